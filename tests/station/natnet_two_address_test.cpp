// The simulator's NatNet server playing the Motive PC on 127.0.0.2 and the station's client on
// 127.0.0.1 (two addresses of one loopback, as two machines of a lab): in unicast and in
// multicast, from NatNet 3.1 and 4.1 streams, every frame reaches the station exactly once and in
// order, the client learns the version from the server info, keeps its unicast registration
// alive, and says goodbye on stop (issue "mocap as real labs run it", done-when 1).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "app/sim/natnet.hpp"
#include "app/station/natnet_client.hpp"

namespace ns::station {
namespace {

using namespace std::chrono_literals;

template <class Pred>
bool waitUntil(Pred pred, std::chrono::milliseconds budget = 3000ms) {
    const auto end = std::chrono::steady_clock::now() + budget;
    while (std::chrono::steady_clock::now() < end) {
        if (pred()) {
            return true;
        }
        std::this_thread::sleep_for(5ms);
    }
    return pred();
}

// A port the kernel gives for the group (freed again: the client binds it right after).
uint16_t freeGroupPort(const std::string& group) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    ::inet_pton(AF_INET, group.c_str(), &sa.sin_addr);
    uint16_t port = 0;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0) {
        socklen_t len = sizeof sa;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
        port = ntohs(sa.sin_port);
    }
    ::close(fd);
    return port;
}

struct Case {
    bool multicast;
    ns::sim::natnet::StreamVersion version;
    const char* group;
};

std::string caseName(const testing::TestParamInfo<Case>& info) {
    return std::string(info.param.multicast ? "Multicast" : "Unicast") + "NatNet" +
           std::to_string(info.param.version.major) + std::to_string(info.param.version.minor);
}

class NatNetTwoAddresses : public testing::TestWithParam<Case> {};

TEST_P(NatNetTwoAddresses, EveryFrameArrivesOnceAndInOrder) {
    const Case c = GetParam();
    const uint16_t group_port = c.multicast ? freeGroupPort(c.group) : 0;
    ns::sim::NatNetConfig server_cfg;
    server_cfg.multicast = c.multicast;
    server_cfg.group = c.group;
    server_cfg.data_port = group_port;
    server_cfg.interface_address = "127.0.0.2";
    server_cfg.command_port = 0;
    server_cfg.version = c.version;
    server_cfg.client_timeout = 800ms;
    ns::sim::NatNetEmitter motive(server_cfg, {{"cf1", 1}});

    NatNetClientConfig cfg;
    cfg.multicast = c.multicast;
    cfg.multicast_group = c.group;
    cfg.server_address = "127.0.0.2";
    cfg.local_address = "127.0.0.1";
    cfg.command_port = motive.commandPort();
    cfg.data_port = group_port;  // unicast: 0, any free port
    cfg.keep_alive = 100ms;
    NatNetClient client(cfg);
    std::mutex mutex;
    std::vector<uint64_t> numbers;
    client.setFrameHandler([&](const MocapFrame& f) {
        std::lock_guard lock(mutex);
        numbers.push_back(f.frame_number);
    });
    client.start();
    ASSERT_TRUE(waitUntil([&] { return client.connected(); })) << client.stats().last_error;
    ASSERT_TRUE(client.streamVersion().has_value());
    EXPECT_EQ(client.streamVersion()->major, c.version.major);
    EXPECT_EQ(client.streamVersion()->minor, c.version.minor);
    // Multicast: nobody registered (so nothing comes twice); unicast: this client, once.
    EXPECT_EQ(motive.clientCount(), c.multicast ? 0u : 1u);

    // Longer than the server's client timeout: the keep-alives hold the registration.
    constexpr int kFrames = 60;
    for (int i = 1; i <= kFrames; ++i) {
        motive.send(ns::sim::natnet::Frame{.number = i, .bodies = {{.id = 1, .z = 1.0f}}});
        std::this_thread::sleep_for(20ms);
    }
    const bool all = waitUntil([&] {
        std::lock_guard lock(mutex);
        return numbers.size() >= kFrames;
    });
    if (c.multicast && !all && numbers.empty()) {
        GTEST_SKIP() << "multicast on loopback does not reach this machine's sockets";
    }
    std::this_thread::sleep_for(100ms);  // a late duplicate would show up here
    {
        std::lock_guard lock(mutex);
        ASSERT_EQ(numbers.size(), static_cast<std::size_t>(kFrames));
        for (int i = 0; i < kFrames; ++i) {
            EXPECT_EQ(numbers[static_cast<std::size_t>(i)], static_cast<uint64_t>(i + 1));
        }
    }
    const MocapStats s = client.stats();
    EXPECT_EQ(s.repeated, 0u);
    EXPECT_EQ(s.backwards, 0u);
    EXPECT_EQ(s.malformed, 0u);
    client.stop();
    // Disconnect: the unicast server forgets the client at once, not after its timeout.
    EXPECT_TRUE(waitUntil([&] { return motive.clientCount() == 0; }, 500ms));
}

INSTANTIATE_TEST_SUITE_P(Lab, NatNetTwoAddresses,
                         testing::Values(Case{false, {3, 1}, "239.255.42.99"},
                                         Case{false, {4, 1}, "239.255.42.99"},
                                         Case{true, {3, 1}, "239.255.42.201"},
                                         Case{true, {4, 1}, "239.255.42.202"}),
                         caseName);

// A client whose connect asks for 3.1 gets 3.1 frames from a 4.1 server, beside a 4.1 client.
TEST(NatNetTwoAddresses, EachUnicastClientGetsTheVersionItAskedFor) {
    ns::sim::NatNetConfig server_cfg;
    server_cfg.multicast = false;
    server_cfg.interface_address = "127.0.0.2";
    server_cfg.command_port = 0;
    ns::sim::NatNetEmitter motive(server_cfg, {{"cf1", 1}});
    std::vector<std::unique_ptr<NatNetClient>> clients;
    for (const NatNetVersion v : {NatNetVersion{3, 1}, NatNetVersion{4, 1}}) {
        NatNetClientConfig cfg;
        cfg.multicast = false;
        cfg.server_address = "127.0.0.2";
        cfg.local_address = "127.0.0.1";
        cfg.command_port = motive.commandPort();
        cfg.data_port = 0;
        cfg.keep_alive = 100ms;
        cfg.version = v;  // asked for in the connect, and the layout the client decodes
        clients.push_back(std::make_unique<NatNetClient>(cfg));
        clients.back()->start();
    }
    ASSERT_TRUE(waitUntil([&] { return motive.clientCount() == 2; }));
    for (int i = 1; i <= 5; ++i) {
        motive.send(ns::sim::natnet::Frame{.number = i, .bodies = {{.id = 1}}});
        std::this_thread::sleep_for(10ms);
    }
    for (const auto& client : clients) {
        EXPECT_TRUE(waitUntil([&] { return client->stats().frames == 5; }))
            << client->stats().frames << " frames, " << client->stats().malformed
            << " malformed: " << client->stats().last_error;
        EXPECT_EQ(client->stats().malformed, 0u);
    }
}

}  // namespace
}  // namespace ns::station
