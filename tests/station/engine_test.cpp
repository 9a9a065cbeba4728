// Station engine behaviour against the lockstep simulator: refusals that name the vehicles,
// unicast take-off of a subset, the manual pilot, e-stop, the TOC cache, and where q_bm is
// applied.
#include <gtest/gtest.h>

#include <cmath>

#include "core/crtp/setpoint.hpp"
#include "core/math/quaternion.hpp"
#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::PilotMode;

namespace {

bool connectAll(rig::ServeRig& r) {
    return r.station->connect().ok &&
           r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 30s) &&
           r.runUntil([&] { return r.all([](auto& s) { return s.has_pose && !s.mocap_lost; }); },
                      2s);
}

double angleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return a.angularDistance(b) * 180.0 / 3.14159265358979;
}

}  // namespace

TEST(Engine, RefusesWhatItCannotDoAndNamesTheVehicle) {
    rig::Options o;
    o.vehicles = 2;
    rig::ServeRig r(o);
    // Not connected yet: no link, so no take-off.
    r.run(50ms);
    auto t = r.station->takeoff({"cf1"}, 1.0f);
    EXPECT_FALSE(t.ok);
    EXPECT_NE(t.message.find("cf1"), std::string::npos) << t.message;
    EXPECT_FALSE(r.station->takeoff({"cf9"}, 1.0f).ok);
    EXPECT_NE(r.station->takeoff({"cf9"}, 1.0f).message.find("cf9"), std::string::npos);
    ASSERT_TRUE(connectAll(r)) << r.describe();
    EXPECT_FALSE(r.station->takeoff({}, 9.0f).ok);  // above the flight bounds
    // Go-to while on the ground.
    const auto g = r.station->goTo({{"cf2", ns::Vec3(0, 0, 1), std::nullopt}});
    EXPECT_FALSE(g.ok);
    EXPECT_NE(g.message.find("cf2"), std::string::npos) << g.message;
    EXPECT_FALSE(r.station->startManual("cf1").ok);
}

TEST(Engine, GoToPlansThatBringVehiclesTooCloseAreRefusedNamingThem) {
    rig::Options o;
    o.vehicles = 3;  // cf1 (0,0), cf2 (0.5,0), cf3 (0,0.5)
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    r.run(1s);
    // cf1 and cf2 swap places head-on: they would meet in the middle.
    const auto swap = r.station->goTo(
        {{"cf1", ns::Vec3(0.5f, 0, 1), std::nullopt}, {"cf2", ns::Vec3(0, 0, 1), std::nullopt}});
    ASSERT_FALSE(swap.ok);
    EXPECT_NE(swap.message.find("cf1 and cf2"), std::string::npos) << swap.message;
    // cf3 flies to where cf1 hovers: cf1 is an obstacle even though it does not move.
    const auto onto = r.station->goTo({{"cf3", ns::Vec3(0.1f, 0.0f, 1.0f), std::nullopt}});
    ASSERT_FALSE(onto.ok);
    EXPECT_NE(onto.message.find("cf1"), std::string::npos) << onto.message;
    EXPECT_NE(onto.message.find("cf3"), std::string::npos) << onto.message;
    // Nothing moved.
    r.run(1s);
    for (const auto& s : r.status()) {
        EXPECT_EQ(s.mode, PilotMode::Hovering) << s.name;
    }
    EXPECT_LT((r.status()[0].position_m - ns::Vec3(0, 0, 1)).norm(), 0.05f);
    // A plan that keeps its distance is flown; one that is too quick is refused.
    const auto quick = r.station->goTo({{"cf3", ns::Vec3(-1.0f, 1.5f, 1.2f), std::nullopt}}, 0.5);
    EXPECT_FALSE(quick.ok);
    EXPECT_NE(quick.message.find("too short"), std::string::npos) << quick.message;
    ASSERT_TRUE(r.station->goTo({{"cf3", ns::Vec3(-1.0f, 1.5f, 1.2f), 0.5f}}).ok);
    ASSERT_TRUE(r.runUntil([&] { return r.status()[2].mode == PilotMode::Hovering; }, 10s));
    r.run(1s);
    const auto s3 = r.status()[2];
    EXPECT_LT((s3.position_m - ns::Vec3(-1.0f, 1.5f, 1.2f)).norm(), 0.05f);
    const auto truth = r.serve->snapshot(2);
    EXPECT_NEAR(ns::quatToEuler(truth.q_bv.cast<float>()).z(), 0.5f, 0.05f);  // yaw
    ASSERT_TRUE(r.station->land().ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Grounded; }); }, 15s));
}

TEST(Engine, ASubsetTakesOffByUnicastAndTheRestStaysDown) {
    rig::Options o;
    o.vehicles = 3;
    rig::ServeRig r(o);
    ASSERT_TRUE(connectAll(r)) << r.describe();
    ASSERT_TRUE(r.station->takeoff({"cf2"}, 0.8f).ok);
    ASSERT_TRUE(r.runUntil([&] { return r.status()[1].mode == PilotMode::Hovering; }, 10s))
        << r.describe();
    r.run(1s);
    EXPECT_NEAR(r.serve->snapshot(1).position_m.z(), 0.8, 0.05);
    for (std::size_t i : {0u, 2u}) {
        EXPECT_EQ(r.serve->snapshot(i).state, ns::FlightState::Idle) << i;
        EXPECT_EQ(r.status()[i].mode, PilotMode::Grounded);
    }
    ASSERT_TRUE(r.station->land({"cf2"}).ok);
    ASSERT_TRUE(r.runUntil([&] { return r.status()[1].mode == PilotMode::Grounded; }, 10s));
    r.run(500ms);
    EXPECT_EQ(r.serve->snapshot(1).state, ns::FlightState::Landed);
}

// Another client's last packet was a zero RPYT (cflib's close_link): the vehicle keeps the
// low-level priority, as stock, so a bare high-level take-off would wait on the ground. The
// station leaves any low-level session (notify-setpoint-stop) before it takes off.
TEST(Engine, ATakeOffFliesAfterAnotherClientsCloseLink) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    ASSERT_TRUE(connectAll(r)) << r.describe();
    r.serve->post(0, ns::crtp::encodeRpyt(ns::crtp::Rpyt{}));
    r.run(500ms);
    ASSERT_TRUE(r.station->takeoff({"cf1"}, 0.8f).ok);
    ASSERT_TRUE(r.runUntil([&] { return r.status()[0].mode == PilotMode::Hovering; }, 10s))
        << r.describe();
    EXPECT_NEAR(r.serve->snapshot(0).position_m.z(), 0.8, 0.05);
}

// A gamepad refreshes its sticks at its poll rate; the engine treats sticks that stop coming as
// stale, so the test feeds them after every station tick, as the dock does.
void holdSticks(rig::ServeRig& r, const ns::Sticks& k, std::chrono::milliseconds d) {
    r.runUntil(
        [&] {
            r.station->setSticks(k);
            return false;
        },
        d);
}

TEST(Engine, TheManualPilotMovesItsVehicleAndNoOther) {
    rig::Options o;
    o.vehicles = 2;
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    r.run(1s);
    const ns::Vec3 start = r.status()[0].position_m;
    const ns::Vec3 other = r.status()[1].position_m;
    // Sticks not centred: the pilot waits (holds) until they are.
    r.station->setSticks({0.0f, -0.8f, 0.0f, 0.0f});
    ASSERT_TRUE(r.station->startManual("cf1").ok);
    holdSticks(r, {0.0f, -0.8f, 0.0f, 0.0f}, 1s);
    EXPECT_LT((r.status()[0].position_m - start).norm(), 0.05f);
    holdSticks(r, {}, 100ms);
    // Full stick backwards (−x) for 1 s, then let go.
    holdSticks(r, {-1.0f, 0.0f, 0.0f, 0.0f}, 1s);
    holdSticks(r, {}, 2s);
    const auto s = r.status()[0];
    EXPECT_EQ(s.mode, PilotMode::Manual);
    const float moved = start.x() - s.position_m.x();
    EXPECT_GT(moved, 0.8f);  // ~1.5 m/s for a second, minus the expo and the ramp
    EXPECT_LT(moved, 1.8f);
    EXPECT_NEAR(s.position_m.y(), start.y(), 0.05f);
    EXPECT_NEAR(s.position_m.z(), start.z(), 0.05f);
    EXPECT_LT((r.status()[1].position_m - other).norm(), 0.05f);
    ASSERT_TRUE(r.station->stopManual().ok);
    r.run(1s);
    EXPECT_EQ(r.status()[0].mode, PilotMode::Hovering);
}

TEST(Engine, SticksThatStopComingHoldTheVehicleUntilFreshCentredSticks) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    r.run(1s);
    ASSERT_TRUE(r.station->startManual("cf1").ok);
    holdSticks(r, {}, 200ms);
    // Full stick +x, then the input stalls with the stick still deflected (a frozen GUI).
    holdSticks(r, {1.0f, 0.0f, 0.0f, 0.0f}, 500ms);
    r.run(1500ms);  // no setSticks: stale after manualInputTimeout_s (0.5 s)
    const float stalled_x = r.status()[0].position_m.x();
    r.run(2s);
    const auto held = r.status()[0];
    EXPECT_EQ(held.mode, PilotMode::Manual);
    // Without the timeout it would have flown on at 1.5 m/s for 3.5 s more.
    EXPECT_NEAR(held.position_m.x(), stalled_x, 0.1f);
    // Fresh input with the stick still deflected does not move it ...
    holdSticks(r, {1.0f, 0.0f, 0.0f, 0.0f}, 1s);
    EXPECT_NEAR(r.status()[0].position_m.x(), stalled_x, 0.1f);
    // ... centred, then deflected again, it does.
    holdSticks(r, {}, 200ms);
    holdSticks(r, {1.0f, 0.0f, 0.0f, 0.0f}, 1s);
    holdSticks(r, {}, 1s);
    EXPECT_GT(r.status()[0].position_m.x() - stalled_x, 0.5f);
}

TEST(Engine, EmergencyStopCutsTheMotors) {
    rig::Options o;
    o.vehicles = 2;
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(0.5f, &why)) << why;
    ASSERT_TRUE(r.station->emergencyStop({"cf1"}).ok);
    r.run(100ms);
    EXPECT_FALSE(r.serve->snapshot(0).motors_on);
    EXPECT_TRUE(r.serve->snapshot(1).motors_on);
    EXPECT_EQ(r.status()[0].mode, PilotMode::Stopped);
    ASSERT_TRUE(r.station->emergencyStop().ok);
    r.run(100ms);
    EXPECT_FALSE(r.serve->snapshot(1).motors_on);
    EXPECT_FALSE(r.station->takeoff({"cf1"}, 0.5f).ok);  // e-stopped: not "on the ground"
}

TEST(Engine, TocsComeFromTheCacheOnTheNextConnect) {
    rig::TempDir cache;
    double first_s = 0.0, second_s = 0.0;
    for (int round = 0; round < 2; ++round) {
        rig::Options o;
        o.vehicles = 2;
        o.cache_dir = cache.path;
        rig::ServeRig r(o);
        const double t0 = r.seconds();
        ASSERT_TRUE(connectAll(r));
        (round == 0 ? first_s : second_s) = r.seconds() - t0;
        for (const auto& s : r.status()) {
            if (round == 1) {
                EXPECT_TRUE(s.connect.param_from_cache) << s.name;
                EXPECT_TRUE(s.connect.log_from_cache) << s.name;
            }
        }
    }
    std::printf("connect 2 vehicles: %.2f s fetching, %.2f s from the TOC cache\n", first_s,
                second_s);
    EXPECT_LT(second_s, first_s);
}

// The roster's q_bm is applied once, by the station: the poses it sends carry q_bv, and the
// vehicle's own calib.qbm* params are zeroed at connect so it does not apply it again.
TEST(Engine, MarkerCalibrationIsAppliedOnceByTheStation) {
    rig::Options o;
    o.vehicles = 1;
    Eigen::Quaterniond true_q_bm;
    {
        // The simulated vehicle's true marker misalignment (2° about a body axis by default).
        ns::sim::ServeConfig sc;
        sc.vehicles = 1;
        sc.udp_base_port = 0;
        sc.natnet.enabled = false;
        ns::sim::ServeEngine probe(sc);
        probe.withVehicle(
            0, [&](ns::sim::SimVehicle& v) { true_q_bm = v.world().trueMarkerCalibration(); });
    }
    o.station = [&](ns::station::StationConfig& c) {
        c.roster.vehicles[0].q_bm = true_q_bm.cast<float>();
        c.roster.vehicles[0].has_marker_calibration = true;
    };
    rig::ServeRig r(o);
    // Give the vehicle a q_bm of its own first, to see the station take it away.
    r.serve->withVehicle(0, [](ns::sim::SimVehicle& v) {
        ASSERT_EQ(v.vehicle().setParam("calib.qbmYaw", 0.3f), ns::fw::ParamStatus::Ok);
    });
    ASSERT_TRUE(connectAll(r)) << r.describe();
    std::optional<ns::radio::ParamResult> yaw;
    ASSERT_TRUE(r.station->readParam("cf1", "calib.qbmYaw", [&](auto& p) { yaw = p; }).ok);
    ASSERT_TRUE(r.runUntil([&] { return yaw.has_value(); }, 2s));
    ASSERT_TRUE(yaw->value.has_value());
    EXPECT_EQ(yaw->value->toDouble(), 0.0);
    // The station's body attitude matches the truth better than the raw marker attitude.
    r.run(500ms);
    const auto s = r.status()[0];
    const auto truth = r.serve->snapshot(0);
    Eigen::Quaterniond q_mv_raw;
    r.serve->withVehicle(0, [&](ns::sim::SimVehicle& v) { q_mv_raw = v.world().truth().q_mv; });
    const double with = angleDeg(s.q_bv.cast<double>(), truth.q_bv);
    const double without = angleDeg(q_mv_raw, truth.q_bv);
    std::printf("q_bm: station's q_bv %.2f deg from the truth, raw marker attitude %.2f deg\n",
                with, without);
    EXPECT_GT(without, 1.5);
    EXPECT_LT(with, 0.8);  // what is left: the mocap frame's 0.5° tilt and noise
}

// Two channels, two dongles: each dongle serves the vehicles on its channel (its own schedule,
// poses, and take-off broadcast), the station drives them as one swarm.
TEST(Engine, TwoChannelsOnTwoDonglesFlyAsOneSwarm) {
    rig::Options o;
    o.vehicles = 4;
    o.dongles = 2;
    o.serve = [](ns::sim::ServeConfig& c) { c.channels = {80, 90}; };
    rig::ServeRig r(o);
    ASSERT_EQ(r.station->radio()->schedulerCount(), 2u);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(0.9f, &why)) << why;
    ns::station::FormationSpec f;
    f.shape = ns::station::FormationShape::Grid;
    f.center_m = ns::Vec3(0.25f, 0.25f, 1.1f);
    f.spacing_m = 0.8f;
    ASSERT_TRUE(r.station->formation({}, f).ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 10s));
    r.run(1s);
    for (const auto& s : r.status()) {
        EXPECT_NEAR(s.position_m.z(), 1.1f, 0.05f) << s.name;
        EXPECT_GT(s.setpoints_sent, 100u) << s.name;
    }
    EXPECT_GT(r.dongle->stats().bulk_transfers, 100u);
    EXPECT_GT(r.extra_dongles[0]->stats().bulk_transfers, 100u);
    ASSERT_TRUE(r.station->land().ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Grounded; }); }, 15s));
}

TEST(Engine, ATakeOffIntoABadLinkEndsOnTheFloorOnceWithoutSkidding) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    ASSERT_TRUE(connectAll(r)) << r.describe();
    // 90 % of the transfers lost each way while it takes off: the command gets through, the
    // poses do not, so the vehicle's pose failsafe takes it down blind from a few cm up.
    r.cutLink(0, true, 0.9);
    ASSERT_TRUE(r.station->takeoff({}, 1.0f).ok);
    r.run(600ms);
    r.cutLink(0, false);
    const auto start = r.serve->snapshot(0).position_m;
    ASSERT_TRUE(r.runUntil([&] { return !r.serve->snapshot(0).motors_on; }, 6s)) << r.describe();
    const double motors_off_s = r.seconds();
    r.run(2s);
    int motors_off_events = 0;
    int pose_lost = 0;
    double pose_lost_s = -1.0;
    for (const auto& e : r.station->events()) {
        if (e.text.find("failsafe touch-down") != std::string::npos) {
            ++motors_off_events;
        }
        if (e.text.find("pose lost") != std::string::npos) {
            ++pose_lost;
            pose_lost_s = std::chrono::duration<double>(e.time).count();
        }
    }
    const auto snap = r.serve->snapshot(0);
    const double slid_m = (snap.position_m - start).head<2>().norm();
    std::printf("[ failsafe ] pose lost at %.2f s, motors off at %.2f s, slid %.2f m\n",
                pose_lost_s, motors_off_s, slid_m);
    ASSERT_EQ(pose_lost, 1) << r.describe();
    // Down from a few cm the floor is found within the failsafe's time to descend that far
    // (it used to hover on the floor for its whole 6 s maxTime, skidding on any tilt).
    EXPECT_LT(motors_off_s - pose_lost_s, 2.0);
    EXPECT_LT(slid_m, 0.3);
    EXPECT_EQ(motors_off_events, 1);  // once, not at every step after
    EXPECT_FALSE(snap.motors_on);
    EXPECT_EQ(r.status()[0].mode, PilotMode::Grounded);
}
