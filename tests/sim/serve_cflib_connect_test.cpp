// `serve` in real time over UDP, connected to the way cflib's Crazyflie.open_link does it: one
// request at a time, each waiting for the answer cflib's pattern matching accepts (same port and
// channel, payload starting with the expected bytes) and resent after cflib's timeout when none
// comes. Before the memory service, the memory count was never answered and cflib resent it
// forever ("Connecting…"). The byte layouts themselves are checked in
// tests/firmware/crtp_conformance_cflib_test.cpp; this test proves the sequence completes through
// the real transport, for two vehicles, and that a full trajectory upload reads back.
#include <chrono>
#include <cstring>

#include "../firmware/cflib_wire.hpp"
#include "serve_test_util.hpp"
#include "udp_test_client.hpp"

namespace ns::sim {
namespace {

using namespace std::chrono_literals;
using namespace ns::cflib;

struct CflibUdp {
    test::UdpClient socket;
    std::uint16_t port = 0;
    int resends = 0;

    // send_packet(pk, expected_reply) with cflib's resend timer (0.2 s; 1 s for memory reads
    // and writes). Gives up after 10 tries, where cflib would go on for ever.
    std::optional<Bytes> ask(const crtp::Packet& request, const Bytes& expected,
                             std::chrono::milliseconds timeout = 200ms) {
        for (int attempt = 0; attempt < 10; ++attempt) {
            resends += attempt > 0 ? 1 : 0;
            socket.sendCrtp(port, request);
            const auto deadline = std::chrono::steady_clock::now() + timeout;
            while (std::chrono::steady_clock::now() < deadline) {
                const auto d = socket.receive(5ms);
                const auto p = d ? crtp::packetFromBytes(*d) : std::nullopt;
                if (!p || p->port() != request.port() || p->channel() != request.channel()) {
                    continue;
                }
                const Bytes b(p->data.begin(), p->data.begin() + p->size);
                if (b.size() >= expected.size() &&
                    std::equal(expected.begin(), expected.end(), b.begin())) {
                    return b;
                }
            }
        }
        return std::nullopt;
    }
};

// The TOC (log or param) after its v2 info request: how many items answered.
std::size_t fetchToc(CflibUdp& c, crtp::Port port, std::vector<std::uint8_t>* types) {
    const auto info = c.ask(cflibPacket(port, 0, {3}), {3});
    if (!info || info->size() < 3) {
        return 0;
    }
    const std::uint16_t count = static_cast<std::uint16_t>((*info)[1] | (*info)[2] << 8);
    for (std::uint16_t id = 0; id < count; ++id) {
        const auto item = c.ask(cflibPacket(port, 0, cat({2}, lohi(id))), cat({2}, lohi(id)));
        if (!item || item->size() < 6) {
            return id;
        }
        if (types) {
            types->push_back((*item)[3]);
        }
    }
    return count;
}

// Crazyflie.open_link up to fully_connected; false at the first request left unanswered.
bool openLink(CflibUdp& c) {
    if (!c.ask(cflibPacket(crtp::Port::Link, 1, {0}), {'B'}) ||
        !c.ask(cflibPacket(crtp::Port::Platform, 1, {0}), {0}) ||
        !c.ask(cflibPacket(crtp::Port::Log, 1, {5}), {5}) ||
        fetchToc(c, crtp::Port::Log, nullptr) == 0) {
        return false;
    }
    const auto count = c.ask(cflibPacket(crtp::Port::Mem, 0, {1}), {1});
    if (!count || count->size() != 2 || (*count)[1] == 0) {
        return false;
    }
    for (std::uint8_t id = 0; id < (*count)[1]; ++id) {
        if (!c.ask(cflibPacket(crtp::Port::Mem, 0, {2, id}), {2, id})) {
            return false;
        }
    }
    std::vector<std::uint8_t> types;
    const std::size_t params = fetchToc(c, crtp::Port::Param, &types);
    if (params == 0 || params != types.size()) {
        return false;
    }
    for (std::uint16_t id = 0; id < params; ++id) {
        const auto v = c.ask(cflibPacket(crtp::Port::Param, 1, lohi(id)), lohi(id));
        if (!v || v->size() != 3 + (std::size_t{1} << (types[id] & 3))) {
            return false;
        }
    }
    return true;
}

ServeConfig udpConfig() {
    ServeConfig c;
    c.vehicles = 2;
    c.udp_ephemeral = true;
    c.natnet.enabled = false;
    c.seed = 3;
    return c;
}

TEST(ServeCflibConnect, OpenLinkCompletesOnEveryVehicleAndAFullTrajectoryReadsBack) {
    ServeEngine engine(udpConfig());
    engine.start();
    for (std::size_t i = 0; i < 2; ++i) {
        CflibUdp c;
        c.port = engine.udpPort(i);
        const auto t0 = std::chrono::steady_clock::now();
        EXPECT_TRUE(openLink(c)) << "vehicle " << i;
        const auto connect_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        RecordProperty("connect_ms_" + std::to_string(i), static_cast<int>(connect_ms));
        EXPECT_LT(connect_ms, 5000.0);
        EXPECT_EQ(c.resends, 0) << "every request was answered before cflib's timer";

        // 31 poly4d pieces (4092 bytes) in cflib's 24-byte chunks, then read back.
        Bytes data(4092);
        for (std::size_t k = 0; k < data.size(); ++k) {
            data[k] = static_cast<std::uint8_t>(k * 7 + i);
        }
        for (std::uint32_t at = 0; at < data.size(); at += 24) {
            const std::size_t n = std::min<std::size_t>(24, data.size() - at);
            const Bytes head = cat({0}, le32Bytes(at));
            const Bytes chunk(data.begin() + at,
                              data.begin() + static_cast<std::ptrdiff_t>(at + n));
            const auto r = c.ask(cflibPacket(crtp::Port::Mem, 2, cat(head, chunk)), head, 1000ms);
            ASSERT_TRUE(r && r->size() == 6 && (*r)[5] == 0) << at;
        }
        Bytes back;
        for (std::uint32_t at = 0; at < data.size(); at += 24) {
            const auto n = static_cast<std::uint8_t>(std::min<std::size_t>(24, data.size() - at));
            const Bytes head = cat({0}, le32Bytes(at));
            const auto r = c.ask(cflibPacket(crtp::Port::Mem, 1, cat(head, {n})), head, 1000ms);
            ASSERT_TRUE(r && r->size() == 6u + n && (*r)[5] == 0) << at;
            back.insert(back.end(), r->begin() + 6, r->end());
        }
        EXPECT_EQ(back, data) << "vehicle " << i;
    }
    engine.stop();
}

}  // namespace
}  // namespace ns::sim
