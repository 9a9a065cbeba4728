#pragma once
// Shared by the libFuzzer targets: turn fuzz input into a packet aimed at one port, and check
// properties of what the decoders accept.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "core/crtp/packet.hpp"

namespace ns::crtp::fuzz {

// Input byte 0: link bits and channel (the port is forced, so no run is wasted on routing);
// the rest is the payload. Inputs longer than a packet reuse byte 1 as a raw size field, so
// corrupt sizes (> 30) are exercised too.
inline Packet packetFor(Port port, const uint8_t* data, std::size_t size) {
    Packet p;
    if (size == 0) {
        p.setHeader(port, 0, 0);
        return p;
    }
    p.header = static_cast<uint8_t>((static_cast<uint8_t>(port) << 4) | (data[0] & 0x0Fu));
    std::size_t n = size - 1;
    if (n > kMaxPayload) {
        p.size = data[1];
        n = kMaxPayload;
    } else {
        p.size = static_cast<uint8_t>(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        p.data[i] = data[1 + i];
    }
    return p;
}

inline void require(bool condition) {
    if (!condition) {
        std::abort();
    }
}

// An accepted packet had a sane size field.
template <class D>
bool accepted(const D& d, const Packet& p) {
    if (d.ok()) {
        require(p.size <= kMaxPayload);
    }
    return d.ok();
}

// Same payload bytes (re-encoding an accepted message must reproduce it).
inline bool samePayload(const Packet& a, const Packet& b) {
    if (a.size != b.size || a.port() != b.port() || a.channel() != b.channel()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size; ++i) {
        if (a.data[i] != b.data[i]) {
            return false;
        }
    }
    return true;
}

}  // namespace ns::crtp::fuzz
