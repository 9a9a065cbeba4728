#include "radio/udp_connection.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

using namespace ns::radio;
using namespace std::chrono_literals;

namespace {

// A loopback UDP socket that echoes each datagram and remembers what it got.
class EchoServer {
public:
    EchoServer() {
        fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
        socklen_t len = sizeof a;
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
        thread_ = std::thread([this] { loop(); });
    }
    ~EchoServer() {
        running_ = false;
        thread_.join();
        ::close(fd_);
    }
    uint16_t port() const { return port_; }
    std::vector<std::vector<uint8_t>> received() {
        std::lock_guard lock(m_);
        return got_;
    }
    // Sends a raw datagram to the last client.
    void push(const std::vector<uint8_t>& bytes) {
        std::lock_guard lock(m_);
        ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&client_),
                 client_len_);
    }

private:
    void loop() {
        while (running_) {
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 20) <= 0) {
                continue;
            }
            uint8_t buf[128];
            sockaddr_storage from{};
            socklen_t fl = sizeof from;
            const ssize_t n =
                ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &fl);
            if (n < 0) {
                continue;
            }
            std::lock_guard lock(m_);
            client_ = from;
            client_len_ = fl;
            got_.emplace_back(buf, buf + n);
            ::sendto(fd_, buf, static_cast<std::size_t>(n), 0, reinterpret_cast<sockaddr*>(&from),
                     fl);
        }
    }
    int fd_ = -1;
    uint16_t port_ = 0;
    std::atomic<bool> running_{true};
    std::thread thread_;
    std::mutex m_;
    std::vector<std::vector<uint8_t>> got_;
    sockaddr_storage client_{};
    socklen_t client_len_ = 0;
};

ns::crtp::Packet packet(uint8_t port, uint8_t channel, std::vector<uint8_t> payload) {
    ns::crtp::Packet p;
    p.header = static_cast<uint8_t>(port << 4 | channel);
    p.size = static_cast<uint8_t>(payload.size());
    std::copy(payload.begin(), payload.end(), p.data.begin());
    return p;
}

}  // namespace

TEST(UdpConnection, OneCrtpPacketPerDatagramWithoutChecksum) {
    EchoServer server;
    auto conn = UdpConnection::open(parseUri("udp://127.0.0.1:" + std::to_string(server.port())));
    EXPECT_EQ(conn->state(), LinkState::Connecting);  // nothing is sent on connect
    EXPECT_TRUE(server.received().empty());

    const auto a = packet(15, 0, {1, 2, 3});
    std::vector<uint8_t> big(30);
    for (std::size_t i = 0; i < big.size(); ++i) {
        big[i] = static_cast<uint8_t>(i * 7);
    }
    const auto b = packet(5, 2, big);
    const auto c = packet(13, 1, {});
    ASSERT_TRUE(conn->send(a));
    ASSERT_TRUE(conn->send(b));
    ASSERT_TRUE(conn->send(c));

    for (const auto& expected : {a, b, c}) {
        const auto got = conn->receive(1000ms);
        ASSERT_TRUE(got.has_value());
        EXPECT_EQ(got->header, expected.header);
        ASSERT_EQ(got->size, expected.size);
        EXPECT_TRUE(
            std::equal(got->payload().begin(), got->payload().end(), expected.payload().begin()));
    }
    const auto wire = server.received();
    ASSERT_EQ(wire.size(), 3u);
    EXPECT_EQ(wire[0], (std::vector<uint8_t>{0xF0, 1, 2, 3}));  // header + payload, nothing else
    EXPECT_EQ(wire[1].size(), 31u);
    EXPECT_EQ(wire[2], (std::vector<uint8_t>{0xD1}));
    EXPECT_EQ(conn->state(), LinkState::Connected);
    EXPECT_EQ(conn->stats().packets_sent, 3u);
    EXPECT_EQ(conn->stats().packets_received, 3u);
    EXPECT_EQ(conn->uri(), "udp://127.0.0.1:" + std::to_string(server.port()));
}

TEST(UdpConnection, DropsDatagramsThatAreNotCrtpPackets) {
    EchoServer server;
    UdpConfig cfg;
    cfg.port = server.port();
    UdpConnection conn(cfg);
    std::mutex m;
    std::vector<uint8_t> got;
    const auto count = [&] {
        std::lock_guard lock(m);
        return got.size();
    };
    conn.setReceiveHandler([&](const ns::crtp::Packet& p) {
        std::lock_guard lock(m);
        got.push_back(p.header);
    });
    conn.send(packet(0, 0, {}));  // lets the server learn our address
    for (int i = 0; i < 100 && count() == 0; ++i) {
        std::this_thread::sleep_for(5ms);
    }
    ASSERT_EQ(count(), 1u);
    server.push(std::vector<uint8_t>(40, 0x11));  // oversize
    server.push({});                              // empty
    server.push({0x52, 9});
    for (int i = 0; i < 100 && count() < 2; ++i) {
        std::this_thread::sleep_for(5ms);
    }
    std::this_thread::sleep_for(20ms);
    std::lock_guard lock(m);
    EXPECT_EQ(got, (std::vector<uint8_t>{0x00, 0x52}));
}

TEST(UdpConnection, RefusedPortIsReportedAsLost) {
    // Bind then close to find a port nobody listens on.
    uint16_t port = 0;
    {
        EchoServer s;
        port = s.port();
    }
    UdpConfig cfg;
    cfg.port = port;
    UdpConnection conn(cfg);
    for (int i = 0; i < 50 && conn.state() != LinkState::Lost; ++i) {
        conn.send(packet(15, 0, {0}));
        std::this_thread::sleep_for(10ms);
    }
    EXPECT_EQ(conn.state(), LinkState::Lost);
    EXPECT_NE(conn.lastReason().find("connection refused"), std::string::npos);
}

TEST(UdpConnection, ScanFindsTheAnsweringPort) {
    EchoServer server;
    const auto found = scanUdp("127.0.0.1", server.port(), 1, 200ms);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].port, server.port());
    ASSERT_EQ(server.received().size(), 1u);
    EXPECT_EQ(server.received()[0], std::vector<uint8_t>{0xFF});  // cflib's probe
}

TEST(UdpConnection, UnresolvableHostThrowsWithTheUri) {
    UdpConfig cfg;
    cfg.host = "no-such-host.invalid";
    try {
        UdpConnection conn(cfg);
        FAIL() << "expected TransportError";
    } catch (const TransportError& e) {
        EXPECT_NE(std::string(e.what()).find("udp://no-such-host.invalid:19850"),
                  std::string::npos);
    }
    EXPECT_THROW(UdpConnection::open(parseUri("radio://0/80/2M")), TransportError);
}

TEST(UdpConnection, AllConnectionsShareOneReceiveThread) {
    // A thread per link made 1 000 vehicles 1 005 threads; now the process has one for all.
    const auto threads = [] {
        int n = 0;
        for ([[maybe_unused]] const auto& e :
             std::filesystem::directory_iterator("/proc/self/task")) {
            ++n;
        }
        return n;
    };
    std::vector<std::unique_ptr<EchoServer>> servers;
    for (int i = 0; i < 8; ++i) {
        servers.push_back(std::make_unique<EchoServer>());
    }
    const int before = threads();
    std::vector<std::unique_ptr<UdpConnection>> links;
    for (const auto& s : servers) {
        links.push_back(
            UdpConnection::open(parseUri("udp://127.0.0.1:" + std::to_string(s->port()))));
    }
    EXPECT_LE(threads() - before, 1) << "one receive thread per link";
    EXPECT_EQ(UdpConnection::receiveThreads(), 1);
    // Every link still gets its own replies, and only its own.
    for (std::size_t i = 0; i < links.size(); ++i) {
        ASSERT_TRUE(links[i]->send(packet(3, 1, {static_cast<uint8_t>(i)})));
    }
    for (std::size_t i = 0; i < links.size(); ++i) {
        const auto p = links[i]->receive(1000ms);
        ASSERT_TRUE(p) << "link " << i;
        EXPECT_EQ(p->data[0], i);
        EXPECT_EQ(links[i]->state(), LinkState::Connected);
    }
    // Closing some links while the others keep receiving.
    for (std::size_t i = 0; i < links.size(); i += 2) {
        links[i].reset();
    }
    for (std::size_t i = 1; i < links.size(); i += 2) {
        ASSERT_TRUE(links[i]->send(packet(3, 1, {static_cast<uint8_t>(100 + i)})));
        const auto p = links[i]->receive(1000ms);
        ASSERT_TRUE(p) << "link " << i;
        EXPECT_EQ(p->data[0], 100 + i);
    }
}
