#pragma once
// Angular-acceleration based torque disturbance observer (paper eq. 11–12).
#include "core/math/types.hpp"

namespace ns {

// Model (eq. 2): J ω̇ = (Jω)×ω + τ + d, so d = J ω̇ − (Jω)×ω − τ (eq. 11) and
// ḋ̂ = K_DO,a (d − d̂) (eq. 12, a differential equation).
//
// Implementation: the standard disturbance-observer form with the auxiliary state
// z = d̂ − K J ω, whose derivative ż = −K((Jω)×ω + τ + d̂) contains no ω̇. This is exactly
// eq. 11–12 (substitute d̂ = z + KJω into eq. 12) but never differentiates the gyro, so gyro noise
// enters only through the K·J·ω term, and irregular dt needs no special care. Discretised with the
// forward Euler (K dt ≪ 1 at 500 Hz) it equals, step for step, "difference the gyro, then
// low-pass".
//
// The Coriolis term is kept. Sign convention: d̂ is the torque the world adds; the attitude law
// subtracts it from the torque it commands.
struct TorqueObserver {
    struct Config {
        Vec3 gain{6.0f, 6.0f, 6.0f};  // K_DO,a, 1/s (paper section 4)
        bool enabled = true;
        // Optional first-order model of the motors (s): τ_applied is passed through it before
        // entering the observer, so the motor lag is not mistaken for a disturbance. 0 = paper.
        float actuator_time_constant_s = 0.0f;
    } config;

    Vec3 d_hat = Vec3::Zero();      // N·m
    Vec3 z = Vec3::Zero();          // auxiliary DOB state, N·m
    Vec3 tau_model = Vec3::Zero();  // actuator-model output, N·m
    Vec3 coriolis_prev = Vec3::Zero();
    bool initialised = false;

    void reset();
    // tau_applied_Nm: the torque that acted over the elapsed dt (the previous command, after
    // allocation limits). Returns d̂ (zero when disabled).
    Vec3 step(float dt_s, const Vec3& inertia_diag_kgm2, const Vec3& omega_body_rad_s,
              const Vec3& tau_applied_Nm);
};

}  // namespace ns
