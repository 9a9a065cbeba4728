// ReplayMocapSource (app/station/mocap_replay.hpp): a log's raw frames come out in order, each as
// it was recorded (frame number, timestamps, latency, every body with its tracked flag), at the
// recorded pace (or a multiple of it), and the end of the recording is reported.
#include "app/station/mocap_replay.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "app/recorder/log_reader.hpp"
#include "app/recorder/log_writer.hpp"
#include "tests/station/serve_rig.hpp"

namespace {

using namespace std::chrono_literals;
using ns::station::MocapFrame;

constexpr int kFrames = 60;
constexpr double kPeriod_s = 0.02;

// kFrames frames, 20 ms apart from t = 3 s, body 2 lost in frames 20..29, body 9 no vehicle's.
std::filesystem::path writeLog(const std::filesystem::path& dir) {
    const auto path = dir / "flight.nslog";
    auto w = ns::rec::LogWriter::create(path.string(), {});
    w->addVehicle({"cf1", "radio://0/80/2M/E7E7E7E701", 1});
    w->addVehicle({"cf2", "radio://0/80/2M/E7E7E7E702", 2});
    for (int n = 0; n < kFrames; ++n) {
        MocapFrame f;
        f.frame_number = 500 + static_cast<uint64_t>(n);
        f.timestamp_s = 12.5 + n * kPeriod_s;
        f.latency_s = 0.003;
        ns::station::RigidBodyPose a;
        a.id = 1;
        a.position_m = ns::Vec3(0.01f * static_cast<float>(n), 0.0f, 0.3f);
        ns::station::RigidBodyPose b;
        b.id = 2;
        b.tracked = n < 20 || n >= 30;
        b.position_m = b.tracked ? ns::Vec3(1.0f, 0.0f, 0.3f) : ns::Vec3::Zero();
        ns::station::RigidBodyPose c;
        c.id = 9;
        c.position_m = ns::Vec3(5.0f, 5.0f, 0.0f);
        f.bodies = {a, b, c};
        w->mocapFrame(ns::station::recordedMocapFrame(f, 3.0 + n * kPeriod_s));
    }
    w->close();
    return path;
}

struct Seen {
    MocapFrame frame;
    std::chrono::steady_clock::time_point at;
};

std::vector<Seen> replay(const std::filesystem::path& log, double speed) {
    ns::station::ReplayMocapSource src({log, speed});
    std::mutex mutex;
    std::vector<Seen> seen;
    src.setFrameHandler([&](const MocapFrame& f) {
        std::lock_guard lock(mutex);
        seen.push_back({f, std::chrono::steady_clock::now()});
    });
    src.start();
    const auto end = std::chrono::steady_clock::now() + 10s;
    while (!src.finished() && std::chrono::steady_clock::now() < end) {
        std::this_thread::sleep_for(5ms);
    }
    EXPECT_TRUE(src.finished());
    EXPECT_FALSE(src.running());
    EXPECT_EQ(src.framesReplayed(), static_cast<uint64_t>(kFrames));
    EXPECT_EQ(src.stats().last_error, "replay: end of the recording (60 frames, 1.2 s)");
    std::lock_guard lock(mutex);
    return seen;
}

}  // namespace

TEST(MocapReplay, FramesComeOutAsRecordedInOrderAtTheRecordedPace) {
    rig::TempDir dir;
    const auto log = writeLog(dir.path);
    const auto seen = replay(log, 1.0);
    ASSERT_EQ(seen.size(), static_cast<std::size_t>(kFrames));
    for (int n = 0; n < kFrames; ++n) {
        SCOPED_TRACE(n);
        const MocapFrame& f = seen[static_cast<std::size_t>(n)].frame;
        EXPECT_EQ(f.frame_number, 500u + static_cast<uint64_t>(n));
        EXPECT_NEAR(f.timestamp_s, 12.5 + n * kPeriod_s, 1e-9);
        ASSERT_TRUE(f.latency_s.has_value());
        EXPECT_NEAR(*f.latency_s, 0.003, 1e-12);
        ASSERT_EQ(f.bodies.size(), 3u);
        EXPECT_FLOAT_EQ(f.bodies[0].position_m.x(), 0.01f * static_cast<float>(n));
        EXPECT_EQ(f.bodies[1].tracked, n < 20 || n >= 30);  // the occlusion, as it was
        EXPECT_EQ(f.bodies[2].id, 9);                       // a body no vehicle has
        // The pace: arrival k is k·20 ms after the first (the scheduler's wake-up aside).
        const double at_s =
            std::chrono::duration<double>(seen[static_cast<std::size_t>(n)].at - seen[0].at)
                .count();
        EXPECT_NEAR(at_s, n * kPeriod_s, 0.03);
    }
}

TEST(MocapReplay, TheSpeedFactorScalesThePace) {
    rig::TempDir dir;
    const auto log = writeLog(dir.path);
    const auto seen = replay(log, 4.0);
    ASSERT_EQ(seen.size(), static_cast<std::size_t>(kFrames));
    const double span_s = std::chrono::duration<double>(seen.back().at - seen.front().at).count();
    EXPECT_NEAR(span_s, (kFrames - 1) * kPeriod_s / 4.0, 0.04);
}

TEST(MocapReplay, ALogWithoutRawFramesOrNoLogAtAllDoesNotStart) {
    rig::TempDir dir;
    const auto empty = dir.path / "empty.nslog";
    {
        auto w = ns::rec::LogWriter::create(empty.string(), {});
        w->addVehicle({"cf1", "", 1});
        w->close();
    }
    ns::station::ReplayMocapSource none({empty, 1.0});
    try {
        none.start();
        FAIL() << "started on a log without frames";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("holds no raw mocap frames"), std::string::npos)
            << e.what();
    }
    ns::station::ReplayMocapSource missing({dir.path / "nothing.nslog", 1.0});
    EXPECT_THROW(missing.start(), std::runtime_error);
    EXPECT_FALSE(missing.running());
}

TEST(MocapReplay, TheLogsVehiclesMakeTheRoster) {
    rig::TempDir dir;
    const ns::rec::LogReader log(writeLog(dir.path).string());
    const ns::station::Roster r = ns::station::rosterOfLog(log);
    ASSERT_EQ(r.vehicles.size(), 2u);
    EXPECT_EQ(r.vehicles[1].name, "cf2");
    EXPECT_EQ(r.vehicles[1].uri, "radio://0/80/2M/E7E7E7E702");
    EXPECT_EQ(r.vehicles[1].mocap_id, 2);
}

TEST(MocapReplay, StoppingMidWayEndsAtOnce) {
    rig::TempDir dir;
    ns::station::ReplayMocapSource src({writeLog(dir.path), 0.1});
    src.start();
    std::this_thread::sleep_for(100ms);
    const auto t0 = std::chrono::steady_clock::now();
    src.stop();
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 200ms);
    EXPECT_FALSE(src.running());
    EXPECT_FALSE(src.finished());
    EXPECT_LT(src.framesReplayed(), static_cast<uint64_t>(kFrames));
}

// StationConfig::poses_replayed: every command that would reach a vehicle is refused with the
// replay's reason and noted as a refusal; an e-stop is not refused.
TEST(MocapReplay, AReplayingEngineRefusesToDialConfigureOrFlyAnyVehicle) {
    rig::Options o;
    o.vehicles = 2;
    o.station = [](ns::station::StationConfig& c) { c.poses_replayed = true; };
    rig::ServeRig r(o);
    const std::string why = "replay: poses are from a recording";
    const auto refused = [&](const ns::station::CommandResult& res, const char* what) {
        EXPECT_FALSE(res.ok) << what;
        EXPECT_EQ(res.message.rfind(why, 0), 0u) << what << ": " << res.message;
    };
    refused(r.station->connect(), "connect");
    refused(r.station->takeoff({}, 0.5f), "take-off");
    refused(r.station->goTo({{"cf1", ns::Vec3(0.0f, 0.0f, 1.0f), std::nullopt}}), "go-to");
    refused(r.station->formation({}, {}), "formation");
    refused(r.station->startManual("cf1"), "manual");
    refused(r.station->reboot(), "reboot");
    refused(r.station->setParam("cf1", "posCtl.kp", 1.0), "parameter write");
    refused(r.station->startTrajectory({}, {}), "trajectory");
    EXPECT_TRUE(r.station->emergencyStop().ok);
    const auto events = r.station->events();
    EXPECT_TRUE(std::any_of(events.begin(), events.end(), [&](const auto& e) {
        return e.kind == ns::station::StationEventKind::Refusal && e.text.rfind(why, 0) == 0;
    }));
    r.run(500ms);
    EXPECT_TRUE(r.all([](const auto& s) { return !s.connect.ready(); }));
}
