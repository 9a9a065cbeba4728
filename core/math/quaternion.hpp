#pragma once
// Quaternion helpers for the attitude stack. Convention: q_bi rotates body vectors into the
// world (v_world = q_bi * v_body), Hamilton product, [w x y z] in text.
#include "core/math/types.hpp"

namespace ns {

// eq. 5: q̃ = conj(q_d) ⊗ q_b, the rotation from the body frame B to the desired frame D.
// q and −q are the same attitude; the result is flipped to w ≥ 0 so callers always see the
// shorter of the two rotations (antipodal-safe).
Quat quatError(const Quat& q_d, const Quat& q_b);

// Roll, pitch, yaw (ZYX: q = qz(yaw) ⊗ qy(pitch) ⊗ qx(roll)), rad. Pitch is clamped at ±90°.
Vec3 quatToEuler(const Quat& q);
Quat eulerToQuat(float roll_rad, float pitch_rad, float yaw_rad);
inline Quat eulerToQuat(const Vec3& rpy_rad) {
    return eulerToQuat(rpy_rad.x(), rpy_rad.y(), rpy_rad.z());
}

// eq. 27: rotation by yaw about the world z axis.
Quat quatFromYaw(float yaw_rad);

// Angle between body z and world z, in [0, π].
float tiltAngle_rad(const Quat& q_bi);

// q ⊗ exp(½ ω dt): exact for a body rate that is constant over dt; result normalised.
Quat integrateBodyRate(const Quat& q, const Vec3& omega_body_rad_s, float dt_s);

// Rotation vector (axis·angle, angle in [0, π]) of a unit quaternion; inverse of the exp map.
Vec3 quatToRotationVector(const Quat& q);

// Wraps an angle to (−π, π].
float wrapAngle_rad(float angle_rad);

}  // namespace ns
