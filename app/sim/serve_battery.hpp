#pragma once
// The simulated battery and the current the paper's onboard current-measurement module reads.
// Electrical model per motor: I = k·T^1.5 (momentum theory: rotor power ∝ T^1.5 at hover, and at
// a nearly constant voltage current follows power), plus the electronics' idle draw. Defaults:
// k = 21 A/N^1.5 gives 0.5 A per motor at the 34 g vehicle's hover thrust (~2.1 A total, about
// 7 min from a 250 mAh pack, what a Crazyflie 2.1 flies); internal resistance 0.15 Ω reproduces
// the sag of docs/core-api.md, "Vehicle model facts" (4.0 V → ~3.3 V at full thrust).
#include <array>
#include <cstdint>

#include "app/sim/sim_random.hpp"

namespace ns::sim {

struct BatteryParams {
    double capacity_mAh = 250.0;
    double initial_charge = 0.95;  // fraction of capacity
    double internal_ohm = 0.15;
    double k_A_per_N15 = 21.0;
    double idle_A = 0.10;
    double sensor_noise_A = 0.01;  // the measurement module's noise (1σ per sample)
    double sensor_noise_V = 0.002;
};

class BatteryModel {
public:
    explicit BatteryModel(const BatteryParams& params = {}, std::uint64_t seed = 1);

    // Advances by dt with the motors producing `thrust_N`.
    void step(double dt_s, const std::array<double, 4>& thrust_N);

    double current_A() const { return current_; }  // true
    double voltage_V() const { return voltage_; }  // true, at the terminals
    double charge() const { return charge_; }      // fraction left
    // What the onboard sensors read (with noise).
    double measuredCurrent_A() { return current_ + rng_.normal(params_.sensor_noise_A); }
    double measuredVoltage_V() { return voltage_ + rng_.normal(params_.sensor_noise_V); }

    // Open-circuit voltage of a 1S LiPo at a charge fraction.
    static double openCircuitVoltage(double charge);
    static double motorCurrent_A(double thrust_N, double k);

private:
    BatteryParams params_;
    SimRandom rng_;
    double charge_;
    double current_ = 0.0;
    double voltage_ = 0.0;
};

}  // namespace ns::sim
