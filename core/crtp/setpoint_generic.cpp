#include "core/crtp/setpoint_generic.hpp"

#include <cmath>

#include "core/crtp/wire.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t kSetpointCh = static_cast<uint8_t>(GenericChannel::Setpoint);
constexpr uint8_t kMetaCh = static_cast<uint8_t>(GenericChannel::Meta);
constexpr uint8_t code(GenericType t) {
    return static_cast<uint8_t>(t);
}

Packet encode4f(GenericType type, float a, float b, float c, float d) {
    Packet p;
    Writer(p, Port::SetpointGeneric, kSetpointCh, kLinkBitsHost)
        .u8(code(type))
        .f32(a)
        .f32(b)
        .f32(c)
        .f32(d);
    return p;
}

struct Four {
    GenericType type;
    std::array<float, 4> v;
};

// The 16-byte float layouts; `legacy` / `current` are the accepted type codes.
Decoded<Four> decode4f(const Packet& p, GenericType legacy, GenericType current) {
    DecodeError e = checkRoute(p, Port::SetpointGeneric, kSetpointCh);
    if (e == DecodeError::Ok && p.size < 1) {
        e = DecodeError::TooShort;
    }
    if (e == DecodeError::Ok && p.data[0] != code(legacy) && p.data[0] != code(current)) {
        e = DecodeError::WrongCommand;
    }
    if (e == DecodeError::Ok) {
        e = checkSize(p, 17);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<Four>(e);
    }
    Reader r(p);
    Four f{static_cast<GenericType>(r.u8()), {}};
    for (float& x : f.v) {
        x = r.f32();
        if (!std::isfinite(x)) {
            return decodeFail<Four>(DecodeError::NotFinite);
        }
    }
    return decodeOk(f);
}

// Fixed point with rounding; false when it does not fit int16 or is not finite.
bool toFixed16(float value, float scale, int16_t& out) {
    if (!std::isfinite(value)) {
        return false;
    }
    const float s = std::round(value * scale);
    if (s < -32768.0f || s > 32767.0f) {
        return false;
    }
    out = static_cast<int16_t>(s);
    return true;
}

}  // namespace

std::optional<GenericType> genericSetpointType(const Packet& p) {
    if (checkRoute(p, Port::SetpointGeneric, kSetpointCh) != DecodeError::Ok || p.size < 1 ||
        p.data[0] > code(GenericType::Manual)) {
        return std::nullopt;
    }
    return static_cast<GenericType>(p.data[0]);
}

Packet encodeStopSetpoint() {
    Packet p;
    Writer(p, Port::SetpointGeneric, kSetpointCh, kLinkBitsHost).u8(code(GenericType::Stop));
    return p;
}

Decoded<Empty> decodeStopSetpoint(const Packet& p) {
    DecodeError e = checkCommand(p, Port::SetpointGeneric, kSetpointCh, code(GenericType::Stop));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return Decoded<Empty>{e, {}};
}

Packet encodeVelocityWorld(const VelocityWorld& m, bool legacy) {
    return legacy ? encode4f(GenericType::VelocityWorldLegacy, m.vx_m_s, m.vy_m_s, m.vz_m_s,
                             -m.yaw_rate_deg_s)
                  : encode4f(GenericType::VelocityWorld, m.vx_m_s, m.vy_m_s, m.vz_m_s,
                             m.yaw_rate_deg_s);
}

Decoded<VelocityWorld> decodeVelocityWorld(const Packet& p) {
    const auto f = decode4f(p, GenericType::VelocityWorldLegacy, GenericType::VelocityWorld);
    if (!f) {
        return decodeFail<VelocityWorld>(f.error);
    }
    const float sign = f->type == GenericType::VelocityWorldLegacy ? -1.0f : 1.0f;
    return decodeOk(VelocityWorld{f->v[0], f->v[1], f->v[2], sign * f->v[3]});
}

Packet encodeZDistance(const ZDistance& m, bool legacy) {
    return legacy
               ? encode4f(GenericType::ZDistanceLegacy, m.roll_deg, m.pitch_deg, -m.yaw_rate_deg_s,
                          m.z_m)
               : encode4f(GenericType::ZDistance, m.roll_deg, m.pitch_deg, m.yaw_rate_deg_s, m.z_m);
}

Decoded<ZDistance> decodeZDistance(const Packet& p) {
    const auto f = decode4f(p, GenericType::ZDistanceLegacy, GenericType::ZDistance);
    if (!f) {
        return decodeFail<ZDistance>(f.error);
    }
    const float sign = f->type == GenericType::ZDistanceLegacy ? -1.0f : 1.0f;
    return decodeOk(ZDistance{f->v[0], f->v[1], sign * f->v[2], f->v[3]});
}

std::optional<Packet> encodeCppmEmu(const CppmEmu& m) {
    if (m.num_aux > kCppmMaxAux) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::SetpointGeneric, kSetpointCh, kLinkBitsHost);
    w.u8(code(GenericType::CppmEmu)).u8(m.num_aux);
    w.u16(m.roll).u16(m.pitch).u16(m.yaw).u16(m.thrust);
    for (uint8_t i = 0; i < m.num_aux; ++i) {
        w.u16(m.aux[i]);
    }
    return p;
}

Decoded<CppmEmu> decodeCppmEmu(const Packet& p) {
    const DecodeError e =
        checkCommand(p, Port::SetpointGeneric, kSetpointCh, code(GenericType::CppmEmu));
    if (e != DecodeError::Ok) {
        return decodeFail<CppmEmu>(e);
    }
    if (p.size < 10) {
        return decodeFail<CppmEmu>(DecodeError::TooShort);
    }
    CppmEmu m;
    m.num_aux = p.data[1] & 0x0F;
    if (m.num_aux > kCppmMaxAux) {
        return decodeFail<CppmEmu>(DecodeError::OutOfRange);
    }
    const DecodeError s = checkSize(p, 10u + 2u * m.num_aux);
    if (s != DecodeError::Ok) {
        return decodeFail<CppmEmu>(s);
    }
    Reader r(p);
    r.u8();
    r.u8();
    m.roll = r.u16();
    m.pitch = r.u16();
    m.yaw = r.u16();
    m.thrust = r.u16();
    for (uint8_t i = 0; i < m.num_aux; ++i) {
        m.aux[i] = r.u16();
    }
    return decodeOk(m);
}

Packet encodeAltHold(const AltHold& m) {
    return encode4f(GenericType::AltHold, m.roll, m.pitch, m.yaw_rate_deg_s, m.vz_m_s);
}

Decoded<AltHold> decodeAltHold(const Packet& p) {
    const auto f = decode4f(p, GenericType::AltHold, GenericType::AltHold);
    if (!f) {
        return decodeFail<AltHold>(f.error);
    }
    return decodeOk(AltHold{f->v[0], f->v[1], f->v[2], f->v[3]});
}

Packet encodeHover(const Hover& m, bool legacy) {
    return legacy ? encode4f(GenericType::HoverLegacy, m.vx_m_s, m.vy_m_s, -m.yaw_rate_deg_s, m.z_m)
                  : encode4f(GenericType::Hover, m.vx_m_s, m.vy_m_s, m.yaw_rate_deg_s, m.z_m);
}

Decoded<Hover> decodeHover(const Packet& p) {
    const auto f = decode4f(p, GenericType::HoverLegacy, GenericType::Hover);
    if (!f) {
        return decodeFail<Hover>(f.error);
    }
    const float sign = f->type == GenericType::HoverLegacy ? -1.0f : 1.0f;
    return decodeOk(Hover{f->v[0], f->v[1], sign * f->v[2], f->v[3]});
}

std::optional<Packet> encodeFullState(const FullState& m) {
    std::array<int16_t, 12> fixed{};
    std::size_t k = 0;
    for (const auto* group : {&m.position_m, &m.velocity_m_s, &m.accel_m_s2}) {
        for (float v : *group) {
            if (!toFixed16(v, 1000.0f, fixed[k++])) {
                return std::nullopt;
            }
        }
    }
    for (float v : m.rate_rad_s) {
        if (!toFixed16(v, 1000.0f, fixed[k++])) {
            return std::nullopt;
        }
    }
    if (!quatUsable(m.attitude)) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::SetpointGeneric, kSetpointCh, kLinkBitsHost);
    w.u8(code(GenericType::FullState));
    for (std::size_t i = 0; i < 9; ++i) {
        w.i16(fixed[i]);
    }
    w.u32(compressQuat(m.attitude));
    for (std::size_t i = 9; i < 12; ++i) {
        w.i16(fixed[i]);
    }
    return p;
}

Decoded<FullState> decodeFullState(const Packet& p) {
    DecodeError e =
        checkCommand(p, Port::SetpointGeneric, kSetpointCh, code(GenericType::FullState));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 29);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<FullState>(e);
    }
    Reader r(p);
    r.u8();
    FullState m;
    for (auto* group : {&m.position_m, &m.velocity_m_s, &m.accel_m_s2}) {
        for (float& v : *group) {
            v = static_cast<float>(r.i16()) / 1000.0f;
        }
    }
    if (!decompressQuat(r.u32(), m.attitude)) {
        return decodeFail<FullState>(DecodeError::OutOfRange);
    }
    for (float& v : m.rate_rad_s) {
        v = static_cast<float>(r.i16()) / 1000.0f;
    }
    return decodeOk(m);
}

Packet encodePositionSetpoint(const PositionSetpoint& m) {
    return encode4f(GenericType::Position, m.x_m, m.y_m, m.z_m, m.yaw_deg);
}

Decoded<PositionSetpoint> decodePositionSetpoint(const Packet& p) {
    const auto f = decode4f(p, GenericType::Position, GenericType::Position);
    if (!f) {
        return decodeFail<PositionSetpoint>(f.error);
    }
    return decodeOk(PositionSetpoint{f->v[0], f->v[1], f->v[2], f->v[3]});
}

Packet encodeManualSetpoint(const ManualSetpoint& m) {
    Packet p;
    Writer(p, Port::SetpointGeneric, kSetpointCh, kLinkBitsHost)
        .u8(code(GenericType::Manual))
        .f32(m.roll)
        .f32(m.pitch)
        .f32(m.yaw_rate_deg_s)
        .u16(m.thrust)
        .boolean(m.rate);
    return p;
}

Decoded<ManualSetpoint> decodeManualSetpoint(const Packet& p) {
    DecodeError e = checkCommand(p, Port::SetpointGeneric, kSetpointCh, code(GenericType::Manual));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 16);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<ManualSetpoint>(e);
    }
    Reader r(p);
    r.u8();
    ManualSetpoint m;
    m.roll = r.f32();
    m.pitch = r.f32();
    m.yaw_rate_deg_s = r.f32();
    m.thrust = r.u16();
    m.rate = r.boolean();
    if (!std::isfinite(m.roll) || !std::isfinite(m.pitch) || !std::isfinite(m.yaw_rate_deg_s)) {
        return decodeFail<ManualSetpoint>(DecodeError::NotFinite);
    }
    return decodeOk(m);
}

Packet encodeNotifySetpointStop(uint32_t remain_valid_ms) {
    Packet p;
    Writer(p, Port::SetpointGeneric, kMetaCh, kLinkBitsHost)
        .u8(static_cast<uint8_t>(MetaType::NotifySetpointStop))
        .u32(remain_valid_ms);
    return p;
}

Decoded<uint32_t> decodeNotifySetpointStop(const Packet& p) {
    DecodeError e = checkCommand(p, Port::SetpointGeneric, kMetaCh,
                                 static_cast<uint8_t>(MetaType::NotifySetpointStop));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 5);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<uint32_t>(e);
    }
    Reader r(p);
    r.u8();
    return decodeOk(r.u32());
}

}  // namespace ns::crtp
