// The serve engine in real time, in-process, reached the ways a ground station reaches it:
// cflib-framed UDP (scan probe, TOCs, log data), the emulated Crazyradio on the shared air, and
// NatNet mocap frames (unicast destination and the command port).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "radio/emulated_dongle.hpp"
#include "radio/radio_connection.hpp"
#include "serve_test_util.hpp"
#include "udp_test_client.hpp"

namespace ns::sim {
namespace {

using namespace std::chrono_literals;

using test::UdpClient;

ServeConfig realtimeConfig(int vehicles, std::uint16_t natnet_dest) {
    ServeConfig c;
    c.vehicles = vehicles;
    c.udp_ephemeral = true;
    c.natnet.enabled = true;
    c.natnet.multicast = false;
    c.natnet.command = true;
    c.natnet.command_port = 0;  // ephemeral
    c.natnet.unicast = {"127.0.0.1:" + std::to_string(natnet_dest)};
    c.seed = 5;
    return c;
}

TEST(ServeNet, UdpAnswersTheScanProbeAndTheTocs) {
    UdpClient mocap;
    ServeEngine engine(realtimeConfig(2, mocap.port()));
    engine.start();
    UdpClient client;
    for (std::size_t i = 0; i < 2; ++i) {
        const std::uint8_t probe = 0xFF;
        client.sendTo(engine.udpPort(i), std::span<const std::uint8_t>(&probe, 1));
        const auto answer = client.receive(500ms);
        ASSERT_TRUE(answer) << i;
        ASSERT_EQ(answer->size(), 1u);
        EXPECT_EQ((*answer)[0], 0xF3);  // a null packet
    }
    // Param TOC info from vehicle 1 matches its table.
    client.sendCrtp(engine.udpPort(1), crtp::encodeParamTocInfoRequest());
    const auto info = client.receiveOn(crtp::Port::Param, 1000ms);
    ASSERT_TRUE(info);
    const auto decoded = crtp::decodeParamTocInfo(*info);
    ASSERT_TRUE(decoded);
    std::uint32_t crc = 0;
    std::size_t count = 0;
    engine.withVehicle(1, [&](SimVehicle& v) {
        crc = v.router().paramTable().crc();
        count = v.router().paramTable().count();
    });
    EXPECT_EQ(decoded->count, count);
    EXPECT_EQ(decoded->crc, crc);
    // Log TOC info and a log block streaming back over UDP at 10 Hz.
    client.sendCrtp(engine.udpPort(1), crtp::encodeLogTocInfoRequest());
    const auto log_info = client.receiveOn(crtp::Port::Log, 1000ms);
    ASSERT_TRUE(log_info);
    EXPECT_TRUE(crtp::decodeLogTocInfo(*log_info));
    int vbat = -1;
    engine.withVehicle(1, [&](SimVehicle& v) { vbat = v.router().logTable().find("pm", "vbat"); });
    crtp::LogBlockVar var;
    var.var_id = static_cast<std::uint16_t>(vbat);
    var.format = crtp::LogBlockVar::makeFormat(crtp::LogType::Float, crtp::LogType::Float);
    client.sendCrtp(engine.udpPort(1),
                    *crtp::encodeLogCreateBlock(1, std::span<const crtp::LogBlockVar>(&var, 1)));
    client.sendCrtp(engine.udpPort(1), *crtp::encodeLogStartBlock(1, 100));
    int data = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < 700ms) {
        if (const auto p = client.receiveOn(crtp::Port::Log, 100ms)) {
            if (const auto d = crtp::decodeLogData(*p)) {
                ++data;
                const crtp::LogType types[] = {crtp::LogType::Float};
                float v = 0.0f;
                ASSERT_TRUE(crtp::unpackLogValues(d->values.view(), types, std::span(&v, 1)));
                EXPECT_GT(v, 3.5f);
                EXPECT_LT(v, 4.3f);
            }
        }
    }
    EXPECT_GE(data, 4);
    EXPECT_LE(data, 9);
    engine.stop();
    EXPECT_GT(engine.stats().ticks, 500u);
}

TEST(ServeNet, NatNetFramesCarryEveryVehicleAtItsStartPosition) {
    UdpClient mocap;
    ServeEngine engine(realtimeConfig(3, mocap.port()));
    engine.start();
    std::optional<natnet::Frame> frame;
    for (int k = 0; k < 20 && !frame; ++k) {
        if (const auto d = mocap.receive(200ms)) {
            frame = natnet::decodeFrame(*d);
        }
    }
    ASSERT_TRUE(frame);
    ASSERT_EQ(frame->bodies.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const natnet::RigidBody& b = frame->bodies[i];
        EXPECT_EQ(b.id, static_cast<int>(i + 1));  // = low address byte = packed-pose id
        const Vec3d p = serveStartPosition(static_cast<int>(i), 3, 0.5);
        EXPECT_NEAR(b.x, p.x(), 0.01);
        EXPECT_NEAR(b.y, p.y(), 0.01);
        EXPECT_LT(std::fabs(b.z), 0.05);
        EXPECT_NEAR(b.qx * b.qx + b.qy * b.qy + b.qz * b.qz + b.qw * b.qw, 1.0, 1e-4);
        EXPECT_TRUE(b.tracked);
    }
    // Frames come at the mocap rate (100 Hz), numbered consecutively.
    int received = 0;
    std::int32_t first = 0, last = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < 500ms) {
        if (const auto d = mocap.receive(50ms)) {
            if (const auto f = natnet::decodeFrame(*d)) {
                first = received == 0 ? f->number : first;
                last = f->number;
                ++received;
            }
        }
    }
    EXPECT_GT(received, 35);
    EXPECT_LT(received, 65);
    EXPECT_EQ(last - first + 1, received);

    // The command port: connect → server info; model definitions.
    UdpClient client;
    const auto connect = natnet::encodeMessage(natnet::kConnect, {});
    client.sendTo(engine.natnetCommandPort(), connect);
    std::optional<natnet::ServerInfo> info;
    for (int k = 0; k < 10 && !info; ++k) {
        if (const auto d = client.receive(200ms)) {
            info = natnet::decodeServerInfo(*d);
        }
    }
    ASSERT_TRUE(info);
    EXPECT_EQ(info->natnet_version[0], 4);  // Motive 3's bitstream unless a client asks
    EXPECT_EQ(info->natnet_version[1], 1);
    EXPECT_EQ(info->clock_hz, 1000000u);
    // A connected client also gets the frames unicast.
    bool got_frame = false;
    for (int k = 0; k < 10 && !got_frame; ++k) {
        if (const auto d = client.receive(100ms)) {
            got_frame = natnet::decodeFrame(*d).has_value();
        }
    }
    EXPECT_TRUE(got_frame);
    engine.stop();
}

TEST(ServeNet, StationAttachesThroughTheEmulatedRadio) {
    ServeConfig c = realtimeConfig(2, 9);  // NatNet to the discard port
    c.udp_ephemeral = false;
    c.udp_base_port = 0;
    ServeEngine engine(c);
    engine.start();
    ns::radio::EmulatedDongleConfig dc;
    dc.real_time = true;
    ns::radio::FixedDongleProvider radios(
        std::make_shared<ns::radio::EmulatedDongle>(engine.air(), dc));
    auto conn = ns::radio::openConnection(engine.radioUri(1), &radios);
    auto* rc = dynamic_cast<ns::radio::RadioConnection*>(conn.get());
    ASSERT_NE(rc, nullptr);
    ASSERT_TRUE(rc->waitConnected(2000ms));
    EXPECT_TRUE(rc->link().safelinkActive());
    ASSERT_TRUE(conn->send(crtp::encodeSourceRequest()));
    std::optional<crtp::Packet> source;
    const auto t0 = std::chrono::steady_clock::now();
    while (!source && std::chrono::steady_clock::now() - t0 < 2s) {
        if (auto p = conn->receive(200ms); p && p->is(crtp::Port::Link, 1)) {
            source = p;
        }
    }
    ASSERT_TRUE(source);
    EXPECT_EQ(crtp::decodeSourceReply(*source)->view(), "Bitcraze Crazyflie");
    ASSERT_TRUE(conn->send(crtp::encodeVersionRequest(crtp::VersionCommand::GetProtocolVersion)));
    std::optional<std::int32_t> version;
    while (!version && std::chrono::steady_clock::now() - t0 < 4s) {
        if (auto p = conn->receive(200ms); p && p->is(crtp::Port::Platform, 1)) {
            if (auto v = crtp::decodeProtocolVersionReply(*p)) {
                version = *v;
            }
        }
    }
    ASSERT_TRUE(version);
    EXPECT_EQ(*version, 12);
    // The polls count as link activity: vehicle 1's link is up, vehicle 0 was never contacted.
    std::this_thread::sleep_for(200ms);
    bool connected1 = false;
    engine.withVehicle(1, [&](SimVehicle& v) {
        connected1 = v.replyTransport() == Transport::Radio &&
                     v.router().serviceLog().radio_connected == 1 &&
                     v.router().serviceLog().radio_rx_uc > 0;
    });
    EXPECT_TRUE(connected1);
    rc->close();
    engine.stop();
}

TEST(ServeNet, BadOptionsAndBusyPortsFailClearly) {
    ServeConfig c;
    c.vehicles = 0;
    EXPECT_THROW(ServeEngine{c}, std::invalid_argument);
    ServeConfig a = realtimeConfig(1, 9);
    a.udp_ephemeral = false;
    a.udp_base_port = 0;
    a.natnet.command_port = 0;
    ServeEngine first(a);
    ServeConfig b = a;
    b.natnet.command_port = first.natnetCommandPort();  // taken
    try {
        ServeEngine second(b);
        ADD_FAILURE() << "bound a busy port";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(b.natnet.command_port)),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace ns::sim
