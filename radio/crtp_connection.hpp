#pragma once
// What the param/log/console clients and the station engine use to talk to one vehicle,
// whatever carries the packets (radio link, UDP to the simulator).
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/crtp/packet.hpp"

namespace ns::radio {

// Outbound order: lower value first; FIFO within one priority. The firmware keeps order within a
// port only (docs/crtp.md, docs/protocol.md), so mixing priorities on one port may reorder those
// packets.
enum class Priority : uint8_t { Emergency = 0, High = 1, Normal = 2, Low = 3 };
inline constexpr std::size_t kPriorityCount = 4;

enum class LinkState : uint8_t {
    Disconnected,  // not opened yet / closed
    Connecting,    // opened, no ack seen yet
    Connected,
    Lost,  // too many consecutive failures, or the dongle is gone; may come back
};
const char* toString(LinkState s);

struct LinkStats {
    // Totals since open.
    uint64_t transfers = 0;  // dongle transfers (USB OUT) made by this link
    uint64_t acked = 0;
    uint64_t failed = 0;           // no ack after the dongle's ARC retransmissions
    uint64_t radio_retries = 0;    // sum of ESB retransmissions (status bits 4..7)
    uint64_t packets_sent = 0;     // CRTP packets acknowledged (polls excluded)
    uint64_t polls = 0;            // null packets sent to fetch downlink data
    uint64_t packets_received = 0;  // CRTP packets delivered to the client
    uint64_t empty_acks = 0;
    uint64_t duplicates_dropped = 0;       // downlink duplicates removed by Safelink
    uint64_t queue_rejected = 0;           // send() refused: queue full
    uint64_t stale_setpoints_dropped = 0;  // setpoints not sent after a reconnect (too old)
    unsigned consecutive_failures = 0;

    // Over the last `window` transfers (LinkConfig::stats_window).
    double ack_rate = 0.0;        // acked / transfers
    double link_quality_pct = 0;  // 100 = every packet acked at the first try, 0 = nothing acked
    double packet_loss = 0.0;     // per air attempt: 1 - acks / attempts
    double mean_retries = 0.0;    // retransmissions per acked transfer
    double latency_s = 0.0;      // queued -> acked, running mean (EWMA)
    std::chrono::nanoseconds last_ack{0};  // dongle clock
};

class CrtpConnection {
public:
    virtual ~CrtpConnection() = default;
    // Thread-safe. False if the packet was not accepted (queue full, closed, malformed).
    virtual bool send(const ns::crtp::Packet& packet, Priority priority = Priority::Normal) = 0;
    // Downlink packets go to the handler if set (called on the transport's thread), otherwise
    // they are queued for receive().
    virtual void setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) = 0;
    virtual std::optional<ns::crtp::Packet> receive(std::chrono::milliseconds timeout) = 0;
    virtual LinkState state() const = 0;
    virtual LinkStats stats() const = 0;
    virtual std::string uri() const = 0;
};

}  // namespace ns::radio
