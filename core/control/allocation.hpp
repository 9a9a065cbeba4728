#pragma once
// Control allocation for the X layout (paper eq. 13–16) with saturation handling.
#include <array>

#include "core/math/types.hpp"

namespace ns {

struct AllocationConfig {
    float arm_m = 0.046f;           // L, centre to motor
    float torque_ratio_m = 0.006f;  // k = k_Q / k_F
    float motor_min_N = 0.0f;
    float motor_max_N = 0.14f;
    // Largest change of the collective thrust (N, total) allowed to keep roll/pitch torque when
    // a motor saturates (step 2 of allocate()).
    float thrust_shift_max_N = 0.2f;
};

// eq. 15: Ω = B u with Ω = [τx τy τz T], u = [T1 T2 T3 T4]. Motors (eq. 14): M1 front-right
// (+x,−y), M2 rear-right (−x,−y), M3 rear-left (−x,+y), M4 front-left (+x,+y); τ = r × F.
Mat4 allocationMatrix(const AllocationConfig& cfg);
// eq. 16: B⁻¹ in closed form (B = D·S with S a ±1 matrix of orthogonal rows, so B⁻¹ = Sᵀ D⁻¹/4).
Mat4 allocationInverse(const AllocationConfig& cfg);

// eq. 16 without limits.
std::array<float, 4> allocateUnconstrained(const AllocationConfig& cfg, const Vec3& tau_Nm,
                                           float thrust_N);

struct AllocationResult {
    std::array<float, 4> thrust_N{};  // per motor, within [motor_min_N, motor_max_N]
    Vec3 tau_achieved_Nm = Vec3::Zero();
    float thrust_achieved_N = 0.0f;
    bool saturated = false;         // anything was given up
    float yaw_scale = 1.0f;         // fraction of τz kept
    float roll_pitch_scale = 1.0f;  // fraction of (τx, τy) kept
};

// Priorities when a motor would leave [min, max]: roll/pitch > thrust > yaw.
//  1. give up yaw (scale τz down to what fits);
//  2. still infeasible: keep τx, τy by shifting the collective thrust (≤ thrust_shift_max_N);
//  3. only then scale τx, τy together (their direction is kept).
// The collective is first clamped to [4 min, 4 max]. Achieved τ and T are B·u.
AllocationResult allocate(const AllocationConfig& cfg, const Vec3& tau_Nm, float thrust_N);

}  // namespace ns
