#pragma once
// CRTP over UDP, server side, as cflib's current udp:// driver expects it (reference crtp.md §8):
// one socket per vehicle at base_port + i, exactly one CRTP packet (header + 0..30 bytes) per
// datagram, no checksum, no handshake. The vehicle answers whoever sent it the last packet. A
// lone 0xFF (cflib's scan probe) is answered with a null packet [0xF3] and not handed on.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/crtp/packet.hpp"

namespace ns::sitl {

class UdpServer {
public:
    using Handler = std::function<void(std::size_t vehicle, const crtp::Packet& packet)>;

    // base_port 0: every socket gets an ephemeral port (tests); see port(i). Throws
    // std::runtime_error if a port cannot be bound (the message names it).
    UdpServer(const std::string& bind_address, std::uint16_t base_port, std::size_t count,
              Handler handler);
    ~UdpServer();
    UdpServer(const UdpServer&) = delete;
    UdpServer& operator=(const UdpServer&) = delete;

    // To the vehicle's client (the sender of its latest packet); false if there is none yet.
    bool send(std::size_t vehicle, const crtp::Packet& packet);
    std::uint16_t port(std::size_t vehicle) const { return ports_.at(vehicle); }
    bool hasClient(std::size_t vehicle) const;
    std::uint64_t datagramsIn() const { return in_.load(); }
    std::uint64_t datagramsOut() const { return out_.load(); }
    std::uint64_t badDatagrams() const { return bad_.load(); }
    std::uint64_t scanProbes() const { return probes_.load(); }

private:
    struct Client {
        bool valid = false;
        std::uint32_t addr_be = 0;
        std::uint16_t port_be = 0;
    };
    void loop();

    Handler handler_;
    std::vector<int> fds_;
    std::vector<std::uint16_t> ports_;
    mutable std::mutex mutex_;
    std::vector<Client> clients_;
    int wake_[2] = {-1, -1};
    std::atomic<bool> running_{true};
    std::thread thread_;
    std::atomic<std::uint64_t> in_{0}, out_{0}, bad_{0}, probes_{0};
};

}  // namespace ns::sitl
