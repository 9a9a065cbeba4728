#include "core/math/quaternion.hpp"

#include <cmath>

namespace ns {

Quat quatError(const Quat& q_d, const Quat& q_b) {
    Quat e = q_d.conjugate() * q_b;  // eq. 5
    if (e.w() < 0.0f) {
        e.coeffs() = -e.coeffs();
    }
    return e;
}

Vec3 quatToEuler(const Quat& q) {
    const float w = q.w(), x = q.x(), y = q.y(), z = q.z();
    const float roll = std::atan2(2.0f * (w * x + y * z), 1.0f - 2.0f * (x * x + y * y));
    float s = 2.0f * (w * y - z * x);
    s = s > 1.0f ? 1.0f : (s < -1.0f ? -1.0f : s);
    const float pitch = std::asin(s);
    const float yaw = std::atan2(2.0f * (w * z + x * y), 1.0f - 2.0f * (y * y + z * z));
    return {roll, pitch, yaw};
}

Quat eulerToQuat(float roll_rad, float pitch_rad, float yaw_rad) {
    const float cr = std::cos(0.5f * roll_rad), sr = std::sin(0.5f * roll_rad);
    const float cp = std::cos(0.5f * pitch_rad), sp = std::sin(0.5f * pitch_rad);
    const float cy = std::cos(0.5f * yaw_rad), sy = std::sin(0.5f * yaw_rad);
    return Quat(cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr,
                cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr);
}

Quat quatFromYaw(float yaw_rad) {
    return Quat(std::cos(0.5f * yaw_rad), 0.0f, 0.0f, std::sin(0.5f * yaw_rad));  // eq. 27
}

float tiltAngle_rad(const Quat& q_bi) {
    // Third column of R(q): body z in world. atan2 keeps precision near 0 and π, unlike acos.
    const float x = q_bi.x(), y = q_bi.y(), z = q_bi.z(), w = q_bi.w();
    const float zx = 2.0f * (x * z + w * y);
    const float zy = 2.0f * (y * z - w * x);
    const float zz = 1.0f - 2.0f * (x * x + y * y);
    return std::atan2(std::sqrt(zx * zx + zy * zy), zz);
}

Quat integrateBodyRate(const Quat& q, const Vec3& omega_body_rad_s, float dt_s) {
    const Vec3 phi = omega_body_rad_s * dt_s;
    const float angle = phi.norm();
    Quat dq;
    if (angle < 1e-6f) {
        // Second-order series of exp(½ φ): avoids 0/0 and is exact to float precision here.
        dq = Quat(1.0f - angle * angle / 8.0f, 0.5f * phi.x(), 0.5f * phi.y(), 0.5f * phi.z());
    } else {
        const float s = std::sin(0.5f * angle) / angle;
        dq = Quat(std::cos(0.5f * angle), s * phi.x(), s * phi.y(), s * phi.z());
    }
    Quat out = q * dq;
    out.normalize();
    return out;
}

Vec3 quatToRotationVector(const Quat& q) {
    Quat p = q;
    if (p.w() < 0.0f) {
        p.coeffs() = -p.coeffs();
    }
    const Vec3 v = p.vec();
    const float s = v.norm();
    if (s < 1e-7f) {
        return 2.0f * v;
    }
    const float angle = 2.0f * std::atan2(s, p.w());
    return v * (angle / s);
}

float wrapAngle_rad(float angle_rad) {
    float a = std::fmod(angle_rad + kPi, 2.0f * kPi);
    if (a <= 0.0f) {
        a += 2.0f * kPi;
    }
    return a - kPi;
}

}  // namespace ns
