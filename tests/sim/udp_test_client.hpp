#pragma once
// A client socket on loopback (ephemeral port) for the serve engine's UDP and NatNet tests: plain
// datagrams and cflib-framed CRTP (one packet a datagram).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/crtp/packet.hpp"

namespace ns::sim::test {

class UdpClient {
public:
    UdpClient() {
        fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
        socklen_t len = sizeof sa;
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len);
        port_ = ntohs(sa.sin_port);
    }
    ~UdpClient() { close(); }
    UdpClient(const UdpClient&) = delete;
    UdpClient& operator=(const UdpClient&) = delete;

    // What cflib's close() does: the socket goes, nothing is sent.
    void close() {
        if (fd_ >= 0) {
            ::close(fd_);
            fd_ = -1;
        }
    }
    std::uint16_t port() const { return port_; }
    void sendTo(std::uint16_t port, std::span<const std::uint8_t> bytes) {
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        sa.sin_port = htons(port);
        ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    }
    void sendCrtp(std::uint16_t port, const crtp::Packet& p) {
        std::array<std::uint8_t, crtp::kMaxWireBytes> wire{};
        sendTo(port, std::span<const std::uint8_t>(wire.data(), crtp::packetToBytes(p, wire)));
    }
    std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout) {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) {
            return std::nullopt;
        }
        std::vector<std::uint8_t> buf(2048);
        const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
        if (n < 0) {
            return std::nullopt;
        }
        buf.resize(static_cast<std::size_t>(n));
        return buf;
    }
    // The next CRTP packet on `port`, skipping others (console text, log data).
    std::optional<crtp::Packet> receiveOn(crtp::Port port, std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            const auto d = receive(std::chrono::milliseconds(20));
            if (!d) {
                continue;
            }
            const auto p = crtp::packetFromBytes(*d);
            if (p && p->port() == port) {
                return p;
            }
        }
        return std::nullopt;
    }
    // Every datagram that arrives within `window` (counts what a socket was sent).
    std::size_t drain(std::chrono::milliseconds window) {
        std::size_t n = 0;
        const auto deadline = std::chrono::steady_clock::now() + window;
        while (std::chrono::steady_clock::now() < deadline) {
            if (receive(std::chrono::milliseconds(5))) {
                ++n;
            }
        }
        return n;
    }

private:
    int fd_ = -1;
    std::uint16_t port_ = 0;
};

}  // namespace ns::sim::test
