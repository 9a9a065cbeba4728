// `nanoswarm-sim serve` as a user starts it: its options (pose mode, bind address), what it says
// at start-up, that every socket it opens is on the bind address, and that a cflib-style client
// can take off from the default configuration without any ground station.
#include <algorithm>
#include <chrono>
#include <thread>

#include "serve_test_util.hpp"

namespace ns::sim {
namespace {

using namespace std::chrono_literals;

ServeConfig parsed(const std::vector<std::string>& args) {
    const std::optional<ServeConfig> c = parseServeArgs(args);
    EXPECT_TRUE(c.has_value());
    return c.value_or(ServeConfig{});
}

bool anyLineHas(const std::vector<std::string>& lines, const std::string& a,
                const std::string& b = "") {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
        return l.find(a) != std::string::npos && l.find(b) != std::string::npos;
    });
}

TEST(ServeCli, FliesOnTheSimulatorsOwnPoseByDefault) {
    EXPECT_TRUE(parsed({}).onboard_pose);
    EXPECT_TRUE(parsed({"--onboard-pose"}).onboard_pose);  // the old flag still works
    EXPECT_FALSE(parsed({"--mocap-pose"}).onboard_pose);
    EXPECT_THROW(parseServeArgs({"--mocap-pose", "--onboard-pose"}), std::invalid_argument);
    EXPECT_FALSE(parseServeArgs({"--help"}).has_value());
    EXPECT_DOUBLE_EQ(parsed({"--udp-owner-timeout", "1.5"}).udp_owner_timeout_s, 1.5);
    EXPECT_THROW(parseServeArgs({"--udp-owner-timeout", "0"}), std::invalid_argument);
    EXPECT_THROW(parseServeArgs({"--udp-owner-timeout", "nan"}), std::invalid_argument);
}

TEST(ServeCli, StartupLinesSayThePoseModeAndWhereNatNetGoes) {
    ServeConfig c = parsed({"--vehicles", "2", "--natnet-dest", "127.0.0.1:9"});
    EXPECT_TRUE(c.vrpn.enabled);  // serve serves VRPN on 3883 unless told otherwise
    EXPECT_EQ(c.vrpn.port, 3883);
    c.udp_ephemeral = true;
    c.natnet.command_port = 0;
    c.vrpn.ephemeral = true;
    c.radio = false;
    {
        ServeEngine engine(c);
        const auto lines = serveStartupLines(c, engine);
        EXPECT_TRUE(anyLineHas(lines, "vehicle 1: udp://127.0.0.1:"));
        EXPECT_TRUE(anyLineHas(lines, "pose: onboard"));
        EXPECT_TRUE(anyLineHas(lines, "natnet: frames from 127.0.0.1", "239.255.42.99:1511"));
        EXPECT_TRUE(anyLineHas(lines, "natnet:", "127.0.0.1:9"));
        EXPECT_TRUE(anyLineHas(
            lines, "command port 127.0.0.1:" + std::to_string(engine.natnetCommandPort())));
        EXPECT_TRUE(anyLineHas(lines, "udp: a link belongs to its first client", "3.0 s"));
        EXPECT_TRUE(anyLineHas(lines, "vrpn: trackers cf1..",
                               "127.0.0.1:" + std::to_string(engine.vrpnPort())));
        EXPECT_TRUE(anyLineHas(lines, "sockets: 5, bound to 127.0.0.1"));  // 2 UDP, 2 NatNet, VRPN
    }
    ServeConfig m =
        parsed({"--mocap-pose", "--natnet", "off", "--udp-base-port", "0", "--vrpn-port", "0"});
    EXPECT_FALSE(m.vrpn.enabled);
    m.radio = false;
    ServeEngine engine(m);
    const auto lines = serveStartupLines(m, engine);
    EXPECT_TRUE(anyLineHas(lines, "pose: mocap", "relays"));
    EXPECT_TRUE(anyLineHas(lines, "natnet: off"));
    EXPECT_TRUE(anyLineHas(lines, "vrpn: off"));
    EXPECT_FALSE(anyLineHas(lines, "udp: a link"));
}

// Every socket of serve, the NatNet data socket (send-only) included, is on the bind address: a
// second loopback address makes a socket on 0.0.0.0 or on 127.0.0.1 show.
TEST(ServeCli, EverySocketIsBoundToTheBindAddress) {
    for (const std::string bind : {"127.0.0.1", "127.0.0.2"}) {
        for (const std::string natnet : {"multicast", "unicast"}) {
            ServeConfig c = parsed({"--vehicles", "3", "--bind", bind, "--natnet", natnet,
                                    "--natnet-dest", "127.0.0.1:9"});
            c.udp_ephemeral = true;  // free ports: tests may run side by side
            c.natnet.command_port = 0;
            c.vrpn.ephemeral = true;
            ServeEngine engine(c);
            engine.start();  // a send would bind an unbound socket to 0.0.0.0
            std::this_thread::sleep_for(100ms);
            engine.stop();
            EXPECT_GT(engine.stats().natnet_frames, 0u);
            const std::vector<ServeSocket> sockets = engine.sockets();
            ASSERT_EQ(sockets.size(), 3u + 2u + 1u);  // UDP, NatNet, VRPN
            for (const ServeSocket& s : sockets) {
                EXPECT_EQ(s.address, bind) << s.role << " (" << natnet << ")";
                EXPECT_NE(s.port, 0) << s.role;
            }
        }
    }
}

// What a cflib script does against a plain `serve`: a high-level take-off, no station, no
// relayed poses. It must climb.
TEST(ServeCli, AHighLevelTakeoffFliesOnTheDefaultConfiguration) {
    ServeConfig c = parsed({});
    c.udp_base_port = 0;
    c.radio = false;
    c.natnet.enabled = false;
    c.vrpn.enabled = false;
    test::Rig rig(c);
    rig.run(1.5);
    crtp::HlTakeoffLand2 t;
    t.height_m = 0.4f;
    t.duration_s = 2.0f;
    t.use_current_yaw = true;
    rig.engine.post(0, crtp::encodeHlTakeoff2(t));
    rig.run(3.5);
    const auto replies = rig.replies(0, crtp::Port::SetpointHl);
    ASSERT_FALSE(replies.empty());
    EXPECT_EQ(crtp::decodeHlReply(replies.front())->result, 0);
    const SimVehicleSnapshot s = rig.engine.snapshot(0);
    EXPECT_EQ(s.state, FlightState::Flying);
    EXPECT_NEAR(s.position_m.z(), 0.4, 0.08);
}

}  // namespace
}  // namespace ns::sim
