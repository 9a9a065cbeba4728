#include "core/crtp/packed_setpoint.hpp"

#include <cmath>

#include "core/crtp/wire.hpp"

namespace ns::crtp {
namespace {

// The int8 range is kept symmetric (−127..127) so that ±max both round-trip.
bool toVelocityStep(float v_m_s, int8_t& out) {
    if (!std::isfinite(v_m_s)) {
        return false;
    }
    const float steps = std::round(v_m_s / kPackedVelocityStep_m_s);
    if (steps < -127.0f || steps > 127.0f) {
        return false;
    }
    out = static_cast<int8_t>(steps);
    return true;
}

}  // namespace

bool packedSetpointFits(const PackedSetpoint& s) {
    int16_t mm = 0;
    int8_t step = 0;
    for (int k = 0; k < 3; ++k) {
        if (!toMm(s.position_m[k], mm) || !toVelocityStep(s.velocity_m_s[k], step)) {
            return false;
        }
    }
    return true;
}

std::optional<Packet> encodePackedSetpoints(std::span<const PackedSetpoint> items) {
    if (items.empty() || items.size() > kMaxPackedSetpoints) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::SetpointGeneric, kPackedSetpointChannel, kLinkBitsHost);
    for (std::size_t i = 0; i < items.size(); ++i) {
        const PackedSetpoint& it = items[i];
        for (std::size_t j = 0; j < i; ++j) {
            if (items[j].id == it.id) {
                return std::nullopt;
            }
        }
        std::array<int16_t, 3> mm{};
        std::array<int8_t, 3> v{};
        for (int k = 0; k < 3; ++k) {
            if (!toMm(it.position_m[k], mm[k]) || !toVelocityStep(it.velocity_m_s[k], v[k])) {
                return std::nullopt;
            }
        }
        w.u8(it.id).i16(mm[0]).i16(mm[1]).i16(mm[2]);
        w.u8(static_cast<uint8_t>(v[0]))
            .u8(static_cast<uint8_t>(v[1]))
            .u8(static_cast<uint8_t>(v[2]));
    }
    if (!w.ok()) {
        return std::nullopt;
    }
    return p;
}

Decoded<PackedSetpoints> decodePackedSetpoints(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::SetpointGeneric, kPackedSetpointChannel);
    if (e != DecodeError::Ok) {
        return decodeFail<PackedSetpoints>(e);
    }
    if (p.size < kPackedSetpointItemBytes) {
        return decodeFail<PackedSetpoints>(DecodeError::TooShort);
    }
    if (p.size > kPackedSetpointItemBytes * kMaxPackedSetpoints) {
        return decodeFail<PackedSetpoints>(DecodeError::TooLong);
    }
    if (p.size % kPackedSetpointItemBytes != 0) {
        return decodeFail<PackedSetpoints>(DecodeError::BadLength);
    }
    Reader r(p);
    PackedSetpoints m;
    m.count = static_cast<uint8_t>(p.size / kPackedSetpointItemBytes);
    for (uint8_t i = 0; i < m.count; ++i) {
        PackedSetpoint& it = m.items[i];
        it.id = r.u8();
        for (uint8_t j = 0; j < i; ++j) {
            if (m.items[j].id == it.id) {
                return decodeFail<PackedSetpoints>(DecodeError::OutOfRange);
            }
        }
        for (int k = 0; k < 3; ++k) {
            it.position_m[k] = static_cast<float>(r.i16()) / 1000.0f;
        }
        for (int k = 0; k < 3; ++k) {
            const auto step = static_cast<int8_t>(r.u8());
            if (step == -128) {
                return decodeFail<PackedSetpoints>(DecodeError::OutOfRange);  // never encoded
            }
            it.velocity_m_s[k] = static_cast<float>(step) * kPackedVelocityStep_m_s;
        }
    }
    return decodeOk(m);
}

}  // namespace ns::crtp
