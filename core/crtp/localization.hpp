#pragma once
// Port 6, localization (docs/crtp.md, docs/protocol.md): external position (ch 0), the generic
// channel (ch 1, [type][data]: external pose, packed poses, legacy emergency stop) and packed
// positions (ch 2). Packed items address a vehicle by the low byte of its radio address; positions
// are int16 millimetres (±32.767 m).
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/crtp/packet.hpp"
#include "core/crtp/quat_compress.hpp"

namespace ns::crtp {

enum class LocChannel : uint8_t { ExtPosition = 0, Generic = 1, ExtPositionPacked = 2 };

enum class LocGenericType : uint8_t {
    RangeStreamFloat = 0,
    RangeStreamFp16 = 1,
    LppShortPacket = 2,
    EmergencyStop = 3,          // deprecated: port 9 cmd 3
    EmergencyStopWatchdog = 4,  // deprecated: port 9 cmd 4
    CommGnssNmea = 6,
    CommGnssProprietary = 7,
    ExtPose = 8,
    ExtPosePacked = 9,
    LhAngleStream = 10,
    LhPersistData = 11,
    LhMatchedAngleStream = 12,
};

inline constexpr std::size_t kMaxPackedPositions = 4;  // 4 × 7 = 28 bytes
inline constexpr std::size_t kMaxPackedPoses = 2;      // 1 + 2 × 11 = 23 bytes

// Type byte of a channel-1 packet (any value, unknown ones included); nullopt if not ch 1.
std::optional<uint8_t> locGenericTypeOf(const Packet& p);

// The vehicle id used in packed items.
constexpr uint8_t packedIdFromAddress(uint64_t radio_address) {
    return static_cast<uint8_t>(radio_address & 0xFFu);
}

struct ExtPosition {
    float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
};
Packet encodeExtPosition(const ExtPosition& m);
Decoded<ExtPosition> decodeExtPosition(const Packet& p);  // rejects non-finite

struct ExtPose {
    float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
    WireQuat q;
};
Packet encodeExtPose(const ExtPose& m);
Decoded<ExtPose> decodeExtPose(const Packet& p);  // rejects non-finite, |‖q‖ − 1| > 0.1

struct PackedPosition {
    uint8_t id = 0;
    float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
};
struct PackedPositions {
    uint8_t count = 0;
    std::array<PackedPosition, kMaxPackedPositions> items{};
};
// nullopt: 0 or more than 4 items, or a coordinate that is not finite / beyond ±32.767 m.
std::optional<Packet> encodePackedPositions(std::span<const PackedPosition> items);
Decoded<PackedPositions> decodePackedPositions(const Packet& p);

struct PackedPose {
    uint8_t id = 0;
    float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
    WireQuat q;  // decoded: largest component non-negative (q or −q)
};
struct PackedPoses {
    uint8_t count = 0;
    std::array<PackedPose, kMaxPackedPoses> items{};
};
// nullopt: 0 or more than 2 items, a coordinate out of range, or an unusable quaternion.
std::optional<Packet> encodePackedPoses(std::span<const PackedPose> items);
Decoded<PackedPoses> decodePackedPoses(const Packet& p);

// Legacy e-stop paths, [3] and [4] on channel 1; still sent by crazyflie_cpp / Crazyswarm.
Packet encodeLocEmergencyStop();
Decoded<Empty> decodeLocEmergencyStop(const Packet& p);
Packet encodeLocEmergencyStopWatchdog();
Decoded<Empty> decodeLocEmergencyStopWatchdog(const Packet& p);

}  // namespace ns::crtp
