#pragma once
// Port 3 channel 0: the legacy roll/pitch/yaw/thrust commander (docs/crtp.md, docs/protocol.md).
// 14 bytes: roll, pitch, yaw floats then thrust u16. The fields are carried as they are on the
// wire; their meaning depends on the flightmode params (angle vs rate, deg vs deg/s), cflib
// sends −pitch and the firmware negates yaw in rate mode — that belongs to the commander
// service, not to the wire format.
#include <cstdint>

#include "core/crtp/packet.hpp"

namespace ns::crtp {

struct Rpyt {
    float roll = 0.0f;
    float pitch = 0.0f;
    float yaw = 0.0f;
    uint16_t thrust = 0;  // < 1000 is treated as 0 by the firmware, capped at 60000
};

inline constexpr uint16_t kRpytThrustMin = 1000;
inline constexpr uint16_t kRpytThrustMax = 60000;
// The firmware's thrust rule: below 1000 → 0, above 60000 → 60000.
constexpr uint16_t rpytEffectiveThrust(uint16_t t) {
    return t < kRpytThrustMin ? 0 : (t > kRpytThrustMax ? kRpytThrustMax : t);
}

Packet encodeRpyt(const Rpyt& m);
Decoded<Rpyt> decodeRpyt(const Packet& p);  // rejects NaN / inf angles

}  // namespace ns::crtp
