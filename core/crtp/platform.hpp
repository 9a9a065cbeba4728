#pragma once
// Port 13, platform (docs/crtp.md, docs/protocol.md): ch 0 platform commands, ch 1 version queries,
// ch 2 the app channel. Arming and crash recovery here are the deprecated paths (port 9 is the
// current one) that crazyflie_cpp / Crazyswarm still use.
#include <cstdint>
#include <string_view>

#include "core/crtp/packet.hpp"
#include "core/crtp/wire.hpp"

namespace ns::crtp {

enum class PlatformChannel : uint8_t { Command = 0, Version = 1, App = 2 };
enum class PlatformCommand : uint8_t {
    SetContinuousWave = 0,
    RequestArming = 1,
    RequestCrashRecovery = 2,
    UserNotification = 3,
};
enum class VersionCommand : uint8_t {
    GetProtocolVersion = 0,
    GetFirmwareVersion = 1,
    GetDeviceTypeName = 2,
};

using PlatformText = FixedString<kMaxPayload - 1>;

// --- ch 1: versions. Requests are the bare command byte. ---
Packet encodeVersionRequest(VersionCommand c);
Decoded<Empty> decodeVersionRequest(const Packet& p, VersionCommand c);
// [0, version int32 LE] — 5 bytes like the firmware (cflib reads byte 1 only).
Packet encodeProtocolVersionReply(int32_t version = kProtocolVersion);
Decoded<int32_t> decodeProtocolVersionReply(const Packet& p);
// [1 | 2, text] without NUL; text longer than 29 bytes is cut like the firmware's strncpy.
Packet encodeFirmwareVersionReply(std::string_view tag);
Decoded<PlatformText> decodeFirmwareVersionReply(const Packet& p);
Packet encodeDeviceTypeNameReply(std::string_view name);
Decoded<PlatformText> decodeDeviceTypeNameReply(const Packet& p);

// --- ch 0: commands ---
Packet encodePlatformArmRequest(bool arm);
Decoded<bool> decodePlatformArmRequest(const Packet& p);
Packet encodePlatformRecoverRequest();
Decoded<Empty> decodePlatformRecoverRequest(const Packet& p);
Packet encodeContinuousWave(bool enable);
Decoded<bool> decodeContinuousWave(const Packet& p);

// Arming reply [1, success, isArmed]; recovery reply [2, success, !isCrashed].
struct PlatformStatusReply {
    bool success = false;
    bool state = false;  // isArmed / recovered
};
Packet encodePlatformArmReply(const PlatformStatusReply& m);
Decoded<PlatformStatusReply> decodePlatformArmReply(const Packet& p);
Packet encodePlatformRecoverReply(const PlatformStatusReply& m);
Decoded<PlatformStatusReply> decodePlatformRecoverReply(const Packet& p);

// --- ch 2: app channel, raw bytes both ways ---
std::optional<Packet> encodeAppChannel(std::span<const uint8_t> data, bool from_vehicle);
Decoded<ByteBuffer<kMaxPayload>> decodeAppChannel(const Packet& p);

}  // namespace ns::crtp
