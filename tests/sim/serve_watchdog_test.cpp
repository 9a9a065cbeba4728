// The setpoint watchdog, measured in the lockstep simulator (docs/protocol.md):
//   mocap alive, low-level stream stops  → hold at 0.5 s, onboard landing at 2.0 s, landed;
//   high-level control, link goes silent → the same timings on link silence;
//   link and mocap both gone             → the vehicle's pose failsafe levels out and lands;
//   stream comes back during the hold    → flight resumes, no landing.
#include <cmath>
#include <iostream>

#include "serve_test_util.hpp"

namespace ns::sim {
namespace {

using test::Rig;

constexpr double kTol_s = 0.012;  // a tick plus the 100 Hz position loop

crtp::Packet hover(const Vec3d& p) {
    return crtp::encodePositionSetpoint(
        {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()), 0.0f});
}

fw::WatchdogState wdt(Rig& rig) {
    return rig.with(0, [](SimVehicle& v) { return v.router().commander().watchdog(); });
}

struct Trace {
    double min_vz = 0.0;
    double max_tilt_deg = 0.0;
    double min_z = 10.0, max_z = -10.0;
};

TEST(ServeWatchdog, LostSetpointStreamHoldsThenLandsWithMocapAlive) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.0);
    const Vec3d start = rig.engine.snapshot(0).position_m;
    const Vec3d target(start.x() + 0.2, start.y(), 0.6);
    // Stream position setpoints at 50 Hz: the vehicle takes off and flies there.
    for (int k = 0; k < 250; ++k) {
        rig.engine.post(0, hover(target));
        rig.run(0.02);
    }
    SimVehicleSnapshot s = rig.engine.snapshot(0);
    ASSERT_EQ(s.state, FlightState::Flying);
    ASSERT_LT((s.position_m - target).norm(), 0.05);
    // The stream stops (the last packet went out at the end of the loop above, 20 ms ago).
    const double last = rig.engine.time_s() - 0.02;
    Trace tr;
    rig.each_tick = [&](double) {
        rig.engine.withVehicle(0, [&](SimVehicle& v) {
            const TruthState t = v.world().truth();
            tr.min_vz = std::min(tr.min_vz, t.velocity_v_m_s.z());
            tr.max_tilt_deg = std::max(tr.max_tilt_deg, tiltDeg(t.q_bg));
            tr.min_z = std::min(tr.min_z, t.position_v_m.z());
            tr.max_z = std::max(tr.max_z, t.position_v_m.z());
        });
    };
    ASSERT_GT(rig.until([&] { return wdt(rig) == fw::WatchdogState::Hold; }, 1.0), 0.0);
    const double hold = rig.engine.time_s() - last;
    tr = Trace{};
    ASSERT_GT(rig.until([&] { return wdt(rig) == fw::WatchdogState::Landing; }, 3.0), 0.0);
    const double land = rig.engine.time_s() - last;
    // Holding: stayed at its height.
    EXPECT_GT(tr.min_z, 0.55);
    EXPECT_LT(tr.max_z, 0.65);
    tr = Trace{};
    ASSERT_GT(rig.until([&] { return rig.engine.snapshot(0).state == FlightState::Landed; }, 6.0),
              0.0);
    const double down = rig.engine.time_s() - last;
    s = rig.engine.snapshot(0);
    std::cout << "[watchdog, mocap alive] hold after " << hold << " s, landing after " << land
              << " s, landed (motors off) after " << down << " s; min vz " << tr.min_vz
              << " m/s, max tilt " << tr.max_tilt_deg << " deg\n";
    RecordProperty("hold_s", std::to_string(hold));
    RecordProperty("land_s", std::to_string(land));
    RecordProperty("landed_s", std::to_string(down));
    EXPECT_NEAR(hold, 0.5, kTol_s);
    EXPECT_NEAR(land, 2.0, kTol_s);
    EXPECT_LT(down, 2.0 + 0.6 / 0.4 + 1.5);  // descent at fsm.landV plus detection
    EXPECT_FALSE(s.motors_on);
    EXPECT_TRUE(s.in_contact);
    EXPECT_GT(tr.min_vz, -0.8);  // landed, not dropped
    EXPECT_LT(tr.max_tilt_deg, 10.0);
    EXPECT_LT(std::hypot(s.position_m.x() - target.x(), s.position_m.y() - target.y()), 0.1);
}

TEST(ServeWatchdog, StreamReturningDuringTheHoldResumesFlight) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.0);
    const Vec3d start = rig.engine.snapshot(0).position_m;
    const Vec3d target(start.x(), start.y(), 0.5);
    for (int k = 0; k < 200; ++k) {
        rig.engine.post(0, hover(target));
        rig.run(0.02);
    }
    rig.run(1.0);  // silence: into the hold
    EXPECT_EQ(wdt(rig), fw::WatchdogState::Hold);
    const Vec3d moved(target.x() + 0.3, target.y(), 0.5);
    for (int k = 0; k < 150; ++k) {
        rig.engine.post(0, hover(moved));
        rig.run(0.02);
    }
    EXPECT_EQ(wdt(rig), fw::WatchdogState::Ok);
    const SimVehicleSnapshot s = rig.engine.snapshot(0);
    EXPECT_EQ(s.state, FlightState::Flying);
    EXPECT_LT((s.position_m - moved).norm(), 0.05);
}

// After the watchdog has landed a vehicle, the stale setpoint a reconnecting link re-sends must
// not launch it again; an explicit notify-setpoint-stop (the operator's new stream) re-arms.
TEST(ServeWatchdog, WatchdogLandingIsNotUndoneByAStaleSetpoint) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.0);
    const Vec3d start = rig.engine.snapshot(0).position_m;
    const Vec3d target(start.x(), start.y(), 0.5);
    for (int k = 0; k < 200; ++k) {
        rig.engine.post(0, hover(target));
        rig.run(0.02);
    }
    ASSERT_EQ(rig.engine.snapshot(0).state, FlightState::Flying);
    ASSERT_GT(rig.until([&] { return rig.engine.snapshot(0).state == FlightState::Landed; }, 9.0),
              0.0);
    double max_z = -10.0;
    for (int k = 0; k < 100; ++k) {  // the link is back and re-sends the old setpoint for 2 s
        rig.engine.post(0, hover(target));
        rig.run(0.02);
        max_z = std::max(max_z, rig.engine.snapshot(0).position_m.z());
    }
    EXPECT_LT(max_z, start.z() + 0.05);
    EXPECT_FALSE(rig.engine.snapshot(0).motors_on);
    rig.engine.post(0, crtp::encodeNotifySetpointStop(0));
    rig.run(0.1);
    for (int k = 0; k < 200; ++k) {
        rig.engine.post(0, hover(target));
        rig.run(0.02);
    }
    EXPECT_EQ(rig.engine.snapshot(0).state, FlightState::Flying);
    EXPECT_LT((rig.engine.snapshot(0).position_m - target).norm(), 0.05);
}

TEST(ServeWatchdog, HighLevelControlLandsWhenTheLinkGoesSilent) {
    test::Rig rig([] {
        ServeConfig c = test::lockstepConfig(1, true);
        c.direct_is_radio = true;  // injected packets count as a polling radio link
        return c;
    }());
    rig.polls = true;
    rig.run(1.0);
    crtp::HlTakeoffLand2 t;
    t.height_m = 0.6f;
    t.duration_s = 2.0f;
    t.use_current_yaw = true;
    rig.engine.post(0, crtp::encodeHlTakeoff2(t));
    rig.run(4.0);
    ASSERT_EQ(rig.engine.snapshot(0).state, FlightState::Flying);
    // Idle link: polls keep the watchdog quiet for a long hover.
    rig.run(5.0);
    EXPECT_EQ(wdt(rig), fw::WatchdogState::Ok);
    // The dongle goes away: no packet at all any more (mocap keeps feeding onboard).
    rig.polls = false;
    const double last = std::floor(rig.engine.time_s() * 100.0) / 100.0;  // last poll
    ASSERT_GT(rig.until([&] { return wdt(rig) == fw::WatchdogState::Hold; }, 1.0), 0.0);
    const double hold = rig.engine.time_s() - last;
    const double z_hold = rig.engine.snapshot(0).position_m.z();
    ASSERT_GT(rig.until([&] { return wdt(rig) == fw::WatchdogState::Landing; }, 3.0), 0.0);
    const double land = rig.engine.time_s() - last;
    EXPECT_NEAR(rig.engine.snapshot(0).position_m.z(), z_hold, 0.05);
    ASSERT_GT(rig.until([&] { return rig.engine.snapshot(0).state == FlightState::Landed; }, 6.0),
              0.0);
    const double down = rig.engine.time_s() - last;
    std::cout << "[watchdog, high-level, link silent] hold after " << hold << " s, landing after "
              << land << " s, landed after " << down << " s\n";
    EXPECT_NEAR(hold, 0.5, kTol_s);
    EXPECT_NEAR(land, 2.0, kTol_s);
    EXPECT_FALSE(rig.engine.snapshot(0).motors_on);
}

TEST(ServeWatchdog, WithoutPoseTheVehicleLevelsOutAndLands) {
    Rig rig(test::lockstepConfig(1, false));
    rig.forward_poses = true;  // the station's mocap broadcast
    rig.run(1.0);
    const Vec3d start = rig.engine.snapshot(0).position_m;
    const Vec3d target(start.x(), start.y(), 0.8);
    for (int k = 0; k < 250; ++k) {
        rig.engine.post(0, hover(target));
        rig.run(0.02);
    }
    ASSERT_EQ(rig.engine.snapshot(0).state, FlightState::Flying);
    ASSERT_LT((rig.engine.snapshot(0).position_m - target).norm(), 0.05);
    // The link dies: setpoints and poses stop together.
    rig.forward_poses = false;
    const double lost = rig.engine.time_s();
    Trace tr;
    rig.each_tick = [&](double) {
        rig.engine.withVehicle(0, [&](SimVehicle& v) {
            const TruthState t = v.world().truth();
            tr.min_vz = std::min(tr.min_vz, t.velocity_v_m_s.z());
            tr.max_tilt_deg = std::max(tr.max_tilt_deg, tiltDeg(t.q_bg));
        });
    };
    auto failsafe = [&] {
        return rig.with(0, [](SimVehicle& v) { return v.vehicle().failsafeActive(); });
    };
    ASSERT_GT(rig.until(failsafe, 1.0), 0.0);
    const double blind = rig.engine.time_s() - lost;
    double touchdown = -1.0;
    rig.each_tick = [&, prev = rig.each_tick](double t) {
        prev(t);
        if (touchdown < 0.0 && rig.engine.snapshot(0).in_contact) {
            touchdown = t - lost;
        }
    };
    ASSERT_GT(rig.until([&] { return !rig.engine.snapshot(0).motors_on; }, 8.0), 0.0);
    const double off = rig.engine.time_s() - lost;
    rig.run(0.3);  // motors off at the touch-down spike: let the bounce settle before looking
    const SimVehicleSnapshot s = rig.engine.snapshot(0);
    std::cout << "[no pose] failsafe after " << blind << " s, touch-down after " << touchdown
              << " s, motors off after " << off << " s; min vz " << tr.min_vz << " m/s, max tilt "
              << tr.max_tilt_deg << " deg\n";
    // The last pose arrived up to a mocap period + latency before the cut.
    EXPECT_GT(blind, 0.15);
    EXPECT_LT(blind, 0.25);
    EXPECT_TRUE(s.in_contact);
    EXPECT_GT(touchdown, 0.8 / 0.6);   // a blind descent (failsafe.vDown 0.4 m/s), not a fall
    EXPECT_LT(tr.max_tilt_deg, 15.0);  // levelled out
    EXPECT_GT(tr.min_vz, -1.2);
    EXPECT_LT(s.position_m.z(), 0.05);
    // Found on the floor soon after touching it, not only at failsafe.maxTime (6 s).
    EXPECT_LT(off - touchdown, 1.0);
}

}  // namespace
}  // namespace ns::sim
