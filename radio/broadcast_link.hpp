#pragma once
// Broadcasts on one channel (radiobroadcast://, address 0xFFE7E7E7E7, no ack, no Safelink): every
// vehicle on the channel receives, none answers. Packets can be queued with a repeat count, as
// Crazyswarm repeats safety/high-level broadcasts 15 times (docs/crtp.md, docs/protocol.md);
// repeats of different packets are interleaved so a burst of interference does not take out all
// copies of one. Two queued packets of equal size go out in one USB transfer where the dongle
// allows.
#include <deque>
#include <mutex>

#include "core/crtp/packet.hpp"
#include "radio/dongle.hpp"
#include "radio/uri.hpp"

namespace ns::radio {

struct BroadcastStats {
    uint64_t usb_transfers = 0;
    uint64_t packets = 0;  // air packets, repeats included
    uint64_t errors = 0;
    uint64_t queue_rejected = 0;
};

class BroadcastLink {
public:
    // `settings` gives channel and rate; address and ack are forced to broadcast.
    BroadcastLink(Dongle& dongle, RadioSettings settings, std::size_t queue_capacity = 128);
    static RadioSettings settingsFor(const Uri& uri);

    // Queue `repeats` copies. False if the queue is full or the packet malformed.
    bool send(const ns::crtp::Packet& packet, unsigned repeats = 1);
    // Same, but replaces a queued packet with the same key (e.g. this frame's poses supersede
    // last frame's unsent ones). Key 0 = no replacement.
    bool sendLatest(const ns::crtp::Packet& packet, uint32_t key, unsigned repeats = 1);
    // Immediately, bypassing the queue.
    DongleError sendNow(const ns::crtp::Packet& packet);
    DongleError sendNowPair(const ns::crtp::Packet& first, const ns::crtp::Packet& second);

    // One USB transfer: the next copy, paired with another queued packet of the same size when
    // possible. False if nothing was queued.
    bool transferOnce();
    bool hasPending() const;
    std::size_t queued() const;  // copies still to send
    void clear();
    BroadcastStats stats() const;
    const RadioSettings& settings() const { return settings_; }

private:
    struct Entry {
        AirPacket air;
        uint32_t key = 0;
        unsigned remaining = 1;
    };
    Dongle& dongle_;
    RadioSettings settings_;
    std::size_t capacity_;
    mutable std::mutex mutex_;
    std::deque<Entry> queue_;
    BroadcastStats stats_;
};

}  // namespace ns::radio
