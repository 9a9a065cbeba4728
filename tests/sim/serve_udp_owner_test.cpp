// One owner per UDP link (app/sim/udp_server.hpp, docs/security.md): the serve engine in
// real time, a client that connected first, and a second local socket that tries to write a
// parameter, to steal the replies with a flood, and to take over once the owner is quiet or gone.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "core/crtp/crtp.hpp"
#include "serve_test_util.hpp"
#include "udp_test_client.hpp"

namespace ns::sim {
namespace {

using namespace std::chrono_literals;
using test::UdpClient;

ServeConfig ownerConfig(double owner_timeout_s, int vehicles = 1) {
    ServeConfig c;
    c.vehicles = vehicles;
    c.udp_ephemeral = true;
    c.radio = false;
    c.natnet.enabled = false;
    c.onboard_pose = true;
    c.udp_owner_timeout_s = owner_timeout_s;
    c.seed = 3;
    return c;
}

// Asks for the param TOC info and waits for the answer: true if `client` got one.
bool askTocInfo(UdpClient& client, std::uint16_t port, std::chrono::milliseconds wait = 300ms) {
    client.sendCrtp(port, crtp::encodeParamTocInfoRequest());
    const auto reply = client.receiveOn(crtp::Port::Param, wait);
    return reply && crtp::decodeParamTocInfo(*reply).ok();
}

float readParam(ServeEngine& engine, std::uint16_t id) {
    float value = 0.0f;
    engine.withVehicle(0, [&](SimVehicle& v) {
        const auto& table = v.router().paramTable();
        value = crtp::paramValueToFloat(table.entry(id).type, table.read(id)).value_or(-1.0f);
    });
    return value;
}

// A 100 Hz log block of pm.vbat for `client`: telemetry that keeps flowing to the owner.
void startVbatLog(ServeEngine& engine, UdpClient& client) {
    int vbat = -1;
    engine.withVehicle(0, [&](SimVehicle& v) { vbat = v.router().logTable().find("pm", "vbat"); });
    ASSERT_GE(vbat, 0);
    crtp::LogBlockVar var;
    var.var_id = static_cast<std::uint16_t>(vbat);
    var.format = crtp::LogBlockVar::makeFormat(crtp::LogType::Float, crtp::LogType::Float);
    client.sendCrtp(engine.udpPort(0),
                    *crtp::encodeLogCreateBlock(1, std::span<const crtp::LogBlockVar>(&var, 1)));
    client.sendCrtp(engine.udpPort(0), *crtp::encodeLogStartBlock(1, 10));
}

int countLogData(UdpClient& client, std::chrono::milliseconds window) {
    int n = 0;
    const auto end = std::chrono::steady_clock::now() + window;
    while (std::chrono::steady_clock::now() < end) {
        if (const auto p = client.receiveOn(crtp::Port::Log, 20ms); p && crtp::decodeLogData(*p)) {
            ++n;
        }
    }
    return n;
}

TEST(ServeUdpOwner, ASecondSocketCannotWriteParametersOrTakeTheTelemetry) {
    ServeEngine engine(ownerConfig(3.0));
    engine.start();
    UdpClient owner, intruder;
    const std::uint16_t port = engine.udpPort(0);
    ASSERT_TRUE(askTocInfo(owner, port));
    startVbatLog(engine, owner);
    ASSERT_GT(countLogData(owner, 200ms), 5);

    int id = -1;
    engine.withVehicle(0,
                       [&](SimVehicle& v) { id = v.router().paramTable().find("attCtl", "kpX"); });
    ASSERT_GE(id, 0);
    const auto pid = static_cast<std::uint16_t>(id);
    const float before = readParam(engine, pid);
    ASSERT_GT(before, 0.0f);
    // A value any safety band would let through on the ground: only the link owner may write.
    const float wanted = 0.9f * before;
    const auto value = crtp::paramValueFromFloat(crtp::param_type::kFloat, wanted);
    ASSERT_TRUE(value);
    intruder.sendCrtp(port, *crtp::encodeParamWrite(pid, *value));
    intruder.sendCrtp(port, crtp::encodeParamTocInfoRequest());
    std::this_thread::sleep_for(100ms);

    EXPECT_EQ(readParam(engine, pid), before);
    // The owner keeps its telemetry; the intruder got nothing at all.
    EXPECT_GT(countLogData(owner, 300ms), 15);
    EXPECT_EQ(intruder.drain(100ms), 0u);
    const auto link = engine.udpLink(0);
    ASSERT_TRUE(link);
    ASSERT_TRUE(link->owner);
    EXPECT_EQ(ntohs(link->owner->port_be), owner.port());
    EXPECT_EQ(link->foreign, 2u);
    ASSERT_TRUE(link->last_foreign);
    EXPECT_EQ(ntohs(link->last_foreign->port_be), intruder.port());
    EXPECT_EQ(engine.stats().udp_foreign, 2u);
    // The owner itself may write.
    owner.sendCrtp(port, *crtp::encodeParamWrite(pid, *value));
    std::this_thread::sleep_for(100ms);
    EXPECT_FLOAT_EQ(readParam(engine, pid), wanted);
    engine.stop();
}

TEST(ServeUdpOwner, AFloodFromASecondSocketDivertsNoReply) {
    ServeEngine engine(ownerConfig(3.0, 2));
    engine.start();
    UdpClient owner, flooder, neighbour;
    const std::uint16_t port = engine.udpPort(0);
    ASSERT_TRUE(askTocInfo(owner, port));
    ASSERT_TRUE(askTocInfo(neighbour, engine.udpPort(1)));
    std::atomic<bool> flooding{true};
    std::atomic<std::uint64_t> flooded{0};
    std::thread flood([&] {
        while (flooding) {
            for (int k = 0; k < 50; ++k) {
                flooder.sendCrtp(port, crtp::encodeParamTocInfoRequest());
            }
            flooded += 50;
            std::this_thread::sleep_for(1ms);
        }
    });
    while (flooded < 5000) {  // the flood is on before the owner asks, and stays on
        std::this_thread::sleep_for(1ms);
    }
    int answered = 0, neighbour_answered = 0;
    for (int k = 0; k < 20; ++k) {
        answered += askTocInfo(owner, port) ? 1 : 0;
        // The other vehicle's link, on the same receive thread, is not starved by the flood.
        neighbour_answered += askTocInfo(neighbour, engine.udpPort(1)) ? 1 : 0;
    }
    flooding = false;
    flood.join();
    EXPECT_GE(answered, 15) << "of 20, under a flood of " << flooded.load() << " datagrams";
    const std::size_t diverted = flooder.drain(200ms);
    std::printf("[ flood    ] %llu datagrams; the owner got %d of 20 answers, the flooder %zu\n",
                static_cast<unsigned long long>(flooded.load()), answered, diverted);
    EXPECT_EQ(diverted, 0u);
    EXPECT_GE(neighbour_answered, 15);
    EXPECT_GT(engine.stats().udp_foreign, 2000u);
    // serve's status lines say what was dropped and from whom.
    ServeStatusReporter status;
    const auto lines = status.poll(engine);
    const std::string from = "127.0.0.1:" + std::to_string(flooder.port());
    bool said = false;
    for (const std::string& l : lines) {
        said =
            said || (l.find("dropped") != std::string::npos && l.find(from) != std::string::npos);
    }
    EXPECT_TRUE(said);
    EXPECT_TRUE(status.poll(engine).empty());  // nothing new, nothing said
    engine.stop();
}

TEST(ServeUdpOwner, AQuietOwnerKeepsItsRepliesUntilAnotherClientTakesOver) {
    ServeEngine engine(ownerConfig(0.3));
    engine.start();
    UdpClient first, second;
    const std::uint16_t port = engine.udpPort(0);
    ASSERT_TRUE(askTocInfo(first, port));
    EXPECT_FALSE(askTocInfo(second, port, 100ms));  // within the timeout: not yet
    // A scan probe from a stranger is not answered while the link is owned either.
    const std::uint8_t probe = 0xFF;
    second.sendTo(port, std::span<const std::uint8_t>(&probe, 1));
    EXPECT_EQ(second.drain(100ms), 0u);
    // Quiet but still connected: the owner's telemetry keeps coming past the timeout.
    startVbatLog(engine, first);
    std::this_thread::sleep_for(400ms);
    EXPECT_GT(countLogData(first, 200ms), 10);
    // Quiet for longer than the timeout: the next client takes the link, the first is out.
    std::this_thread::sleep_for(400ms);
    EXPECT_TRUE(askTocInfo(second, port));
    EXPECT_FALSE(askTocInfo(first, port, 100ms));
    // The first client's session ended with it: its log block does not stream to the newcomer.
    EXPECT_EQ(countLogData(second, 200ms), 0);
    const auto link = engine.udpLink(0);
    ASSERT_TRUE(link && link->owner);
    EXPECT_EQ(ntohs(link->owner->port_be), second.port());
    EXPECT_EQ(link->owner_changes, 2u);
    engine.stop();
}

TEST(ServeUdpOwner, AnOwnerThatClosesItsSocketFreesTheLinkAtOnce) {
    ServeEngine engine(ownerConfig(3.0));
    engine.start();
    UdpClient next;
    const std::uint16_t port = engine.udpPort(0);
    {
        UdpClient first;
        ASSERT_TRUE(askTocInfo(first, port));
        startVbatLog(engine, first);
        ASSERT_GT(countLogData(first, 100ms), 3);
        first.close();  // no goodbye: cflib's close() only closes the socket
    }
    // The next log packet to the closed port comes back as ICMP port unreachable.
    std::this_thread::sleep_for(100ms);
    const auto link = engine.udpLink(0);
    ASSERT_TRUE(link);
    EXPECT_FALSE(link->owner);
    EXPECT_EQ(link->owner_gone, 1u);
    EXPECT_TRUE(askTocInfo(next, port));  // long before the 3 s timeout
    engine.stop();
}

}  // namespace
}  // namespace ns::sim
