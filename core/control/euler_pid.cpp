#include "core/control/euler_pid.hpp"

#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns {
void EulerPid::reset() {
    pos_integral.setZero();
    vel_integral.setZero();
    att_integral.setZero();
    euler_desired.setZero();
    rate_desired.setZero();
}

Vec3 EulerPid::rateStep(const Vec3& rate_desired_rad_s, const Vec3& omega_body_rad_s,
                        const Vec3& inertia_diag_kgm2) const {
    return inertia_diag_kgm2.cwiseProduct(
        config.rate_kp.cwiseProduct(rate_desired_rad_s - omega_body_rad_s));
}

Vec3 EulerPid::attitudeStep(float dt_s, const Vec3& euler_desired_rad, float yaw_rate_desired_rad_s,
                            const Quat& q_bi, const Vec3& omega_body_rad_s,
                            const Vec3& inertia_diag_kgm2) {
    const Vec3 euler = quatToEuler(q_bi);
    Vec3 err = euler_desired_rad - euler;
    err.z() = wrapAngle_rad(err.z());
    const float il = config.att_integral_limit_rad_s;
    for (int i = 0; i < 3; ++i) {
        if (dt_s > 0.0f) {
            att_integral[i] = clampf(att_integral[i] + err[i] * dt_s, -il, il);
        }
        const float r = config.att_kp[i] * err[i] + config.att_ki[i] * att_integral[i] +
                        (i == 2 ? yaw_rate_desired_rad_s : 0.0f);
        rate_desired[i] = clampf(r, -config.rate_max_rad_s[i], config.rate_max_rad_s[i]);
    }
    return rateStep(rate_desired, omega_body_rad_s, inertia_diag_kgm2);
}

ThrustAttitude EulerPid::positionStep(float dt_s, float mass_kg, const Vec3& p_d, const Vec3& v_d,
                                      const Vec3& p_hat, const Vec3& v_hat, float yaw_rad,
                                      bool integrate) {
    const bool run_i = integrate && dt_s > 0.0f;
    const Vec3 e_p = p_d - p_hat;
    Vec3 v_sp;
    for (int i = 0; i < 3; ++i) {
        if (run_i) {
            pos_integral[i] = clampf(pos_integral[i] + e_p[i] * dt_s,
                                     -config.pos_integral_limit_m_s, config.pos_integral_limit_m_s);
        }
        v_sp[i] = v_d[i] + config.pos_kp[i] * e_p[i] + config.pos_ki[i] * pos_integral[i];
    }
    v_sp.x() = clampf(v_sp.x(), -config.vel_max_xy_m_s, config.vel_max_xy_m_s);
    v_sp.y() = clampf(v_sp.y(), -config.vel_max_xy_m_s, config.vel_max_xy_m_s);
    v_sp.z() = clampf(v_sp.z(), -config.vel_max_z_m_s, config.vel_max_z_m_s);

    const Vec3 e_v = v_sp - v_hat;
    Vec3 out;
    for (int i = 0; i < 3; ++i) {
        if (run_i) {
            vel_integral[i] = clampf(vel_integral[i] + e_v[i] * dt_s, -config.vel_integral_limit_m,
                                     config.vel_integral_limit_m);
        }
        out[i] = config.vel_kp[i] * e_v[i] + config.vel_ki[i] * vel_integral[i];
    }
    // out.x/y are tilts towards world +x/+y; rotate into the heading frame. A positive pitch
    // (about +y) tilts thrust towards +x; a positive roll (about +x) tilts it towards −y.
    const float c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const float fwd = c * out.x() + s * out.y();
    const float left = -s * out.x() + c * out.y();
    const float lim = config.angle_limit_rad;
    const float pitch = clampf(fwd, -lim, lim);
    const float roll = clampf(-left, -lim, lim);
    float thrust = mass_kg * (kGravity_m_s2 + out.z());
    if (config.tilt_compensation) {
        thrust /= std::cos(roll) * std::cos(pitch);
    }
    ThrustAttitude res;
    res.thrust_N = clampf(thrust, config.thrust_min_N, config.thrust_max_N);
    euler_desired = Vec3(roll, pitch, yaw_rad);
    res.q_di = eulerToQuat(roll, pitch, yaw_rad);
    return res;
}

}  // namespace ns
