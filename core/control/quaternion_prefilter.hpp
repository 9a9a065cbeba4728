#pragma once
// Second-order quaternion prefilter with angular-velocity feed-forward (paper eq. 7–9).
#include "core/math/types.hpp"

namespace ns {

// With q̃_f = conj(q_di) ⊗ q_df (eq. 7):
//   ω̇_df = k_stiff·(−2 η̃_f ε̃_f) − k_damp·ω_df     (eq. 8, a differential equation)
//   q̇_df = ½ q_df ⊗ ω_df                            (eq. 9)
// For small errors each axis is θ̈ + k_damp θ̇ + k_stiff θ = 0.
// The paper prints one gain α = 36. Taken literally (k_stiff = k_damp = α) the poles are
// s = −35.0 and s ≈ −1.03 rad/s: heavily overdamped, and the slow pole makes q_df settle in
// ~4 s. The defaults keep the paper's value; an improved controller sets
// stiffness = ω_n², damping = 2ζω_n (e.g. ω_n = 20, ζ = 1 → 400, 40).
struct QuaternionPrefilter {
    struct Config {
        float stiffness = 36.0f;        // 1/s²
        float damping = 36.0f;          // 1/s
        bool full_range_error = false;  // 2 sign(η̃)ε̃ instead of 2η̃ε̃ (see AttitudeGains)
    } config;

    Quat q_df = Quat::Identity();
    Vec3 omega_df = Vec3::Zero();      // rad/s, in the frame of q_df
    Vec3 omega_dot_df = Vec3::Zero();  // rad/s², last ω̇_df (available as feed-forward)

    void reset(const Quat& q, const Vec3& omega = Vec3::Zero());
    // Semi-implicit Euler: ω_df is updated first and q_df is then rotated by exactly ω_df·dt,
    // so the finite-difference rate of q_df equals ω_df at every step.
    void step(float dt_s, const Quat& q_di);
};

}  // namespace ns
