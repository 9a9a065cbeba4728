#include "core/estimate/mahony_ahrs.hpp"

#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns {

namespace {

Vec3 clampAbs(const Vec3& v, float limit) {
    return v.cwiseMax(Vec3::Constant(-limit)).cwiseMin(Vec3::Constant(limit));
}

}  // namespace

void MahonyAhrs::reset(const Quat& q0, const Vec3& bias) {
    q = q0.normalized();
    gyro_bias = bias;
    omega_body.setZero();
    accel_used = false;
    time_s = 0.0f;
    history_head_ = 0;
    history_count_ = 0;
    last_mocap_s_ = -1.0f;
    mocap_seen_ = false;
    mocap_error_.setZero();
}

bool MahonyAhrs::mocapFresh() const {
    return mocap_seen_ && time_s - last_mocap_s_ <= config.mocap_timeout_s;
}

void MahonyAhrs::update(float dt_s, const ImuSample& imu) {
    if (!(dt_s > 0.0f) || !imu.gyro_rad_s.allFinite() || !imu.accel_m_s2.allFinite()) {
        return;  // keep the estimate rather than integrate garbage into it
    }
    const bool with_mocap = mocapFresh();
    const float kp = with_mocap ? config.accel_kp_with_mocap : config.accel_kp;
    const float ki = with_mocap ? config.accel_ki_with_mocap : config.accel_ki;

    Vec3 correction = Vec3::Zero();
    const float a_norm = imu.accel_m_s2.norm();
    accel_used = (kp > 0.0f || ki > 0.0f) && a_norm > 0.0f &&
                 std::fabs(a_norm - kGravity_m_s2) < config.accel_gate_m_s2;
    if (accel_used) {
        // World "up" seen from the estimated body, against the measured specific force (which
        // points up at rest). e is the body rotation that turns the first onto the second.
        const Vec3 up_est = q.conjugate() * Vec3::UnitZ();
        const Vec3 e = (imu.accel_m_s2 / a_norm).cross(up_est);
        correction = kp * e;
        gyro_bias = clampAbs(gyro_bias - ki * dt_s * e, config.gyro_bias_max_rad_s);
    }

    omega_body = imu.gyro_rad_s - gyro_bias;
    q = integrateBodyRate(q, omega_body + correction, dt_s);
    time_s += dt_s;

    history_q_[history_head_] = q;
    history_t_[history_head_] = time_s;
    history_head_ = (history_head_ + 1) % kHistory;
    if (history_count_ < kHistory) {
        ++history_count_;
    }
}

Quat MahonyAhrs::attitudeAt(float t_s) const {
    // The stored attitude nearest to t_s (the oldest one if the history does not reach back that
    // far). Nearest, not "at or before": the clock is a float sum of dt and drifts by a few µs.
    Quat best = q;
    float best_gap = 1e30f;
    for (int i = 1; i <= history_count_; ++i) {
        const int idx = (history_head_ - i + kHistory) % kHistory;
        const float gap = std::fabs(history_t_[idx] - t_s);
        if (gap > best_gap) {
            break;  // entries only get older from here
        }
        best_gap = gap;
        best = history_q_[idx];
    }
    return best;
}

void MahonyAhrs::correctWithMocap(float dt_s, const Quat& q_bv_in) {
    const float n = q_bv_in.norm();
    if (!(n > 0.5f && n < 2.0f)) {
        return;  // not an attitude (NaN, zero): ignore, do not count it as fresh
    }
    const Quat q_bv(q_bv_in.coeffs() / n);
    if (config.snap_to_first_mocap && !mocap_seen_) {
        q = q_bv;
        history_count_ = 0;  // older attitudes belong to the wrong estimate
        mocap_seen_ = true;
        last_mocap_s_ = time_s;
        mocap_error_.setZero();
        return;
    }
    mocap_seen_ = true;
    last_mocap_s_ = time_s;
    if (!(dt_s > 0.0f)) {
        return;
    }

    // Compare with the estimate from when the pose was taken, then carry the error (a rotation
    // of the body frame at that time) into today's body frame before applying it.
    const bool delayed = config.mocap_latency_s > 0.0f && history_count_ > 0;
    const Quat q_then = delayed ? attitudeAt(time_s - config.mocap_latency_s) : q;
    const Vec3 e_then = quatToRotationVector(q_then.conjugate() * q_bv);
    const Vec3 e = delayed ? Vec3(q.conjugate() * (q_then * e_then)) : e_then;
    mocap_error_ = e;

    const float fraction = 1.0f - std::exp(-config.mocap_kp * dt_s);
    q = integrateBodyRate(q, fraction * e, 1.0f);
    if (e.squaredNorm() < config.mocap_bias_max_error_rad * config.mocap_bias_max_error_rad) {
        gyro_bias = clampAbs(gyro_bias - config.mocap_ki * dt_s * e, config.gyro_bias_max_rad_s);
    }
}

}  // namespace ns
