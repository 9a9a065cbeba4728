// The engine on its own QThread (Station), in real time, with every real code path: the serve
// engine on its thread, the emulated Crazyradio paced to the wall clock on the swarm radio's
// worker, and motion capture as NatNet datagrams over UDP from the simulator's emitter into the
// station's NatNet client.
#include <gtest/gtest.h>

#include <QCoreApplication>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "app/sim/serve_engine.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/station.hpp"
#include "radio/emulated_dongle.hpp"
#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::PilotMode;

namespace {

QCoreApplication& app() {
    static int argc = 1;
    static char name[] = "test_station";
    static char* argv[] = {name, nullptr};
    static QCoreApplication a(argc, argv);
    return a;
}

template <class F>
bool waitFor(F done, std::chrono::milliseconds budget) {
    const auto end = std::chrono::steady_clock::now() + budget;
    while (std::chrono::steady_clock::now() < end) {
        if (done()) {
            return true;
        }
        std::this_thread::sleep_for(20ms);
    }
    return done();
}

}  // namespace

TEST(StationThread, RealTimeOverUdpNatNetConnectFlyAndLand) {
    app();
    const auto wall0 = std::chrono::steady_clock::now();
    ns::station::NatNetClientConfig nc;
    nc.multicast = false;
    nc.local_address = "127.0.0.1";
    nc.data_port = 0;
    nc.send_connect = false;
    ns::station::NatNetClient natnet(nc);
    natnet.start();
    ASSERT_NE(natnet.boundDataPort(), 0);

    auto air = std::make_shared<ns::radio::EmulatedAir>();
    ns::sim::ServeConfig sc;
    sc.vehicles = 2;
    sc.udp_base_port = 0;
    sc.air = air;
    sc.natnet.multicast = false;
    sc.natnet.command = false;
    sc.natnet.interface_address = "127.0.0.1";
    sc.natnet.unicast = {"127.0.0.1:" + std::to_string(natnet.boundDataPort())};
    ns::sim::ServeEngine serve(sc);

    ns::radio::EmulatedDongleConfig dc;
    dc.model = ns::radio::DongleModel::Crazyradio2;
    dc.real_time = true;
    auto dongle = std::make_shared<ns::radio::EmulatedDongle>(air, dc);

    rig::TempDir cache;
    ns::station::StationConfig c;
    for (std::size_t i = 0; i < serve.vehicleCount(); ++i) {
        c.roster.vehicles.push_back(rig::vehicleSpecOf(serve, i));
    }
    c.dongles = {dongle};
    c.toc_cache_dir = cache.path;
    ns::station::Station st(c);
    std::atomic<int> ticks{0}, events{0}, batches{0}, progress{0};
    QObject::connect(
        &st, &ns::station::Station::statusUpdated, &st, [&] { ++ticks; }, Qt::DirectConnection);
    QObject::connect(
        &st, &ns::station::Station::eventRaised, &st,
        [&](const QString&, const QString&) { ++events; }, Qt::DirectConnection);
    QObject::connect(
        &st, &ns::station::Station::telemetryBatch, &st,
        [&](ns::station::TelemetryBatchPtr b) { batches += b && !b->empty(); },
        Qt::DirectConnection);
    // Connect stages are sampled once per tick, so a fast connect may skip some; every vehicle
    // must still report some progress and end on "ready".
    std::mutex stagesMutex;
    std::map<QString, QString> lastStage;
    QObject::connect(
        &st, &ns::station::Station::connectProgress, &st,
        [&](const QString& vehicle, const QString& stage) {
            ++progress;
            std::lock_guard lock(stagesMutex);
            lastStage[vehicle] = stage;
        },
        Qt::DirectConnection);
    st.attachMocap(natnet);
    serve.start();
    st.start();

    auto all = [&](auto pred) {
        for (const auto& s : st.status()) {
            if (!pred(s)) {
                return false;
            }
        }
        return true;
    };
    auto describe = [&] {
        std::string out;
        for (const auto& s : st.status()) {
            out += "\n  " + s.name + ": " + s.connect.describe() + ", " +
                   ns::station::toString(s.mode) + (s.mocap_lost ? ", mocap lost" : "");
        }
        return out;
    };
    ASSERT_TRUE(st.connectVehicles().get().ok);
    ASSERT_TRUE(waitFor([&] { return all([](auto& s) { return s.connect.ready(); }); }, 20s))
        << describe();
    ASSERT_TRUE(
        waitFor([&] { return all([](auto& s) { return s.has_pose && !s.mocap_lost; }); }, 3s))
        << describe();
    EXPECT_GT(natnet.stats().frames, 10u);
    EXPECT_EQ(natnet.stats().malformed, 0u);
    EXPECT_NEAR(natnet.stats().rate_hz, 100.0, 20.0);  // the simulator's capture rate
    ASSERT_TRUE(natnet.streamVersion().has_value());
    EXPECT_TRUE(natnet.streamVersion()->hasSectionSizes());  // serve streams 4.1 (Motive 3)
    EXPECT_EQ(natnet.stats().repeated, 0u);

    const auto gain = st.setParam("cf1", "posCtl.kdZ", 6.5).get();
    EXPECT_TRUE(gain.ok()) << ns::radio::toString(gain.status);
    const auto back = st.readParam("cf1", "posCtl.kdZ").get();
    ASSERT_TRUE(back.ok());
    EXPECT_NEAR(back.value->toDouble(), 6.5, 1e-6);

    ASSERT_TRUE(st.takeoff({}, 0.8f).get().ok);
    ASSERT_TRUE(
        waitFor([&] { return all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 10s))
        << describe();
    std::this_thread::sleep_for(1s);
    ns::station::FormationSpec f;
    f.shape = ns::station::FormationShape::Line;
    f.center_m = ns::Vec3(0.25f, 0.5f, 1.0f);
    f.spacing_m = 0.8f;
    f.rotation_rad = 1.0f;
    const auto fr = st.formation({}, f).get();
    ASSERT_TRUE(fr.ok) << fr.message;
    ASSERT_TRUE(
        waitFor([&] { return all([](auto& s) { return s.mode == PilotMode::Moving; }); }, 1s));
    ASSERT_TRUE(
        waitFor([&] { return all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 10s))
        << describe();
    std::this_thread::sleep_for(1500ms);
    const auto targets = ns::station::formationTargets(f, 2);
    for (const auto& s : st.status()) {
        double best = 1e9;
        for (const auto& t : targets) {
            best = std::min(best, static_cast<double>((s.position_m - t).norm()));
        }
        EXPECT_LT(best, 0.06) << s.name;
    }
    ASSERT_TRUE(st.land().get().ok);
    ASSERT_TRUE(
        waitFor([&] { return all([](auto& s) { return s.mode == PilotMode::Grounded; }); }, 12s))
        << describe();
    st.stop();
    serve.stop();
    natnet.stop();
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(serve.snapshot(i).state, ns::FlightState::Landed) << i;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::printf(
        "station thread: %d ticks (%.1f Hz), %d events, %d telemetry batches, %d progress "
        "signals, %.1f s wall, serve overruns %llu ms\n",
        ticks.load(), ticks.load() / wall, events.load(), batches.load(), progress.load(), wall,
        static_cast<unsigned long long>(serve.stats().overruns));
    EXPECT_GT(ticks.load() / wall, 40.0);  // the 50 Hz timer kept up
    EXPECT_GT(events.load(), 4);
    EXPECT_GT(batches.load(), 50);
    EXPECT_GE(progress.load(), 2 * static_cast<int>(serve.vehicleCount()));
    {
        std::lock_guard lock(stagesMutex);
        ASSERT_EQ(lastStage.size(), serve.vehicleCount());
        for (const auto& [vehicle, stage] : lastStage) {
            EXPECT_EQ(stage, QStringLiteral("ready")) << vehicle.toStdString();
        }
    }
}
