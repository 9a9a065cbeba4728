#include "core/crtp/localization.hpp"

#include <cmath>

#include "core/crtp/wire.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t ch(LocChannel c) {
    return static_cast<uint8_t>(c);
}
constexpr uint8_t type(LocGenericType t) {
    return static_cast<uint8_t>(t);
}

float fromMm(int16_t mm) {
    return static_cast<float>(mm) / 1000.0f;
}

bool allFinite(float a, float b, float c) {
    return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}

Packet genericOnly(LocGenericType t) {
    Packet p;
    Writer(p, Port::Localization, ch(LocChannel::Generic), kLinkBitsHost).u8(type(t));
    return p;
}

Decoded<Empty> decodeGenericOnly(const Packet& p, LocGenericType t) {
    DecodeError e = checkCommand(p, Port::Localization, ch(LocChannel::Generic), type(t));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return Decoded<Empty>{e, {}};
}

}  // namespace

std::optional<uint8_t> locGenericTypeOf(const Packet& p) {
    if (checkRoute(p, Port::Localization, ch(LocChannel::Generic)) != DecodeError::Ok ||
        p.size < 1) {
        return std::nullopt;
    }
    return p.data[0];
}

Packet encodeExtPosition(const ExtPosition& m) {
    Packet p;
    Writer(p, Port::Localization, ch(LocChannel::ExtPosition), kLinkBitsHost)
        .f32(m.x_m)
        .f32(m.y_m)
        .f32(m.z_m);
    return p;
}

Decoded<ExtPosition> decodeExtPosition(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Localization, ch(LocChannel::ExtPosition));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 12);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<ExtPosition>(e);
    }
    Reader r(p);
    ExtPosition m;
    m.x_m = r.f32();
    m.y_m = r.f32();
    m.z_m = r.f32();
    if (!allFinite(m.x_m, m.y_m, m.z_m)) {
        return decodeFail<ExtPosition>(DecodeError::NotFinite);
    }
    return decodeOk(m);
}

Packet encodeExtPose(const ExtPose& m) {
    Packet p;
    Writer(p, Port::Localization, ch(LocChannel::Generic), kLinkBitsHost)
        .u8(type(LocGenericType::ExtPose))
        .f32(m.x_m)
        .f32(m.y_m)
        .f32(m.z_m)
        .f32(m.q.x)
        .f32(m.q.y)
        .f32(m.q.z)
        .f32(m.q.w);
    return p;
}

Decoded<ExtPose> decodeExtPose(const Packet& p) {
    DecodeError e =
        checkCommand(p, Port::Localization, ch(LocChannel::Generic), type(LocGenericType::ExtPose));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 29);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<ExtPose>(e);
    }
    Reader r(p);
    r.u8();
    ExtPose m;
    m.x_m = r.f32();
    m.y_m = r.f32();
    m.z_m = r.f32();
    m.q.x = r.f32();
    m.q.y = r.f32();
    m.q.z = r.f32();
    m.q.w = r.f32();
    if (!allFinite(m.x_m, m.y_m, m.z_m) || !allFinite(m.q.x, m.q.y, m.q.z) ||
        !std::isfinite(m.q.w)) {
        return decodeFail<ExtPose>(DecodeError::NotFinite);
    }
    if (!quatUsable(m.q)) {
        return decodeFail<ExtPose>(DecodeError::OutOfRange);
    }
    return decodeOk(m);
}

std::optional<Packet> encodePackedPositions(std::span<const PackedPosition> items) {
    if (items.empty() || items.size() > kMaxPackedPositions) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::Localization, ch(LocChannel::ExtPositionPacked), kLinkBitsHost);
    for (const PackedPosition& it : items) {
        int16_t x = 0, y = 0, z = 0;
        if (!toMm(it.x_m, x) || !toMm(it.y_m, y) || !toMm(it.z_m, z)) {
            return std::nullopt;
        }
        w.u8(it.id).i16(x).i16(y).i16(z);
    }
    return p;
}

Decoded<PackedPositions> decodePackedPositions(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Localization, ch(LocChannel::ExtPositionPacked));
    if (e != DecodeError::Ok) {
        return decodeFail<PackedPositions>(e);
    }
    if (p.size < 7) {
        return decodeFail<PackedPositions>(DecodeError::TooShort);
    }
    if (p.size > 7 * kMaxPackedPositions) {
        return decodeFail<PackedPositions>(DecodeError::TooLong);
    }
    if (p.size % 7 != 0) {
        return decodeFail<PackedPositions>(DecodeError::BadLength);
    }
    Reader r(p);
    PackedPositions m;
    m.count = static_cast<uint8_t>(p.size / 7);
    for (uint8_t i = 0; i < m.count; ++i) {
        PackedPosition& it = m.items[i];
        it.id = r.u8();
        it.x_m = fromMm(r.i16());
        it.y_m = fromMm(r.i16());
        it.z_m = fromMm(r.i16());
    }
    return decodeOk(m);
}

std::optional<Packet> encodePackedPoses(std::span<const PackedPose> items) {
    if (items.empty() || items.size() > kMaxPackedPoses) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::Localization, ch(LocChannel::Generic), kLinkBitsHost);
    w.u8(type(LocGenericType::ExtPosePacked));
    for (const PackedPose& it : items) {
        int16_t x = 0, y = 0, z = 0;
        if (!toMm(it.x_m, x) || !toMm(it.y_m, y) || !toMm(it.z_m, z) || !quatUsable(it.q)) {
            return std::nullopt;
        }
        w.u8(it.id).i16(x).i16(y).i16(z).u32(compressQuat(it.q));
    }
    return p;
}

Decoded<PackedPoses> decodePackedPoses(const Packet& p) {
    const DecodeError e = checkCommand(p, Port::Localization, ch(LocChannel::Generic),
                                       type(LocGenericType::ExtPosePacked));
    if (e != DecodeError::Ok) {
        return decodeFail<PackedPoses>(e);
    }
    const std::size_t body = p.size - 1u;
    if (body < 11) {
        return decodeFail<PackedPoses>(DecodeError::TooShort);
    }
    if (body > 11 * kMaxPackedPoses) {
        return decodeFail<PackedPoses>(DecodeError::TooLong);
    }
    if (body % 11 != 0) {
        return decodeFail<PackedPoses>(DecodeError::BadLength);
    }
    Reader r(p);
    r.u8();
    PackedPoses m;
    m.count = static_cast<uint8_t>(body / 11);
    for (uint8_t i = 0; i < m.count; ++i) {
        PackedPose& it = m.items[i];
        it.id = r.u8();
        it.x_m = fromMm(r.i16());
        it.y_m = fromMm(r.i16());
        it.z_m = fromMm(r.i16());
        if (!decompressQuat(r.u32(), it.q)) {
            return decodeFail<PackedPoses>(DecodeError::OutOfRange);
        }
    }
    return decodeOk(m);
}

Packet encodeLocEmergencyStop() {
    return genericOnly(LocGenericType::EmergencyStop);
}
Decoded<Empty> decodeLocEmergencyStop(const Packet& p) {
    return decodeGenericOnly(p, LocGenericType::EmergencyStop);
}
Packet encodeLocEmergencyStopWatchdog() {
    return genericOnly(LocGenericType::EmergencyStopWatchdog);
}
Decoded<Empty> decodeLocEmergencyStopWatchdog(const Packet& p) {
    return decodeGenericOnly(p, LocGenericType::EmergencyStopWatchdog);
}

}  // namespace ns::crtp
