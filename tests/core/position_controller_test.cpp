#include "core/control/position_controller.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ns {
namespace {

constexpr float kMass = 0.033f;

TEST(PositionController, EquilibriumIsExactlyGravity) {
    PositionController pc;
    const Vec3 p(0.3f, -1.0f, 0.6f);
    const Vec3 f =
        pc.step(0.01f, kMass, p, Vec3::Zero(), Vec3::Zero(), p, Vec3::Zero(), Vec3::Zero(), true);
    EXPECT_FLOAT_EQ(f.x(), 0.0f);
    EXPECT_FLOAT_EQ(f.y(), 0.0f);
    EXPECT_FLOAT_EQ(f.z(), kMass * kGravity_m_s2);
    EXPECT_EQ(pc.f_i, f);
}

TEST(PositionController, PdAndFeedForwardTermsHaveTheirGains) {
    PositionController pc;
    const Vec3 p_d(0, 0, 1), v_d(0.1f, 0, 0), a_d(0, 0.2f, 0);
    const Vec3 p_hat(0.01f, 0.02f, 0.97f), v_hat(0.0f, 0.05f, -0.01f);
    const Vec3 f = pc.step(0.01f, kMass, p_d, v_d, a_d, p_hat, v_hat, Vec3::Zero(), false);
    const PositionGains g;
    for (int i = 0; i < 3; ++i) {
        const float expected =
            kMass * (a_d[i] - g.kd[i] * (v_hat[i] - v_d[i]) - g.kp[i] * (p_hat[i] - p_d[i])) +
            (i == 2 ? kMass * kGravity_m_s2 : 0.0f);
        EXPECT_NEAR(f[i], expected, 1e-7f);
    }
}

TEST(PositionController, SubtractsObservedForce) {
    PositionController pc;
    const Vec3 p(0, 0, 1);
    const Vec3 fe(0.01f, -0.02f, -0.0098f);
    const Vec3 f = pc.step(0.01f, kMass, p, Vec3::Zero(), Vec3::Zero(), p, Vec3::Zero(), fe, false);
    EXPECT_LT((f - (Vec3(0, 0, kMass * kGravity_m_s2) - fe)).norm(), 1e-7f);
}

TEST(PositionController, LimitsHold) {
    PositionController pc;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> big(-20.0f, 20.0f);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 e(big(rng), big(rng), big(rng));
        const Vec3 f = pc.step(0.01f, kMass, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), e,
                               Vec3(big(rng), big(rng), big(rng)), Vec3::Zero(), true);
        ASSERT_LE(std::abs(f.x()), 0.4f);
        ASSERT_LE(std::abs(f.y()), 0.4f);
        ASSERT_GE(f.z(), 0.0f);
        ASSERT_LE(f.z(), 0.6f);
    }
    // and the limits are parameters
    pc.gains.f_xy_max_N = 0.1f;
    pc.gains.f_z_max_N = 0.5f;
    const Vec3 f = pc.step(0.01f, kMass, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                           Vec3(-10, 10, -10), Vec3::Zero(), Vec3::Zero(), false);
    EXPECT_FLOAT_EQ(f.x(), 0.1f);
    EXPECT_FLOAT_EQ(f.y(), -0.1f);
    EXPECT_FLOAT_EQ(f.z(), 0.5f);
}

TEST(PositionController, IntegralRemovesUnobservedOffsetAndIsClamped) {
    // A point mass with a constant horizontal force the observer cannot see (the tilted-frame
    // effect of the paper's section 4): PD leaves an offset, the integral path removes it.
    auto fly = [](const Vec3& ki) {
        PositionController pc;
        pc.gains.ki = ki;
        Vec3 p = Vec3::Zero(), v = Vec3::Zero();
        const Vec3 f_hidden(0.005f, -0.003f, 0.0f);
        const float dt = 0.01f;
        for (int i = 0; i < 3000; ++i) {
            const Vec3 f = pc.step(dt, kMass, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), p, v,
                                   Vec3::Zero(), true);
            const Vec3 acc = (f + f_hidden) / kMass - kGravity_m_s2 * Vec3::UnitZ();
            v += dt * acc;
            p += dt * v;
        }
        return p;
    };
    const Vec3 pd_only = fly(Vec3::Zero());
    const Vec3 with_i = fly(Vec3(2.0f, 2.0f, 2.0f));
    EXPECT_GT(pd_only.head<2>().norm(), 0.03f);  // f/(m K_p) ≈ 5 cm on x
    EXPECT_LT(with_i.head<2>().norm(), 1e-3f);

    PositionController pc;
    pc.gains.ki = Vec3(5, 5, 5);
    pc.gains.integral_max_m_s2 = 0.3f;
    for (int i = 0; i < 1000; ++i) {
        pc.step(0.01f, kMass, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(0.01f, -0.01f, 0.0f),
                Vec3::Zero(), Vec3::Zero(), true);
    }
    EXPECT_FLOAT_EQ(pc.integral.x(), -0.3f);
    EXPECT_FLOAT_EQ(pc.integral.y(), 0.3f);
}

TEST(PositionController, IntegralFreezesWhileSaturated) {
    PositionController pc;
    pc.gains.ki = Vec3(1, 1, 1);
    pc.gains.integral_max_m_s2 = 100.0f;
    // Huge x error: f_x saturates at −0.4 N and the integral must not wind further.
    for (int i = 0; i < 500; ++i) {
        pc.step(0.01f, kMass, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(10, 0, 0),
                Vec3::Zero(), Vec3::Zero(), true);
    }
    EXPECT_TRUE(pc.limited[0]);
    EXPECT_GT(pc.integral.x(), -0.2f);  // a single step's worth at most
    // Not integrating on the ground.
    PositionController ground;
    ground.gains.ki = Vec3(1, 1, 1);
    ground.step(0.01f, kMass, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(0.1f, 0, 0),
                Vec3::Zero(), Vec3::Zero(), false);
    EXPECT_EQ(ground.integral, Vec3::Zero());
}

}  // namespace
}  // namespace ns
