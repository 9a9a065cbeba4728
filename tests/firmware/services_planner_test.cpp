// The high-level commander's segments: exact end conditions, continuity with a moving start,
// the linear variant, yaw the short way round.
#include <cmath>

#include <gtest/gtest.h>

#include "firmware/services/hl_planner.hpp"

namespace ns::fw {
namespace {

TEST(ServicesPlanner, RestToRestHitsBothEndsAndStopsSmoothly) {
    TrajectoryPoint from;
    from.p = Vec3(0.0f, 1.0f, 0.5f);
    Segment s;
    s.plan(from, Vec3(2.0f, -1.0f, 1.5f), 0.0f, 4.0f, false);
    const TrajectoryPoint a = s.eval(0.0f);
    EXPECT_TRUE(a.p.isApprox(from.p, 1e-6f));
    EXPECT_LT(a.v.norm(), 1e-6f);
    const TrajectoryPoint b = s.eval(4.0f - 1e-4f);
    EXPECT_NEAR(b.p.x(), 2.0f, 1e-4f);
    EXPECT_LT(b.v.norm(), 1e-3f);
    EXPECT_LT(b.a.norm(), 1e-2f);
    EXPECT_TRUE(s.eval(10.0f).p.isApprox(Vec3(2.0f, -1.0f, 1.5f), 1e-6f));
    EXPECT_TRUE(s.finished(4.0f));
    // 1-D monotone, peak speed 35/16 · d / T in the middle.
    float prev = -1.0f, peak = 0.0f;
    for (int i = 0; i <= 400; ++i) {
        const TrajectoryPoint p = s.eval(0.01f * static_cast<float>(i));
        EXPECT_GE(p.p.x(), prev - 1e-5f);
        prev = p.p.x();
        peak = std::fmax(peak, p.v.x());
    }
    EXPECT_NEAR(peak, 35.0f / 16.0f * 2.0f / 4.0f, 1e-3f);
    EXPECT_NEAR(s.eval(2.0f).v.x(), peak, 1e-3f);
}

TEST(ServicesPlanner, DerivativesAreConsistent) {
    TrajectoryPoint from;
    from.v = Vec3(0.4f, 0.0f, -0.2f);
    from.a = Vec3(0.0f, 0.3f, 0.0f);
    Segment s;
    s.plan(from, Vec3(1.0f, 1.0f, 1.0f), 1.0f, 3.0f, false);
    // Starts with the given velocity and acceleration: no jump when re-planning mid-flight.
    EXPECT_TRUE(s.eval(0.0f).v.isApprox(from.v, 1e-5f));
    EXPECT_TRUE(s.eval(0.0f).a.isApprox(from.a, 1e-4f));
    // Central differences (float: a step large enough that rounding does not dominate).
    const float h = 1e-2f;
    for (float t : {0.3f, 1.1f, 2.5f}) {
        const Vec3 dp = (s.eval(t + h).p - s.eval(t - h).p) / (2.0f * h);
        const Vec3 dv = (s.eval(t + h).v - s.eval(t - h).v) / (2.0f * h);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(dp[i], s.eval(t).v[i], 2e-3f) << t;
            EXPECT_NEAR(dv[i], s.eval(t).a[i], 2e-2f) << t;
        }
        const float dyaw = (s.eval(t + h).yaw - s.eval(t - h).yaw) / (2.0f * h);
        EXPECT_NEAR(dyaw, s.eval(t).yaw_rate, 2e-3f);
    }
}

TEST(ServicesPlanner, LinearAndYawTheShortWay) {
    TrajectoryPoint from;
    from.yaw = 3.0f;
    Segment s;
    s.plan(from, Vec3(1.0f, 0.0f, 0.0f), -3.0f, 2.0f, true);
    EXPECT_NEAR(s.eval(1.0f).p.x(), 0.5f, 1e-6f);
    EXPECT_NEAR(s.eval(0.3f).v.x(), 0.5f, 1e-6f);
    // 3 → −3 rad is 0.28 rad forward through π, not 6 rad back.
    EXPECT_NEAR(s.goalYaw() - 3.0f, 2.0f * kPi - 6.0f, 1e-4f);
    EXPECT_NEAR(angleDiff(3.0f, -3.0f), 2.0f * kPi - 6.0f, 1e-5f);
    EXPECT_NEAR(angleDiff(-3.0f, 3.0f), -(2.0f * kPi - 6.0f), 1e-5f);
}

TEST(ServicesPlanner, TooShortDurationIsStretched) {
    Segment s;
    s.plan(TrajectoryPoint{}, Vec3(0.1f, 0.0f, 0.0f), 0.0f, 0.0f, false);
    EXPECT_GE(s.duration_s(), Segment::kMinDuration_s);
    EXPECT_TRUE(std::isfinite(s.eval(0.05f).v.x()));
}

}  // namespace
}  // namespace ns::fw
