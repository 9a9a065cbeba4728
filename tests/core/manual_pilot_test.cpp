#include "core/pilot/manual_pilot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ns {
namespace {

constexpr float kDt = 0.01f;

ManualPilot engaged(const Vec3& p = Vec3(0.0f, 0.0f, 0.6f), float yaw = 0.0f) {
    ManualPilot pilot;
    EXPECT_TRUE(pilot.engage(p, yaw, Sticks{}));
    return pilot;
}

TEST(ManualPilot, FullStickMovesAtMaxSpeed) {
    ManualPilot pilot = engaged();
    const Setpoint& sp = pilot.step(kDt, Sticks{1.0f, 0.0f, 0.0f, 0.0f});
    EXPECT_NEAR(sp.velocity_m_s.x(), 1.5f, 1e-6f);
    EXPECT_NEAR(sp.position_m.x(), 1.5f * kDt, 1e-6f);
}

TEST(ManualPilot, SpeedNeverExceedsTheLimit) {
    for (float max : {1.5f, 0.5f}) {
        ManualPilot pilot = engaged();
        pilot.config.max_speed_m_s = max;
        pilot.config.max_vertical_speed_m_s = 3.0f;
        for (const Sticks& s : {Sticks{1.0f, 1.0f, 0.0f, 0.0f}, Sticks{-1.0f, 1.0f, 1.0f, 1.0f},
                                Sticks{0.7f, -0.9f, -1.0f, 0.0f}, Sticks{5.0f, 0.0f, 0.0f, 0.0f}}) {
            const Vec3 before = pilot.setpoint().position_m;
            const Setpoint& sp = pilot.step(kDt, s);
            EXPECT_LE(sp.velocity_m_s.norm(), max + 1e-5f);
            EXPECT_LE((sp.position_m - before).norm(), max * kDt + 1e-5f);
        }
    }
}

TEST(ManualPilot, VerticalAndYawScales) {
    ManualPilot pilot = engaged();
    const Setpoint& sp = pilot.step(kDt, Sticks{0.0f, 0.0f, -1.0f, 1.0f});
    EXPECT_NEAR(sp.velocity_m_s.z(), -1.0f, 1e-6f);
    EXPECT_NEAR(sp.yaw_rate_rad_s, degToRad(90.0f), 1e-6f);
    EXPECT_NEAR(sp.yaw_rad, degToRad(90.0f) * kDt, 1e-6f);
}

TEST(ManualPilot, DeadbandReadsZeroAndHasNoJump) {
    ManualPilot pilot;
    const float db = pilot.config.deadband;
    EXPECT_EQ(pilot.shape(0.0f), 0.0f);
    EXPECT_EQ(pilot.shape(0.9f * db), 0.0f);
    EXPECT_EQ(pilot.shape(-db), 0.0f);
    EXPECT_GT(pilot.shape(db + 0.01f), 0.0f);
    EXPECT_LT(pilot.shape(db + 0.001f), 0.001f);  // continuous at the edge
    ManualPilot still = engaged();
    for (int k = 0; k < 1000; ++k) {
        still.step(kDt, Sticks{0.04f, -0.04f, 0.03f, -0.02f});  // a worn stick resting off-centre
    }
    EXPECT_TRUE(still.setpoint().position_m.isApprox(Vec3(0.0f, 0.0f, 0.6f)));
    EXPECT_FLOAT_EQ(still.setpoint().yaw_rad, 0.0f);
}

TEST(ManualPilot, ExpoShape) {
    ManualPilot pilot;
    pilot.config.deadband = 0.0f;
    pilot.config.expo = 0.3f;
    EXPECT_FLOAT_EQ(pilot.shape(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(pilot.shape(-1.0f), -1.0f);
    EXPECT_NEAR(pilot.shape(0.5f), 0.7f * 0.5f + 0.3f * 0.125f, 1e-6f);
    EXPECT_FLOAT_EQ(pilot.shape(-0.5f), -pilot.shape(0.5f));  // odd
    EXPECT_LT(pilot.shape(0.5f), 0.5f);                       // softer near centre
    float prev = -2.0f;
    for (int i = -100; i <= 100; ++i) {  // monotone
        const float y = pilot.shape(static_cast<float>(i) / 100.0f);
        EXPECT_GT(y, prev);
        prev = y;
    }
    pilot.config.expo = 0.0f;
    EXPECT_FLOAT_EQ(pilot.shape(0.5f), 0.5f);
    pilot.config.expo = 1.0f;
    EXPECT_FLOAT_EQ(pilot.shape(0.5f), 0.125f);
}

TEST(ManualPilot, IntegratesVelocityIntoPosition) {
    ManualPilot pilot = engaged(Vec3(1.0f, 2.0f, 0.5f), 0.2f);
    const Sticks s{0.6f, -0.4f, 0.5f, -0.3f};
    const float vx = pilot.shape(0.6f) * 1.5f, vy = pilot.shape(-0.4f) * 1.5f;
    const float vz = pilot.shape(0.5f) * 1.0f, wz = pilot.shape(-0.3f) * degToRad(90.0f);
    for (int k = 0; k < 200; ++k) {
        pilot.step(kDt, s);
    }
    const Setpoint& sp = pilot.setpoint();
    EXPECT_NEAR(sp.position_m.x(), 1.0f + 2.0f * vx, 1e-4f);
    EXPECT_NEAR(sp.position_m.y(), 2.0f + 2.0f * vy, 1e-4f);
    EXPECT_NEAR(sp.position_m.z(), 0.5f + 2.0f * vz, 1e-4f);
    EXPECT_NEAR(sp.yaw_rad, 0.2f + 2.0f * wz, 1e-4f);
    EXPECT_TRUE(sp.accel_m_s2.isZero());
    pilot.step(kDt, Sticks{});
    EXPECT_TRUE(pilot.setpoint().velocity_m_s.isZero());
}

TEST(ManualPilot, RefusesToEngageWithSticksOffCentre) {
    ManualPilot pilot;
    const Vec3 p(0.5f, 0.5f, 0.8f);
    EXPECT_FALSE(pilot.engage(p, 1.0f, Sticks{0.0f, 0.0f, 0.8f, 0.0f}));
    EXPECT_FALSE(pilot.engaged());
    EXPECT_TRUE(pilot.waitingForCentre());
    for (int k = 0; k < 100; ++k) {  // held off-centre: the setpoint holds still
        const Setpoint& sp = pilot.step(kDt, Sticks{0.0f, 0.0f, 0.8f, 0.0f});
        ASSERT_TRUE(sp.position_m.isApprox(p));
        ASSERT_TRUE(sp.velocity_m_s.isZero());
    }
    pilot.step(kDt, Sticks{});  // centred: engages
    EXPECT_TRUE(pilot.engaged());
    pilot.step(kDt, Sticks{0.0f, 0.0f, 0.8f, 0.0f});
    EXPECT_GT(pilot.setpoint().position_m.z(), p.z());
}

TEST(ManualPilot, DisengagedHoldsStill) {
    ManualPilot pilot = engaged();
    pilot.step(kDt, Sticks{1.0f, 0.0f, 0.0f, 0.0f});
    pilot.disengage();
    const Vec3 p = pilot.setpoint().position_m;
    pilot.step(kDt, Sticks{1.0f, 0.0f, 0.0f, 0.0f});
    EXPECT_FALSE(pilot.engaged());
    EXPECT_TRUE(pilot.setpoint().position_m.isApprox(p));
    EXPECT_TRUE(pilot.setpoint().velocity_m_s.isZero());
}

TEST(ManualPilot, HeadingFrameRotatesTheSticks) {
    ManualPilot pilot = engaged(Vec3::Zero(), degToRad(90.0f));
    pilot.config.heading_frame = true;
    pilot.config.bounds_min_m.z() = -10.0f;
    const Setpoint& sp = pilot.step(kDt, Sticks{1.0f, 0.0f, 0.0f, 0.0f});
    EXPECT_NEAR(sp.velocity_m_s.x(), 0.0f, 1e-5f);
    EXPECT_NEAR(sp.velocity_m_s.y(), 1.5f, 1e-5f);  // facing +y, forward is +y
}

TEST(ManualPilot, StaysInsideTheBounds) {
    ManualPilot pilot = engaged(Vec3(0.0f, 0.0f, 0.05f));
    for (int k = 0; k < 100; ++k) {
        pilot.step(kDt, Sticks{0.0f, 0.0f, -1.0f, 0.0f});
    }
    EXPECT_FLOAT_EQ(pilot.setpoint().position_m.z(), 0.0f);
    EXPECT_FLOAT_EQ(pilot.setpoint().velocity_m_s.z(), 0.0f);
}

TEST(ManualPilot, IgnoresNonFiniteSticks) {
    ManualPilot pilot = engaged();
    pilot.step(kDt, Sticks{std::nanf(""), 0.0f, 0.0f, 0.0f});
    EXPECT_TRUE(pilot.setpoint().position_m.allFinite());
    EXPECT_FALSE(pilot.engage(Vec3::Zero(), 0.0f, Sticks{std::nanf(""), 0.0f, 0.0f, 0.0f}));
}

}  // namespace
}  // namespace ns
