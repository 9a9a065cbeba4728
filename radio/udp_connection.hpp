#pragma once
// CRTP over UDP, client side, as cflib's current udp:// driver frames it (docs/crtp.md,
// docs/protocol.md): exactly one CRTP packet (header + 0..30 payload bytes) per datagram, no
// checksum, no handshake, no polling, no Safelink; the server pushes downlink packets on its own.
// One receive thread of the process (UdpReceiver in udp_connection.cpp) polls every open
// connection's socket and delivers their packets in turn: a thread per link made 1 000 vehicles 1
// 005 threads at 119 % CPU idle. A receive handler therefore runs on that shared thread and must
// not block (none waits for another link's packets).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "radio/crtp_connection.hpp"
#include "radio/uri.hpp"

namespace ns::radio {

class TransportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct UdpConfig {
    std::string host = "127.0.0.1";
    uint16_t port = kDefaultUdpPort;
    std::size_t receive_capacity = 256;
    // Lost when nothing arrived for this long after the last datagram; 0 = never.
    std::chrono::milliseconds silence_timeout{0};
};

class UdpConnection : public CrtpConnection {
public:
    // Resolves and connects the socket; throws TransportError if that fails.
    explicit UdpConnection(UdpConfig config);
    static std::unique_ptr<UdpConnection> open(const Uri& uri);
    ~UdpConnection() override;
    UdpConnection(const UdpConnection&) = delete;
    UdpConnection& operator=(const UdpConnection&) = delete;

    // Sends at once (priority has no meaning on a socket). False on a socket error.
    bool send(const ns::crtp::Packet& packet, Priority priority = Priority::Normal) override;
    void setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) override;
    std::optional<ns::crtp::Packet> receive(std::chrono::milliseconds timeout) override;
    // Connecting until the first datagram arrives; Lost on ICMP "port unreachable" or silence.
    LinkState state() const override;
    std::string lastReason() const;
    LinkStats stats() const override;
    std::string uri() const override;
    void close();

    // The number of threads that receive for all UdpConnections of the process (0 before the
    // first one is opened, then 1).
    static int receiveThreads();

private:
    friend class UdpReceiver;
    // On the receive thread: the socket is readable (or has an error pending).
    void onReadable();
    // On the receive thread, every 50 ms: Lost after silence_timeout without a datagram.
    void checkSilence();
    void deliver(const ns::crtp::Packet& packet);
    void setState(LinkState s, const std::string& reason);

    UdpConfig config_;
    std::atomic<int> fd_{-1};
    std::atomic<bool> running_{false};

    mutable std::mutex mutex_;
    std::condition_variable cv_;
    std::deque<ns::crtp::Packet> rx_;
    std::function<void(const ns::crtp::Packet&)> handler_;
    LinkState state_ = LinkState::Connecting;
    std::string reason_;
    LinkStats stats_;
    std::chrono::steady_clock::time_point last_rx_{};
};

// cflib's UDP scan: a lone 0xFF to each port, any reply within `timeout` means a vehicle.
std::vector<Uri> scanUdp(const std::string& host = "127.0.0.1", uint16_t first_port = 19850,
                         unsigned count = 10,
                         std::chrono::milliseconds timeout = std::chrono::milliseconds(100));

}  // namespace ns::radio
