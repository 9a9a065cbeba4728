#pragma once
// Collective thrust and desired attitude from the world control force and yaw (eq. 26–27).
#include "core/math/types.hpp"

namespace ns {

struct ThrustAttitude {
    float thrust_N = 0.0f;
    Quat q_di = Quat::Identity();
};

// T = ‖f‖; q_f = normalize([‖f‖ + f_z, −f_y, f_x, 0]) (eq. 26 as corrected in docs/design.md) turns
// e3 onto f along the shortest arc; q_di = q_f ⊗ q_Ψ (eq. 27), so the yaw is applied about the
// body z axis before tilting. Degenerate f: ‖f‖ ≈ 0 gives T = 0 and q_di = q_Ψ (level);
// f straight down gives a 180° flip about the yawed body x axis.
ThrustAttitude thrustToAttitude(const Vec3& f_N, float yaw_rad);

}  // namespace ns
