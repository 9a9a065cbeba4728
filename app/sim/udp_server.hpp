#pragma once
// CRTP over UDP, server side, as cflib's current udp:// driver expects it (docs/crtp.md,
// docs/protocol.md): one socket per vehicle at base_port + i, exactly one CRTP packet (header +
// 0..30 bytes) per datagram, no checksum, no handshake. A lone 0xFF (cflib's scan probe) is
// answered with a null packet [0xF3] and not handed on.
//
// One owner per link (docs/security.md): the first sender (address + port) of a CRTP packet owns
// the vehicle's link. Datagrams from anybody else are dropped and counted, and every reply goes
// to the owner. Ownership ends when
//   - the owner has been quiet for `owner_timeout` (cflib's udp driver sends nothing while idle,
//     so a quiet owner keeps its replies and its link until somebody else actually sends: only
//     then does the other sender take over), or
//   - the owner is gone: cflib has no goodbye (close_link() sends a zero setpoint, an ordinary
//     command, then the driver closes its socket), so the next reply to it comes back as ICMP
//     "port unreachable" (read with IP_RECVERR), which releases the link at once.
// This is not authentication: any local process that waits for a quiet owner, or binds the
// owner's port after it left, gets the link.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/crtp/packet.hpp"

namespace ns::sim {

struct UdpEndpoint {
    std::uint32_t addr_be = 0;
    std::uint16_t port_be = 0;
    bool operator==(const UdpEndpoint&) const = default;
    std::string toString() const;  // "127.0.0.1:40000"
};

// What one vehicle's link looks like from outside (serve's status lines, tests).
struct UdpLinkStatus {
    std::optional<UdpEndpoint> owner;  // nullopt: nobody yet, or the owner went away
    std::uint64_t foreign = 0;         // datagrams from others than the owner, dropped
    std::optional<UdpEndpoint> last_foreign;
    std::uint64_t owner_changes = 0;  // a different sender took a free or quiet link
    std::uint64_t owner_gone = 0;     // owners released because their port was unreachable
};

class UdpServer {
public:
    using Handler = std::function<void(std::size_t vehicle, const crtp::Packet& packet)>;
    static constexpr std::chrono::milliseconds kDefaultOwnerTimeout{3000};

    // base_port 0: every socket gets an ephemeral port (tests); see port(i). Throws
    // std::runtime_error if a port cannot be bound (the message names it).
    UdpServer(const std::string& bind_address, std::uint16_t base_port, std::size_t count,
              Handler handler, std::chrono::milliseconds owner_timeout = kDefaultOwnerTimeout);
    ~UdpServer();
    UdpServer(const UdpServer&) = delete;
    UdpServer& operator=(const UdpServer&) = delete;

    // To the vehicle's owner; false if there is none (yet, or any more).
    bool send(std::size_t vehicle, const crtp::Packet& packet);
    std::uint16_t port(std::size_t vehicle) const { return ports_.at(vehicle); }
    bool hasClient(std::size_t vehicle) const;
    UdpLinkStatus linkStatus(std::size_t vehicle) const;
    // How often the link got a new owner (lock-free: the simulation asks every tick).
    std::uint64_t ownerChanges(std::size_t vehicle) const {
        return owner_changes_[vehicle].load(std::memory_order_acquire);
    }
    // The socket of a vehicle's link (getsockname in tests; never read or write it).
    int socketFd(std::size_t vehicle) const { return fds_.at(vehicle); }
    std::uint64_t datagramsIn() const { return in_.load(); }
    std::uint64_t datagramsOut() const { return out_.load(); }
    std::uint64_t badDatagrams() const { return bad_.load(); }
    std::uint64_t scanProbes() const { return probes_.load(); }
    std::uint64_t foreignDatagrams() const { return foreign_.load(); }

private:
    using SteadyClock = std::chrono::steady_clock;
    struct Link {
        bool owned = false;
        UdpEndpoint owner;
        SteadyClock::time_point last_heard{};
        UdpLinkStatus status;
    };
    void loop();
    void receive(std::size_t vehicle);
    void readErrors(std::size_t vehicle);
    // Whether a datagram from `from` may reach the vehicle (and maybe takes the link over).
    bool admit(std::size_t vehicle, const UdpEndpoint& from, bool takes_over);

    Handler handler_;
    std::chrono::milliseconds owner_timeout_;
    std::vector<int> fds_;
    std::vector<std::uint16_t> ports_;
    mutable std::mutex mutex_;
    std::vector<Link> links_;
    std::unique_ptr<std::atomic<std::uint64_t>[]> owner_changes_;
    int wake_[2] = {-1, -1};
    std::atomic<bool> running_{true};
    std::thread thread_;
    std::atomic<std::uint64_t> in_{0}, out_{0}, bad_{0}, probes_{0}, foreign_{0};
};

}  // namespace ns::sim
