#include "core/crtp/setpoint.hpp"

#include <cmath>

#include "core/crtp/wire.hpp"

namespace ns::crtp {

Packet encodeRpyt(const Rpyt& m) {
    Packet p;
    Writer(p, Port::Setpoint, 0, kLinkBitsHost).f32(m.roll).f32(m.pitch).f32(m.yaw).u16(m.thrust);
    return p;
}

Decoded<Rpyt> decodeRpyt(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Setpoint, 0);
    if (e == DecodeError::Ok) {
        e = checkSize(p, 14);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<Rpyt>(e);
    }
    Reader r(p);
    Rpyt m;
    m.roll = r.f32();
    m.pitch = r.f32();
    m.yaw = r.f32();
    m.thrust = r.u16();
    if (!std::isfinite(m.roll) || !std::isfinite(m.pitch) || !std::isfinite(m.yaw)) {
        return decodeFail<Rpyt>(DecodeError::NotFinite);
    }
    return decodeOk(m);
}

}  // namespace ns::crtp
