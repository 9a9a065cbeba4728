// The simulator's NatNet command port as Motive answers (app/sim/natnet_commands.hpp): who is
// registered for unicast frames and for how long, which version each gets, and the answers to
// discovery, echo and the FrameRate / Bitstream commands. Datagrams are built here byte by byte
// the way NaturalPoint's clients send them (docs/mocap-natnet.md), not with the station's
// encoder, so the two ends are checked against the wire and not against each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "app/sim/natnet_commands.hpp"
#include "app/sim/serve_engine.hpp"

namespace ns::sim::natnet {
namespace {

using namespace std::chrono_literals;

std::vector<std::uint8_t> datagram(std::uint16_t id, std::vector<std::uint8_t> payload,
                                   std::optional<std::uint16_t> declared = std::nullopt) {
    const std::uint16_t n = declared.value_or(static_cast<std::uint16_t>(payload.size()));
    std::vector<std::uint8_t> d(4 + payload.size());
    d[0] = static_cast<std::uint8_t>(id);
    d[1] = static_cast<std::uint8_t>(id >> 8);
    d[2] = static_cast<std::uint8_t>(n);
    d[3] = static_cast<std::uint8_t>(n >> 8);
    std::copy(payload.begin(), payload.end(), d.begin() + 4);
    return d;
}

// The full-size connect: "Ping", zeros, the version asked for at byte 265, 271 bytes.
std::vector<std::uint8_t> fullConnect(std::uint8_t major, std::uint8_t minor) {
    std::vector<std::uint8_t> p(271, 0);
    std::memcpy(p.data(), "Ping", 4);
    p[265] = major;
    p[266] = minor;
    return datagram(kConnect, p);
}

std::vector<std::uint8_t> command(const std::string& text) {
    std::vector<std::uint8_t> p(text.begin(), text.end());
    p.push_back(0);
    return datagram(kRequest, p);
}

NatNetServerState unicastServer() {
    NatNetServerState s;
    s.unicast = true;
    s.bodies = {{"cf1", 1}};
    return s;
}

constexpr ClientEndpoint kA{0x0100007F, 0x1234};
constexpr ClientEndpoint kB{0x0100007F, 0x5678};
const SteadyTime kT0 = SteadyTime{} + 100s;

std::uint16_t idOf(const std::vector<std::uint8_t>& m) {
    return static_cast<std::uint16_t>(m.at(0) | m.at(1) << 8);
}

TEST(SimNatNetCommands, MulticastServersRegisterNobody) {
    NatNetServerState s;
    s.unicast = false;
    const auto answer = answerNatNetCommand(s, fullConnect(4, 1), kA, kT0, 0);
    const auto info = decodeServerInfo(answer);
    ASSERT_TRUE(info);
    EXPECT_TRUE(info->multicast);
    EXPECT_TRUE(answerNatNetCommand(s, datagram(kKeepAlive, {}), kA, kT0, 0).empty());
    EXPECT_TRUE(s.clients.empty());
}

TEST(SimNatNetCommands, AUnicastClientGetsTheVersionItsConnectAsksFor) {
    NatNetServerState s = unicastServer();
    const auto info = decodeServerInfo(answerNatNetCommand(s, fullConnect(3, 1), kA, kT0, 0));
    ASSERT_TRUE(info);
    EXPECT_FALSE(info->multicast);
    EXPECT_EQ(info->natnet_version[0], 3);
    EXPECT_EQ(info->natnet_version[1], 1);
    ASSERT_EQ(s.clients.size(), 1u);
    EXPECT_EQ(s.clients[0].version, (StreamVersion{3, 1}));
    // The old 5-byte "Ping" and a version this server cannot write get the server's own.
    const std::vector<std::uint8_t> ping = {'P', 'i', 'n', 'g', 0};
    const auto old = decodeServerInfo(answerNatNetCommand(s, datagram(kConnect, ping), kB, kT0, 0));
    ASSERT_TRUE(old);
    EXPECT_EQ(old->natnet_version[0], 4);
    EXPECT_EQ(old->natnet_version[1], 1);
    answerNatNetCommand(s, fullConnect(9, 9), kB, kT0, 0);
    EXPECT_EQ(s.clients.at(1).version, kDefaultVersion);
}

TEST(SimNatNetCommands, AServerStreamsNoNewerVersionThanItHas) {
    NatNetServerState s = unicastServer();
    s.stream = s.newest = StreamVersion{3, 1};  // a Motive 2
    const auto info = decodeServerInfo(answerNatNetCommand(s, fullConnect(4, 1), kA, kT0, 0));
    ASSERT_TRUE(info);
    EXPECT_EQ(info->natnet_version[0], 3);
    EXPECT_EQ(s.clients.at(0).version, (StreamVersion{3, 1}));
    const auto refused = answerNatNetCommand(s, command("Bitstream,4.1"), kA, kT0, 0);
    ASSERT_EQ(refused.size(), 8u);
    EXPECT_EQ(refused[4], 1);
    EXPECT_EQ(s.stream, (StreamVersion{3, 1}));
}

TEST(SimNatNetCommands, SilentClientsExpireAndKeepAlivesKeepThem) {
    NatNetServerState s = unicastServer();
    answerNatNetCommand(s, fullConnect(4, 1), kA, kT0, 0);
    answerNatNetCommand(s, fullConnect(4, 1), kB, kT0, 0);
    // The SDK's keep-alive: declared 0 bytes long, with a NUL after the header.
    answerNatNetCommand(s, datagram(kKeepAlive, {0}, 0), kA, kT0 + 4s, 0);
    EXPECT_EQ(expireNatNetClients(s, kT0 + 5s, 5000ms), 1u);
    ASSERT_EQ(s.clients.size(), 1u);
    EXPECT_EQ(s.clients[0].at, kA);
    EXPECT_EQ(expireNatNetClients(s, kT0 + 9s, 5000ms), 1u);
    EXPECT_TRUE(s.clients.empty());
}

TEST(SimNatNetCommands, AKeepAliveFromADataSocketRegistersIt) {
    NatNetServerState s = unicastServer();
    answerNatNetCommand(s, datagram(kKeepAlive, {}), kB, kT0, 0);
    ASSERT_EQ(s.clients.size(), 1u);
    EXPECT_EQ(s.clients[0].at, kB);
}

TEST(SimNatNetCommands, DisconnectForgetsTheClientAndTheListIsBounded) {
    NatNetServerState s = unicastServer();
    s.max_clients = 3;
    for (std::uint16_t port = 1; port <= 5; ++port) {
        answerNatNetCommand(s, fullConnect(4, 1), ClientEndpoint{0x0100007F, port}, kT0, 0);
    }
    EXPECT_EQ(s.clients.size(), 3u);
    answerNatNetCommand(s, datagram(kDisconnect, {}), ClientEndpoint{0x0100007F, 2}, kT0, 0);
    EXPECT_EQ(s.clients.size(), 2u);
    // Room again: the next one is taken.
    answerNatNetCommand(s, fullConnect(4, 1), ClientEndpoint{0x0100007F, 9}, kT0, 0);
    EXPECT_EQ(s.clients.size(), 3u);
}

TEST(SimNatNetCommands, DiscoveryIsAnsweredWithoutRegistering) {
    NatNetServerState s = unicastServer();
    const auto answer = answerNatNetCommand(s, datagram(kDiscovery, {}), kA, kT0, 0);
    EXPECT_TRUE(decodeServerInfo(answer).has_value());
    EXPECT_TRUE(s.clients.empty());
}

TEST(SimNatNetCommands, EchoReturnsTheTokenAndTheServerClock) {
    NatNetServerState s = unicastServer();
    std::vector<std::uint8_t> token = {1, 2, 3, 4, 5, 6, 7, 8};
    const auto answer =
        answerNatNetCommand(s, datagram(kEchoRequest, token), kA, kT0, 0x1122334455667788ull);
    ASSERT_EQ(messageId(answer), std::optional<std::uint16_t>(kEchoResponse));
    ASSERT_EQ(answer.size(), 4u + 16u);
    EXPECT_TRUE(std::equal(token.begin(), token.end(), answer.begin() + 4));
    std::uint64_t clock = 0;
    std::memcpy(&clock, answer.data() + 12, 8);
    EXPECT_EQ(clock, 0x1122334455667788ull);
    // No token: not an echo request this server understands.
    EXPECT_EQ(idOf(answerNatNetCommand(s, datagram(kEchoRequest, {1, 2}), kA, kT0, 0)),
              kUnrecognized);
}

TEST(SimNatNetCommands, FrameRateAndBitstreamCommands) {
    NatNetServerState s = unicastServer();
    s.frame_rate_hz = 120.0f;
    answerNatNetCommand(s, fullConnect(4, 1), kA, kT0, 0);
    const auto rate = answerNatNetCommand(s, command("FrameRate"), kA, kT0, 0);
    ASSERT_EQ(messageId(rate), std::optional<std::uint16_t>(kResponse));
    ASSERT_EQ(rate.size(), 8u);
    float hz = 0.0f;
    std::memcpy(&hz, rate.data() + 4, 4);
    EXPECT_EQ(hz, 120.0f);

    const auto ok = answerNatNetCommand(s, command("Bitstream,3.1"), kA, kT0, 0);
    ASSERT_EQ(ok.size(), 8u);
    EXPECT_EQ(ok[4], 0);
    EXPECT_EQ(s.stream, (StreamVersion{3, 1}));
    EXPECT_EQ(s.clients.at(0).version, (StreamVersion{3, 1}));
    const auto refused = answerNatNetCommand(s, command("Bitstream,2.9"), kA, kT0, 0);
    ASSERT_EQ(refused.size(), 8u);
    EXPECT_EQ(refused[4], 1);
    EXPECT_EQ(s.stream, (StreamVersion{3, 1}));
    EXPECT_EQ(idOf(answerNatNetCommand(s, command("TimelinePlay"), kA, kT0, 0)), kUnrecognized);
}

TEST(SimNatNetCommands, AFrameRequestGetsTheLastFrameInTheSendersVersion) {
    NatNetServerState s = unicastServer();
    EXPECT_TRUE(answerNatNetCommand(s, datagram(kRequestFrame, {}), kA, kT0, 0).empty());
    Frame f;
    f.number = 42;
    f.bodies.resize(1);
    s.last_frame = f;
    answerNatNetCommand(s, fullConnect(3, 1), kA, kT0, 0);
    const auto answer = answerNatNetCommand(s, datagram(kRequestFrame, {}), kA, kT0, 0);
    EXPECT_FALSE(decodeFrame(answer, StreamVersion{4, 1}).has_value());
    const auto frame = decodeFrame(answer, StreamVersion{3, 1});
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->number, 42);
}

TEST(SimNatNetFrames, The41LayoutCarriesSectionSizesAndThe31OneDoesNot) {
    Frame f;
    f.number = 7;
    f.bodies.resize(3);
    f.bodies[1].id = 2;
    f.bodies[1].z = 1.5f;
    const auto v41 = encodeFrame(f, StreamVersion{4, 1});
    const auto v31 = encodeFrame(f, StreamVersion{3, 1});
    // 4.1 adds a byte count to each of the seven sections, the asset section (count and bytes)
    // and the precision timestamp (8 bytes).
    EXPECT_EQ(v41.size() - v31.size(), 7u * 4u + 8u + 8u);
    for (const auto& [bytes, v] : {std::pair{v41, StreamVersion{4, 1}}, {v31, {3, 1}}}) {
        const auto back = decodeFrame(bytes, v);
        ASSERT_TRUE(back);
        ASSERT_EQ(back->bodies.size(), 3u);
        EXPECT_EQ(back->bodies[1].id, 2);
        EXPECT_EQ(back->bodies[1].z, 1.5f);
    }
}

TEST(SimNatNetFrames, TimestampsAreRoundedAndStampedWhereMotiveStampsThem) {
    Frame f;
    // Captured at 1.0000006 s, sent 10 ms later: µs rounded, not truncated.
    stampNatNetFrame(f, 1.0000006, 1.0100006);
    EXPECT_EQ(f.exposure_us, 1000001u);
    EXPECT_EQ(f.transmit_us, 1010001u);
    // Camera data reached the PC before Motive's 2 ms solve, not after the whole latency.
    EXPECT_EQ(f.received_us, 1008001u);
    EXPECT_DOUBLE_EQ(f.timestamp_s, 1.0000006);
    // A latency shorter than the solve: half of it each.
    stampNatNetFrame(f, 2.0, 2.001);
    EXPECT_EQ(f.received_us, 2000500u);
    EXPECT_LE(f.exposure_us, f.received_us);
    EXPECT_LE(f.received_us, f.transmit_us);
}

}  // namespace
}  // namespace ns::sim::natnet
