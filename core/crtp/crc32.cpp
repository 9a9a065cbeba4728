#include "core/crtp/crc32.hpp"

#include <array>

namespace ns::crtp {
namespace {

constexpr std::array<uint32_t, 256> makeTable() {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
        uint32_t c = i;
        for (int k = 0; k < 8; ++k) {
            c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
        }
        t[i] = c;
    }
    return t;
}

constexpr std::array<uint32_t, 256> kTable = makeTable();

uint32_t updateByte(uint32_t state, uint8_t b) {
    return kTable[(state ^ b) & 0xFFu] ^ (state >> 8);
}

}  // namespace

uint32_t crc32Update(uint32_t state, std::span<const uint8_t> bytes) {
    for (uint8_t b : bytes) {
        state = updateByte(state, b);
    }
    return state;
}

uint32_t crc32(std::span<const uint8_t> bytes) {
    return crc32Final(crc32Update(kCrc32Init, bytes));
}

uint32_t tocCrcAppend(uint32_t crc, uint8_t type, std::string_view name) {
    uint32_t s = kCrc32Init;
    for (int i = 0; i < 4; ++i) {
        s = updateByte(s, static_cast<uint8_t>(crc >> (8 * i)));
    }
    s = updateByte(s, type);
    for (char c : name) {
        s = updateByte(s, static_cast<uint8_t>(c));
    }
    return crc32Final(s);
}

}  // namespace ns::crtp
