#pragma once
// CRC-32 as the Crazyflie firmware computes it for its param and log TOCs (src/utils/src/crc32.c):
// the common reflected CRC-32 (poly 0xEDB88320, init 0xFFFFFFFF, final XOR 0xFFFFFFFF), whose
// check value over "123456789" is 0xCBF43926.
#include <cstdint>
#include <span>
#include <string_view>

namespace ns::crtp {

inline constexpr uint32_t kCrc32Init = 0xFFFFFFFFu;

// Incremental form: state = crc32Update(kCrc32Init, ...) ... ; crc = crc32Final(state).
uint32_t crc32Update(uint32_t state, std::span<const uint8_t> bytes);
constexpr uint32_t crc32Final(uint32_t state) {
    return state ^ 0xFFFFFFFFu;
}
uint32_t crc32(std::span<const uint8_t> bytes);

// One step of the TOC CRC chain (FW param_logic.c / log.c): start with 0, and for every table
// entry in order, group start/end markers included, crc = CRC32(crc as 4 LE bytes, type byte,
// name bytes without NUL). `type` is the full type byte as stored (group flags included).
uint32_t tocCrcAppend(uint32_t crc, uint8_t type, std::string_view name);

}  // namespace ns::crtp
