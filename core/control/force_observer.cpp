#include "core/control/force_observer.hpp"

#include <cmath>

namespace ns {

Vec3 externalForce_N(float mass_kg, const Quat& q_bi, const Vec3& accel_body_m_s2, float thrust_N) {
    // eq. 22 in the body frame, rotated into the world (eq. 23): one rotation instead of two.
    const Vec3 f_body = mass_kg * accel_body_m_s2 - Vec3(0.0f, 0.0f, thrust_N);
    return q_bi * f_body;
}

void ForceObserver::reset(const Vec3& f0) {
    f_e_raw = f0;
    f_e_hat = f0;
}

Vec3 ForceObserver::step(float dt_s, float mass_kg, const Quat& q_bi, const Vec3& accel_body_m_s2,
                         float thrust_N) {
    f_e_raw = externalForce_N(mass_kg, q_bi, accel_body_m_s2, thrust_N);
    if (!config.enabled) {
        f_e_hat.setZero();
        return f_e_hat;
    }
    if (dt_s > 0.0f) {
        for (int i = 0; i < 3; ++i) {
            const float a = 1.0f - std::exp(-config.gain[i] * dt_s);
            f_e_hat[i] += a * (f_e_raw[i] - f_e_hat[i]);  // eq. 24
        }
    }
    return f_e_hat;
}

}  // namespace ns
