// Record and replay (docs/station.md "Replaying the motion capture"): a short flight of the
// built-in simulated swarm with one vehicle hidden from the cameras for 0.5 s is recorded; the
// log holds every raw frame, the untracked ones too; replayed into the console
// (--mocap-replay) the same frames arrive in order with the same poses and tracked flags at
// the recorded pace, nothing may take off, and the end of the recording shows.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QLabel>
#include <array>
#include <chrono>
#include <fstream>
#include <mutex>
#include <vector>

#include "app/recorder/log_reader.hpp"
#include "app/recorder/log_writer.hpp"
#include "app/sim/serve_engine.hpp"
#include "app/station/station_recorder.hpp"
#include "console_fixture.hpp"

namespace {

using console::waitFor;
using Steady = std::chrono::steady_clock;

struct Arrival {
    ns::station::MocapFrame frame;
    Steady::time_point at;
};

// Records ~3 s of a two-vehicle hover with cf1 occluded for 0.5 s; returns the log's path.
std::filesystem::path recordOccludedFlight(const std::filesystem::path& folder) {
    console::app();  // the station's thread and timers need the application object
    ns::ui::ConsoleSession session(console::Console::options(2));
    const auto ready = [&] {
        const auto st = session.station().status();
        return st.size() == 2 && std::all_of(st.begin(), st.end(), [](const auto& s) {
                   return s.connect.ready() && s.has_pose;
               });
    };
    EXPECT_TRUE(waitFor(ready, 30000));
    ns::station::RecorderConfig rc;
    rc.folder = folder;
    rc.auto_record = false;
    ns::station::StationRecorder rec(session.station().engine(), rc);
    EXPECT_TRUE(rec.start()) << rec.info().error;
    EXPECT_TRUE(session.station().takeoff({}, 0.4f).get().ok);
    EXPECT_TRUE(waitFor(
        [&] {
            const auto st = session.station().status();
            return std::all_of(st.begin(), st.end(), [](const auto& s) {
                return s.mode == ns::station::PilotMode::Hovering;
            });
        },
        20000));
    session.simulator()->occlude(0, 0.5);
    QTest::qWait(1200);
    rec.stop();
    rec.waitClosed();
    const std::filesystem::path file = rec.info().file;
    session.station().land().get();
    session.stop();
    return file;
}

std::vector<ns::rec::RecordedMocapFrame> framesOf(const std::filesystem::path& file) {
    const ns::rec::LogReader log(file.string());
    return log.mocapFrames(0, 1u << 20);
}

}  // namespace

TEST(MocapReplayConsole, ARecordedOcclusionReplaysFrameForFrameAtItsPaceAndFliesNothing) {
    const console::TempDir dir;
    const auto file = recordOccludedFlight(dir.path);
    ASSERT_FALSE(file.empty());
    const auto recorded = framesOf(file);
    ASSERT_GT(recorded.size(), 150u);  // ~3 s at the simulator's 100 Hz
    int32_t cf1_id = 0;
    {
        const ns::rec::LogReader log(file.string());
        ASSERT_EQ(log.vehicles().size(), 2u);
        cf1_id = log.vehicles()[0].mocap_id.value_or(-1);
    }
    std::size_t untracked = 0;
    for (std::size_t i = 0; i < recorded.size(); ++i) {
        if (i > 0) {
            ASSERT_GT(recorded[i].frame_number, recorded[i - 1].frame_number);
        }
        for (const auto& b : recorded[i].bodies) {
            untracked += b.id == cf1_id && !b.tracked ? 1 : 0;
        }
    }
    EXPECT_GE(untracked, 30u) << "the 0.5 s occlusion is not in the raw frames";

    ns::ui::SessionOptions o = console::Console::options(1);
    o.mocap_replay = file;
    console::Console c(o);
    ASSERT_TRUE(c.session().replaying());
    EXPECT_EQ(c.session().simulator(), nullptr);
    EXPECT_TRUE(c.window->windowTitle().contains(QStringLiteral("replay of")))
        << c.window->windowTitle().toStdString();
    EXPECT_TRUE(c.window->problemText().contains(QStringLiteral("poses are from a recording")));
    std::mutex mutex;
    std::vector<Arrival> seen;
    c.window->station().engine().setMocapObserver([&](const ns::station::MocapFrame& f) {
        std::lock_guard lock(mutex);
        seen.push_back({f, Steady::now()});
    });

    // Nothing flies on a recording, whatever the operator tries.
    const auto takeoff = c.window->station().takeoff({}, 0.5f).get();
    EXPECT_FALSE(takeoff.ok);
    EXPECT_NE(takeoff.message.find("replay: poses are from a recording"), std::string::npos)
        << takeoff.message;
    EXPECT_FALSE(c.window->station().connectVehicles().get().ok);

    auto* source = c.session().mocap();
    ASSERT_NE(source, nullptr);
    ASSERT_TRUE(waitFor(
        [&] { return source->stats().last_error.rfind("replay: end of the recording", 0) == 0; },
        20000))
        << source->stats().last_error;
    c.window->station().engine().setMocapObserver({});
    // After the end: every vehicle lost, and the banner says why.
    EXPECT_TRUE(waitFor([&] { return c.all([](const auto& s) { return s.mocap_lost; }); }, 2000));
    EXPECT_TRUE(waitFor(
        [&] { return c.window->bannerText().contains(QStringLiteral("end of the recording")); },
        2000))
        << c.window->bannerText().toStdString();

    std::lock_guard lock(mutex);
    ASSERT_GT(seen.size(), recorded.size() - 10);  // the first few may precede the observer
    std::size_t k = 0;
    while (k < recorded.size() && recorded[k].frame_number != seen[0].frame.frame_number) {
        ++k;
    }
    ASSERT_LT(k, 10u);
    ASSERT_EQ(seen.size(), recorded.size() - k);
    double worst_s = 0.0;
    for (std::size_t i = 0; i < seen.size(); ++i) {
        const auto& want = recorded[k + i];
        const auto& got = seen[i].frame;
        ASSERT_EQ(got.frame_number, want.frame_number) << i;
        ASSERT_EQ(got.bodies.size(), want.bodies.size()) << i;
        for (std::size_t b = 0; b < got.bodies.size(); ++b) {
            EXPECT_EQ(got.bodies[b].tracked, want.bodies[b].tracked);
            EXPECT_NEAR(got.bodies[b].position_m.z(), want.bodies[b].position_m[2], 1e-6);
            EXPECT_NEAR(got.bodies[b].position_m.x(), want.bodies[b].position_m[0], 1e-6);
        }
        const double recorded_s = want.t_s - recorded[k].t_s;
        const double replayed_s = std::chrono::duration<double>(seen[i].at - seen[0].at).count();
        worst_s = std::max(worst_s, std::abs(replayed_s - recorded_s));
    }
    std::printf("replayed %zu frames, worst pace error %.1f ms\n", seen.size(), worst_s * 1e3);
    EXPECT_LT(worst_s, 0.1);
}

namespace {

// A vehicle that listens: a UDP socket on 127.0.0.1, port of the kernel's choosing.
struct ListeningVehicle {
    ListeningVehicle() {
        fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        ::inet_pton(AF_INET, "127.0.0.1", &sa.sin_addr);
        ::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
        socklen_t len = sizeof sa;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
        port = ntohs(sa.sin_port);
    }
    ~ListeningVehicle() { ::close(fd); }
    ListeningVehicle(const ListeningVehicle&) = delete;
    ListeningVehicle& operator=(const ListeningVehicle&) = delete;
    int datagrams() const {
        int n = 0;
        pollfd p{fd, POLLIN, 0};
        std::array<char, 256> buf{};
        while (::poll(&p, 1, 0) == 1 && ::recv(fd, buf.data(), buf.size(), 0) > 0) {
            ++n;
        }
        return n;
    }
    int fd = -1;
    uint16_t port = 0;
};

}  // namespace

// With --roster, a replay shows the roster's vehicles, and still nothing reaches them: a udp://
// vehicle (the simulator's, or a real one behind a bridge) gets not one datagram, whatever the
// operator asks for.
TEST(MocapReplayConsole, TheRostersVehiclesGetNothingWhileTheirPosesAreReplayed) {
    const console::TempDir dir;
    const ListeningVehicle vehicle;
    const auto roster = dir.path / "lab.yaml";
    std::ofstream(roster) << "robots:\n  cf7:\n    uri: udp://127.0.0.1:" << vehicle.port
                          << "\n    mocap_id: 7\n    initial_position: [0, 0, 0]\n";
    const auto log = dir.path / "flight.nslog";
    {
        auto w = ns::rec::LogWriter::create(log.string(), {});
        w->addVehicle({"cf7", "", 7});
        for (int n = 0; n < 100; ++n) {
            ns::rec::RecordedMocapFrame f;
            f.t_s = 0.01 * n;
            f.frame_number = static_cast<uint64_t>(n + 1);
            f.bodies.resize(1);
            f.bodies[0].id = 7;
            f.bodies[0].tracked = true;
            f.bodies[0].position_m[2] = 0.5f;
            w->mocapFrame(f);
        }
        w->close();
    }
    ns::ui::SessionOptions o = console::Console::options(1);
    o.mocap_replay = log;
    o.roster = roster;
    console::Console c(o);
    ASSERT_TRUE(c.session().replaying());
    EXPECT_TRUE(waitFor(
        [&] {
            const auto s = c.window->station().engine().status("cf7");
            return s && s->has_pose && std::abs(s->position_m.z() - 0.5f) < 1e-4f;
        },
        2000))
        << "the replayed pose does not reach the station";
    c.window->connectTargets();
    c.window->takeoffTargets();
    EXPECT_FALSE(
        c.window->station().goTo({{"cf7", ns::Vec3(0.0f, 0.0f, 1.0f), std::nullopt}}).get().ok);
    QTest::qWait(1500);
    EXPECT_EQ(vehicle.datagrams(), 0) << "a replay sent something to a vehicle";
}
