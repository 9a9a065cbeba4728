#pragma once
// Acceleration-based external force observer (paper eq. 22–24).
#include "core/math/types.hpp"

namespace ns {

// Model (eq. 1, world z up): m p̈ = −m g e3 + R_ib [0 0 T] + f_e. The accelerometer reads the
// specific force a_b = R_ibᵀ(p̈ + g e3), so f_e = m R_ib a_b − R_ib [0 0 T] (eq. 23, from eq. 22).
// Resting on the ground with T = 0 this gives f_e = +m g e3 (what the landing detector tests);
// in exact hover it is zero. ḟ̂_e = K_DO,p (f_e − f̂_e) (eq. 24, a differential equation),
// discretised with the exact first-order factor 1 − e^{−K dt}.
struct ForceObserver {
    struct Config {
        Vec3 gain{2.5f, 2.5f, 3.0f};  // K_DO,p, 1/s (paper section 4)
        bool enabled = true;
    } config;

    Vec3 f_e_raw = Vec3::Zero();  // eq. 23, unfiltered (the collision detector's input), N
    Vec3 f_e_hat = Vec3::Zero();  // eq. 24, N (zero when disabled)

    void reset(const Vec3& f0 = Vec3::Zero());
    // thrust_N: the collective thrust acting on the body (ideally the allocation's achieved T).
    Vec3 step(float dt_s, float mass_kg, const Quat& q_bi, const Vec3& accel_body_m_s2,
              float thrust_N);
};

// eq. 23 alone.
Vec3 externalForce_N(float mass_kg, const Quat& q_bi, const Vec3& accel_body_m_s2, float thrust_N);

}  // namespace ns
