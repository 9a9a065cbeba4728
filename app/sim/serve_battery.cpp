#include "app/sim/serve_battery.hpp"

#include <algorithm>
#include <cmath>

namespace ns::sim {

BatteryModel::BatteryModel(const BatteryParams& params, std::uint64_t seed)
    : params_(params), rng_(seed), charge_(std::clamp(params.initial_charge, 0.0, 1.0)) {
    voltage_ = openCircuitVoltage(charge_) - params_.idle_A * params_.internal_ohm;
    current_ = params_.idle_A;
}

double BatteryModel::openCircuitVoltage(double charge) {
    // Rest voltage vs charge of a small LiPo cell (the inverse of the firmware's level table).
    static constexpr double kCharge[] = {0.0, 0.05, 0.15, 0.30, 0.45, 0.60, 0.75, 0.90, 1.0};
    static constexpr double kVolt[] = {3.00, 3.50, 3.68, 3.74, 3.80, 3.90, 4.00, 4.10, 4.20};
    const double c = std::clamp(charge, 0.0, 1.0);
    for (int i = 1; i < 9; ++i) {
        if (c <= kCharge[i]) {
            const double f = (c - kCharge[i - 1]) / (kCharge[i] - kCharge[i - 1]);
            return kVolt[i - 1] + f * (kVolt[i] - kVolt[i - 1]);
        }
    }
    return kVolt[8];
}

double BatteryModel::motorCurrent_A(double thrust_N, double k) {
    return thrust_N > 0.0 ? k * std::pow(thrust_N, 1.5) : 0.0;
}

void BatteryModel::step(double dt_s, const std::array<double, 4>& thrust_N) {
    double i = params_.idle_A;
    for (double t : thrust_N) {
        i += motorCurrent_A(t, params_.k_A_per_N15);
    }
    current_ = i;
    charge_ = std::max(0.0, charge_ - i * dt_s / 3.6 / params_.capacity_mAh);
    voltage_ = std::max(0.0, openCircuitVoltage(charge_) - i * params_.internal_ohm);
}

}  // namespace ns::sim
