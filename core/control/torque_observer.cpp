#include "core/control/torque_observer.hpp"

#include <cmath>

namespace ns {

void TorqueObserver::reset() {
    d_hat.setZero();
    z.setZero();
    tau_model.setZero();
    coriolis_prev.setZero();
    initialised = false;
}

Vec3 TorqueObserver::step(float dt_s, const Vec3& inertia_diag_kgm2, const Vec3& omega_body_rad_s,
                          const Vec3& tau_applied_Nm) {
    if (!config.enabled) {
        reset();
        return d_hat;
    }
    const Vec3 h = inertia_diag_kgm2.cwiseProduct(omega_body_rad_s);  // angular momentum Jω
    if (!initialised) {
        // Start from d̂ = 0 at the current rate, i.e. no spurious ω̇ from the first sample.
        z = -config.gain.cwiseProduct(h);
        tau_model = tau_applied_Nm;
        coriolis_prev = h.cross(omega_body_rad_s);
        initialised = true;
    }
    if (dt_s > 0.0f) {
        if (config.actuator_time_constant_s > 0.0f) {
            const float a = 1.0f - std::exp(-dt_s / config.actuator_time_constant_s);
            tau_model += a * (tau_applied_Nm - tau_model);
        } else {
            tau_model = tau_applied_Nm;
        }
        // (Jω)×ω (eq. 2 / 11), averaged over the interval like the ω difference it pairs with.
        const Vec3 coriolis_now = h.cross(omega_body_rad_s);
        const Vec3 coriolis = 0.5f * (coriolis_now + coriolis_prev);
        coriolis_prev = coriolis_now;
        // ż = −K((Jω)×ω + τ + d̂): forward Euler, with d̂ of the previous step. Equal, step for
        // step, to d̂_k = d̂_{k−1} + K dt (d_k − d̂_{k−1}) with d_k from the differenced gyro.
        z -= dt_s * config.gain.cwiseProduct(coriolis + tau_model + d_hat);
    }
    d_hat = z + config.gain.cwiseProduct(h);
    return d_hat;
}

}  // namespace ns
