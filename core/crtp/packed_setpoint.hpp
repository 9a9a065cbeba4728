#pragma once
// Port 7 channel 2: packed setpoints, a nanoswarm extension (not in bitcraze's firmware, which
// ignores this channel). Up to three vehicles' position + velocity setpoints in one broadcast, so
// a swarm's 50 Hz setpoint stream costs a third of the transfers of per-vehicle unicasts
// (docs/crtp.md, "Nanoswarm extensions"). Item (10 bytes, little endian): id u8 (low radio address
// byte, as in packed poses), x, y, z int16 mm, vx, vy, vz int8 in 20 mm/s steps (±2.54 m/s).
// The vehicle flies it like a full-state setpoint with yaw 0 and no acceleration feed-forward.
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/crtp/packet.hpp"

namespace ns::crtp {

inline constexpr uint8_t kPackedSetpointChannel = 2;
inline constexpr std::size_t kPackedSetpointItemBytes = 10;
inline constexpr std::size_t kMaxPackedSetpoints = 3;  // 3 × 10 = 30 bytes
inline constexpr float kPackedVelocityStep_m_s = 0.02f;
inline constexpr float kPackedVelocityMax_m_s = 127.0f * kPackedVelocityStep_m_s;

struct PackedSetpoint {
    uint8_t id = 0;
    std::array<float, 3> position_m{};
    std::array<float, 3> velocity_m_s{};
};
struct PackedSetpoints {
    uint8_t count = 0;
    std::array<PackedSetpoint, kMaxPackedSetpoints> items{};
};

// True when the setpoint survives packing: finite, position within ±32.767 m, every velocity
// component within ±2.54 m/s.
bool packedSetpointFits(const PackedSetpoint& s);
// nullopt: 0 or more than 3 items, an item that does not fit, or an id given twice.
std::optional<Packet> encodePackedSetpoints(std::span<const PackedSetpoint> items);
// Rejects wrong route, a length that is not 10, 20 or 30 bytes, and duplicate ids.
Decoded<PackedSetpoints> decodePackedSetpoints(const Packet& p);

}  // namespace ns::crtp
