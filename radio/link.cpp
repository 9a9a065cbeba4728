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
    : dongle_(dongle), config_(std::move(config)), window_(config_.statsWindow) {
    needHandshake_ = config_.safelink && config_.radio.ackEnable;
}

bool Link::connect() {
    if (!config_.radio.ackEnable) {
        // Broadcast: nobody answers, so there is nothing to wait for.
        setState(LinkState::Connected, "broadcasting (no ack)");
        return true;
    }
    setState(LinkState::Connecting, "connecting");
    const unsigned attempts = std::max(1u, config_.safelinkAttempts);
    for (unsigned i = 0; i < attempts; ++i) {
        const TransferReport r = transferOnce(true);
        if (r.error == DongleError::Disconnected) {
            return false;
        }
        if (state() == LinkState::Connected && !needHandshake_) {
            return true;
        }
    }
    return false;
}

bool Link::safelinkActive() const {
    std::lock_guard lock(queueMutex_);
    return safelinkOn_;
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
        std::lock_guard lock(queueMutex_);
        if (key != 0) {
            for (auto& q : queues_) {
                for (auto& o : q) {
                    if (o.key == key) {
                        o.packet = packet;
                        o.queuedAt = now;
                        return true;
                    }
                }
            }
        }
        auto& q = queues_[static_cast<std::size_t>(priority)];
        if (q.size() < config_.queueCapacity) {
            q.push_back(Outgoing{packet, key, priority, now, false});
            return true;
        }
    }
    std::lock_guard lock(stateMutex_);
    ++stats_.queueRejected;
    return false;
}

void Link::clearQueue() {
    std::lock_guard lock(queueMutex_);
    for (auto& q : queues_) {
        q.clear();
    }
}

std::size_t Link::queued() const {
    std::lock_guard lock(queueMutex_);
    std::size_t n = 0;
    for (const auto& q : queues_) {
        n += q.size();
    }
    return n;
}

bool Link::hasPending() const {
    std::lock_guard lock(queueMutex_);
    if (inFlight_ || needHandshake_) {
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
    if (safelinkOn_) {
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
            return isSetpoint(o.packet) && now - o.queuedAt >= config_.setpointMaxAge;
        });
        dropped += n - q.size();
    }
    if (dropped > 0) {
        std::lock_guard lock(stateMutex_);
        stats_.staleSetpointsDropped += dropped;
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
    std::lock_guard lock(queueMutex_);
    needHandshake_ = false;
    safelinkOn_ = safelink_echoed;
    up_ = 0;
    down_ = 0;
    // Both sides start over, so a packet that never got its ack may be stamped afresh.
    if (inFlight_) {
        if (!inFlight_->poll) {
            queues_[static_cast<std::size_t>(inFlight_->priority)].push_front(*inFlight_);
        }
        inFlight_.reset();
    }
    dropStaleSetpointsLocked(dongle_.now());
}

std::optional<Link::PendingTransfer> Link::takePendingTransfer(bool poll_if_idle) {
    const auto now = dongle_.now();
    const bool lost = state() == LinkState::Lost;
    std::lock_guard lock(queueMutex_);
    if (lost) {
        // Probing a lost vehicle (without Safelink there is no handshake to do it at).
        dropStaleSetpointsLocked(now);
    }
    PendingTransfer pending;
    if (inFlight_) {
        pending.outgoing = *inFlight_;
        pending.fromFlight = true;
    } else if (auto next = takeNextLocked()) {
        pending.outgoing = *next;
    } else if (config_.autoping && poll_if_idle) {
        pending.outgoing.poll = true;
        pending.outgoing.queuedAt = now;
    } else {
        return std::nullopt;
    }
    pending.air = stamp(pending.outgoing);
    return pending;
}

void Link::noteTransferAcked(const PendingTransfer& pending, bool acked) {
    {
        std::lock_guard lock(queueMutex_);
        if (pending.fromFlight) {
            inFlight_.reset();
        }
        if (safelinkOn_ && acked) {
            up_ ^= 1;
        }
    }
    {
        std::lock_guard lock(stateMutex_);
        if (!pending.outgoing.poll) {
            ++stats_.packetsSent;
            const double lat_s =
                std::chrono::duration<double>(dongle_.now() - pending.outgoing.queuedAt).count();
            // The first packet seeds the average; after that an EWMA follows the recent latency.
            stats_.latency_s = stats_.packetsSent == 1
                                   ? lat_s
                                   : stats_.latency_s + kLatencyEwma * (lat_s - stats_.latency_s);
        } else {
            ++stats_.polls;
        }
        stats_.consecutiveFailures = 0;
        stats_.lastAck = dongle_.now();
    }
    if (state() != LinkState::Connected) {
        setState(LinkState::Connected, "acked");
    }
}

void Link::requeueUnacked(const Outgoing& o) {
    // The packet must go out again. With Safelink exactly as it was (same sequence bit), so a copy
    // the vehicle did get is recognised as a duplicate. Without it, back to the front of its queue
    // so a more urgent packet may overtake it.
    std::lock_guard lock(queueMutex_);
    if (safelinkOn_) {
        inFlight_ = o;
    } else if (!o.poll) {
        queues_[static_cast<std::size_t>(o.priority)].push_front(o);
    }
}

Link::TransferReport Link::transferOnce(bool poll_if_idle) {
    if (needHandshake_) {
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
    if (r.ok() && (r.acked || !r.ackRequested)) {
        report.acked = r.acked;
        report.delivered = !pending->outgoing.poll;
        noteTransferAcked(*pending, r.acked);
        report.received = !r.ack.empty();
        report.downlinkData = handleAck(r.ack);
        return report;
    }
    // Not acked (or USB error).
    requeueUnacked(pending->outgoing);
    noteFailure(r.error);
    return report;
}

void Link::recordTransfer(const SendResult& r, unsigned arc) {
    std::lock_guard lock(stateMutex_);
    ++stats_.transfers;
    if (!r.ackRequested) {
        return;
    }
    if (r.acked) {
        ++stats_.acked;
        stats_.radioRetries += r.retries;
    } else {
        ++stats_.failed;
    }
    window_.add(r.acked, r.acked ? r.retries : arc, arc);
}

void Link::noteAck(const char* reason) {
    {
        std::lock_guard lock(stateMutex_);
        stats_.consecutiveFailures = 0;
        stats_.lastAck = dongle_.now();
    }
    setState(LinkState::Connected, reason);
}

void Link::noteFailure(DongleError e) {
    std::string reason;
    {
        std::lock_guard lock(stateMutex_);
        ++stats_.consecutiveFailures;
        const auto silence = dongle_.now() - stats_.lastAck;
        if (e == DongleError::Disconnected) {
            reason = "dongle disconnected";
        } else if (stats_.consecutiveFailures >= config_.lostAfterFailures) {
            reason = std::to_string(stats_.consecutiveFailures) + " consecutive transfers failed";
            if (e != DongleError::None) {
                reason += std::string(" (") + toString(e) + ")";
            }
        } else if (config_.lostAfterSilence.count() > 0 && stats_.lastAck.count() > 0 &&
                   silence > config_.lostAfterSilence) {
            reason = "no ack for " +
                     std::to_string(std::chrono::duration<double>(silence).count()) + " s";
        }
    }
    if (!reason.empty() && state() != LinkState::Lost) {
        {
            std::lock_guard lock(queueMutex_);
            // The vehicle may reboot or time out its side; start Safelink over when it answers.
            if (config_.safelink && config_.radio.ackEnable) {
                needHandshake_ = true;
            }
        }
        setState(LinkState::Lost, reason);
    }
}

bool Link::handleAck(const AirPacket& ack) {
    if (ack.empty()) {
        std::lock_guard lock(stateMutex_);
        ++stats_.emptyAcks;
        return false;
    }
    {
        std::lock_guard lock(queueMutex_);
        if (safelinkOn_) {
            if (((ack.bytes[0] & 0x04) != 0) != (down_ != 0)) {
                std::lock_guard slock(stateMutex_);
                ++stats_.duplicatesDropped;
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
            std::lock_guard lock(stateMutex_);
            ++stats_.emptyAcks;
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
        std::lock_guard lock(stateMutex_);
        ++stats_.packetsReceived;
    }
    std::function<void(const ns::crtp::Packet&)> handler;
    {
        std::lock_guard lock(rxMutex_);
        handler = rxHandler_;
        if (!handler) {
            if (rx_.size() >= config_.receiveCapacity) {
                rx_.pop_front();  // the client is not reading: keep the newest
            }
            rx_.push_back(p);
        }
    }
    if (handler) {
        handler(p);
    } else {
        rxCv_.notify_one();
    }
}

void Link::setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) {
    std::lock_guard lock(rxMutex_);
    rxHandler_ = std::move(handler);
}

std::optional<ns::crtp::Packet> Link::receive(std::chrono::milliseconds timeout) {
    std::unique_lock lock(rxMutex_);
    if (!rxCv_.wait_for(lock, timeout, [&] { return !rx_.empty(); })) {
        return std::nullopt;
    }
    ns::crtp::Packet p = rx_.front();
    rx_.pop_front();
    return p;
}

std::optional<ns::crtp::Packet> Link::tryReceive() {
    std::lock_guard lock(rxMutex_);
    if (rx_.empty()) {
        return std::nullopt;
    }
    ns::crtp::Packet p = rx_.front();
    rx_.pop_front();
    return p;
}

void Link::setStateHandler(std::function<void(LinkState, const std::string&)> handler) {
    std::lock_guard lock(stateMutex_);
    stateHandler_ = std::move(handler);
}

void Link::setState(LinkState s, const std::string& reason) {
    std::function<void(LinkState, const std::string&)> handler;
    {
        std::lock_guard lock(stateMutex_);
        if (state_ == s) {
            return;
        }
        state_ = s;
        reason_ = reason;
        handler = stateHandler_;
    }
    if (handler) {
        handler(s, reason);
    }
}

LinkState Link::state() const {
    std::lock_guard lock(stateMutex_);
    return state_;
}

std::string Link::lastReason() const {
    std::lock_guard lock(stateMutex_);
    return reason_;
}

LinkStats Link::stats() const {
    std::lock_guard lock(stateMutex_);
    LinkStats s = stats_;
    s.ackRate = window_.ackRate();
    s.linkQuality_pct = window_.quality_pct();
    s.packetLoss = window_.packetLoss();
    s.meanRetries = window_.meanRetries();
    return s;
}

}  // namespace ns::radio
