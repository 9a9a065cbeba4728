#pragma once
// Port 9, supervisor (docs/crtp.md, docs/protocol.md, protocol 12): ch 0 state queries, ch 1
// commands (arm, crash recovery, emergency stop, e-stop watchdog keep-alive). Replies set bit 7 of
// the command byte.
#include <cstdint>

#include "core/crtp/packet.hpp"

namespace ns::crtp {

enum class SupervisorChannel : uint8_t { Info = 0, Command = 1 };

enum class SupervisorCommand : uint8_t {
    Arm = 0x01,
    Recover = 0x02,
    EmergencyStop = 0x03,
    EmergencyStopWatchdog = 0x04,  // keep-alive; armed by the first one, then ≥ 1 per 1000 ms
};

enum class SupervisorQuery : uint8_t {
    CanBeArmed = 0x01,
    IsArmed = 0x02,
    IsAutoArmed = 0x03,
    CanFly = 0x04,
    IsFlying = 0x05,
    IsTumbled = 0x06,
    IsLocked = 0x07,
    IsCrashed = 0x08,
    HlControlActive = 0x09,
    HlTrajectoryFinished = 0x0A,
    HlControlDisabled = 0x0B,
    StateBitfield = 0x0C,
};

inline constexpr uint8_t kSupervisorResponse = 0x80;
inline constexpr uint32_t kEmergencyStopWatchdogTimeout_ms = 1000;

// State bits, also the log variable supervisor.info. Query n (1..0x0B) reports bit n − 1.
namespace supervisor_bits {
inline constexpr uint16_t kCanBeArmed = 1u << 0;
inline constexpr uint16_t kIsArmed = 1u << 1;
inline constexpr uint16_t kAutoArm = 1u << 2;
inline constexpr uint16_t kCanFly = 1u << 3;
inline constexpr uint16_t kIsFlying = 1u << 4;
inline constexpr uint16_t kIsTumbled = 1u << 5;
inline constexpr uint16_t kIsLocked = 1u << 6;
inline constexpr uint16_t kIsCrashed = 1u << 7;
inline constexpr uint16_t kHlControlActive = 1u << 8;
inline constexpr uint16_t kHlTrajectoryFinished = 1u << 9;
inline constexpr uint16_t kHlControlDisabled = 1u << 10;
inline constexpr uint16_t kDeckFault = 1u << 11;  // log only
}  // namespace supervisor_bits

// --- ch 0 ---
Packet encodeSupervisorQuery(SupervisorQuery q);
Decoded<SupervisorQuery> decodeSupervisorQuery(const Packet& p);
struct SupervisorQueryReply {
    SupervisorQuery query = SupervisorQuery::StateBitfield;
    uint16_t value = 0;  // 0/1 for single flags, the bitfield for StateBitfield
};
// Builds [q|0x80, flag u8] or [0x8C, bitfield u16]; a single flag is taken from `bitfield`.
Packet encodeSupervisorQueryReply(SupervisorQuery q, uint16_t bitfield);
Decoded<SupervisorQueryReply> decodeSupervisorQueryReply(const Packet& p);

// --- ch 1 ---
Packet encodeSupervisorArm(bool arm);
Decoded<bool> decodeSupervisorArm(const Packet& p);
Packet encodeSupervisorRecover();
Decoded<Empty> decodeSupervisorRecover(const Packet& p);
Packet encodeSupervisorEmergencyStop();
Decoded<Empty> decodeSupervisorEmergencyStop(const Packet& p);
Packet encodeSupervisorWatchdog();
Decoded<Empty> decodeSupervisorWatchdog(const Packet& p);

struct SupervisorCommandReply {
    SupervisorCommand command = SupervisorCommand::Arm;  // Arm or Recover
    bool success = false;
    bool state = false;  // isArmed / isRecovered
};
std::optional<Packet> encodeSupervisorCommandReply(const SupervisorCommandReply& m);
Decoded<SupervisorCommandReply> decodeSupervisorCommandReply(const Packet& p);

}  // namespace ns::crtp
