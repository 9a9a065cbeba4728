#pragma once
// Basic math types shared by every unit in core/. Single precision only: the Cortex-M4F has a
// single-precision FPU and double would be soft-float there.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ns {

using Vec3 = Eigen::Vector3f;
using Vec4 = Eigen::Vector4f;
using Mat3 = Eigen::Matrix3f;
using Mat4 = Eigen::Matrix4f;
using Quat = Eigen::Quaternionf;  // mind: coeffs() is x y z w; text and logs use w x y z

// World frame z is up; gravity acts along -z with this magnitude (docs/design.md, Conventions).
inline constexpr float kGravity_m_s2 = 9.81f;
inline constexpr float kPi = 3.14159265358979f;

inline constexpr float degToRad(float deg) {
    return deg * (kPi / 180.0f);
}
inline constexpr float radToDeg(float rad) {
    return rad * (180.0f / kPi);
}

// v limited to [lo, hi] (lo ≤ hi). Written as two comparisons, not std::clamp, so every caller
// keeps the exact arithmetic it had: a NaN v passes through unchanged.
inline constexpr float clampf(float v, float lo, float hi) {
    return v < lo ? lo : (v > hi ? hi : v);
}

}  // namespace ns
