// The style example's test, beside it: properties, not recorded numbers.
#include "examples/style/slew_limiter.hpp"

#include <gtest/gtest.h>

namespace ns::examples {
namespace {

TEST(SlewLimiter, StartsAtTheFirstTargetAndHasNoOutputBefore) {
    SlewLimiter s(1.0f);
    EXPECT_FALSE(s.output_m());
    const Vec3 first_m(1.0f, 2.0f, 3.0f);
    EXPECT_TRUE(s.step(0.01f, first_m).isApprox(first_m));
    ASSERT_TRUE(s.output_m());
}

TEST(SlewLimiter, NeverMovesFasterThanItsSpeedAndKeepsTheDirection) {
    const float max_speed_m_s = 0.5f;
    const float dt_s = 0.01f;
    SlewLimiter s(max_speed_m_s);
    s.step(dt_s, Vec3::Zero());
    const Vec3 target_m(3.0f, 4.0f, 0.0f);  // 5 m away: 10 s at 0.5 m/s
    Vec3 previous_m = Vec3::Zero();
    for (int i = 0; i < 500; ++i) {
        const Vec3 out_m = s.step(dt_s, target_m);
        EXPECT_LE((out_m - previous_m).norm(), max_speed_m_s * dt_s * 1.0001f);
        EXPECT_NEAR(out_m.normalized().dot(target_m.normalized()), 1.0f, 1e-5f);
        previous_m = out_m;
    }
    EXPECT_NEAR(previous_m.norm(), 2.5f, 1e-3f);  // halfway after 5 s
}

TEST(SlewLimiter, ReachesATargetWithinOneStepExactly) {
    SlewLimiter s(1.0f);
    s.step(0.1f, Vec3::Zero());
    const Vec3 near_m(0.05f, 0.0f, 0.0f);
    EXPECT_TRUE(s.step(0.1f, near_m).isApprox(near_m));
    s.reset();
    EXPECT_FALSE(s.output_m());
}

}  // namespace
}  // namespace ns::examples
