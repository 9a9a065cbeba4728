#pragma once
// One vehicle over a Dongle (which may be shared with other links): Safelink (docs/crtp.md,
// docs/protocol.md), polling when idle, resending until acked, a priority queue, downlink delivery,
// statistics and link-lost detection. The link does not own a thread: someone calls transferOnce()
// (the swarm scheduler, or RadioConnection's thread for a single vehicle). send()/receive()/stats()
// are thread-safe; transferOnce() and connect() must not run concurrently with each other.
#include <array>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "radio/crtp_connection.hpp"
#include "radio/dongle.hpp"
#include "radio/link_quality.hpp"
#include "radio/uri.hpp"

namespace ns::radio {

struct LinkConfig {
    RadioSettings radio;  // channel, rate, address, ARC/ARD of this vehicle
    bool safelink = true;
    bool autoping = true;   // poll with null packets when the queue is empty
    bool ackfilter = true;  // drop empty acks and null packets instead of delivering them
    unsigned lost_after_failures = 100;  // consecutive un-acked transfers (cflib's value)
    // Also lost when the last ack is older than this while transfers fail; 0 = off.
    std::chrono::nanoseconds lost_after_silence{0};
    unsigned safelink_attempts = 10;  // handshake tries, as cflib
    std::size_t queue_capacity = 64;  // per priority
    std::size_t receive_capacity = 256;
    std::size_t stats_window = 100;
    // After a reconnect, setpoints (ports 3 and 7 except meta commands) queued or in flight for
    // longer than this are dropped instead of sent: flying an old setpoint is worse than none.
    // Requests (param, log, ...) always survive. 0 = drop every pending setpoint.
    std::chrono::nanoseconds setpoint_max_age{std::chrono::milliseconds(100)};
    std::string uri;  // for reports

    // Channel/rate/address and flags of a radio:// URI.
    static LinkConfig fromUri(const Uri& uri);
};

class Link : public CrtpConnection {
public:
    Link(Dongle& dongle, LinkConfig config);

    // Handshake (Safelink enable if configured, otherwise one poll). True if the vehicle acked;
    // state becomes Connected, else stays Connecting (Lost once the failure limit is hit).
    bool connect();
    bool safelinkActive() const;

    bool send(const ns::crtp::Packet& packet, Priority priority = Priority::Normal) override;
    // Like send, but replaces a still-queued packet with the same key (e.g. the newest setpoint
    // supersedes an unsent older one). Key 0 means no replacement.
    bool sendLatest(const ns::crtp::Packet& packet, uint32_t key,
                    Priority priority = Priority::Normal);
    void clearQueue();
    // Start over with the vehicle as after a connect: the Safelink handshake again before
    // anything else (the vehicle rebooted, or the operator asks to reconnect a silent link).
    void restartSession();
    std::size_t queued() const;
    // Something to send: queued packets or an un-acked one waiting to be resent.
    bool hasPending() const;

    struct TransferReport {
        bool sent = false;  // a USB transfer was made
        bool poll = false;  // it was a null packet
        bool acked = false;
        bool delivered = false;     // a queued CRTP packet got through
        bool received = false;      // an ack payload came back (before filtering)
        bool downlink_data = false;  // a CRTP packet was delivered to the client
        DongleError error = DongleError::None;
    };
    // One transfer: the packet waiting for resend, else the highest-priority queued packet, else
    // (autoping && poll_if_idle) a poll. Without anything to send it does nothing.
    TransferReport transferOnce(bool poll_if_idle = true);

    void setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) override;
    std::optional<ns::crtp::Packet> receive(std::chrono::milliseconds timeout) override;
    std::optional<ns::crtp::Packet> tryReceive();

    // Called on the transferring thread whenever the state changes.
    void setStateHandler(std::function<void(LinkState, const std::string& reason)> handler);
    LinkState state() const override;
    std::string lastReason() const;
    LinkStats stats() const override;
    std::string uri() const override { return config_.uri; }
    const LinkConfig& config() const { return config_; }
    Dongle& dongle() { return dongle_; }

private:
    struct Outgoing {
        ns::crtp::Packet packet;
        uint32_t key = 0;
        Priority priority = Priority::Normal;
        std::chrono::nanoseconds queued_at{0};
        bool poll = false;
    };

    // What transferOnce sends next, taken off the queues (or the packet awaiting resend).
    struct PendingTransfer {
        Outgoing outgoing;
        bool from_flight = false;  // it is in_flight_, sent before and not acked
        AirPacket air;            // stamped with the Safelink bits
    };

    // The steps of transferOnce.
    TransferReport transferSafelinkHandshake();
    void restartSequence(bool safelink_echoed);
    std::optional<PendingTransfer> takePendingTransfer(bool poll_if_idle);
    void noteTransferAcked(const PendingTransfer& pending, bool acked);
    void requeueUnacked(const Outgoing& o);
    void dropStaleSetpointsLocked(std::chrono::nanoseconds now);
    std::optional<Outgoing> takeNextLocked();
    AirPacket stamp(const Outgoing& o) const;
    void recordTransfer(const SendResult& r, unsigned arc);
    bool handleAck(const AirPacket& ack);  // true if a packet was delivered
    void deliver(const ns::crtp::Packet& p);
    void setState(LinkState s, const std::string& reason);
    void noteAck(const char* reason);
    void noteFailure(DongleError e);

    Dongle& dongle_;
    const LinkConfig config_;

    mutable std::mutex queue_mutex_;
    std::array<std::deque<Outgoing>, kPriorityCount> queues_;
    std::optional<Outgoing> in_flight_;  // sent but not acked: must go out again unchanged

    mutable std::mutex rx_mutex_;
    std::condition_variable rx_cv_;
    std::deque<ns::crtp::Packet> rx_;
    std::function<void(const ns::crtp::Packet&)> rx_handler_;

    mutable std::mutex state_mutex_;
    LinkState state_ = LinkState::Disconnected;
    std::string reason_;
    std::function<void(LinkState, const std::string&)> state_handler_;
    LinkStats stats_;
    LinkQualityWindow window_;

    // Safelink bits (host side): toggled on every ack / every accepted downlink payload.
    bool safelink_on_ = false;
    bool need_handshake_ = false;
    uint8_t up_ = 0;
    uint8_t down_ = 0;
};

}  // namespace ns::radio
