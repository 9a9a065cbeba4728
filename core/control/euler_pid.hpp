#pragma once
// The original Crazyflie 2.0 cascade controller (the baseline the paper replaced), written from
// its description: Euler position PID → roll/pitch/thrust (100 Hz); PI Euler-angle loop → body
// rate setpoints and P rate loop → torques (500 Hz). SI units throughout.
#include "core/control/thrust_to_attitude.hpp"
#include "core/math/types.hpp"

namespace ns {

// Gains are the firmware's legacy PID defaults converted to SI for a 33 g vehicle
// (docs/core-api.md, "Vehicle model facts"), using a hover thrust slope of ≈2.5e-6 N per PWM count
// per motor, L cos45° = 0.0325 m, k = 0.006 m and the legacy mixer (±roll/2, ±pitch/2, ±yaw per
// motor):
//  - rate roll/pitch KP 250 /(°/s) → τ = 2.4e-3 N·m per rad/s → /J ≈ 140 1/s; yaw KP 120 →
//    4.2e-4 N·m per rad/s → /J_z ≈ 14 1/s;
//  - attitude KP 6, KI 3 (yaw KI 1), integral limit 20°·s — unit-free;
//  - velocity xy KP 25°/(m/s), KI 1°/m; velocity z KP 25, KI 15 (×1000 PWM) → ≈7 and 4 m/s²
//    per m/s and per m; position KP 2 (z KI 0.5); velocity setpoint limit 1 m/s; angle limit 20°.
// The converted roll/pitch rate gain (≈140 1/s) limit-cycles with the simulator's 60 ms motor lag,
// 80 Hz gyro filter and a one-tick delay (the real firmware adds rate I and D terms that a pure P
// loop lacks); 70 1/s keeps margin up to ≈100 ms motor lag, so that is the default.
struct EulerPidConfig {
    // position → velocity setpoint
    Vec3 pos_kp{2.0f, 2.0f, 2.0f};        // 1/s
    Vec3 pos_ki{0.0f, 0.0f, 0.5f};        // 1/s²
    float pos_integral_limit_m_s = 1.0f;  // per axis, on ∫e (m·s)
    float vel_max_xy_m_s = 1.0f;
    float vel_max_z_m_s = 1.0f;
    // velocity → roll/pitch (rad per m/s) and vertical acceleration (m/s² per m/s)
    Vec3 vel_kp{0.436f, 0.436f, 7.0f};
    Vec3 vel_ki{0.0175f, 0.0175f, 4.0f};
    float vel_integral_limit_m = 1.0f;  // per axis, on ∫e (m)
    float angle_limit_rad = 0.349f;     // 20°
    float thrust_min_N = 0.0f;
    float thrust_max_N = 0.6f;
    bool tilt_compensation = false;  // divide thrust by cos(roll)cos(pitch); the original does not
    // attitude angle PI → rate setpoint
    Vec3 att_kp{6.0f, 6.0f, 6.0f};             // 1/s
    Vec3 att_ki{3.0f, 3.0f, 1.0f};             // 1/s²
    float att_integral_limit_rad_s = 0.349f;   // per axis, on ∫e (rad·s)
    Vec3 rate_max_rad_s{3.49f, 3.49f, 3.49f};  // 200 °/s
    // body rate P → torque = J · rate_kp · (ω_d − ω)
    Vec3 rate_kp{70.0f, 70.0f, 14.0f};  // 1/s (see above: half the legacy roll/pitch value)
};

struct EulerPid {
    using Config = EulerPidConfig;
    Config config;
    Vec3 pos_integral = Vec3::Zero();   // m·s
    Vec3 vel_integral = Vec3::Zero();   // m
    Vec3 att_integral = Vec3::Zero();   // rad·s
    Vec3 euler_desired = Vec3::Zero();  // last positionStep output: roll, pitch, yaw (rad)
    Vec3 rate_desired = Vec3::Zero();   // last attitudeStep rate setpoint (rad/s)

    void reset();

    // Angle loop (PI, ZYX Euler errors, yaw wrapped) → rate setpoint (+ yaw-rate feed-forward),
    // then the P rate loop. Returns the body torque (N·m).
    Vec3 attitudeStep(float dt_s, const Vec3& euler_desired_rad, float yaw_rate_desired_rad_s,
                      const Quat& q_bi, const Vec3& omega_body_rad_s,
                      const Vec3& inertia_diag_kgm2);

    // The rate loop alone (also used by attitudeStep).
    Vec3 rateStep(const Vec3& rate_desired_rad_s, const Vec3& omega_body_rad_s,
                  const Vec3& inertia_diag_kgm2) const;

    // Position P (+ z integral) → velocity setpoint (+ v_d feed-forward, limited), velocity PI →
    // world-frame tilt commands rotated into the heading frame (yaw) → roll/pitch, and
    // thrust = m(g + a_z). integrate = false holds the integrals (on the ground).
    // Returns thrust and q_di; euler_desired keeps roll, pitch, yaw.
    ThrustAttitude positionStep(float dt_s, float mass_kg, const Vec3& p_d, const Vec3& v_d,
                                const Vec3& p_hat, const Vec3& v_hat, float yaw_rad,
                                bool integrate = true);
};

}  // namespace ns
