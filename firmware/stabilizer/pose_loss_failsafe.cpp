#include "firmware/stabilizer/pose_loss_failsafe.hpp"

#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns::fw {
namespace {

bool finite3(const Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

void PoseLossFailsafe::enter(float vz_m_s, float yaw_rad, const Vec3& f_e_hat_N, float height_m,
                             const VehicleConfig& v) {
    active_ = true;
    elapsed_s_ = 0.0f;
    stopped_s_ = 0.0f;
    vz_m_s_ = std::isfinite(vz_m_s) ? vz_m_s : 0.0f;
    yaw_rad_ = yaw_rad;
    f_e_N_ = finite3(f_e_hat_N) ? f_e_hat_N : Vec3::Zero();
    // The last height known above the take-off point bounds how long the descent can take. The
    // dead-reckoned speed drifts with the accelerometer bias, so "stopped" may never show on
    // the floor; past this time the descent is treated as down there (see step()).
    const float clamped_m =
        std::isfinite(height_m) ? std::fmin(std::fmax(0.0f, height_m), 5.0f) : 2.0f;
    ground_s_ = v.failsafe_min_s + clamped_m / std::fmax(0.05f, v.failsafe_descent_m_s) + 0.5f;
}

FailsafeCommand PoseLossFailsafe::step(float dt_s, const Quat& q_bi, const Vec3& accel_body_m_s2,
                                       const Vec3& landing_fast_N, float mass_kg,
                                       const FlightParams& params) {
    // Blind: no position. Touch-down shows as the support force in the raw f_e.
    const VehicleConfig& v = params.vehicle;
    FailsafeCommand cmd;
    cmd.yaw_rad = yaw_rad_;
    elapsed_s_ += dt_s;
    const Vec3 a_world = q_bi * accel_body_m_s2 - Vec3(0.0f, 0.0f, kGravity_m_s2);
    vz_m_s_ += a_world.z() * dt_s;

    const bool down = elapsed_s_ > v.failsafe_min_s &&
                      landing_fast_N.norm() > params.landing.threshold_N &&
                      landing_fast_N.z() > 0.0f;
    if (down || elapsed_s_ > v.failsafe_max_s) {
        cmd.motors_off = true;  // the caller stops the motors and then cancel()s
        return cmd;
    }
    const float az = v.failsafe_vz_gain * (-v.failsafe_descent_m_s - vz_m_s_);
    const float cos_tilt = std::fmax(std::cos(tiltAngle_rad(q_bi)), 0.7f);
    float thrust = (mass_kg * (kGravity_m_s2 + az) - f_e_N_.z()) / cos_tilt;
    // Stopped although told to descend: probably on the ground, where the speed loop alone
    // would hover on the floor with too little support force to see. Halve the thrust; in the
    // air it then falls faster, is no longer "stopped" and the speed loop takes over again.
    // Also past the time the descent from the last known height takes: on the floor the
    // speed loop would otherwise hold most of the weight (too little support force to see)
    // and skid on any tilt.
    const bool stopped = vz_m_s_ > -0.25f * v.failsafe_descent_m_s;
    stopped_s_ = stopped ? stopped_s_ + dt_s : 0.0f;
    if (elapsed_s_ > v.failsafe_min_s && (stopped_s_ > 0.1f || elapsed_s_ > ground_s_)) {
        thrust = std::fmin(thrust, 0.5f * mass_kg * kGravity_m_s2);
    }
    cmd.thrust_N = clampf(thrust, 0.0f, params.position.f_z_max_N);
    return cmd;
}

}  // namespace ns::fw
