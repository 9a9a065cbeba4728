#include "core/control/allocation.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ns {
namespace {

// Motor positions (eq. 14), body frame: M1 front-right, M2 rear-right, M3 rear-left, M4 front-left.
Vec3 motorPosition(const AllocationConfig& c, int i) {
    const float a = c.arm_m * 0.70710678f;
    const float xs[4] = {a, -a, -a, a};
    const float ys[4] = {-a, -a, a, a};
    return {xs[i], ys[i], 0.0f};
}

TEST(Allocation, MatrixMatchesRCrossF) {
    const AllocationConfig c;
    const Mat4 b = allocationMatrix(c);
    for (int i = 0; i < 4; ++i) {
        const Vec3 tau = motorPosition(c, i).cross(Vec3(0.0f, 0.0f, 1.0f));  // 1 N on motor i
        EXPECT_NEAR(b(0, i), tau.x(), 1e-7f);
        EXPECT_NEAR(b(1, i), tau.y(), 1e-7f);
        EXPECT_FLOAT_EQ(b(3, i), 1.0f);
    }
    // Raising the +y-side motors (M3, M4) rolls the vehicle about +x (right side goes down).
    EXPECT_GT(b(0, 2), 0.0f);
    EXPECT_GT(b(0, 3), 0.0f);
    // Raising the rear motors (M2, M3) pitches the nose down, i.e. positive about +y.
    EXPECT_GT(b(1, 1), 0.0f);
    EXPECT_GT(b(1, 2), 0.0f);
    // eq. 14c: τz = k(−T1 + T2 − T3 + T4)
    EXPECT_FLOAT_EQ(b(2, 0), -c.torque_ratio_m);
    EXPECT_FLOAT_EQ(b(2, 1), c.torque_ratio_m);
    EXPECT_FLOAT_EQ(b(2, 2), -c.torque_ratio_m);
    EXPECT_FLOAT_EQ(b(2, 3), c.torque_ratio_m);
}

TEST(Allocation, InverseIsExact) {
    const AllocationConfig c;
    const Mat4 prod = allocationMatrix(c) * allocationInverse(c);
    EXPECT_LT((prod - Mat4::Identity()).cwiseAbs().maxCoeff(), 1e-5f);
    const Vec3 tau(1e-3f, -2e-3f, 3e-4f);
    const float thrust = 0.33f;
    const auto u = allocateUnconstrained(c, tau, thrust);
    const Vec4 omega = allocationMatrix(c) * Vec4(u[0], u[1], u[2], u[3]);
    EXPECT_NEAR(omega[0], tau.x(), 1e-8f);
    EXPECT_NEAR(omega[1], tau.y(), 1e-8f);
    EXPECT_NEAR(omega[2], tau.z(), 1e-8f);
    EXPECT_NEAR(omega[3], thrust, 1e-6f);
}

TEST(Allocation, FeasibleCommandIsAllocatedExactly) {
    const AllocationConfig c;
    const Vec3 tau(5e-4f, -4e-4f, 1e-4f);
    const AllocationResult r = allocate(c, tau, 0.32f);
    EXPECT_FALSE(r.saturated);
    EXPECT_LT((r.tau_achieved_Nm - tau).norm(), 1e-8f);
    EXPECT_NEAR(r.thrust_achieved_N, 0.32f, 1e-6f);
}

TEST(Allocation, YawIsGivenUpFirst) {
    const AllocationConfig c;
    const Vec3 tau(1e-3f, 0.5e-3f, 2e-3f);  // yaw far beyond what fits
    const AllocationResult r = allocate(c, tau, 0.33f);
    EXPECT_TRUE(r.saturated);
    EXPECT_NEAR(r.tau_achieved_Nm.x(), tau.x(), 1e-7f);
    EXPECT_NEAR(r.tau_achieved_Nm.y(), tau.y(), 1e-7f);
    EXPECT_NEAR(r.thrust_achieved_N, 0.33f, 1e-6f);
    EXPECT_LT(r.tau_achieved_Nm.z(), tau.z());
    EXPECT_GT(r.tau_achieved_Nm.z(), 0.0f);  // as much as fits, same sign
    EXPECT_LT(r.yaw_scale, 1.0f);
}

TEST(Allocation, RollPitchKeptByShiftingThrust) {
    const AllocationConfig c;
    // Near full thrust a large roll torque cannot be added on top: the collective drops.
    const Vec3 tau(3e-3f, 0.0f, 0.0f);
    const float thrust = 0.50f;
    const AllocationResult r = allocate(c, tau, thrust);
    EXPECT_TRUE(r.saturated);
    EXPECT_NEAR(r.tau_achieved_Nm.x(), tau.x(), 1e-7f);
    EXPECT_NEAR(r.tau_achieved_Nm.y(), 0.0f, 1e-7f);
    EXPECT_LT(r.thrust_achieved_N, thrust);
    EXPECT_GE(r.thrust_achieved_N, thrust - c.thrust_shift_max_N - 1e-6f);
    // and the naive clip loses roll torque here
    const auto u = allocateUnconstrained(c, tau, thrust);
    float clipped[4];
    for (int i = 0; i < 4; ++i) {
        clipped[i] = std::clamp(u[i], c.motor_min_N, c.motor_max_N);
    }
    const Vec4 naive = allocationMatrix(c) * Vec4(clipped[0], clipped[1], clipped[2], clipped[3]);
    EXPECT_LT(naive[0], 0.9f * tau.x());
}

TEST(Allocation, ScalesRollPitchKeepingDirectionWhenNothingElseHelps) {
    const AllocationConfig c;
    const Vec3 tau(2e-2f, -1e-2f, 1e-3f);  // beyond any feasible torque
    const AllocationResult r = allocate(c, tau, 0.3f);
    EXPECT_TRUE(r.saturated);
    EXPECT_LT(r.roll_pitch_scale, 1.0f);
    EXPECT_GT(r.roll_pitch_scale, 0.0f);
    // Direction of (τx, τy) kept.
    EXPECT_NEAR(r.tau_achieved_Nm.x() * tau.y() - r.tau_achieved_Nm.y() * tau.x(), 0.0f, 1e-9f);
    EXPECT_GT(r.tau_achieved_Nm.x(), 0.0f);
    // It is the largest that fits: some motor is at each bound.
    float lo = 1.0f, hi = 0.0f;
    for (float t : r.thrust_N) {
        lo = std::min(lo, t);
        hi = std::max(hi, t);
    }
    EXPECT_NEAR(lo, c.motor_min_N, 1e-6f);
    EXPECT_NEAR(hi, c.motor_max_N, 1e-6f);
}

TEST(Allocation, RandomCommandsRespectLimitsAndPriorities) {
    const AllocationConfig c;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> tx(-4e-3f, 4e-3f), tz(-1.5e-3f, 1.5e-3f), th(0.0f, 0.7f);
    const Mat4 b = allocationMatrix(c);
    for (int k = 0; k < 5000; ++k) {
        const Vec3 tau(tx(rng), tx(rng), tz(rng));
        const float thrust = th(rng);
        const AllocationResult r = allocate(c, tau, thrust);
        for (float t : r.thrust_N) {
            ASSERT_GE(t, c.motor_min_N - 1e-7f);
            ASSERT_LE(t, c.motor_max_N + 1e-7f);
        }
        const Vec4 achieved = b * Vec4(r.thrust_N[0], r.thrust_N[1], r.thrust_N[2], r.thrust_N[3]);
        ASSERT_NEAR(achieved[0], r.tau_achieved_Nm.x(), 1e-7f);
        ASSERT_NEAR(achieved[3], r.thrust_achieved_N, 1e-6f);
        if (!r.saturated) {
            ASSERT_LT((r.tau_achieved_Nm - tau).norm(), 1e-7f);
        }
        // Roll/pitch is never reduced while only yaw or a bounded thrust shift was needed.
        if (r.roll_pitch_scale >= 1.0f) {
            ASSERT_NEAR(r.tau_achieved_Nm.x(), tau.x(), 1e-7f);
            ASSERT_NEAR(r.tau_achieved_Nm.y(), tau.y(), 1e-7f);
            const float t_clamped = std::clamp(thrust, 4 * c.motor_min_N, 4 * c.motor_max_N);
            ASSERT_LE(std::abs(r.thrust_achieved_N - t_clamped), c.thrust_shift_max_N + 1e-5f);
        }
        // Yaw keeps its sign.
        ASSERT_GE(r.tau_achieved_Nm.z() * tau.z(), -1e-12f);
    }
}

}  // namespace
}  // namespace ns
