// Fault tests of the whole chain (station engine, swarm radio, emulated dongle, simulated
// vehicles): a link lost for one vehicle and for all (the dongle unplugged) mid-flight, and
// flight under 10 % packet loss with 30 ms of extra pose latency. Timings are the firmware's
// (docs/protocol.md, "Watchdogs and their timings"): hold after 0.5 s without setpoints, land
// after 2.0 s; without a pose, the pose failsafe after 0.2 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::PilotMode;

namespace {

// What the simulated vehicle does after a fault, from the simulator's truth.
struct Watch {
    double fault_at_s = 0.0;
    ns::Vec3 at = ns::Vec3::Zero();     // where it was when the fault hit
    double max_drift_hold_m = 0.0;      // from `at`, while still flying in the first 1.9 s
    std::optional<double> landing_at_s;  // first time in Landing (onboard landing started)
    std::optional<double> down_at_s;     // Landed / Idle with motors off
    double max_tilt_deg = 0.0;
    double min_z_m = 1e9;
};

double tiltDeg(const Eigen::Quaterniond& q) {
    const Eigen::Vector3d up = q * Eigen::Vector3d::UnitZ();
    return std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180.0 / 3.14159265358979;
}

void observe(rig::ServeRig& r, std::vector<Watch>& w, const std::vector<std::size_t>& who) {
    const double t = r.seconds();
    for (std::size_t k = 0; k < who.size(); ++k) {
        const auto s = r.serve->snapshot(who[k]);
        Watch& x = w[k];
        const double since = t - x.fault_at_s;
        x.max_tilt_deg = std::max(x.max_tilt_deg, tiltDeg(s.q_bv));
        x.min_z_m = std::min(x.min_z_m, s.position_m.z());
        if (since < 1.9 && s.state == ns::FlightState::Flying) {
            x.max_drift_hold_m =
                std::max(x.max_drift_hold_m, (s.position_m.cast<float>() - x.at).norm() * 1.0);
        }
        if (!x.landing_at_s && s.state == ns::FlightState::Landing) {
            x.landing_at_s = since;
        }
        if (!x.down_at_s && !s.motors_on && s.in_contact) {
            x.down_at_s = since;
        }
    }
}

}  // namespace

// One vehicle's radio goes silent in the air while motion capture keeps reaching it (its pose
// comes onboard, as with any positioning system independent of the radio): it holds where it
// is and then lands on its own; the other three fly on, undisturbed.
TEST(Faults, LinkLossOfOneVehicleItHoldsThenLandsTheOthersFlyOn) {
    rig::Options o;
    o.serve = [](ns::sim::ServeConfig& c) { c.onboard_pose = true; };
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    r.run(2s);

    const std::size_t lost = 1;  // cf2
    std::vector<Watch> w(1);
    w[0].fault_at_s = r.seconds();
    w[0].at = r.serve->snapshot(lost).position_m.cast<float>();
    r.cutLink(lost, true);
    double others_worst = 0.0;
    bool station_noticed = false;
    r.after_tick = [&] {
        observe(r, w, {lost});
        for (const auto& s : r.status()) {
            if (s.index != lost) {
                others_worst = std::max(others_worst,
                                        static_cast<double>((s.position_m - s.setpoint.p).norm()));
            } else if (s.mode == PilotMode::LinkLost) {
                station_noticed = true;
            }
        }
    };
    r.run(8s);
    const Watch& x = w[0];
    std::printf(
        "one link lost: drift during hold %.3f m, landing after %.2f s, down after %.2f s, "
        "max tilt %.1f deg; others' worst error %.3f m\n",
        x.max_drift_hold_m, x.landing_at_s.value_or(-1), x.down_at_s.value_or(-1), x.max_tilt_deg,
        others_worst);
    EXPECT_TRUE(station_noticed) << r.describe();
    EXPECT_LT(x.max_drift_hold_m, 0.1);  // held where it was
    ASSERT_TRUE(x.landing_at_s.has_value());
    EXPECT_NEAR(*x.landing_at_s, 2.0, 0.15);  // cmdrWdt.landTmo
    ASSERT_TRUE(x.down_at_s.has_value());
    EXPECT_LT(*x.down_at_s, 6.0);
    EXPECT_LT(x.max_tilt_deg, 15.0);
    const auto truth = r.serve->snapshot(lost);
    EXPECT_LT((truth.position_m.cast<float>() - x.at).head<2>().norm(), 0.1f);
    EXPECT_LT(others_worst, 0.05);
    for (const auto& s : r.status()) {
        if (s.index != lost) {
            EXPECT_EQ(s.mode, PilotMode::Hovering) << s.name;
            EXPECT_EQ(s.flight_state, ns::FlightState::Flying) << s.name;
        }
    }

    // The link comes back: the station learns the vehicle is down; the rest land normally.
    r.cutLink(lost, false);
    ASSERT_TRUE(r.runUntil([&] { return r.status()[lost].mode == PilotMode::Grounded; }, 5s))
        << r.describe();
    ASSERT_TRUE(r.station->land().ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Grounded; }); }, 15s))
        << r.describe();
}

// The dongle is pulled mid-flight: nobody gets setpoints. With motion capture still reaching
// the vehicles every one holds and then lands.
TEST(Faults, DongleGoneEveryVehicleHoldsThenLands) {
    rig::Options o;
    o.serve = [](ns::sim::ServeConfig& c) { c.onboard_pose = true; };
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    // Mid-move, to make holding mean something.
    ns::station::FormationSpec f;
    f.shape = ns::station::FormationShape::Line;
    f.center_m = ns::Vec3(0.25f, 0.25f, 1.0f);
    f.spacing_m = 0.6f;
    ASSERT_TRUE(r.station->formation({}, f).ok);
    r.run(3s);
    std::vector<Watch> w(4);
    std::vector<std::size_t> all = {0, 1, 2, 3};
    for (std::size_t i = 0; i < 4; ++i) {
        w[i].fault_at_s = r.seconds();
        w[i].at = r.serve->snapshot(i).position_m.cast<float>();
    }
    r.dongle->setUnplugged(true);
    r.after_tick = [&] { observe(r, w, all); };
    r.run(8s);
    for (std::size_t i = 0; i < 4; ++i) {
        const Watch& x = w[i];
        std::printf(
            "dongle gone, cf%zu: drift during hold %.3f m, landing after %.2f s, down "
            "after %.2f s, max tilt %.1f deg\n",
            i + 1, x.max_drift_hold_m, x.landing_at_s.value_or(-1), x.down_at_s.value_or(-1),
            x.max_tilt_deg);
        EXPECT_LT(x.max_drift_hold_m, 0.15) << i;
        ASSERT_TRUE(x.landing_at_s.has_value()) << i;
        EXPECT_NEAR(*x.landing_at_s, 2.0, 0.15) << i;
        ASSERT_TRUE(x.down_at_s.has_value()) << i;
        EXPECT_LT(*x.down_at_s, 6.0) << i;
        EXPECT_LT(x.max_tilt_deg, 15.0) << i;
    }
    for (const auto& s : r.status()) {
        EXPECT_EQ(s.mode, PilotMode::LinkLost) << s.name;
        EXPECT_EQ(s.link, ns::radio::LinkState::Lost) << s.name;
    }
    // Plugged in again: links come back, the station finds everybody on the ground (and lands
    // anyone a setpoint left over from before the outage lifted off again).
    r.dongle->setUnplugged(false);
    double max_z_after = 0.0;
    r.after_tick = [&] {
        for (std::size_t i = 0; i < 4; ++i) {
            max_z_after = std::max(max_z_after, r.serve->snapshot(i).position_m.z());
        }
    };
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Grounded; }); }, 10s))
        << r.describe();
    r.run(2s);
    int relaunched = 0;
    for (const auto& e : r.station->events()) {
        relaunched += e.text.find("by itself") != std::string::npos ||
                      e.text.find("should have ended") != std::string::npos;
    }
    std::printf(
        "dongle back: highest point afterwards %.2f m, %d vehicle(s) relaunched by a stale "
        "setpoint and landed again\n",
        max_z_after, relaunched);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_FALSE(r.serve->snapshot(i).motors_on) << i;
    }
    EXPECT_LT(max_z_after, 0.6);
}

// The realistic Crazyradio case: the poses travel over the same radio, so without the dongle
// the vehicles have no pose either. Each levels out and descends on its own (pose failsafe).
TEST(Faults, DongleGoneWithoutOnboardPoseEveryVehicleDescendsLevel) {
    rig::ServeRig r;
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(0.8f, &why)) << why;
    r.run(2s);
    std::vector<Watch> w(4);
    for (std::size_t i = 0; i < 4; ++i) {
        w[i].fault_at_s = r.seconds();
        w[i].at = r.serve->snapshot(i).position_m.cast<float>();
    }
    r.dongle->setUnplugged(true);
    r.after_tick = [&] { observe(r, w, {0, 1, 2, 3}); };
    r.run(9s);
    for (std::size_t i = 0; i < 4; ++i) {
        const auto s = r.serve->snapshot(i);
        std::printf(
            "no radio, no pose, cf%zu: down after %.2f s, max tilt %.1f deg, ends at z "
            "%.3f, %.2f m from where it was\n",
            i + 1, w[i].down_at_s.value_or(-1), w[i].max_tilt_deg, s.position_m.z(),
            (s.position_m.cast<float>() - w[i].at).head<2>().norm());
        EXPECT_TRUE(w[i].down_at_s.has_value()) << i;
        EXPECT_FALSE(s.motors_on) << i;
        EXPECT_LT(w[i].max_tilt_deg, 15.0) << i;
        EXPECT_LT(std::fabs(s.position_m.z()), 0.05) << i;
        // A blind descent drifts: it has no pose to hold on to.
        EXPECT_LT((s.position_m.cast<float>() - w[i].at).head<2>().norm(), 1.5f) << i;
    }
}

// 10 % of the frames lost in each direction and 30 ms more pose latency: connect, take off,
// a formation change and the landing all still work, and the flight stays stable.
TEST(Faults, TenPercentLossAndThirtyMsLatencyFlightStaysStable) {
    rig::Options o;
    o.dongle.uplink_loss = 0.10;
    o.dongle.downlink_loss = 0.10;
    o.dongle.seed = 42;
    o.mocap_delay = 30ms;
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    double hover_worst = 0.0, move_worst = 0.0, tilt_worst = 0.0;
    const auto track = [&](double& worst) {
        for (const auto& s : r.status()) {
            worst = std::max(worst, static_cast<double>((s.position_m - s.setpoint.p).norm()));
        }
        for (std::size_t i = 0; i < 4; ++i) {
            tilt_worst = std::max(tilt_worst, tiltDeg(r.serve->snapshot(i).q_bv));
        }
    };
    r.run(1s);
    r.after_tick = [&] { track(hover_worst); };
    r.run(4s);
    ns::station::FormationSpec f;
    f.shape = ns::station::FormationShape::Circle;
    f.center_m = ns::Vec3(0.25f, 0.25f, 1.0f);
    f.spacing_m = 0.7f;
    ASSERT_TRUE(r.station->formation({}, f).ok);
    r.after_tick = [&] { track(move_worst); };
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 15s));
    r.run(2s);
    r.after_tick = {};
    const auto targets = ns::station::formationTargets(f, 4);
    for (const auto& s : r.status()) {
        double best = 1e9;
        for (const auto& t : targets) {
            best = std::min(best, static_cast<double>((s.position_m - t).norm()));
        }
        EXPECT_LT(best, 0.08) << s.name;
        EXPECT_LT(s.packet_loss, 0.5);
        EXPECT_GT(s.packet_loss, 0.02) << "the loss is really there";
    }
    ASSERT_TRUE(r.station->land().ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Grounded; }); }, 20s))
        << r.describe();
    r.run(1s);
    for (std::size_t i = 0; i < 4; ++i) {
        const auto s = r.serve->snapshot(i);
        EXPECT_FALSE(s.motors_on) << i;
        EXPECT_LT(std::fabs(s.position_m.z()), 0.05) << i;
    }
    std::printf(
        "10%% loss + 30 ms: hover error %.3f m, moving %.3f m, tilt %.1f deg, dongle "
        "link quality cf1 %.0f %%\n",
        hover_worst, move_worst, tilt_worst, r.status()[0].link_quality_pct);
    EXPECT_LT(hover_worst, 0.08);
    EXPECT_LT(move_worst, 0.35);
    EXPECT_LT(tilt_worst, 20.0);
}
