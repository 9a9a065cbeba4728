// NatNet as a real lab runs it (docs/mocap-natnet.md): the roster's motion_capture section,
// Motive's Y-up stream turned into the z-up world once, a station that hears only the Motive PC it
// is given (the simulator's NatNet server on 127.0.0.2, a stranger on 127.0.0.1), and the line it
// reports when that PC does not answer. Loopback only: Linux routes all of 127.0.0.0/8 to lo.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "app/sim/natnet.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/roster.hpp"

using namespace ns::station;

namespace {

const char* const kRobots = R"(robots:
  cf1:
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0, 0, 0]
)";

std::string withSection(const std::string& section) {
    return std::string(kRobots) + section;
}

template <class Pred>
bool waitFor(Pred pred, std::chrono::milliseconds budget = std::chrono::milliseconds(2000)) {
    const auto end = std::chrono::steady_clock::now() + budget;
    while (std::chrono::steady_clock::now() < end) {
        if (pred()) {
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return pred();
}

// A UDP socket bound to a loopback address (any of 127/8), port of the kernel's choosing.
struct Socket {
    explicit Socket(const char* address) {
        fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        ::inet_pton(AF_INET, address, &sa.sin_addr);
        ok = ::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0;
        socklen_t len = sizeof sa;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
        port = ntohs(sa.sin_port);
    }
    ~Socket() { ::close(fd); }
    Socket(const Socket&) = delete;
    Socket& operator=(const Socket&) = delete;
    // Datagrams waiting now or within `wait_ms`; the last sender in `from`.
    int drain(int wait_ms, sockaddr_in* from = nullptr) const {
        int n = 0;
        std::array<uint8_t, 2048> buf{};
        pollfd p{fd, POLLIN, 0};
        while (::poll(&p, 1, n == 0 ? wait_ms : 0) == 1) {
            sockaddr_in f{};
            socklen_t len = sizeof f;
            if (::recvfrom(fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&f), &len) >
                0) {
                ++n;
                if (from != nullptr) {
                    *from = f;
                }
            }
        }
        return n;
    }
    int fd = -1;
    bool ok = false;
    uint16_t port = 0;
};

ns::sim::natnet::Frame bodyFrame(int32_t number, float x, float y, float z) {
    ns::sim::natnet::Frame f;
    f.number = number;
    ns::sim::natnet::RigidBody b;
    b.id = 1;
    b.x = x;
    b.y = y;
    b.z = z;
    f.bodies.push_back(b);
    return f;
}

}  // namespace

// --- the roster's section -----------------------------------------------------------------------

TEST(NatNetRoster, WithoutTheSectionTheClientKeepsTodaysDefaults) {
    const Roster r = parseRoster(kRobots);
    EXPECT_FALSE(r.mocap.has_value());
    const NatNetClientConfig c = natNetConfig(r.mocap.value_or(MocapSettings{}));
    const NatNetClientConfig old;  // what the console built before the section existed
    EXPECT_EQ(c.server_address, old.server_address);
    EXPECT_EQ(c.local_address, old.local_address);
    EXPECT_EQ(c.multicast, old.multicast);
    EXPECT_EQ(c.multicast_group, old.multicast_group);
    EXPECT_EQ(c.command_port, old.command_port);
    EXPECT_EQ(c.data_port, old.data_port);
    EXPECT_EQ(c.up_axis, old.up_axis);
    EXPECT_EQ(c.scale, old.scale);
}

TEST(NatNetRoster, CrazyswarmKeysSetEveryField) {
    const Roster r = parseRoster(withSection(R"(motion_capture:
  type: optitrack
  hostname: 192.168.1.10
  interface_ip: 192.168.1.20
  transmission: unicast
  multicast_group: 239.255.42.98
  port_command: 1610
  port_data: 1611
  up_axis: Y
  length_unit: mm
)"));
    ASSERT_TRUE(r.mocap.has_value());
    const NatNetClientConfig c = natNetConfig(*r.mocap);
    EXPECT_EQ(c.server_address, "192.168.1.10");
    EXPECT_EQ(c.local_address, "192.168.1.20");
    EXPECT_FALSE(c.multicast);
    EXPECT_EQ(c.multicast_group, "239.255.42.98");
    EXPECT_EQ(c.command_port, 1610);
    EXPECT_EQ(c.data_port, 1611);
    EXPECT_EQ(c.up_axis, UpAxis::Y);
    EXPECT_DOUBLE_EQ(c.scale, 0.001);
    // Written out and read back: the editor's save keeps the section.
    const Roster back = parseRoster(rosterToYaml(r));
    ASSERT_TRUE(back.mocap.has_value());
    EXPECT_EQ(*back.mocap, *r.mocap);
}

TEST(NatNetRoster, ShortSpellingAndV1LayoutWork) {
    const Roster r = parseRoster(R"(crazyflies:
  - id: 1
    channel: 80
    initialPosition: [0, 0, 0]
mocap:
  hostname: 10.0.0.5
  scale: 0.01
)");
    ASSERT_TRUE(r.mocap.has_value());
    EXPECT_EQ(r.mocap->server_address, "10.0.0.5");
    EXPECT_DOUBLE_EQ(r.mocap->scale, 0.01);
    EXPECT_TRUE(r.mocap->multicast);
    EXPECT_FALSE(r.mocap->y_up);
}

TEST(NatNetRoster, AMisspeltKeyIsAnErrorNamingTheRightOne) {
    try {
        parseRoster(withSection("motion_capture:\n  hostnme: 192.168.1.10\n"), "lab.yaml");
        FAIL() << "a misspelt key was accepted";
    } catch (const RosterError& e) {
        EXPECT_EQ(e.line(), 6);
        EXPECT_NE(std::string(e.what()).find("did you mean 'hostname'"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(parseRoster(withSection("motion_capture:\n  up_axis: x\n")), RosterError);
    EXPECT_THROW(parseRoster(withSection("motion_capture:\n  hostname: motive.lab\n")),
                 RosterError);  // no DNS at load time
    EXPECT_THROW(parseRoster(withSection("motion_capture:\n  transmission: broadcast\n")),
                 RosterError);
    EXPECT_THROW(parseRoster(withSection("motion_capture:\n  multicast_group: 10.0.0.1\n")),
                 RosterError);
    EXPECT_THROW(parseRoster(withSection("motion_capture:\n  scale: 1\n  length_unit: m\n")),
                 RosterError);
    EXPECT_THROW(parseRoster(withSection("motion_capture:\n  type: vicon\n")), RosterError);
    EXPECT_THROW(parseRoster(withSection("motion_capture: {}\nmocap: {}\n")), RosterError);
    EXPECT_THROW(parseRoster(withSection("motion_capture: 192.168.1.10\n")), RosterError);
}

// --- Y-up to z-up -------------------------------------------------------------------------------

// A Y-up frame as Motive streams it by default: the body hovers 1.2 m high, which Motive puts on
// y, and is turned by 30° about Motive's up axis.
TEST(NatNetYUp, AYUpFrameComesOutZUpThroughARotation) {
    ns::sim::natnet::Frame f = bodyFrame(7, 0.5f, 1.2f, -0.3f);
    const ns::Quat yaw_yup(Eigen::AngleAxisf(ns::kPi / 6.0f, ns::Vec3::UnitY()));
    f.bodies[0].qx = yaw_yup.x();
    f.bodies[0].qy = yaw_yup.y();
    f.bodies[0].qz = yaw_yup.z();
    f.bodies[0].qw = yaw_yup.w();
    NatNetClientConfig c;
    c.send_connect = false;
    c.version = NatNetVersion{3, 1};
    c.up_axis = UpAxis::Y;
    NatNetClient client(c);
    std::vector<MocapFrame> got;
    client.setFrameHandler([&](const MocapFrame& m) { got.push_back(m); });
    client.handleDatagram(ns::sim::natnet::encodeFrame(f, {3, 1}));
    ASSERT_EQ(got.size(), 1u);
    ASSERT_EQ(got[0].bodies.size(), 1u);
    const RigidBodyPose& b = got[0].bodies[0];
    EXPECT_NEAR(b.position_m.z(), 1.2f, 1e-6f);  // the height is on z now
    EXPECT_NEAR(b.position_m.x(), 0.5f, 1e-6f);
    EXPECT_NEAR(b.position_m.y(), 0.3f, 1e-6f);  // Motive's +z (toward the viewer) is −y

    // The map of positions, column by column, is a rotation: orthonormal with det +1 (a
    // reflection such as swapping y and z would pass the height check above with det −1).
    Eigen::Matrix3f m;
    for (int i = 0; i < 3; ++i) {
        RigidBodyPose axis;
        axis.position_m = ns::Vec3::Unit(i);
        m.col(i) = NatNetClient::toZUp(axis, UpAxis::Y, 1.0).position_m;
    }
    EXPECT_TRUE((m.transpose() * m).isIdentity(1e-6f));
    EXPECT_NEAR(m.determinant(), 1.0f, 1e-6f);

    // The attitude turned alike: a marker fixed on the body lands where the converted position
    // and attitude put it. And the yaw about Motive's up is a yaw about z.
    const ns::Vec3 marker_b(0.03f, -0.01f, 0.02f);
    const ns::Vec3 marker_yup = yaw_yup * marker_b + ns::Vec3(0.5f, 1.2f, -0.3f);
    const ns::Vec3 marker_zup = b.q_mv * (m * marker_b) + b.position_m;
    EXPECT_TRUE(marker_zup.isApprox(m * marker_yup, 1e-5f));
    const ns::Vec3 up = b.q_mv * ns::Vec3::UnitZ();
    EXPECT_NEAR(up.z(), 1.0f, 1e-5f);
    const ns::Vec3 yaw = ns::Quat(b.q_mv).toRotationMatrix().eulerAngles(2, 1, 0);
    EXPECT_NEAR(std::abs(yaw[0]), ns::kPi / 6.0f, 1e-5f);
}

// --- only the configured Motive PC --------------------------------------------------------------

// The simulator's NatNet server on 127.0.0.2 (Motive's PC), the station on 127.0.0.1, unicast,
// configured from a roster; a second simulator left running on 127.0.0.1 streams at the
// station's data port too. Only the first one's frames come through.
TEST(NatNetLab, StationHearsTheMotivePcItIsGivenAndNoOtherServer) {
    ns::sim::NatNetConfig motive_cfg;
    motive_cfg.multicast = false;
    motive_cfg.interface_address = "127.0.0.2";
    motive_cfg.command_port = 0;
    ns::sim::NatNetEmitter motive(motive_cfg, {{"cf1", 1}});
    const Roster r = parseRoster(withSection(R"(motion_capture:
  hostname: 127.0.0.2
  interface_ip: 127.0.0.1
  transmission: unicast
  port_command: )" + std::to_string(motive.commandPort()) +
                                             "\n"));
    ASSERT_TRUE(r.mocap.has_value());
    NatNetClientConfig c = natNetConfig(*r.mocap);
    c.data_port = 0;  // an ephemeral port, not 1511
    c.keep_alive = std::chrono::milliseconds(100);
    NatNetClient client(c);
    std::mutex mutex;
    std::vector<MocapFrame> got;
    client.setFrameHandler([&](const MocapFrame& m) {
        std::lock_guard lock(mutex);
        got.push_back(m);
    });
    client.start();
    ASSERT_TRUE(waitFor([&] { return client.serverInfo().has_value(); }))
        << "no server info from 127.0.0.2: " << client.stats().last_error;

    ns::sim::NatNetConfig other_cfg;
    other_cfg.multicast = false;
    other_cfg.command = false;
    other_cfg.interface_address = "127.0.0.1";
    other_cfg.unicast = {"127.0.0.1:" + std::to_string(client.boundDataPort())};
    ns::sim::NatNetEmitter other(other_cfg, {{"cf1", 1}});
    for (int i = 0; i < 5; ++i) {
        other.send(bodyFrame(900 + i, 9.0f, 9.0f, 9.0f));
        motive.send(bodyFrame(1 + i, 0.1f * static_cast<float>(i), 0.0f, 1.0f));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(
        waitFor([&] { return client.stats().frames >= 5 && client.foreignDatagrams() >= 5; }));
    client.stop();
    std::lock_guard lock(mutex);
    ASSERT_EQ(got.size(), 5u);
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].frame_number, i + 1);
        EXPECT_NEAR(got[i].bodies.at(0).position_m.z(), 1.0f, 1e-6f);
    }
    EXPECT_EQ(client.foreignDatagrams(), 5u);
    EXPECT_NE(client.stats().last_error.find("127.0.0.1"), std::string::npos)
        << client.stats().last_error;
}

// --- the Motive PC does not answer --------------------------------------------------------------

TEST(NatNetLab, ASilentServerIsNamedAndTheConnectIsRepeated) {
    Socket silent("127.0.0.2");  // a port that takes the connect and never answers
    ASSERT_TRUE(silent.ok) << "127.0.0.2 is not usable here";
    NatNetClientConfig c;
    c.multicast = false;
    c.server_address = "127.0.0.2";
    c.local_address = "127.0.0.1";
    c.data_port = 0;
    c.command_port = silent.port;
    c.keep_alive = std::chrono::milliseconds(100);
    c.answer_timeout = std::chrono::milliseconds(400);
    NatNetClient client(c);
    client.start();
    const std::string expected = "NatNet: no answer from 127.0.0.2:" + std::to_string(silent.port) +
                                 " \u2014 is Motive streaming, is the address right?";
    ASSERT_TRUE(waitFor([&] { return client.stats().last_error == expected; }))
        << "last error: '" << client.stats().last_error << "'";
    EXPECT_EQ(natNetNoAnswerText(c), expected);
    EXPECT_GE(silent.drain(200), 2) << "the connect is not repeated";
    // The PC answers at last: the line says so.
    sockaddr_in from{};
    ASSERT_GE(silent.drain(500, &from), 1);
    const auto info = ns::sim::natnet::encodeServerInfo({});
    ::sendto(silent.fd, info.data(), info.size(), 0, reinterpret_cast<sockaddr*>(&from),
             sizeof from);
    ASSERT_TRUE(waitFor([&] { return client.serverInfo().has_value(); }));
    EXPECT_EQ(client.stats().last_error, "NatNet: 127.0.0.2 answers again");
    // ... and goes on answering every connect, as Motive does, but sends no frames (multicast
    // to another interface, say): that is said too.
    bool said = false;
    for (int i = 0; i < 40 && !said; ++i) {
        if (silent.drain(50, &from) > 0) {
            ::sendto(silent.fd, info.data(), info.size(), 0, reinterpret_cast<sockaddr*>(&from),
                     sizeof from);
        }
        said = client.stats().last_error.find("answers, but no frames reach this machine") !=
               std::string::npos;
    }
    EXPECT_TRUE(said) << client.stats().last_error;
    client.stop();
}

TEST(NatNetLab, AnAnsweringServerGetsNoComplaint) {
    ns::sim::NatNetConfig motive_cfg;
    motive_cfg.multicast = false;
    motive_cfg.interface_address = "127.0.0.2";
    motive_cfg.command_port = 0;
    ns::sim::NatNetEmitter motive(motive_cfg, {{"cf1", 1}});
    NatNetClientConfig c;
    c.multicast = false;
    c.server_address = "127.0.0.2";
    c.local_address = "127.0.0.1";
    c.data_port = 0;
    c.command_port = motive.commandPort();
    c.keep_alive = std::chrono::milliseconds(100);
    c.answer_timeout = std::chrono::milliseconds(300);
    NatNetClient client(c);
    client.start();
    // Frames keep it talking; four timeouts pass without the line.
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(1200);
    int n = 0;
    while (std::chrono::steady_clock::now() < end) {
        motive.send(bodyFrame(++n, 0.0f, 0.0f, 1.0f));
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_GT(client.stats().frames, 0u);
    EXPECT_EQ(client.stats().last_error.find("no answer"), std::string::npos)
        << client.stats().last_error;
    client.stop();
}

// --- rigid bodies by name -----------------------------------------------------------------------

namespace {

struct Le {
    std::vector<uint8_t> b;
    Le& i32(int32_t v) {
        const auto* p = reinterpret_cast<const uint8_t*>(&v);
        b.insert(b.end(), p, p + 4);
        return *this;
    }
    Le& f32(float v) {
        const auto* p = reinterpret_cast<const uint8_t*>(&v);
        b.insert(b.end(), p, p + 4);
        return *this;
    }
    Le& str(const std::string& s) {
        b.insert(b.end(), s.begin(), s.end());
        b.push_back(0);
        return *this;
    }
    Le& raw(const std::vector<uint8_t>& r) {
        b.insert(b.end(), r.begin(), r.end());
        return *this;
    }
    std::vector<uint8_t> message(uint16_t id) const {
        std::vector<uint8_t> m = {static_cast<uint8_t>(id), static_cast<uint8_t>(id >> 8),
                                  static_cast<uint8_t>(b.size()),
                                  static_cast<uint8_t>(b.size() >> 8)};
        m.insert(m.end(), b.begin(), b.end());
        return m;
    }
};

}  // namespace

TEST(NatNetModelDef, NamesAndIdsOf31And41Descriptions) {
    // The simulator's model definitions in both layouts.
    for (const NatNetVersion v : {NatNetVersion{3, 1}, NatNetVersion{4, 1}}) {
        const auto sim = decodeNatNet(
            ns::sim::natnet::encodeModelDef({{"cf1", 1}, {"wand", 42}}, {v.major, v.minor}), v);
        ASSERT_EQ(sim.kind, NatNetDecoded::Kind::ModelDef) << toString(v) << ": " << sim.error;
        EXPECT_EQ(sim.body_names, (std::vector<NatNetBodyName>{{"cf1", 1}, {"wand", 42}}));
    }

    // NatNet 4.1 as Motive 3 sends it: a marker set, a rigid body with two markers (positions,
    // labels, names), a camera (type 5, skipped by its byte count).
    Le markerset;
    markerset.str("drone_a").i32(1).str("m0");
    Le body;
    body.str("drone_a").i32(7).i32(-1).f32(0).f32(0).f32(0).i32(2);
    for (int i = 0; i < 6; ++i) {
        body.f32(0.01f * static_cast<float>(i));
    }
    body.i32(0).i32(0).str("Marker1").str("Marker2");
    Le camera;
    camera.str("Prime 13").f32(1).f32(2).f32(3).f32(0).f32(0).f32(0).f32(1);
    Le all;
    all.i32(3);
    all.i32(0).i32(static_cast<int32_t>(markerset.b.size())).raw(markerset.b);
    all.i32(1).i32(static_cast<int32_t>(body.b.size())).raw(body.b);
    all.i32(5).i32(static_cast<int32_t>(camera.b.size())).raw(camera.b);
    const auto v41 = decodeNatNet(all.message(5), NatNetVersion{4, 1});
    ASSERT_EQ(v41.kind, NatNetDecoded::Kind::ModelDef) << v41.error;
    EXPECT_EQ(v41.body_names, (std::vector<NatNetBodyName>{{"drone_a", 7}}));

    // A byte count past the end is rejected, not read.
    Le bad;
    bad.i32(1).i32(1).i32(1000).raw(body.b);
    EXPECT_EQ(decodeNatNet(bad.message(5), NatNetVersion{4, 1}).kind,
              NatNetDecoded::Kind::Malformed);
}

TEST(NatNetModelDef, RosterNamesARigidBodyAndTheClientRenumbersIt) {
    const Roster r = parseRoster(R"(robots:
  cf1:
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0, 0, 0]
    rigid_body: drone_a
)");
    ASSERT_EQ(r.vehicles.at(0).rigid_body, "drone_a");
    EXPECT_EQ(parseRoster(rosterToYaml(r)).vehicles.at(0).rigid_body, "drone_a");
    EXPECT_THROW(parseRoster(R"(robots:
  cf1:
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0, 0, 0]
    rigid_body: drone_a
  cf2:
    uri: radio://0/80/2M/E7E7E7E702
    initial_position: [1, 0, 0]
    rigid_body: drone_a
)"),
                 RosterError);

    // Motive streams drone_a as id 7, and another body, "wand", as id 1: cf1's id.
    ns::sim::NatNetConfig motive_cfg;
    motive_cfg.multicast = false;
    motive_cfg.interface_address = "127.0.0.2";
    motive_cfg.command_port = 0;
    ns::sim::NatNetEmitter motive(motive_cfg, {{"drone_a", 7}, {"wand", 1}});
    NatNetClientConfig c;
    c.multicast = false;
    c.server_address = "127.0.0.2";
    c.local_address = "127.0.0.1";
    c.data_port = 0;
    c.command_port = motive.commandPort();
    c.keep_alive = std::chrono::milliseconds(50);
    c.rigid_bodies = {{r.vehicles[0].rigid_body, r.vehicles[0].mocap_id}};
    NatNetClient client(c);
    std::mutex mutex;
    std::vector<MocapFrame> got;
    client.setFrameHandler([&](const MocapFrame& m) {
        std::lock_guard lock(mutex);
        got.push_back(m);
    });
    client.start();
    ns::sim::natnet::Frame f = bodyFrame(1, 0.0f, 0.0f, 1.0f);
    f.bodies[0].id = 7;
    ns::sim::natnet::RigidBody wand;
    wand.id = 1;
    wand.x = wand.y = wand.z = 5.0f;
    f.bodies.push_back(wand);
    // Before the model definitions, neither body may pass for cf1.
    ASSERT_TRUE(waitFor([&] { return client.serverInfo().has_value(); }));
    motive.send(f);
    ASSERT_TRUE(waitFor([&] { return !client.modelDefinitions().empty(); }));
    for (int i = 0; i < 3; ++i) {
        f.number = 2 + i;
        motive.send(f);
    }
    ASSERT_TRUE(waitFor([&] { return client.stats().frames >= 4; }));
    client.stop();
    std::lock_guard lock(mutex);
    for (const MocapFrame& m : got) {
        if (m.frame_number == 1) {
            for (const RigidBodyPose& b : m.bodies) {
                EXPECT_NE(b.id, 1);  // names not known yet: nobody is cf1 (the wand is dropped)
            }
            continue;
        }
        ASSERT_EQ(m.bodies.size(), 1u) << "frame " << m.frame_number;
        EXPECT_EQ(m.bodies[0].id, 1);  // drone_a, as cf1's id
        EXPECT_NEAR(m.bodies[0].position_m.z(), 1.0f, 1e-6f);
    }
}
