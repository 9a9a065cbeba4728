#pragma once
// The Crazyflie 2.x figures the flight stack starts from (docs/core-api.md, "Vehicle model facts
// used by the gains"), in one place so the firmware's defaults and its Cortex-M4 steps cannot
// drift apart. Parameters may override each at run time; these are only the nominal values.
#include "core/math/types.hpp"

namespace ns::crazyflie {

inline constexpr float kMass_kg = 0.033f;  // nominal take-off mass (paper section 4)

// Principal moments of inertia about body x, y, z (Förster's system identification of the
// Crazyflie 2.0).
inline constexpr float kInertiaX_kgm2 = 16.571710e-6f;
inline constexpr float kInertiaY_kgm2 = 16.655602e-6f;
inline constexpr float kInertiaZ_kgm2 = 29.261652e-6f;

inline constexpr float kArm_m = 0.046f;          // L, centre to motor
inline constexpr float kTorqueRatio_m = 0.006f;  // k = k_Q / k_F, yaw torque per newton of thrust

// The diagonal inertia as the controllers take it.
inline Vec3 inertia_kgm2() {
    return Vec3(kInertiaX_kgm2, kInertiaY_kgm2, kInertiaZ_kgm2);
}

}  // namespace ns::crazyflie
