#pragma once
// Port 7: generic setpoints on channel 0 ([type u8][data], docs/crtp.md, docs/protocol.md) and meta
// commands on channel 1 (§3.3). Every decoder checks the exact length the firmware asserts.
//
// Yaw rates: `yaw_rate_deg_s` is always the rate the firmware's commander uses
// (attitudeRate.yaw). The legacy types 1/2/5 carry its negation on the wire (the firmware
// negates them back); types 8/9/10 carry it as is. Encoders pick the type from `legacy`,
// decoders accept both and undo the negation, so the legacy quirk ends here.
#include <array>
#include <cstdint>
#include <optional>

#include "core/crtp/packet.hpp"
#include "core/crtp/quat_compress.hpp"

namespace ns::crtp {

enum class GenericChannel : uint8_t { Setpoint = 0, Meta = 1 };

enum class GenericType : uint8_t {
    Stop = 0,
    VelocityWorldLegacy = 1,
    ZDistanceLegacy = 2,
    CppmEmu = 3,
    AltHold = 4,
    HoverLegacy = 5,
    FullState = 6,
    Position = 7,
    VelocityWorld = 8,
    ZDistance = 9,
    Hover = 10,
    Manual = 11,
};

enum class MetaType : uint8_t { NotifySetpointStop = 0 };

// The type of a port-7 channel-0 packet, nullopt if it is none of the twelve.
std::optional<GenericType> genericSetpointType(const Packet& p);

// Type 0: motors off, controllers disabled.
Packet encodeStopSetpoint();
Decoded<Empty> decodeStopSetpoint(const Packet& p);

// Types 1 / 8: world-frame velocity.
struct VelocityWorld {
    float vx_m_s = 0.0f, vy_m_s = 0.0f, vz_m_s = 0.0f;
    float yaw_rate_deg_s = 0.0f;
};
Packet encodeVelocityWorld(const VelocityWorld& m, bool legacy = false);
Decoded<VelocityWorld> decodeVelocityWorld(const Packet& p);

// Types 2 / 9: attitude angles with an absolute height.
struct ZDistance {
    float roll_deg = 0.0f, pitch_deg = 0.0f;
    float yaw_rate_deg_s = 0.0f;
    float z_m = 0.0f;
};
Packet encodeZDistance(const ZDistance& m, bool legacy = false);
Decoded<ZDistance> decodeZDistance(const Packet& p);

// Type 3: RC channels 1000..2000 µs (mid 1500); hdr bits 0..3 = aux channel count ≤ 10.
struct CppmEmu {
    uint16_t roll = 1500, pitch = 1500, yaw = 1500, thrust = 1000;
    uint8_t num_aux = 0;
    std::array<uint16_t, 10> aux{};
};
inline constexpr uint8_t kCppmMaxAux = 10;
std::optional<Packet> encodeCppmEmu(const CppmEmu& m);  // nullopt if num_aux > 10
Decoded<CppmEmu> decodeCppmEmu(const Packet& p);

// Type 4: roll/pitch as the firmware takes them (its comment says rad, the attitude loop uses
// deg — the reference marks this unclear; passed through untouched), vertical velocity.
struct AltHold {
    float roll = 0.0f, pitch = 0.0f;
    float yaw_rate_deg_s = 0.0f;
    float vz_m_s = 0.0f;
};
Packet encodeAltHold(const AltHold& m);
Decoded<AltHold> decodeAltHold(const Packet& p);

// Types 5 / 10: body-frame velocity with an absolute height.
struct Hover {
    float vx_m_s = 0.0f, vy_m_s = 0.0f;  // body frame
    float yaw_rate_deg_s = 0.0f;
    float z_m = 0.0f;
};
Packet encodeHover(const Hover& m, bool legacy = false);
Decoded<Hover> decodeHover(const Packet& p);

// Type 6: full state, int16 fixed point: mm, mm/s, mm/s², milli-rad/s; compressed quaternion.
struct FullState {
    std::array<float, 3> position_m{};
    std::array<float, 3> velocity_m_s{};
    std::array<float, 3> accel_m_s2{};
    WireQuat attitude;
    std::array<float, 3> rate_rad_s{};  // roll, pitch, yaw rates
};
// nullopt when a field is not finite, overflows int16 in its unit (±32.767 m, m/s, m/s²,
// rad/s) or the quaternion is unusable.
std::optional<Packet> encodeFullState(const FullState& m);
Decoded<FullState> decodeFullState(const Packet& p);

// Type 7: absolute position and yaw.
struct PositionSetpoint {
    float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
    float yaw_deg = 0.0f;
};
Packet encodePositionSetpoint(const PositionSetpoint& m);
Decoded<PositionSetpoint> decodePositionSetpoint(const Packet& p);

// Type 11: manual flight (proto ≥ 9).
struct ManualSetpoint {
    float roll = 0.0f, pitch = 0.0f;  // deg (angle mode) or deg/s (rate)
    float yaw_rate_deg_s = 0.0f;
    uint16_t thrust = 0;
    bool rate = false;  // roll/pitch are rates
};
Packet encodeManualSetpoint(const ManualSetpoint& m);
Decoded<ManualSetpoint> decodeManualSetpoint(const Packet& p);

// Channel 1, meta 0: hand control back to the high-level commander. The firmware ignores the
// validity time; cflib sends 0 by default.
Packet encodeNotifySetpointStop(uint32_t remain_valid_ms = 0);
Decoded<uint32_t> decodeNotifySetpointStop(const Packet& p);

}  // namespace ns::crtp
