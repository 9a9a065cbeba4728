#include "firmware/stabilizer/attitude_estimate.hpp"

namespace ns::fw {

bool AttitudeEstimate::configure(const FlightParams& params) {
    const VehicleConfig& v = params.vehicle;
    if (gyro_lpf_.axis[0].config.cutoff_hz != v.gyro_lpf_hz ||
        gyro_lpf_.axis[0].config.sample_rate_hz != v.tick_rate_hz) {
        gyro_lpf_.init(v.tick_rate_hz, v.gyro_lpf_hz);
        gyro_lpf_.reset(gyro_rad_s_);
    }
    bool accel_changed = false;
    if (accel_lpf_.axis[0].config.cutoff_hz != v.accel_lpf_hz ||
        accel_lpf_.axis[0].config.sample_rate_hz != v.tick_rate_hz) {
        accel_lpf_.init(v.tick_rate_hz, v.accel_lpf_hz);
        accel_lpf_.reset(accel_m_s2_);
        accel_changed = true;
    }
    ahrs_.config = params.ahrs;
    return accel_changed;
}

void AttitudeEstimate::resetFilters() {
    gyro_lpf_.reset();
    accel_lpf_.reset(Vec3(0.0f, 0.0f, kGravity_m_s2));
}

void AttitudeEstimate::filterImu(const ImuSample& imu) {
    gyro_rad_s_ = gyro_lpf_.step(imu.gyro_rad_s);
    accel_m_s2_ = accel_lpf_.step(imu.accel_m_s2);
}

void AttitudeEstimate::update(float dt_s, std::uint64_t tick, float tick_s, const Quat* q_bv) {
    ImuSample filtered;
    filtered.gyro_rad_s = gyro_rad_s_;
    filtered.accel_m_s2 = accel_m_s2_;
    ahrs_.update(dt_s, filtered);
    if (q_bv != nullptr) {
        const float since_s =
            ready_ ? static_cast<float>(tick - last_correction_tick_) * tick_s : 0.01f;
        ahrs_.correctWithMocap(since_s, *q_bv);
        last_correction_tick_ = tick;
        ready_ = true;
    }
    q_bi_ = ahrs_.q;
    omega_rad_s_ = ahrs_.omega_body;
}

void AttitudeEstimate::restartAt(const Quat& q_bv) {
    ahrs_.reset(q_bv, ahrs_.gyro_bias);
    q_bi_ = ahrs_.q;
}

}  // namespace ns::fw
