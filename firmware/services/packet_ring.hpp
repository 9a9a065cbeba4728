#pragma once
// A fixed-capacity FIFO of CRTP packets: the vehicle's outbound queue that the link layer drains
// (radio ack payloads, UDP datagrams). No heap; a full ring refuses instead of overwriting, so the
// caller decides what to drop (the stock firmware drops log data when its TX queue is full).
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/crtp/packet.hpp"

namespace ns::fw {

template <std::size_t N>
class PacketRing {
public:
    static constexpr std::size_t kCapacity = N;

    bool push(const crtp::Packet& p) {
        if (count_ == N || !p.sizeValid()) {
            ++dropped_;
            return false;
        }
        ring_[(head_ + count_) % N] = p;
        ++count_;
        return true;
    }
    bool pop(crtp::Packet& out) {
        if (count_ == 0) {
            return false;
        }
        out = ring_[head_];
        head_ = (head_ + 1) % N;
        --count_;
        return true;
    }
    const crtp::Packet* front() const { return count_ == 0 ? nullptr : &ring_[head_]; }
    void clear() { head_ = count_ = 0; }
    std::size_t size() const { return count_; }
    std::size_t space() const { return N - count_; }
    bool empty() const { return count_ == 0; }
    std::uint32_t dropped() const { return dropped_; }

private:
    std::array<crtp::Packet, N> ring_{};
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    std::uint32_t dropped_ = 0;
};

// The vehicle's one TX queue (the stock firmware's is a single queue too, ordered per port).
inline constexpr std::size_t kOutboxCapacity = 96;
using Outbox = PacketRing<kOutboxCapacity>;

}  // namespace ns::fw
