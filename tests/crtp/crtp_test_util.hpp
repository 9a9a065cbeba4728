#pragma once
// Helpers shared by the CRTP tests: packets as plain byte vectors (header first) so expected
// layouts can be written straight from the reference tables.
#include <bit>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "core/crtp/packet.hpp"

namespace ns::crtp::test {

inline std::vector<uint8_t> wire(const Packet& p) {
    std::vector<uint8_t> out{p.header};
    for (uint8_t b : p.payload()) {
        out.push_back(b);
    }
    return out;
}

inline Packet fromWire(std::initializer_list<uint8_t> bytes) {
    Packet p;
    auto it = bytes.begin();
    p.header = *it++;
    for (; it != bytes.end(); ++it) {
        p.data[p.size++] = *it;
    }
    return p;
}

inline Packet truncated(Packet p, uint8_t size) {
    p.size = size;
    return p;
}

inline Packet extended(Packet p, uint8_t extra = 0) {
    if (p.size < kMaxPayload) {
        p.data[p.size++] = extra;
    }
    return p;
}

inline Packet withHeader(Packet p, uint8_t header) {
    p.header = header;
    return p;
}

// Overwrites 4 bytes at `offset` with a float's bits (to plant NaN/inf into a valid packet).
inline Packet withFloatAt(Packet p, std::size_t offset, float v) {
    const auto bits = std::bit_cast<uint32_t>(v);
    for (int i = 0; i < 4; ++i) {
        p.data[offset + i] = static_cast<uint8_t>(bits >> (8 * i));
    }
    return p;
}

}  // namespace ns::crtp::test
