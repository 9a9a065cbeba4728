#include "core/control/position_controller.hpp"

namespace ns {
void PositionController::reset() {
    integral.setZero();
    f_i.setZero();
    f.setZero();
    limited[0] = limited[1] = limited[2] = false;
}

Vec3 PositionController::step(float dt_s, float mass_kg, const Vec3& p_d, const Vec3& v_d,
                              const Vec3& a_d, const Vec3& p_hat, const Vec3& v_hat,
                              const Vec3& f_e_hat, bool integrate) {
    const Vec3 e_p = p_hat - p_d;
    if (integrate && dt_s > 0.0f) {
        for (int i = 0; i < 3; ++i) {
            const float d = -gains.ki[i] * e_p[i] * dt_s;
            // Conditional integration: while the output is limited, only unwinding is allowed.
            const bool pushes_out = limited[i] && ((f[i] > 0.0f) == (d > 0.0f));
            if (!pushes_out) {
                integral[i] =
                    clampf(integral[i] + d, -gains.integral_max_m_s2, gains.integral_max_m_s2);
            }
        }
    }
    // eq. 19
    const Vec3 accel =
        a_d - gains.kd.cwiseProduct(v_hat - v_d) - gains.kp.cwiseProduct(e_p) + integral;
    f_i = mass_kg * accel + Vec3(0.0f, 0.0f, mass_kg * kGravity_m_s2);
    // eq. 25 and the force limits
    const Vec3 raw = f_i - f_e_hat;
    f.x() = clampf(raw.x(), -gains.f_xy_max_N, gains.f_xy_max_N);
    f.y() = clampf(raw.y(), -gains.f_xy_max_N, gains.f_xy_max_N);
    f.z() = clampf(raw.z(), gains.f_z_min_N, gains.f_z_max_N);
    for (int i = 0; i < 3; ++i) {
        limited[i] = f[i] != raw[i];
    }
    return f;
}

}  // namespace ns
