// The checks before an upload (app/station/trajectory_check.hpp): summary figures of known
// trajectories, the flight volume and the limits per vehicle with its offset, and the separation
// of every pair at every sample, each problem as a sentence naming vehicle, time and limit.
#include <gtest/gtest.h>

#include <cmath>

#include "app/station/trajectory_check.hpp"

using namespace ns::station;

namespace {

// x = v·t for `duration` (a constant-speed line), then a second piece that stands still.
PolyTrajectory line(float speed_m_s, float duration_s) {
    PolyTrajectory t;
    ns::crtp::Poly4dPiece move;
    move.duration_s = duration_s;
    move.axes[0][1] = speed_m_s;
    move.axes[2][0] = 1.0f;
    ns::crtp::Poly4dPiece hold;
    hold.duration_s = 1.0f;
    hold.axes[0][0] = speed_m_s * duration_s;
    hold.axes[2][0] = 1.0f;
    t.pieces = {move, hold};
    return t;
}

// x = a·t² / 2 over `duration`: constant acceleration from rest.
PolyTrajectory accelerate(float a_m_s2, float duration_s) {
    PolyTrajectory t;
    ns::crtp::Poly4dPiece p;
    p.duration_s = duration_s;
    p.axes[0][2] = 0.5f * a_m_s2;
    p.axes[2][0] = 1.0f;
    t.pieces = {p};
    return t;
}

TrajectoryLimits roomyLimits() {
    TrajectoryLimits l;
    l.volume_min_m = ns::Vec3(-5, -5, 0);
    l.volume_max_m = ns::Vec3(5, 5, 3);
    l.max_speed_m_s = 2.0;
    l.max_accel_m_s2 = 5.0;
    return l;
}

}  // namespace

TEST(TrajectoryCheck, SummaryOfAKnownTrajectory) {
    const TrajectorySummary s = summarizeTrajectory(line(0.5f, 2.0f));
    EXPECT_NEAR(s.duration_s, 3.0, 1e-6);
    EXPECT_EQ(s.samples, 301u);  // every 10 ms, both ends included
    EXPECT_NEAR(s.min_m.x(), 0.0, 1e-6);
    EXPECT_NEAR(s.max_m.x(), 1.0, 1e-6);
    EXPECT_NEAR(s.min_m.z(), 1.0, 1e-6);
    EXPECT_NEAR(s.max_m.z(), 1.0, 1e-6);
    EXPECT_NEAR(s.peak_speed_m_s, 0.5, 1e-6);
    EXPECT_NEAR(s.peak_accel_m_s2, 0.0, 1e-6);

    const TrajectorySummary a = summarizeTrajectory(accelerate(2.0f, 1.5f));
    EXPECT_NEAR(a.peak_accel_m_s2, 2.0, 1e-5);
    EXPECT_NEAR(a.peak_speed_m_s, 3.0, 1e-5);
    EXPECT_NEAR(a.peak_speed_at_s, 1.5, 1e-9);
    EXPECT_NEAR(a.max_m.x(), 2.25, 1e-5);

    EXPECT_EQ(summarizeTrajectory(PolyTrajectory{}).samples, 0u);
}

TEST(TrajectoryCheck, AWellInsideTrajectoryPasses) {
    const std::vector<TrajectoryVehicle> vehicles = {{"cf1", ns::Vec3(0, 0, 0), 0.0},
                                                     {"cf2", ns::Vec3(0, 1, 0), 0.0}};
    EXPECT_TRUE(checkTrajectoryLimits(line(0.5f, 2.0f), vehicles, roomyLimits()).empty());
    EXPECT_TRUE(checkTrajectoryLimits(line(0.5f, 2.0f), {}, roomyLimits()).empty());
    EXPECT_TRUE(checkTrajectorySeparation(line(0.5f, 2.0f), vehicles, 0.5).empty());
}

TEST(TrajectoryCheck, FlightVolumeNamesTheVehicleTheTimeAndTheBound) {
    TrajectoryLimits l = roomyLimits();
    l.volume_max_m.x() = 2.0f;
    const std::vector<TrajectoryVehicle> vehicles = {{"cf1", ns::Vec3(0, 0, 0), 0.0},
                                                     {"cf7", ns::Vec3(1.5f, 0, 0), 0.0}};
    // x = 0.5 t + 1.5 for cf7 passes 2.0 m after 1 s; cf1 never does.
    const auto issues = checkTrajectoryLimits(line(0.5f, 2.0f), vehicles, l);
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].kind, TrajectoryIssueKind::OutsideVolume);
    EXPECT_EQ(issues[0].vehicle, "cf7");
    EXPECT_NEAR(issues[0].time_s, 1.01, 1e-9);
    EXPECT_NEAR(issues[0].limit, 2.0, 1e-9);
    EXPECT_EQ(issues[0].message,
              "cf7 leaves the flight volume at t = 1.01 s: x = 2.005 m, above the maximum 2.000 m");

    // Below the floor: an offset that puts the whole path under z = 0.
    const auto low =
        checkTrajectoryLimits(line(0.5f, 2.0f), {{"cf3", ns::Vec3(0, 0, -1.2f), 0}}, l);
    ASSERT_EQ(low.size(), 1u);
    EXPECT_NEAR(low[0].time_s, 0.0, 1e-9);
    EXPECT_EQ(
        low[0].message,
        "cf3 leaves the flight volume at t = 0.00 s: z = -0.200 m, below the minimum 0.000 m");
}

TEST(TrajectoryCheck, SpeedAndAccelerationLimits) {
    TrajectoryLimits l = roomyLimits();
    l.max_speed_m_s = 2.5;
    l.max_accel_m_s2 = 1.5;
    const auto issues = checkTrajectoryLimits(accelerate(2.0f, 1.5f), {{"cf2", {}, 0.0}}, l);
    ASSERT_EQ(issues.size(), 2u);
    EXPECT_EQ(issues[0].kind, TrajectoryIssueKind::TooFast);
    EXPECT_EQ(issues[0].message,
              "cf2 flies 3.000 m/s at t = 1.50 s, above the speed limit 2.500 m/s");
    EXPECT_EQ(issues[1].kind, TrajectoryIssueKind::TooHardAcceleration);
    EXPECT_NEAR(issues[1].value, 2.0, 1e-5);
    EXPECT_NE(issues[1].message.find("above the limit 1.500 m/s²"), std::string::npos);
    // Without vehicles the trajectory itself is named.
    const auto alone = checkTrajectoryLimits(accelerate(2.0f, 1.5f), {}, l);
    ASSERT_EQ(alone.size(), 2u);
    EXPECT_EQ(alone[0].vehicle, "trajectory");
}

TEST(TrajectoryCheck, SeparationOfEveryPairWithOffsetsAndDelays) {
    // Same shape, offsets 0.2 m apart: too close all along.
    const auto close = checkTrajectorySeparation(line(0.5f, 2.0f),
                                                 {{"cf1", ns::Vec3(0, 0, 0), 0},
                                                  {"cf2", ns::Vec3(0, 0.2f, 0), 0},
                                                  {"cf3", ns::Vec3(0, 2.0f, 0), 0}},
                                                 0.3);
    ASSERT_EQ(close.size(), 1u);
    EXPECT_EQ(close[0].vehicle, "cf1 and cf2");
    EXPECT_NEAR(close[0].value, 0.2, 1e-6);
    EXPECT_EQ(close[0].message,
              "cf1 and cf2 come within 0.200 m of each other at t = 0.00 s (separation 0.300 m)");

    // One behind the other on a line: "lead" starts 0.5 m ahead but 0.6 s late, so "follow"
    // closes in to 0.2 m (at 0.6 s) and stays that close while both move (until 2.0 s).
    const std::vector<TrajectoryVehicle> train = {{"follow", ns::Vec3(0, 0, 0), 0.0},
                                                  {"lead", ns::Vec3(0.5f, 0, 0), 0.6}};
    const auto gap = checkTrajectorySeparation(line(0.5f, 2.0f), train, 0.3);
    ASSERT_EQ(gap.size(), 1u);
    EXPECT_EQ(gap[0].vehicle, "follow and lead");
    EXPECT_NEAR(gap[0].value, 0.2, 1e-5);
    EXPECT_GE(gap[0].time_s, 0.6 - 1e-9);
    EXPECT_LE(gap[0].time_s, 2.0 + 1e-9);
    EXPECT_TRUE(checkTrajectorySeparation(line(0.5f, 2.0f), train, 0.19).empty());
}

TEST(TrajectoryCheck, HostileDurationsDoNotHang) {
    PolyTrajectory t;
    ns::crtp::Poly4dPiece p;
    p.duration_s = 1.0e30f;
    t.pieces = {p};
    const TrajectorySummary s = summarizeTrajectory(t);
    EXPECT_LE(s.samples, 2000001u);
    EXPECT_TRUE(checkTrajectoryLimits(t, {}, roomyLimits(), 0.0).empty());
}
