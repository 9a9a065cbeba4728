#include "core/control/attitude_controller.hpp"

#include "core/math/quaternion.hpp"

namespace ns {

Vec3 attitudeErrorVector(const Quat& q_desired, const Quat& q_body, bool full_range_error) {
    const Quat e = quatError(q_desired, q_body);  // eq. 5, w ≥ 0
    if (full_range_error) {
        return 2.0f * e.vec();
    }
    return 2.0f * e.w() * e.vec();
}

Vec3 attitudeTorque_Nm(const AttitudeGains& gains, const Vec3& inertia_diag_kgm2,
                       const Quat& q_desired, const Vec3& omega_desired_rad_s, const Quat& q_body,
                       const Vec3& omega_body_rad_s, const Vec3& d_hat_Nm,
                       const Vec3& alpha_ff_rad_s2) {
    const Vec3 err = attitudeErrorVector(q_desired, q_body, gains.full_range_error);
    // eq. 6 / eq. 10
    const Vec3 accel = -gains.kd.cwiseProduct(omega_body_rad_s - omega_desired_rad_s) -
                       gains.kp.cwiseProduct(err) + alpha_ff_rad_s2;
    return inertia_diag_kgm2.cwiseProduct(accel) - d_hat_Nm;
}

}  // namespace ns
