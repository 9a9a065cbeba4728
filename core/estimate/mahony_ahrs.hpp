#pragma once
// Attitude estimate q_bi for the controllers (paper section 3.1): a Mahony complementary filter
// on the gyro and accelerometer at 500 Hz, with proportional and integral (gyro bias) feedback,
// pulled toward the motion-capture attitude q_bv = calibrated marker attitude (section 3.3)
// whenever one arrives, so yaw does not drift with the gyro bias.
//
// In flight a quadrotor's accelerometer reads mostly the thrust direction (body z) rather than
// gravity, so the accelerometer correction is weak, gated on |‖a‖ − g|, and by default off while
// mocap attitude is fresh: then mocap alone sets tilt, yaw and bias.
#include "core/flight/messages.hpp"

namespace ns {

struct MahonyAhrs {
    struct Config {
        // Accelerometer feedback (Crazyflie sensfusion6 defaults): ω += kp·e, ḃ = −ki·e with
        // e = â × v̂ (measured vs. estimated "up" in the body frame).
        float accel_kp = 0.4f;             // rad/s per unit of e
        float accel_ki = 0.001f;           // rad/s² per unit of e
        float accel_gate_m_s2 = 1.0f;      // skip accel samples with |‖a‖ − g| above this
        float accel_kp_with_mocap = 0.0f;  // accelerometer gains while mocap attitude is fresh
        float accel_ki_with_mocap = 0.0f;
        // Motion-capture feedback: the error rotation e_m = log(q̂⁻¹ ⊗ q_bv) is removed with time
        // constant 1/mocap_kp; the bias integrates it with mocap_ki (mocap_kp = 2, mocap_ki = 1
        // give a critically damped bias loop with ω_n = 1 rad/s).
        float mocap_kp = 2.0f;  // 1/s
        float mocap_ki = 1.0f;  // 1/s² (rad/s of bias per rad of error per s)
        // The bias only learns from small errors: a large one (start-up, a bad pose) is not a bias
        // and would wind the integrator up.
        float mocap_bias_max_error_rad = 0.1f;
        float mocap_timeout_s = 0.1f;      // mocap counts as fresh this long after a correction
        float mocap_latency_s = 0.0f;      // age of a mocap attitude on arrival; compensated
        bool snap_to_first_mocap = true;   // take the first mocap attitude after reset() as is
        float gyro_bias_max_rad_s = 0.2f;  // bias estimate clamp (per axis)
    } config;

    Quat q = Quat::Identity();       // q_bi: body → world
    Vec3 gyro_bias = Vec3::Zero();   // estimated, rad/s; subtracted from the gyro
    Vec3 omega_body = Vec3::Zero();  // bias-corrected body rate of the last update, rad/s
    bool accel_used = false;         // the last update used the accelerometer
    float time_s = 0.0f;             // sum of update() dt

    void reset(const Quat& q0 = Quat::Identity(), const Vec3& bias = Vec3::Zero());
    // One IMU sample (filtered gyro and accelerometer), at the attitude rate (500 Hz).
    void update(float dt_s, const ImuSample& imu);
    // A motion-capture body attitude q_bv (q_bm already applied), at its own rate; dt_s is the
    // time since the previous correction (use the nominal period for the first).
    void correctWithMocap(float dt_s, const Quat& q_bv);
    bool mocapFresh() const;
    // The last mocap error rotation e_m in the body frame (rad), for telemetry and tests.
    const Vec3& mocapError() const { return mocap_error_; }

private:
    static constexpr int kHistory = 32;  // 64 ms of attitudes at 500 Hz, for mocap latency
    Quat attitudeAt(float t_s) const;

    Quat history_q_[kHistory];
    float history_t_[kHistory] = {};
    int history_head_ = 0;  // next slot to write
    int history_count_ = 0;
    float last_mocap_s_ = -1.0f;
    bool mocap_seen_ = false;
    Vec3 mocap_error_ = Vec3::Zero();
};

}  // namespace ns
