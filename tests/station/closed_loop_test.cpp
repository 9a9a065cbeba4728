// The closed-loop integration test: `nanoswarm-sim serve` with 4 vehicles (in-process,
// lockstep), the station engine connects through the emulated dongle, fetches the param and log
// TOCs, changes a gain and reads it back, starts log blocks and receives samples, takes off all,
// flies a formation change and lands all; every vehicle ends landed within 0.05 m of its target.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::ConnectStage;
using ns::station::PilotMode;

namespace {

std::string describe(const std::vector<ns::station::VehicleStatus>& all) {
    std::string out;
    for (const auto& s : all) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "\n  %s: %s, %s, fsm %d, pos (%.2f %.2f %.2f)%s",
                      s.name.c_str(), s.connect.describe().c_str(), ns::station::toString(s.mode),
                      s.flight_state ? static_cast<int>(*s.flight_state) : -1, s.position_m.x(),
                      s.position_m.y(), s.position_m.z(), s.mocap_lost ? " mocap lost" : "");
        out += buf;
    }
    return out;
}

}  // namespace

TEST(ClosedLoop, FourVehiclesConnectTuneFlyAFormationChangeAndLand) {
    const auto wall0 = std::chrono::steady_clock::now();
    rig::ServeRig r;
    auto& st = *r.station;

    // Telemetry fan-out: every sample reaches a subscriber, with station times.
    std::map<std::size_t, std::set<std::string>> seen;
    uint64_t samples = 0;
    double last_station_time = 0.0;
    st.telemetry().subscribe([&](const ns::station::TelemetryHub::Batch& b) {
        for (const auto& s : b) {
            seen[s.vehicle].insert(s.variable);
            ++samples;
            last_station_time = s.station_time_s;
        }
    });

    // Connect all, with progress through every stage.
    std::set<ConnectStage> stages;
    r.after_tick = [&] {
        for (const auto& s : st.status()) {
            stages.insert(s.connect.stage);
        }
    };
    ASSERT_TRUE(st.connect().ok);
    ASSERT_TRUE(r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 30s))
        << describe(st.status());
    for (const auto& s : st.status()) {
        EXPECT_TRUE(s.connect.link_up);
        EXPECT_GT(s.connect.param_total, 100u) << s.name;
        EXPECT_GT(s.connect.log_total, 50u) << s.name;
        EXPECT_GE(s.connect.blocks, 1u);
        EXPECT_EQ(s.connect.blocks_started, s.connect.blocks);
        EXPECT_EQ(s.link, ns::radio::LinkState::Connected);
    }
    EXPECT_TRUE(stages.count(ConnectStage::ParamToc));
    EXPECT_TRUE(stages.count(ConnectStage::LogToc));
    EXPECT_TRUE(stages.count(ConnectStage::LogBlocks));
    const double connected_s = r.seconds();

    // A gain: write, confirmed by the vehicle's echo, then read back.
    std::optional<ns::radio::ParamResult> wrote, read;
    ASSERT_TRUE(st.setParam("cf2", "posCtl.kpZ", 8.5, [&](const ns::radio::ParamResult& p) {
                      wrote = p;
                  }).ok);
    ASSERT_TRUE(r.runUntil([&] { return wrote.has_value(); }, 3s));
    ASSERT_TRUE(wrote->ok()) << ns::radio::toString(wrote->status);
    ASSERT_TRUE(
        st.readParam("cf2", "posCtl.kpZ", [&](const ns::radio::ParamResult& p) { read = p; }).ok);
    ASSERT_TRUE(r.runUntil([&] { return read.has_value(); }, 3s));
    ASSERT_TRUE(read->ok());
    ASSERT_TRUE(read->value.has_value());
    EXPECT_NEAR(read->value->toDouble(), 8.5, 1e-6);
    // An unknown name is refused at once, naming it.
    const auto bad = st.setParam("cf2", "posCtl.nope", 1.0);
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.message.find("posCtl.nope"), std::string::npos);

    // Log blocks run: samples of every status variable from every vehicle.
    r.run(1s);
    ASSERT_EQ(seen.size(), 4u);
    for (auto& [v, names] : seen) {
        EXPECT_TRUE(names.count("fsm.state")) << v;
        EXPECT_TRUE(names.count("pm.vbat")) << v;
        EXPECT_TRUE(names.count("stateEstimate.z")) << v;
    }
    EXPECT_GE(samples, 4u * 8u * 9u);  // 8 variables at 10 Hz from 4 vehicles for ~1 s
    EXPECT_NEAR(last_station_time, r.seconds(), 0.2);  // vehicle time mapped onto the station's
    for (const auto& s : st.status()) {
        ASSERT_TRUE(s.battery_V.has_value());
        EXPECT_GT(*s.battery_V, 3.0f);
        ASSERT_TRUE(s.has_pose) << s.name;
        EXPECT_FALSE(s.mocap_lost) << s.name;
        ASSERT_TRUE(s.mocap_age_s.has_value());
        EXPECT_LT(*s.mocap_age_s, 0.05);
        EXPECT_EQ(s.flight_state, ns::FlightState::Idle);
    }

    // Take off all (one broadcast), then hover.
    ASSERT_TRUE(st.takeoff({}, 1.0f).ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 10s))
        << describe(st.status());
    r.run(2s);
    for (const auto& s : st.status()) {
        EXPECT_EQ(s.flight_state, ns::FlightState::Flying) << s.name;
        EXPECT_NEAR(s.position_m.z(), 1.0f, 0.05f) << s.name;
    }

    // A formation change: the take-off grid to a circle, in one synchronised move.
    ns::station::FormationSpec f;
    f.shape = ns::station::FormationShape::Circle;
    f.center_m = ns::Vec3(0.25f, 0.25f, 1.2f);
    f.spacing_m = 0.7f;
    f.rotation_rad = 0.4f;
    const auto targets = ns::station::formationTargets(f, 4);
    const auto res = st.formation({}, f);
    ASSERT_TRUE(res.ok) << res.message;
    double worst_tracking = 0.0;
    r.after_tick = [&] {
        for (const auto& s : st.status()) {
            if (s.mode == PilotMode::Moving) {
                worst_tracking = std::max(
                    worst_tracking, static_cast<double>((s.position_m - s.setpoint.p).norm()));
            }
        }
    };
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 15s))
        << describe(st.status());
    r.run(2s);
    r.after_tick = {};
    std::map<std::string, ns::Vec3> goal;
    for (const auto& s : st.status()) {
        // Each vehicle sits on one of the circle's points.
        double best = 1e9;
        for (const auto& t : targets) {
            if ((s.setpoint.p - t).norm() < best) {
                best = (s.setpoint.p - t).norm();
                goal[s.name] = t;
            }
        }
        EXPECT_LT(best, 1e-3) << s.name;
        EXPECT_LT((s.position_m - goal[s.name]).norm(), 0.05f) << s.name;
    }
    std::set<std::pair<float, float>> distinct;
    for (auto& [n, g] : goal) {
        distinct.insert({g.x(), g.y()});
    }
    EXPECT_EQ(distinct.size(), 4u);
    // The vehicle's own setpoint filter (the paper's third-order filter, eq. 18) lags the
    // streamed trajectory a little while it moves.
    EXPECT_LT(worst_tracking, 0.3) << "tracking error while moving";

    // Land all: streamed descent, then the vehicles' own touch-down.
    ASSERT_TRUE(st.land().ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == PilotMode::Grounded; }); }, 15s))
        << describe(st.status());
    r.run(1s);
    double worst_landing = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
        const auto truth = r.serve->snapshot(i);
        const std::string name = "cf" + std::to_string(i + 1);
        EXPECT_EQ(truth.state, ns::FlightState::Landed) << name;
        EXPECT_FALSE(truth.motors_on) << name;
        EXPECT_TRUE(truth.in_contact) << name;
        const ns::Vec3 at = truth.position_m.cast<float>();
        const ns::Vec3 want(goal[name].x(), goal[name].y(), 0.0f);
        const float xy = (at - want).head<2>().norm();
        worst_landing = std::max(worst_landing, static_cast<double>(xy));
        EXPECT_LT(xy, 0.05f) << name << " landed " << xy << " m from its target";
        EXPECT_LT(std::fabs(at.z()), 0.05f) << name;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::printf(
        "closed loop: connected after %.2f s, flight done at %.1f s simulated, %.2f s wall, "
        "worst tracking %.3f m, worst landing %.3f m from its target\n",
        connected_s, r.seconds(), wall, worst_tracking, worst_landing);
    EXPECT_LT(wall, 60.0);
}
