#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/flight/state_machine.hpp"
#include "core/math/types.hpp"
#include "core/model/crazyflie_constants.hpp"

namespace ns {
namespace {

TEST(Clampf, LimitsToTheRange) {
    EXPECT_EQ(clampf(-2.0f, -1.0f, 1.0f), -1.0f);
    EXPECT_EQ(clampf(2.0f, -1.0f, 1.0f), 1.0f);
    EXPECT_EQ(clampf(0.25f, -1.0f, 1.0f), 0.25f);
    EXPECT_EQ(clampf(1.0f, -1.0f, 1.0f), 1.0f);
}

TEST(Clampf, NanPassesThrough) {
    // The callers rely on this (a NaN is caught by their own finiteness checks, not hidden here).
    EXPECT_TRUE(std::isnan(clampf(std::numeric_limits<float>::quiet_NaN(), 0.0f, 1.0f)));
}

TEST(Clampf, UsableAtCompileTime) {
    static_assert(clampf(5.0f, 0.0f, 1.0f) == 1.0f);
}

TEST(IsAirborne, ExactlyTheStatesWhereTheMotorsCarryTheVehicle) {
    EXPECT_FALSE(isAirborne(FlightState::Idle));
    EXPECT_TRUE(isAirborne(FlightState::TakingOff));
    EXPECT_TRUE(isAirborne(FlightState::Flying));
    EXPECT_TRUE(isAirborne(FlightState::CollisionReaction));
    EXPECT_TRUE(isAirborne(FlightState::Landing));
    EXPECT_FALSE(isAirborne(FlightState::Landed));
    EXPECT_FALSE(isAirborne(FlightState::Emergency));
}

TEST(CrazyflieConstants, InertiaIsTheDiagonalOfTheFigures) {
    const Vec3 j = crazyflie::inertia_kgm2();
    EXPECT_EQ(j.x(), 16.571710e-6f);
    EXPECT_EQ(j.y(), 16.655602e-6f);
    EXPECT_EQ(j.z(), 29.261652e-6f);
    // A quadrotor symmetric about x and y: yaw inertia near the sum of the other two.
    EXPECT_NEAR(j.z(), j.x() + j.y(), 0.15f * j.z());
}

}  // namespace
}  // namespace ns
