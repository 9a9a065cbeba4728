// The station engine's trajectory commands against the lockstep simulator (serve_rig.hpp): a
// generated figure-8 is checked for the vehicles that would fly it (offsets out of the volume and
// pairs too close fail, naming the vehicle), uploaded to each with progress up to 1 and the
// vehicle's DEFINE answer, started for the whole channel by one broadcast and flown by both; a
// vehicle that is not hovering is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::PilotMode;
using ns::station::TrajectoryUploadPhase;

namespace {

rig::Options twoVehicles() {
    rig::Options o;
    o.vehicles = 2;
    o.spacing_m = 0.8;
    o.station = [](ns::station::StationConfig& c) {
        c.bounds_min_m = ns::Vec3(-3.0f, -3.0f, 0.0f);
        c.bounds_max_m = ns::Vec3(3.0f, 3.0f, 2.5f);
    };
    return o;
}

ns::station::TrajectoryGenerateSpec smallEight() {
    ns::station::TrajectoryGenerateSpec g;
    g.shape = ns::station::TrajectoryShape::Figure8;
    g.size_m = 1.0;  // 1.0 m by 0.5 m
    g.peak_speed_m_s = 0.5;
    g.height_m = 0.6;
    return g;
}

bool connectAll(rig::ServeRig& r) {
    return r.station->connect().ok &&
           r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 30s) &&
           r.runUntil([&] { return r.all([](auto& s) { return s.has_pose && !s.mocap_lost; }); },
                      2s);
}

// Uploads to everybody; the progress each vehicle reported, in order.
std::map<std::string, std::vector<double>> uploadAll(rig::ServeRig& r) {
    std::map<std::string, std::vector<double>> progress;
    std::map<std::string, ns::station::CommandResult> done;
    const auto started = r.station->uploadTrajectory(
        {}, [&](const std::string& v, double f) { progress[v].push_back(f); },
        [&](const std::string& v, ns::station::CommandResult res) { done[v] = res; });
    EXPECT_TRUE(started.ok) << started.message;
    EXPECT_TRUE(r.runUntil([&] { return done.size() == 2; }, 20s)) << r.describe();
    for (const auto& [v, res] : done) {
        EXPECT_TRUE(res.ok) << v << ": " << res.message;
    }
    return progress;
}

}  // namespace

TEST(TrajectoryEngine, TheCheckPassesTheSwarmAndFailsAnOffsetOutsideAndAPairTooClose) {
    rig::ServeRig r(twoVehicles());
    ns::station::TrajectoryFlightOptions how;
    EXPECT_FALSE(r.station->checkTrajectory({}, how).ok) << "nothing loaded yet";
    ASSERT_TRUE(r.station->generateTrajectory(smallEight()).ok);
    r.run(200ms);  // mocap

    const auto pass = r.station->checkTrajectory({}, how);
    EXPECT_TRUE(pass.ok) << pass.summary;
    ASSERT_EQ(pass.vehicles.size(), 2u);
    for (const auto& v : pass.vehicles) {
        EXPECT_TRUE(v.ok) << v.vehicle << ": " << v.reason;
    }
    // Relative: each flies it from above where it stands, at the trajectory's height.
    EXPECT_NEAR(pass.vehicles[1].offset_m.x() - pass.vehicles[0].offset_m.x(), 0.8, 0.05);
    EXPECT_NEAR(pass.vehicles[0].offset_m.z(), 0.0, 0.05);

    // cf1 2.8 m out: the 8's half-width of 0.5 m takes it past the 3 m bound.
    const auto outside = r.station->checkTrajectory(
        {}, how, {{"cf1", ns::Vec3(2.8f, 0.0f, 0.0f)}, {"cf2", ns::Vec3(0.0f, 1.0f, 0.0f)}});
    EXPECT_FALSE(outside.ok);
    ASSERT_EQ(outside.vehicles.size(), 2u);
    EXPECT_FALSE(outside.vehicles[0].ok);
    EXPECT_NE(outside.vehicles[0].reason.find("cf1"), std::string::npos)
        << outside.vehicles[0].reason;
    EXPECT_TRUE(outside.vehicles[1].ok) << outside.vehicles[1].reason;
    EXPECT_NE(outside.summary.find("1 of 2 fail"), std::string::npos) << outside.summary;

    const auto close = r.station->checkTrajectory(
        {}, how, {{"cf1", ns::Vec3::Zero()}, {"cf2", ns::Vec3(0.1f, 0.0f, 0.0f)}});
    EXPECT_FALSE(close.ok);
    ASSERT_FALSE(close.issues.empty());
    EXPECT_EQ(close.issues.front().kind, ns::station::TrajectoryIssueKind::TooClose);
    EXPECT_FALSE(close.vehicles[0].ok);
    EXPECT_FALSE(close.vehicles[1].ok);

    // Four times slower is four times as long (the check sees the trajectory as flown).
    ns::station::TrajectoryFlightOptions slow;
    slow.time_scale = 4.0;
    const auto held = r.station->heldTrajectory();
    ASSERT_TRUE(held.has_value());
    const auto flown = ns::station::asFlown(held->trajectory, slow);
    EXPECT_NEAR(flown.duration_s(), 4.0 * held->trajectory.duration_s(), 1e-3);
    EXPECT_NEAR(flown.sample(flown.duration_s() / 3.0).p.x(),
                held->trajectory.sample(held->trajectory.duration_s() / 3.0).p.x(), 1e-3);
    ns::station::TrajectoryFlightOptions back;
    back.reversed = true;
    const auto reversed = ns::station::asFlown(held->trajectory, back);
    const double d = held->trajectory.duration_s();
    EXPECT_LT((reversed.sample(0.3 * d).p - held->trajectory.sample(0.7 * d).p).norm(), 1e-3);
}

TEST(TrajectoryEngine, StartIsRefusedOnALandedVehicleAndBeforeTheUpload) {
    rig::ServeRig r(twoVehicles());
    ASSERT_TRUE(connectAll(r)) << r.describe();
    ASSERT_TRUE(r.station->generateTrajectory(smallEight()).ok);
    const auto early = r.station->startTrajectory({"cf1"}, {});
    EXPECT_FALSE(early.ok);
    EXPECT_NE(early.message.find("cf1: grounded, not hovering"), std::string::npos)
        << early.message;

    uploadAll(r);
    const auto landed = r.station->startTrajectory({}, {});
    EXPECT_FALSE(landed.ok);
    EXPECT_NE(landed.message.find("not hovering"), std::string::npos) << landed.message;
    r.run(200ms);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(r.status()[i].mode, PilotMode::Grounded);
        EXPECT_EQ(r.serve->snapshot(i).state, ns::FlightState::Idle) << "a trajectory never lifts";
    }
}

TEST(TrajectoryEngine, OneBroadcastStartsTheUploadedEightOnBothAndTheyFlyIt) {
    rig::ServeRig r(twoVehicles());
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(0.6f, &why)) << why;
    r.run(1s);
    ASSERT_TRUE(r.station->generateTrajectory(smallEight()).ok);

    const auto progress = uploadAll(r);
    ASSERT_EQ(progress.size(), 2u);
    for (const auto& [v, p] : progress) {
        ASSERT_FALSE(p.empty()) << v;
        EXPECT_TRUE(std::is_sorted(p.begin(), p.end())) << v;
        EXPECT_DOUBLE_EQ(p.back(), 1.0) << v;
    }
    for (const auto& u : r.station->trajectoryUploads()) {
        EXPECT_EQ(u.phase, TrajectoryUploadPhase::Defined) << u.vehicle << ": " << u.error;
    }
    const uint64_t generation = r.station->heldTrajectory()->generation;
    EXPECT_EQ(r.station->trajectoryUploads()[0].defined, generation);

    std::vector<Eigen::Vector3d> start;
    for (std::size_t i = 0; i < 2; ++i) {
        start.push_back(r.serve->snapshot(i).position_m);
    }
    const uint64_t copies = r.station->radio()->scheduler(0).stats().command_copies;
    const auto started = r.station->startTrajectory({}, {});
    ASSERT_TRUE(started.ok) << started.message;
    const double t0 = r.seconds();
    r.run(300ms);
    EXPECT_EQ(r.station->radio()->scheduler(0).stats().command_copies, copies + 1)
        << "one START_TRAJECTORY_2 broadcast for the channel";

    const auto eight = r.station->heldTrajectory()->trajectory;
    double worst = 0.0, farthest = 0.0;
    while (r.seconds() - t0 < eight.duration_s() - 0.3) {
        r.run(100ms);
        const double t = r.seconds() - t0;
        for (std::size_t i = 0; i < 2; ++i) {
            ASSERT_EQ(r.status()[i].mode, PilotMode::Trajectory) << r.describe();
            const Eigen::Vector3d want =
                start[i] + (eight.sample(t).p - eight.sample(0.0).p).cast<double>();
            const Eigen::Vector3d at = r.serve->snapshot(i).position_m;
            worst = std::max(worst, (at - want).norm());
            farthest = std::max(farthest, (at - start[i]).head<2>().norm());
        }
    }
    EXPECT_LT(worst, 0.2) << "both follow the 8 from where they hovered";
    EXPECT_GT(farthest, 0.4) << "they moved along it";
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 3s))
        << r.describe();
    r.run(1s);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_LT((r.serve->snapshot(i).position_m - start[i]).norm(), 0.1) << "back at the start";
        EXPECT_TRUE(r.status()[i].streaming);
    }

    // A new trajectory: the vehicles have the old one, so the start is refused.
    ASSERT_TRUE(r.station->generateTrajectory(smallEight()).ok);
    const auto stale = r.station->startTrajectory({"cf2"}, {});
    EXPECT_FALSE(stale.ok);
    EXPECT_NE(stale.message.find("cf2: this trajectory is not uploaded"), std::string::npos)
        << stale.message;
}
