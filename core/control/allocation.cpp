#include "core/control/allocation.hpp"

namespace ns {
namespace {

// Sign pattern of B (eq. 15), rows τx τy τz T, columns M1..M4.
constexpr float kSign[4][4] = {
    {-1.0f, -1.0f, 1.0f, 1.0f},
    {-1.0f, 1.0f, 1.0f, -1.0f},
    {-1.0f, 1.0f, -1.0f, 1.0f},
    {1.0f, 1.0f, 1.0f, 1.0f},
};
constexpr float kCos45 = 0.70710678f;

// Largest s in [0, 1] with lo ≤ base_i + s·delta_i ≤ hi for all i, given base feasible.
float maxFeasibleScale(const float base[4], const float delta[4], float lo, float hi) {
    float s = 1.0f;
    for (int i = 0; i < 4; ++i) {
        if (base[i] + s * delta[i] > hi && delta[i] > 0.0f) {
            s = (hi - base[i]) / delta[i];
        }
        if (base[i] + s * delta[i] < lo && delta[i] < 0.0f) {
            s = (lo - base[i]) / delta[i];
        }
    }
    return clampf(s, 0.0f, 1.0f);
}

}  // namespace

Mat4 allocationMatrix(const AllocationConfig& cfg) {
    const float a = cfg.arm_m * kCos45;  // eq. 14a,b: L cos45° = L sin45°
    const float row_scale[4] = {a, a, cfg.torque_ratio_m, 1.0f};
    Mat4 b;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            b(r, c) = row_scale[r] * kSign[r][c];
        }
    }
    return b;
}

Mat4 allocationInverse(const AllocationConfig& cfg) {
    const float a = cfg.arm_m * kCos45;
    const float inv_scale[4] = {0.25f / a, 0.25f / a, 0.25f / cfg.torque_ratio_m, 0.25f};
    Mat4 bi;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            bi(r, c) = kSign[c][r] * inv_scale[c];
        }
    }
    return bi;
}

std::array<float, 4> allocateUnconstrained(const AllocationConfig& cfg, const Vec3& tau_Nm,
                                           float thrust_N) {
    const Vec4 omega(tau_Nm.x(), tau_Nm.y(), tau_Nm.z(), thrust_N);
    const Vec4 u = allocationInverse(cfg) * omega;  // eq. 16
    return {u[0], u[1], u[2], u[3]};
}

AllocationResult allocate(const AllocationConfig& cfg, const Vec3& tau_Nm, float thrust_N) {
    const float lo = cfg.motor_min_N, hi = cfg.motor_max_N;
    const float a = cfg.arm_m * kCos45;
    AllocationResult res;

    const float thrust = clampf(thrust_N, 4.0f * lo, 4.0f * hi);
    res.saturated = thrust != thrust_N;
    float collective[4], rp[4], yaw[4];
    for (int i = 0; i < 4; ++i) {
        collective[i] = 0.25f * thrust;
        rp[i] = 0.25f * (kSign[0][i] * tau_Nm.x() + kSign[1][i] * tau_Nm.y()) / a;
        yaw[i] = 0.25f * kSign[2][i] * tau_Nm.z() / cfg.torque_ratio_m;
    }

    float u[4];
    bool feasible = true;
    for (int i = 0; i < 4; ++i) {
        u[i] = collective[i] + rp[i] + yaw[i];
        feasible = feasible && u[i] >= lo && u[i] <= hi;
    }

    if (!feasible) {
        res.saturated = true;
        // Thrust shift δ (per motor) that makes collective + rp fit, nearest to zero.
        float rp_min = rp[0], rp_max = rp[0];
        for (int i = 1; i < 4; ++i) {
            rp_min = rp[i] < rp_min ? rp[i] : rp_min;
            rp_max = rp[i] > rp_max ? rp[i] : rp_max;
        }
        const float c = 0.25f * thrust;
        const float shift_lo = lo - (c + rp_min);  // δ must be ≥ this
        const float shift_hi = hi - (c + rp_max);  // δ must be ≤ this
        const float shift_max = 0.25f * cfg.thrust_shift_max_N;
        float delta;
        float rp_scale = 1.0f;
        if (shift_lo <= shift_hi) {
            // Roll/pitch fit at some collective: take the smallest |δ| (0 if step 1 suffices).
            delta = clampf(0.0f, shift_lo, shift_hi);
            if (delta > shift_max || delta < -shift_max) {
                delta = clampf(delta, -shift_max, shift_max);
                rp_scale = -1.0f;  // step 3 needed
            }
        } else {
            // Roll/pitch cannot fit at any collective: centre them in the band, then scale.
            delta = clampf(0.5f * (lo + hi) - c - 0.5f * (rp_min + rp_max), -shift_max, shift_max);
            rp_scale = -1.0f;
        }
        delta = clampf(delta, lo - c, hi - c);  // the collective itself must stay feasible
        float base[4];
        for (int i = 0; i < 4; ++i) {
            base[i] = c + delta;
        }
        if (rp_scale < 0.0f) {
            rp_scale = maxFeasibleScale(base, rp, lo, hi);  // step 3
        }
        for (int i = 0; i < 4; ++i) {
            base[i] += rp_scale * rp[i];
        }
        // Step 1 (and any slack left after steps 2–3): keep as much yaw as fits.
        const float yaw_scale = maxFeasibleScale(base, yaw, lo, hi);
        for (int i = 0; i < 4; ++i) {
            u[i] = clampf(base[i] + yaw_scale * yaw[i], lo, hi);
        }
        res.roll_pitch_scale = rp_scale;
        res.yaw_scale = yaw_scale;
    }

    const Mat4 b = allocationMatrix(cfg);
    const Vec4 uv(u[0], u[1], u[2], u[3]);
    const Vec4 achieved = b * uv;  // eq. 13
    for (int i = 0; i < 4; ++i) {
        res.thrust_N[i] = u[i];
    }
    res.tau_achieved_Nm = achieved.head<3>();
    res.thrust_achieved_N = achieved[3];
    return res;
}

}  // namespace ns
