#pragma once
// Flat float layouts of the attitude and position steps' inputs and outputs, shared by the host
// recorder (tests/cf2/record_vectors.cpp, which writes them as hex-float tables) and the QEMU
// image (which replays the inputs and compares its outputs). Every output the step produces is
// in the record, so a difference anywhere in the chain shows.
#include <cmath>

#include "firmware/cf2/flight_steps.hpp"

namespace ns::cf2::vectors {

inline constexpr int kAttitudeIn = 1 + 4 + 4 + 3 + 1;
inline constexpr int kAttitudeOut = 4 + 3 + 3 + 3 + 4 + 3;
inline constexpr int kPositionIn = 1 + 3 + 1 + 3 + 3 + 4 + 3 + 1 + 1;
inline constexpr int kPositionOut = 3 * 7 + 1 + 4;

// Physical quantity of each output value (same order as pack()). The comparison's absolute floor
// is a fraction of the largest magnitude of that quantity over the run (tests/cf2 computes it):
// a torque near zero is judged against the run's torques, not against itself.
enum Quantity : unsigned char { kForce, kTorque, kUnit, kRate, kPosition, kVelocity, kAccel };
inline constexpr Quantity kAttitudeOutQuantity[kAttitudeOut] = {
    kForce,  kForce,  kForce,  kForce,                             // motor thrusts
    kTorque, kTorque, kTorque, kTorque, kTorque, kTorque,          // τ commanded, achieved
    kTorque, kTorque, kTorque,                                     // d̂
    kUnit,   kUnit,   kUnit,   kUnit,   kRate,   kRate,   kRate};  // q_df, ω_df
inline constexpr Quantity kPositionOutQuantity[kPositionOut] = {
    kPosition, kPosition, kPosition, kVelocity, kVelocity, kVelocity,  // p_d, v_d
    kAccel,    kAccel,    kAccel,    kPosition, kPosition, kPosition,  // a_d, p̂
    kVelocity, kVelocity, kVelocity, kForce,    kForce,    kForce,     // v̂, f̂_e
    kForce,    kForce,    kForce,    kForce,                           // f, T
    kUnit,     kUnit,     kUnit,     kUnit};                           // q_di

namespace detail {
inline void put(float*& p, float v) {
    *p++ = v;
}
inline void put(float*& p, const Vec3& v) {
    for (int i = 0; i < 3; ++i) {
        *p++ = v[i];
    }
}
inline void put(float*& p, const Quat& q) {
    *p++ = q.w();
    *p++ = q.x();
    *p++ = q.y();
    *p++ = q.z();
}
inline float getf(const float*& p) {
    return *p++;
}
inline Vec3 get3(const float*& p) {
    const Vec3 v(p[0], p[1], p[2]);
    p += 3;
    return v;
}
inline Quat getq(const float*& p) {
    const Quat q(p[0], p[1], p[2], p[3]);
    p += 4;
    return q;
}
}  // namespace detail

inline void pack(const AttitudeStepInput& in, float* p) {
    using detail::put;
    put(p, in.dt_s);
    put(p, in.q_di);
    put(p, in.q_bi);
    put(p, in.omega_body_rad_s);
    put(p, in.thrust_N);
}
inline AttitudeStepInput unpackAttitudeInput(const float* p) {
    using namespace detail;
    AttitudeStepInput in;
    in.dt_s = getf(p);
    in.q_di = getq(p);
    in.q_bi = getq(p);
    in.omega_body_rad_s = get3(p);
    in.thrust_N = getf(p);
    return in;
}
inline void pack(const AttitudeStepOutput& out, float* p) {
    using detail::put;
    for (float t : out.motor_thrust_N) {
        put(p, t);
    }
    put(p, out.tau_cmd_Nm);
    put(p, out.tau_achieved_Nm);
    put(p, out.d_hat_Nm);
    put(p, out.q_df);
    put(p, out.omega_df_rad_s);
}

inline void pack(const PositionStepInput& in, float* p) {
    using detail::put;
    put(p, in.dt_s);
    put(p, in.setpoint_m);
    put(p, in.yaw_rad);
    put(p, in.position_m);
    put(p, in.velocity_m_s);
    put(p, in.q_bi);
    put(p, in.accel_body_m_s2);
    put(p, in.thrust_N);
    put(p, in.integrate ? 1.0f : 0.0f);
}
inline PositionStepInput unpackPositionInput(const float* p) {
    using namespace detail;
    PositionStepInput in;
    in.dt_s = getf(p);
    in.setpoint_m = get3(p);
    in.yaw_rad = getf(p);
    in.position_m = get3(p);
    in.velocity_m_s = get3(p);
    in.q_bi = getq(p);
    in.accel_body_m_s2 = get3(p);
    in.thrust_N = getf(p);
    in.integrate = getf(p) != 0.0f;
    return in;
}
inline void pack(const PositionStepOutput& out, float* p) {
    using detail::put;
    put(p, out.p_d);
    put(p, out.v_d);
    put(p, out.a_d);
    put(p, out.p_hat);
    put(p, out.v_hat);
    put(p, out.f_e_hat_N);
    put(p, out.f_N);
    put(p, out.thrust_N);
    put(p, out.q_di);
}

// The comparison rule: |a − b| ≤ rel·max(|a|, |b|) + abs_floor. The floor covers values that
// are zero up to rounding (a torque that cancels, an observer at rest), where a relative bound
// is meaningless; it is small against every signal's scale (N, N·m ~1e-5 at hover, rad, m).
inline constexpr float kRelTol = 1e-5f;
inline constexpr float kAbsFloor = 1e-7f;
inline bool close(float a, float b, float rel = kRelTol, float abs_floor = kAbsFloor) {
    if (std::isnan(a) || std::isnan(b)) {
        return std::isnan(a) && std::isnan(b);
    }
    const float m = std::fabs(a) > std::fabs(b) ? std::fabs(a) : std::fabs(b);
    return std::fabs(a - b) <= rel * m + abs_floor;
}

}  // namespace ns::cf2::vectors
