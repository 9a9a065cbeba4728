#include "core/control/thrust_to_attitude.hpp"

#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns {

ThrustAttitude thrustToAttitude(const Vec3& f_N, float yaw_rad) {
    ThrustAttitude out;
    const Quat q_yaw = quatFromYaw(yaw_rad);  // eq. 27
    const float norm = f_N.norm();
    out.thrust_N = norm;
    if (norm < 1e-6f) {
        out.q_di = q_yaw;
        return out;
    }
    // eq. 26
    // ‖f‖ + f_z cancels when f points down; (‖f‖ + f_z)(‖f‖ − f_z) = f_x² + f_y² avoids that.
    const float fxy2 = f_N.x() * f_N.x() + f_N.y() * f_N.y();
    const float w = f_N.z() >= 0.0f ? norm + f_N.z() : fxy2 / (norm - f_N.z());
    Quat q_f(w, -f_N.y(), f_N.x(), 0.0f);
    const float qn = q_f.norm();
    if (qn < 1e-6f * norm) {
        // f points (almost) straight down: the arc axis is undefined; pick the heading's x axis
        // so that the flip is a pure roll in the yawed frame.
        const float c = std::cos(yaw_rad), s = std::sin(yaw_rad);
        q_f = Quat(0.0f, c, s, 0.0f);
    } else {
        q_f.coeffs() /= qn;
    }
    out.q_di = q_f * q_yaw;
    return out;
}

}  // namespace ns
