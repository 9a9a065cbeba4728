#include "radio/link.hpp"

namespace ns::radio {
namespace {

constexpr double kLatencyEwma = 0.1;

AirPacket safelinkEnablePacket() {
    AirPacket p;
    p.bytes = {0xFF, 0x05, 0x01};
    p.size = 3;
    return p;
}

bool isSafelinkEcho(const AirPacket& a) {
    return a.size == 3 && ns::crtp::isNullHeader(a.bytes[0]) && a.bytes[1] == 0x05 &&
           a.bytes[2] == 0x01;
}

}  // namespace

const char* toString(LinkState s) {
    switch (s) {
        case LinkState::Disconnected:
            return "disconnected";
        case LinkState::Connecting:
            return "connecting";
        case LinkState::Connected:
            return "connected";
        case LinkState::Lost:
            return "lost";
    }
    return "?";
}

LinkConfig LinkConfig::fromUri(const Uri& uri) {
    LinkConfig c;
    c.radio = uri.radioSettings();
    c.safelink = uri.safelink();
    c.autoping = uri.autoping();
    c.ackfilter = uri.ackfilter();
    c.uri = formatUri(uri);
    return c;
}

Link::Link(Dongle& dongle, LinkConfig config)
    : dongle_(dongle), config_(std::move(config)), window_(config_.stats_window) {
    need_handshake_ = config_.safelink && config_.radio.ack_enable;
}

void Link::restartSession() {
    {
        std::lock_guard lock(queue_mutex_);
        need_handshake_ = config_.safelink && config_.radio.ack_enable;
    }
    std::lock_guard lock(state_mutex_);
    stats_.consecutive_failures = 0;
}

bool Link::connect() {
    if (!config_.radio.ack_enable) {
        // Broadcast: nobody answers, so there is nothing to wait for.
        setState(LinkState::Connected, "broadcasting (no ack)");
        return true;
    }
    setState(LinkState::Connecting, "connecting");
    const unsigned attempts = std::max(1u, config_.safelink_attempts);
    for (unsigned i = 0; i < attempts; ++i) {
        const TransferReport r = transferOnce(true);
        if (r.error == DongleError::Disconnected) {
            return false;
        }
        if (state() == LinkState::Connected && !need_handshake_) {
            return true;
        }
    }
    return false;
}

bool Link::safelinkActive() const {
    std::lock_guard lock(queue_mutex_);
    return safelink_on_;
}

bool Link::send(const ns::crtp::Packet& packet, Priority priority) {
    return sendLatest(packet, 0, priority);
}

bool Link::sendLatest(const ns::crtp::Packet& packet, uint32_t key, Priority priority) {
    if (!packet.sizeValid() || static_cast<std::size_t>(priority) >= kPriorityCount) {
        return false;
    }
    const auto now = dongle_.now();
    {
        std::lock_guard lock(queue_mutex_);
        if (key != 0) {
            for (auto& q : queues_) {
                for (auto& o : q) {
                    if (o.key == key) {
                        o.packet = packet;
                        o.queued_at = now;
                        return true;
                    }
                }
            }
        }
        auto& q = queues_[static_cast<std::size_t>(priority)];
        if (q.size() < config_.queue_capacity) {
            q.push_back(Outgoing{packet, key, priority, now, false});
            return true;
        }
    }
    std::lock_guard lock(state_mutex_);
    ++stats_.queue_rejected;
    return false;
}

void Link::clearQueue() {
    std::lock_guard lock(queue_mutex_);
    for (auto& q : queues_) {
        q.clear();
    }
}

std::size_t Link::queued() const {
    std::lock_guard lock(queue_mutex_);
    std::size_t n = 0;
    for (const auto& q : queues_) {
        n += q.size();
    }
    return n;
}

bool Link::hasPending() const {
    std::lock_guard lock(queue_mutex_);
    if (in_flight_ || need_handshake_) {
        return true;
    }
    for (const auto& q : queues_) {
        if (!q.empty()) {
            return true;
        }
    }
    return false;
}

std::optional<Link::Outgoing> Link::takeNextLocked() {
    for (auto& q : queues_) {
        if (!q.empty()) {
            Outgoing o = q.front();
            q.pop_front();
            return o;
        }
    }
    return std::nullopt;
}

AirPacket Link::stamp(const Outgoing& o) const {
    AirPacket a;
    if (o.poll) {
        a = Dongle::nullProbe();
    } else {
        a = AirPacket::fromCrtp(o.packet);
    }
    if (safelink_on_) {
        a.bytes[0] = static_cast<uint8_t>((a.bytes[0] & 0xF3) | up_ << 3 | down_ << 2);
    }
    return a;
}

namespace {

// Streams of setpoints: legacy RPYT, generic setpoints and packed setpoints. Meta commands (port 7
// ch 1, notify-setpoint-stop) are one-shot requests and must survive.
bool isSetpoint(const ns::crtp::Packet& p) {
    return p.port() == ns::crtp::Port::Setpoint ||
           (p.port() == ns::crtp::Port::SetpointGeneric && p.channel() != 1);
}

}  // namespace

void Link::dropStaleSetpointsLocked(std::chrono::nanoseconds now) {
    uint64_t dropped = 0;
    for (auto& q : queues_) {
        const auto n = q.size();
        std::erase_if(q, [&](const Outgoing& o) {
            return isSetpoint(o.packet) && now - o.queued_at >= config_.setpoint_max_age;
        });
        dropped += n - q.size();
    }
    if (dropped > 0) {
        std::lock_guard lock(state_mutex_);
        stats_.stale_setpoints_dropped += dropped;
    }
}

Link::TransferReport Link::transferSafelinkHandshake() {
    // Safelink enable: the vehicle echoes FF 05 01 and resets its sequence bits.
    TransferReport report;
    report.sent = true;
    const SendResult r = dongle_.transfer(config_.radio, safelinkEnablePacket());
    report.error = r.error;
    if (!r.ok()) {
        noteFailure(r.error);
        return report;
    }
    recordTransfer(r, config_.radio.arc);
    report.acked = r.acked;
    if (!r.acked) {
        noteFailure(DongleError::None);
        return report;
    }
    restartSequence(isSafelinkEcho(r.ack));  // no echo: firmware without Safelink
    noteAck(safelinkActive() ? "connected (safelink)" : "connected (no safelink)");
    return report;
}

void Link::restartSequence(bool safelink_echoed) {
    std::lock_guard lock(queue_mutex_);
    need_handshake_ = false;
    safelink_on_ = safelink_echoed;
    up_ = 0;
    down_ = 0;
    // Both sides start over, so a packet that never got its ack may be stamped afresh.
    if (in_flight_) {
        if (!in_flight_->poll) {
            queues_[static_cast<std::size_t>(in_flight_->priority)].push_front(*in_flight_);
        }
        in_flight_.reset();
    }
    dropStaleSetpointsLocked(dongle_.now());
}

std::optional<Link::PendingTransfer> Link::takePendingTransfer(bool poll_if_idle) {
    const auto now = dongle_.now();
    const bool lost = state() == LinkState::Lost;
    std::lock_guard lock(queue_mutex_);
    if (lost) {
        // Probing a lost vehicle (without Safelink there is no handshake to do it at).
        dropStaleSetpointsLocked(now);
    }
    PendingTransfer pending;
    if (in_flight_) {
        pending.outgoing = *in_flight_;
        pending.from_flight = true;
    } else if (auto next = takeNextLocked()) {
        pending.outgoing = *next;
    } else if (config_.autoping && poll_if_idle) {
        pending.outgoing.poll = true;
        pending.outgoing.queued_at = now;
    } else {
        return std::nullopt;
    }
    pending.air = stamp(pending.outgoing);
    return pending;
}

void Link::noteTransferAcked(const PendingTransfer& pending, bool acked) {
    {
        std::lock_guard lock(queue_mutex_);
        if (pending.from_flight) {
            in_flight_.reset();
        }
        if (safelink_on_ && acked) {
            up_ ^= 1;
        }
    }
    {
        std::lock_guard lock(state_mutex_);
        if (!pending.outgoing.poll) {
            ++stats_.packets_sent;
            const double lat_s =
                std::chrono::duration<double>(dongle_.now() - pending.outgoing.queued_at).count();
            // The first packet seeds the average; after that an EWMA follows the recent latency.
            stats_.latency_s = stats_.packets_sent == 1
                                   ? lat_s
                                   : stats_.latency_s + kLatencyEwma * (lat_s - stats_.latency_s);
        } else {
            ++stats_.polls;
        }
        stats_.consecutive_failures = 0;
        stats_.last_ack = dongle_.now();
    }
    if (state() != LinkState::Connected) {
        setState(LinkState::Connected, "acked");
    }
}

void Link::requeueUnacked(const Outgoing& o) {
    // The packet must go out again. With Safelink exactly as it was (same sequence bit), so a copy
    // the vehicle did get is recognised as a duplicate. Without it, back to the front of its queue
    // so a more urgent packet may overtake it.
    std::lock_guard lock(queue_mutex_);
    if (safelink_on_) {
        in_flight_ = o;
    } else if (!o.poll) {
        queues_[static_cast<std::size_t>(o.priority)].push_front(o);
    }
}

Link::TransferReport Link::transferOnce(bool poll_if_idle) {
    if (need_handshake_) {
        return transferSafelinkHandshake();
    }
    const std::optional<PendingTransfer> pending = takePendingTransfer(poll_if_idle);
    if (!pending) {
        return {};
    }
    TransferReport report;
    report.sent = true;
    report.poll = pending->outgoing.poll;
    const SendResult r = dongle_.transfer(config_.radio, pending->air);
    report.error = r.error;
    if (r.ok()) {
        recordTransfer(r, config_.radio.arc);
    }
    // A broadcast (no ack requested) counts as delivered once it is on the air.
    if (r.ok() && (r.acked || !r.ack_requested)) {
        report.acked = r.acked;
        report.delivered = !pending->outgoing.poll;
        noteTransferAcked(*pending, r.acked);
        report.received = !r.ack.empty();
        report.downlink_data = handleAck(r.ack);
        return report;
    }
    // Not acked (or USB error).
    requeueUnacked(pending->outgoing);
    noteFailure(r.error);
    return report;
}

void Link::recordTransfer(const SendResult& r, unsigned arc) {
    std::lock_guard lock(state_mutex_);
    ++stats_.transfers;
    if (!r.ack_requested) {
        return;
    }
    if (r.acked) {
        ++stats_.acked;
        stats_.radio_retries += r.retries;
    } else {
        ++stats_.failed;
    }
    window_.add(r.acked, r.acked ? r.retries : arc, arc);
}

void Link::noteAck(const char* reason) {
    {
        std::lock_guard lock(state_mutex_);
        stats_.consecutive_failures = 0;
        stats_.last_ack = dongle_.now();
    }
    setState(LinkState::Connected, reason);
}

void Link::noteFailure(DongleError e) {
    std::string reason;
    {
        std::lock_guard lock(state_mutex_);
        ++stats_.consecutive_failures;
        const auto silence = dongle_.now() - stats_.last_ack;
        if (e == DongleError::Disconnected) {
            reason = "dongle disconnected";
        } else if (stats_.consecutive_failures >= config_.lost_after_failures) {
            reason = std::to_string(stats_.consecutive_failures) + " consecutive transfers failed";
            if (e != DongleError::None) {
                reason += std::string(" (") + toString(e) + ")";
            }
        } else if (config_.lost_after_silence.count() > 0 && stats_.last_ack.count() > 0 &&
                   silence > config_.lost_after_silence) {
            reason = "no ack for " +
                     std::to_string(std::chrono::duration<double>(silence).count()) + " s";
        }
    }
    if (!reason.empty() && state() != LinkState::Lost) {
        {
            std::lock_guard lock(queue_mutex_);
            // The vehicle may reboot or time out its side; start Safelink over when it answers.
            if (config_.safelink && config_.radio.ack_enable) {
                need_handshake_ = true;
            }
        }
        setState(LinkState::Lost, reason);
    }
}

bool Link::handleAck(const AirPacket& ack) {
    if (ack.empty()) {
        std::lock_guard lock(state_mutex_);
        ++stats_.empty_acks;
        return false;
    }
    {
        std::lock_guard lock(queue_mutex_);
        if (safelink_on_) {
            if (((ack.bytes[0] & 0x04) != 0) != (down_ != 0)) {
                std::lock_guard slock(state_mutex_);
                ++stats_.duplicates_dropped;
                return false;
            }
            down_ ^= 1;
        }
    }
    auto p = ack.toCrtp();
    if (!p) {
        return false;
    }
    // Safelink bits are link business, not the client's.
    p->setLinkBits(ns::crtp::kLinkBitsVehicle);
    if (p->isNull()) {
        {
            std::lock_guard lock(state_mutex_);
            ++stats_.empty_acks;
        }
        if (config_.ackfilter) {
            return false;
        }
    }
    deliver(*p);
    return true;
}

void Link::deliver(const ns::crtp::Packet& p) {
    {
        std::lock_guard lock(state_mutex_);
        ++stats_.packets_received;
    }
    std::function<void(const ns::crtp::Packet&)> handler;
    {
        std::lock_guard lock(rx_mutex_);
        handler = rx_handler_;
        if (!handler) {
            if (rx_.size() >= config_.receive_capacity) {
                rx_.pop_front();  // the client is not reading: keep the newest
            }
            rx_.push_back(p);
        }
    }
    if (handler) {
        handler(p);
    } else {
        rx_cv_.notify_one();
    }
}

void Link::setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) {
    std::lock_guard lock(rx_mutex_);
    rx_handler_ = std::move(handler);
}

std::optional<ns::crtp::Packet> Link::receive(std::chrono::milliseconds timeout) {
    std::unique_lock lock(rx_mutex_);
    if (!rx_cv_.wait_for(lock, timeout, [&] { return !rx_.empty(); })) {
        return std::nullopt;
    }
    ns::crtp::Packet p = rx_.front();
    rx_.pop_front();
    return p;
}

std::optional<ns::crtp::Packet> Link::tryReceive() {
    std::lock_guard lock(rx_mutex_);
    if (rx_.empty()) {
        return std::nullopt;
    }
    ns::crtp::Packet p = rx_.front();
    rx_.pop_front();
    return p;
}

void Link::setStateHandler(std::function<void(LinkState, const std::string&)> handler) {
    std::lock_guard lock(state_mutex_);
    state_handler_ = std::move(handler);
}

void Link::setState(LinkState s, const std::string& reason) {
    std::function<void(LinkState, const std::string&)> handler;
    {
        std::lock_guard lock(state_mutex_);
        if (state_ == s) {
            return;
        }
        state_ = s;
        reason_ = reason;
        handler = state_handler_;
    }
    if (handler) {
        handler(s, reason);
    }
}

LinkState Link::state() const {
    std::lock_guard lock(state_mutex_);
    return state_;
}

std::string Link::lastReason() const {
    std::lock_guard lock(state_mutex_);
    return reason_;
}

LinkStats Link::stats() const {
    std::lock_guard lock(state_mutex_);
    LinkStats s = stats_;
    s.ack_rate = window_.ackRate();
    s.link_quality_pct = window_.quality_pct();
    s.packet_loss = window_.packetLoss();
    s.mean_retries = window_.meanRetries();
    return s;
}

}  // namespace ns::radio
