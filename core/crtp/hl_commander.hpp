#pragma once
// Port 8 channel 0: the high-level commander (docs/crtp.md, docs/protocol.md). Payload =
// [command][fields] with the exact packed sizes listed there. Every command is answered by the
// vehicle with [first three request bytes, result]. A command applies when its group mask is 0 or
// shares a bit with the vehicle's param hlCommander.groupmask.
#include <cstdint>

#include "core/crtp/packet.hpp"

namespace ns::crtp {

enum class HlCommand : uint8_t {
    SetGroupMask = 0,  // deprecated (param instead), still handled
    Takeoff = 1,       // deprecated, still sent by crazyflie_cpp / Crazyswarm
    Land = 2,          // deprecated, idem
    Stop = 3,
    GoTo = 4,             // deprecated; cflib < proto 8 and crazyflie_cpp
    StartTrajectory = 5,  // deprecated
    DefineTrajectory = 6,
    Takeoff2 = 7,
    Land2 = 8,
    TakeoffWithVelocity = 9,
    LandWithVelocity = 10,
    Spiral = 11,
    GoTo2 = 12,
    StartTrajectory2 = 13,
};

constexpr bool hlGroupMaskApplies(uint8_t command_mask, uint8_t vehicle_mask) {
    return command_mask == 0 || (command_mask & vehicle_mask) != 0;
}

// nullopt unless a port-8 channel-0 packet with a known command byte.
std::optional<HlCommand> hlCommandOf(const Packet& p);
// The group mask of any command that has one (all but DefineTrajectory).
std::optional<uint8_t> hlGroupMaskOf(const Packet& p);

// Decoders reject non-finite numbers and negative durations / non-positive time scales.

struct HlGroupMask {
    uint8_t group_mask = 0;
};
Packet encodeHlSetGroupMask(const HlGroupMask& m);
Decoded<HlGroupMask> decodeHlSetGroupMask(const Packet& p);
Packet encodeHlStop(const HlGroupMask& m);
Decoded<HlGroupMask> decodeHlStop(const Packet& p);

// Commands 1 / 2 (9 bytes).
struct HlTakeoffLand {
    uint8_t group_mask = 0;
    float height_m = 0.0f;  // absolute
    float duration_s = 0.0f;
};
Packet encodeHlTakeoff(const HlTakeoffLand& m);
Decoded<HlTakeoffLand> decodeHlTakeoff(const Packet& p);
Packet encodeHlLand(const HlTakeoffLand& m);
Decoded<HlTakeoffLand> decodeHlLand(const Packet& p);

// Commands 7 / 8 (14 bytes), cflib's default.
struct HlTakeoffLand2 {
    uint8_t group_mask = 0;
    float height_m = 0.0f;  // absolute
    float yaw_rad = 0.0f;
    bool use_current_yaw = false;
    float duration_s = 0.0f;
};
Packet encodeHlTakeoff2(const HlTakeoffLand2& m);
Decoded<HlTakeoffLand2> decodeHlTakeoff2(const Packet& p);
Packet encodeHlLand2(const HlTakeoffLand2& m);
Decoded<HlTakeoffLand2> decodeHlLand2(const Packet& p);

// Commands 9 / 10 (15 bytes).
struct HlTakeoffLandVelocity {
    uint8_t group_mask = 0;
    float height_m = 0.0f;
    bool height_is_relative = false;  // takeoff: up positive; land: down positive
    float yaw_rad = 0.0f;
    bool use_current_yaw = false;
    float velocity_m_s = 0.0f;  // ≤ 0: hlCommander.vtoff / vland
};
Packet encodeHlTakeoffWithVelocity(const HlTakeoffLandVelocity& m);
Decoded<HlTakeoffLandVelocity> decodeHlTakeoffWithVelocity(const Packet& p);
Packet encodeHlLandWithVelocity(const HlTakeoffLandVelocity& m);
Decoded<HlTakeoffLandVelocity> decodeHlLandWithVelocity(const Packet& p);

// Commands 4 (22 bytes, no `linear`) / 12 (23 bytes).
struct HlGoTo {
    uint8_t group_mask = 0;
    bool relative = false;
    bool linear = false;  // GO_TO_2 only
    float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
    float yaw_rad = 0.0f;
    float duration_s = 0.0f;
};
Packet encodeHlGoTo(const HlGoTo& m);
Decoded<HlGoTo> decodeHlGoTo(const Packet& p);
Packet encodeHlGoTo2(const HlGoTo& m);
Decoded<HlGoTo> decodeHlGoTo2(const Packet& p);

// Command 11 (23 bytes, proto ≥ 8).
struct HlSpiral {
    uint8_t group_mask = 0;
    bool sideways = false;
    bool clockwise = false;
    float phi_rad = 0.0f;
    float r0_m = 0.0f, rf_m = 0.0f, dz_m = 0.0f;
    float duration_s = 0.0f;
};
Packet encodeHlSpiral(const HlSpiral& m);
Decoded<HlSpiral> decodeHlSpiral(const Packet& p);

// Commands 5 (8 bytes: relative, reversed, id, timescale) / 13 (9 bytes, separate yaw flag).
struct HlStartTrajectory {
    uint8_t group_mask = 0;
    bool relative_position = false;
    bool relative_yaw = false;  // START_TRAJECTORY_2 only
    bool reversed = false;
    uint8_t trajectory_id = 0;
    float time_scale = 1.0f;  // > 1 slower
};
Packet encodeHlStartTrajectory(const HlStartTrajectory& m);
Decoded<HlStartTrajectory> decodeHlStartTrajectory(const Packet& p);
Packet encodeHlStartTrajectory2(const HlStartTrajectory& m);
Decoded<HlStartTrajectory> decodeHlStartTrajectory2(const Packet& p);

// Command 6 (8 bytes).
struct HlDefineTrajectory {
    uint8_t trajectory_id = 0;
    uint8_t location = 1;  // 1 = trajectory memory
    uint8_t type = 0;      // 0 poly4d, 1 poly4d compressed
    uint32_t offset = 0;
    uint8_t n_pieces = 0;
};
Packet encodeHlDefineTrajectory(const HlDefineTrajectory& m);
Decoded<HlDefineTrajectory> decodeHlDefineTrajectory(const Packet& p);

struct HlReply {
    uint8_t command = 0;
    uint8_t echo1 = 0, echo2 = 0;  // request bytes 1 and 2 (0 where the request was shorter)
    uint8_t result = 0;            // 0, EBUSY (16), ENOEXEC (8) or a planner error
};
Packet encodeHlReply(const Packet& request, uint8_t result);
Decoded<HlReply> decodeHlReply(const Packet& p);

}  // namespace ns::crtp
