#pragma once
// Quaternion PD attitude law (paper eq. 5, 6, 10).
#include "core/math/types.hpp"

namespace ns {

struct AttitudeGains {
    Vec3 kp{64.0f, 64.0f, 64.0f};  // 1/s², paper section 4
    Vec3 kd{5.0f, 5.0f, 10.0f};    // 1/s
    // false: the paper's 2η̃ε̃ term (= axis·sin θ), whose pull fades beyond 90° and vanishes at
    // 180°. true: 2·sign(η̃)·ε̃ (= axis·2 sin(θ/2)), identical for small errors but strongest at
    // 180°, which helps recovering from an upset.
    bool full_range_error = false;
};

// The proportional error vector 2η̃ε̃ (or 2 sign(η̃) ε̃) of q̃ = conj(q_desired) ⊗ q_body (eq. 5);
// ≈ rotation vector from D to B for small errors.
Vec3 attitudeErrorVector(const Quat& q_desired, const Quat& q_body, bool full_range_error);

// eq. 10: τ = J(−K_d(ω − ω_df) − 2η̃ K_p ε̃) + J α_ff − d̂.
// d_hat_Nm is the torque observer's estimate (eq. 11–12), subtracted so the observer cancels the
// disturbance; alpha_ff_rad_s2 is an optional angular-acceleration feed-forward (zero = paper).
Vec3 attitudeTorque_Nm(const AttitudeGains& gains, const Vec3& inertia_diag_kgm2,
                       const Quat& q_desired, const Vec3& omega_desired_rad_s, const Quat& q_body,
                       const Vec3& omega_body_rad_s, const Vec3& d_hat_Nm = Vec3::Zero(),
                       const Vec3& alpha_ff_rad_s2 = Vec3::Zero());

}  // namespace ns
