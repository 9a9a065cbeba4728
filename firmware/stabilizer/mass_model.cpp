#include "firmware/stabilizer/mass_model.hpp"

#include <cmath>

namespace ns::fw {

void ThrustModel::configureLowPass(float sample_rate_hz, float cutoff_hz) {
    lpf_.init(sample_rate_hz, cutoff_hz);
    lpf_.reset(thrust_N_);
}

void ThrustModel::step(float dt_s, const std::array<float, 4>& motor_target_N,
                       const VehicleConfig& v, const AllocationConfig& allocation) {
    float sum = 0.0f;
    for (int i = 0; i < 4; ++i) {
        const float target = motor_target_N[i];
        const float tau = target > motor_N_[i] ? v.motor_tau_up_s : v.motor_tau_down_s;
        const float a = tau > 0.0f ? 1.0f - std::exp(-dt_s / tau) : 1.0f;
        motor_N_[i] += a * (target - motor_N_[i]);
        sum += motor_N_[i];
    }
    const Vec4 omega =
        allocationMatrix(allocation) * Vec4(motor_N_[0], motor_N_[1], motor_N_[2], motor_N_[3]);
    torque_Nm_ = omega.head<3>();
    const float filtered = lpf_.step(sum);
    thrust_N_ = v.thrust_model_lpf ? filtered : sum;
}

void MassEstimate::step(float dt_s, bool adapt, const FlightCondition& flight,
                        float accel_body_z_m_s2, float thrust_N, const VehicleConfig& v) {
    if (!adapt || v.thrust_ratio_time_s <= 0.0f) {
        thrust_ratio_ = 1.0f;
        mass_kg_ = v.mass_kg;
        return;
    }
    const float hover_N = v.mass_kg * kGravity_m_s2;
    // The specific force along body z is thrust / true mass whatever the vehicle accelerates, so
    // the ratio can be learnt from lift-off on; only contact (the floor's support, a bump) and
    // drag disturb it, hence free flight only and a slow filter.
    const bool off_ground =
        flight.flying || (flight.taking_off && flight.z_m > flight.takeoff_z_m + 0.1f);
    if (off_ground && !flight.failsafe && thrust_N > 0.5f * hover_N) {
        const float ratio = clampf(v.mass_kg * accel_body_z_m_s2 / thrust_N, 0.7f, 1.3f);
        thrust_ratio_ += (1.0f - std::exp(-dt_s / v.thrust_ratio_time_s)) * (ratio - thrust_ratio_);
    }
    mass_kg_ = v.mass_kg / thrust_ratio_;
}

}  // namespace ns::fw
