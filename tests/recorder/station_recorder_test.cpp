// The station's recorder on a simulated flight (the lockstep rig of tests/station): auto-record
// from take-off to after landing, with telemetry, mocap, setpoints and the flight's events.
#include "app/station/station_recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>

#include "app/recorder/log_reader.hpp"
#include "tests/recorder/log_db.hpp"
#include "tests/station/serve_rig.hpp"

using namespace std::chrono_literals;

namespace {

std::vector<std::filesystem::path> logsIn(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".nslog") {
            out.push_back(e.path());
        }
    }
    return out;
}

}  // namespace

TEST(StationRecorder, AutoRecordsAFlightWithTelemetryMocapSetpointsAndEvents) {
    rectest::TempDir dir;
    rig::Options o;
    o.vehicles = 2;
    o.station = [](ns::station::StationConfig& c) {
        c.telemetry_variables = {"event.landing", "event.collision", "ctrl.thrust"};
    };
    rig::ServeRig r(o);
    ns::station::RecorderConfig rc;
    rc.folder = dir.path() / "recordings";
    rc.auto_stop_after_s = 1.0;
    ns::station::StationRecorder rec(*r.station, rc);
    r.after_tick = [&] { rec.onTick(); };

    // Connecting is not flying: nothing is recorded yet.
    std::string why;
    ASSERT_TRUE(r.station->connect().ok);
    ASSERT_TRUE(r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 60s))
        << r.describe();
    EXPECT_FALSE(rec.info().recording);
    ASSERT_TRUE(r.connectAndTakeOff(0.5f, &why)) << why;
    const auto during = rec.info();
    EXPECT_TRUE(during.recording);
    EXPECT_TRUE(during.automatic);
    r.run(2s);
    ASSERT_TRUE(r.station->land().ok);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == ns::station::PilotMode::Grounded; }); },
        20s))
        << r.describe();
    EXPECT_TRUE(rec.info().recording);  // the tail after landing
    r.run(1500ms);
    const auto after = rec.info();
    EXPECT_FALSE(after.recording) << "auto-stop after all landed";
    EXPECT_TRUE(after.error.empty()) << after.error;
    EXPECT_GT(after.samples, 1000u);
    rec.waitClosed();

    const auto files = logsIn(rc.folder);
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0].string(), after.file);
    rectest::LogDb db(files[0].string());
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='source'"), "station");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM meta WHERE key='end_t_s'"), "1");
    EXPECT_EQ(db.scalar("SELECT unit FROM channels WHERE name='stateEstimate.z' LIMIT 1"), "m");
    EXPECT_EQ(db.scalar("SELECT group_concat(name) FROM (SELECT name FROM vehicles ORDER BY id)"),
              "cf1,cf2");
    auto count = [&](const std::string& vehicle, const std::string& channel) {
        return std::stoll(
            db.scalar("SELECT coalesce(sum(k.n), 0) FROM chunks k JOIN channels c "
                      "ON c.id = k.channel_id JOIN vehicles v ON v.id = "
                      "c.vehicle_id WHERE v.name='" +
                      vehicle + "' AND c.name='" + channel + "'"));
    };
    const double dur = std::stod(db.scalar("SELECT value FROM meta WHERE key='end_t_s'"));
    EXPECT_GT(dur, 4.0);
    for (const std::string v : {"cf1", "cf2"}) {
        SCOPED_TRACE(v);
        // Status telemetry at 10 Hz, extra variables at 50 Hz, mocap at the simulator's rate,
        // setpoints at 50 Hz while streaming.
        EXPECT_GT(count(v, "stateEstimate.z"), static_cast<long long>(dur * 10 * 0.7));
        EXPECT_GT(count(v, "ctrl.thrust"), static_cast<long long>(dur * 50 * 0.7));
        EXPECT_GT(count(v, "mocap.z"), static_cast<long long>(dur * 50));
        EXPECT_GT(count(v, "setpoint.z"), 2 * 50 * 0.8);
        EXPECT_EQ(count(v, "mocap.qw"), count(v, "mocap.z"));
        const auto ev = db.rows(
            "SELECT e.kind FROM events e JOIN vehicles v ON v.id = "
            "e.vehicle_id WHERE v.name='" +
            v + "' ORDER BY e.t_s");
        std::vector<std::string> kinds;
        for (const auto& row : ev) {
            if (row[0] != "mode" && row[0] != "note" && row[0] != "console") {
                kinds.push_back(row[0]);
            }
        }
        EXPECT_EQ(kinds, (std::vector<std::string>{"takeoff", "landing"}));
    }
    // The hover height shows in the mocap channel, and setpoints track it.
    const auto z = db.rows(
        "SELECT max(k.vmax) FROM chunks k JOIN channels c ON c.id = k.channel_id WHERE "
        "c.name='mocap.z'");
    EXPECT_NEAR(std::stod(z[0][0]), 0.5, 0.15);
    const auto spz = db.rows(
        "SELECT max(k.vmax) FROM chunks k JOIN channels c ON c.id = k.channel_id WHERE "
        "c.name='setpoint.z' AND c.kind='setpoint'");
    EXPECT_NEAR(std::stod(spz[0][0]), 0.5, 0.1);
    // Chunk rules hold in a real recording too.
    EXPECT_EQ(db.scalar("SELECT count(*) FROM chunks WHERE n > 512 OR t1_s - t0_s > 0.5 OR "
                        "length(data) != 8 * n"),
              "0");
}

TEST(StationRecorder, ManualStartStopAndParamWrites) {
    rectest::TempDir dir;
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    ns::station::RecorderConfig rc;
    rc.folder = dir.path();
    rc.auto_record = false;
    ns::station::StationRecorder rec(*r.station, rc);
    r.after_tick = [&] { rec.onTick(); };
    ASSERT_TRUE(r.station->connect().ok);
    ASSERT_TRUE(r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 60s));

    ASSERT_TRUE(rec.start()) << rec.info().error;
    EXPECT_TRUE(rec.info().recording);
    EXPECT_FALSE(rec.info().automatic);
    bool confirmed = false;
    ASSERT_TRUE(r.station
                    ->setParam("cf1", "posCtl.kpX", 4.5,
                               [&](const ns::radio::ParamResult& p) { confirmed = p.ok(); })
                    .ok);
    ASSERT_TRUE(r.runUntil([&] { return confirmed; }, 5s));
    r.run(500ms);
    rec.stop();
    rec.waitClosed();
    const auto file = rec.info().file;
    ASSERT_FALSE(file.empty());
    rectest::LogDb db(file);
    const auto p = db.rows("SELECT name, value FROM params");
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0][0], "posCtl.kpX");
    EXPECT_DOUBLE_EQ(std::stod(p[0][1]), 4.5);
    // Not flying: no setpoints, but the mocap stream and status telemetry are there.
    EXPECT_EQ(db.scalar("SELECT count(*) FROM channels WHERE kind='setpoint'"), "0");
    EXPECT_GT(std::stoi(db.scalar("SELECT coalesce(sum(n),0) FROM chunks k JOIN channels c ON "
                                  "c.id=k.channel_id WHERE c.kind='mocap'")),
              0);
}

TEST(StationRecorder, KeepsRefusalsAndConsoleLinesUnderTheirKindAndVehicle) {
    rectest::TempDir dir;
    rig::Options o;
    o.vehicles = 2;
    rig::ServeRig r(o);
    ns::station::RecorderConfig rc;
    rc.folder = dir.path();
    rc.auto_record = false;
    ns::station::StationRecorder rec(*r.station, rc);
    r.after_tick = [&] { rec.onTick(); };
    ASSERT_TRUE(r.station->connect().ok);
    ASSERT_TRUE(r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 60s));
    ASSERT_TRUE(rec.start()) << rec.info().error;
    // Two refusals in the same tick (same time): both are kept.
    const auto g = r.station->goTo({{"cf2", ns::Vec3(0, 0, 1), std::nullopt}});
    ASSERT_FALSE(g.ok);
    ASSERT_FALSE(r.station->startManual("cf1").ok);
    // The e-stop's words on cf1's console (firmware/services/commander.cpp).
    ASSERT_TRUE(r.station->emergencyStop({"cf1"}).ok);
    r.run(1s);
    rec.stop();
    rec.waitClosed();
    ns::rec::LogReader log(rec.info().file);
    std::map<int, std::string> names;
    for (const auto& v : log.vehicles()) {
        names[v.id] = v.name;
    }
    auto find = [&](const std::string& kind, const std::string& vehicle, const std::string& text) {
        for (const auto& e : log.events()) {
            const std::string who = e.vehicle_id ? names[*e.vehicle_id] : std::string();
            if (e.kind == kind && who == vehicle && e.text.find(text) != std::string::npos) {
                return true;
            }
        }
        return false;
    };
    EXPECT_TRUE(find("refusal", "cf2", g.message)) << g.message;
    EXPECT_TRUE(find("refusal", "cf1", "not hovering"));
    EXPECT_TRUE(find("console", "cf1", "console: "));
    EXPECT_TRUE(find("note", "", "EMERGENCY STOP: cf1"));
}

TEST(StationRecorder, UnwritableFolderIsReportedAndNothingBreaks) {
    rectest::TempDir dir;
    {
        std::ofstream f(dir.file("plainfile"));
        f << "x";
    }
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    ns::station::RecorderConfig rc;
    rc.folder = dir.path() / "plainfile" / "recordings";
    ns::station::StationRecorder rec(*r.station, rc);
    r.after_tick = [&] { rec.onTick(); };
    EXPECT_FALSE(rec.start());
    EXPECT_NE(rec.info().error.find("plainfile"), std::string::npos) << rec.info().error;
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(0.4f, &why)) << why;  // auto-record fails quietly
    EXPECT_FALSE(rec.info().recording);
    EXPECT_FALSE(rec.info().error.empty());
}

// The raw stream (table mocap_frames): every frame as the source gave it, with bodies no vehicle
// has and bodies the cameras lost, which the per-vehicle mocap channels leave out.
TEST(StationRecorder, RecordsEveryRawMocapFrameWithUnknownAndUntrackedBodies) {
    rectest::TempDir dir;
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    ns::station::RecorderConfig rc;
    rc.folder = dir.path() / "recordings";
    rc.auto_record = false;
    ns::station::StationRecorder rec(*r.station, rc);
    ASSERT_TRUE(rec.start()) << rec.info().error;
    ns::station::MocapFrame f;
    f.frame_number = 424242;
    f.timestamp_s = 77.25;
    f.received = r.station->now();
    ns::station::RigidBodyPose stranger;
    stranger.id = 200;  // no vehicle's
    stranger.position_m = ns::Vec3(3.0f, 2.0f, 1.0f);
    ns::station::RigidBodyPose lost;
    lost.id = r.station->config().roster.vehicles[0].mocap_id;
    lost.tracked = false;
    f.bodies = {stranger, lost};
    r.station->onMocapFrame(f);
    rec.stop();
    rec.waitClosed();
    const ns::rec::LogReader log(rec.info().file);
    std::vector<ns::rec::RecordedMocapFrame> frames = log.mocapFrames(0, 1u << 20);
    const auto it = std::find_if(frames.begin(), frames.end(),
                                 [](const auto& x) { return x.frame_number == 424242u; });
    ASSERT_NE(it, frames.end()) << frames.size() << " frames, not the one sent";
    EXPECT_DOUBLE_EQ(it->source_t_s, 77.25);
    EXPECT_FALSE(it->latency_s.has_value());
    ASSERT_EQ(it->bodies.size(), 2u);
    EXPECT_EQ(it->bodies[0].id, 200);
    EXPECT_TRUE(it->bodies[0].tracked);
    EXPECT_EQ(it->bodies[0].position_m[0], 3.0f);
    EXPECT_FALSE(it->bodies[1].tracked);
}
