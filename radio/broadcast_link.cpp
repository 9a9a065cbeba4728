#include "radio/broadcast_link.hpp"

namespace ns::radio {

BroadcastLink::BroadcastLink(Dongle& dongle, RadioSettings settings, std::size_t queue_capacity)
    : dongle_(dongle), settings_(settings), capacity_(queue_capacity) {
    settings_.address = kBroadcastAddress;
    settings_.ack_enable = false;
    settings_.arc = 0;
}

RadioSettings BroadcastLink::settingsFor(const Uri& uri) {
    RadioSettings s = uri.radioSettings();
    s.address = kBroadcastAddress;
    s.ack_enable = false;
    s.arc = 0;
    return s;
}

bool BroadcastLink::send(const ns::crtp::Packet& packet, unsigned repeats) {
    return sendLatest(packet, 0, repeats);
}

bool BroadcastLink::sendLatest(const ns::crtp::Packet& packet, uint32_t key, unsigned repeats) {
    if (!packet.sizeValid() || repeats == 0) {
        return false;
    }
    std::lock_guard lock(mutex_);
    if (key != 0) {
        for (Entry& e : queue_) {
            if (e.key == key) {
                e.air = AirPacket::fromCrtp(packet);
                e.remaining = repeats;
                return true;
            }
        }
    }
    if (queue_.size() >= capacity_) {
        ++stats_.queue_rejected;
        return false;
    }
    queue_.push_back(Entry{AirPacket::fromCrtp(packet), key, repeats});
    return true;
}

DongleError BroadcastLink::sendNow(const ns::crtp::Packet& packet) {
    const DongleError e = dongle_.broadcast(settings_, AirPacket::fromCrtp(packet));
    std::lock_guard lock(mutex_);
    ++stats_.usb_transfers;
    if (e == DongleError::None) {
        ++stats_.packets;
    } else {
        ++stats_.errors;
    }
    return e;
}

DongleError BroadcastLink::sendNowPair(const ns::crtp::Packet& first,
                                       const ns::crtp::Packet& second) {
    const auto before = dongle_.info();
    const AirPacket a = AirPacket::fromCrtp(first);
    const AirPacket b = AirPacket::fromCrtp(second);
    const DongleError e = dongle_.broadcastPair(settings_, a, b);
    std::lock_guard lock(mutex_);
    const bool one = before.double_broadcast && !before.inline_settings && a.size == b.size &&
                     a.size > kMaxAirPayload / 2;
    stats_.usb_transfers += one ? 1 : 2;
    if (e == DongleError::None) {
        stats_.packets += 2;
    } else {
        ++stats_.errors;
    }
    return e;
}

bool BroadcastLink::transferOnce() {
    Entry first;
    std::optional<Entry> second;
    {
        std::lock_guard lock(mutex_);
        if (queue_.empty()) {
            return false;
        }
        first = queue_.front();
        queue_.pop_front();
        // A partner of the same size (the dongle splits a double transfer into equal halves).
        if (first.air.size > kMaxAirPayload / 2) {
            for (auto it = queue_.begin(); it != queue_.end(); ++it) {
                if (it->air.size == first.air.size) {
                    second = *it;
                    queue_.erase(it);
                    break;
                }
            }
        }
        // Remaining copies go to the back, interleaved with other packets' copies.
        for (Entry* e : {&first, second ? &*second : nullptr}) {
            if (e != nullptr && e->remaining > 1) {
                Entry again = *e;
                --again.remaining;
                queue_.push_back(again);
            }
        }
    }
    DongleError e;
    unsigned transfers = 1;
    if (second) {
        const auto inf = dongle_.info();
        transfers = inf.double_broadcast && !inf.inline_settings ? 1 : 2;
        e = dongle_.broadcastPair(settings_, first.air, second->air);
    } else {
        e = dongle_.broadcast(settings_, first.air);
    }
    std::lock_guard lock(mutex_);
    stats_.usb_transfers += transfers;
    if (e == DongleError::None) {
        stats_.packets += second ? 2 : 1;
    } else {
        ++stats_.errors;
    }
    return true;
}

bool BroadcastLink::hasPending() const {
    std::lock_guard lock(mutex_);
    return !queue_.empty();
}

std::size_t BroadcastLink::queued() const {
    std::lock_guard lock(mutex_);
    std::size_t n = 0;
    for (const Entry& e : queue_) {
        n += e.remaining;
    }
    return n;
}

void BroadcastLink::clear() {
    std::lock_guard lock(mutex_);
    queue_.clear();
}

BroadcastStats BroadcastLink::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

}  // namespace ns::radio
