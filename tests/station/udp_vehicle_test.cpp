// A vehicle reached over UDP (cflib's framing, `nanoswarm-sim serve`'s second transport) instead
// of the radio: poses go to it as unicast external poses, setpoints as datagrams. Real time,
// with the engine ticked from the test's thread.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/sim/serve_engine.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/station_engine.hpp"
#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::PilotMode;

TEST(UdpVehicle, ConnectsTakesOffAndLandsOverUdp) {
    ns::sim::ServeConfig sc;
    sc.vehicles = 1;
    sc.radio = false;
    sc.udp_ephemeral = true;
    sc.natnet.enabled = false;
    ns::sim::ServeEngine serve(sc);

    rig::TempDir cache;
    ns::station::StationConfig c;
    ns::station::VehicleSpec v;
    v.name = "sim1";
    v.uri = serve.udpUri(0);
    v.mocap_id = 1;
    c.roster.vehicles.push_back(v);
    c.toc_cache_dir = cache.path;
    ns::station::StationEngine st(c);
    ns::station::NatNetClientConfig nc;
    nc.send_connect = false;
    ns::station::NatNetClient natnet(nc);
    st.attachMocap(natnet);
    serve.onMocapFrame([&](const ns::sim::natnet::Frame& f) {
        natnet.handleDatagram(ns::sim::natnet::encodeFrame(f));
    });
    serve.start();
    const auto until = [&](auto done, std::chrono::milliseconds budget) {
        const auto end = std::chrono::steady_clock::now() + budget;
        while (std::chrono::steady_clock::now() < end) {
            st.tick();
            if (done()) {
                return true;
            }
            std::this_thread::sleep_for(20ms);
        }
        return false;
    };
    const auto mode = [&] { return st.status()[0].mode; };
    ASSERT_TRUE(st.connect().ok);
    ASSERT_TRUE(until([&] { return st.status()[0].connect.ready(); }, 15s))
        << st.status()[0].connect.describe();
    ASSERT_TRUE(until([&] { return !st.status()[0].mocap_lost; }, 2s));
    ASSERT_TRUE(st.takeoff({}, 0.6f).ok);
    ASSERT_TRUE(until([&] { return mode() == PilotMode::Hovering; }, 8s))
        << ns::station::toString(mode());
    until([] { return false; }, 1s);
    EXPECT_NEAR(serve.snapshot(0).position_m.z(), 0.6, 0.05);
    ASSERT_TRUE(st.goTo({{"sim1", ns::Vec3(0.4f, -0.3f, 0.8f), std::nullopt}}).ok);
    ASSERT_TRUE(until([&] { return mode() == PilotMode::Hovering; }, 8s));
    until([] { return false; }, 1s);
    EXPECT_LT((serve.snapshot(0).position_m.cast<float>() - ns::Vec3(0.4f, -0.3f, 0.8f)).norm(),
              0.05f);
    ASSERT_TRUE(st.land().ok);
    ASSERT_TRUE(until([&] { return mode() == PilotMode::Grounded; }, 10s))
        << ns::station::toString(mode());
    serve.stop();
    EXPECT_EQ(serve.snapshot(0).state, ns::FlightState::Landed);
}
