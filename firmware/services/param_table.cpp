#include "firmware/services/param_table.hpp"

#include <bit>
#include <cmath>
#include <cstring>

#include "core/crtp/crc32.hpp"
#include "core/crtp/toc.hpp"
#include "core/flight/state_machine.hpp"

namespace ns::fw {
namespace {

using namespace crtp::param_type;

crtp::ParamValue rawBytes(std::uint32_t bits, std::size_t n) {
    crtp::ParamValue v;
    v.size = static_cast<std::uint8_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
        v.bytes[i] = static_cast<std::uint8_t>(bits >> (8 * i));
    }
    return v;
}

std::uint32_t bitsOf(const crtp::ParamValue& v) {
    std::uint32_t bits = 0;
    for (std::size_t i = 0; i < v.size && i < 4; ++i) {
        bits |= static_cast<std::uint32_t>(v.bytes[i]) << (8 * i);
    }
    return bits;
}

// Value of raw bytes as the flight-stack table takes it (a float).
float floatOf(std::uint8_t type, const crtp::ParamValue& v) {
    const std::uint32_t bits = bitsOf(v);
    switch (crtp::paramValueType(type)) {
        case kFloat:
            return std::bit_cast<float>(bits);
        case kUint8:
            return static_cast<float>(bits & 0xFFu);
        case kUint16:
            return static_cast<float>(bits & 0xFFFFu);
        case kInt32:
            return static_cast<float>(static_cast<std::int32_t>(bits));
        default:
            return 0.0f;
    }
}

crtp::ParamValue encodeFloatAs(std::uint8_t type, float value) {
    switch (crtp::paramValueType(type)) {
        case kFloat:
            return rawBytes(std::bit_cast<std::uint32_t>(value), 4);
        case kInt32:
            return rawBytes(static_cast<std::uint32_t>(static_cast<std::int32_t>(value)), 4);
        case kUint16:
            return rawBytes(static_cast<std::uint32_t>(value), 2);
        default:
            return rawBytes(static_cast<std::uint32_t>(value), 1);
    }
}

unsigned char* serviceField(ServiceParams& s, const ServiceParamDescriptor& d) {
    return reinterpret_cast<unsigned char*>(&s) + d.offset;
}

float serviceGet(const ServiceParams& s, const ServiceParamDescriptor& d) {
    const unsigned char* p = reinterpret_cast<const unsigned char*>(&s) + d.offset;
    switch (crtp::paramValueType(d.type)) {
        case kFloat: {
            float f;
            std::memcpy(&f, p, sizeof f);
            return f;
        }
        case kUint16: {
            std::uint16_t u;
            std::memcpy(&u, p, sizeof u);
            return static_cast<float>(u);
        }
        default:
            return static_cast<float>(*p);
    }
}

void serviceSet(ServiceParams& s, const ServiceParamDescriptor& d, float v) {
    unsigned char* p = serviceField(s, d);
    switch (crtp::paramValueType(d.type)) {
        case kFloat:
            std::memcpy(p, &v, sizeof v);
            break;
        case kUint16: {
            const auto u = static_cast<std::uint16_t>(v);
            std::memcpy(p, &u, sizeof u);
            break;
        }
        default:
            *p = static_cast<std::uint8_t>(v);
            break;
    }
}

}  // namespace

std::uint8_t crtpTypeOf(const ParamDescriptor& d) {
    std::uint8_t t = kFloat;
    switch (d.type) {
        case ParamType::Float:
            t = kFloat;
            break;
        case ParamType::Uint8:
        case ParamType::Bool:
            t = kUint8;
            break;
        case ParamType::Int32:
            t = kInt32;
            break;
    }
    return d.read_only ? static_cast<std::uint8_t>(t | kReadOnly) : t;
}

std::uint32_t ParamTable::chainCrc(std::size_t count, const char* (*group)(std::size_t, void*),
                                   const char* (*name)(std::size_t, void*),
                                   std::uint8_t (*type)(std::size_t, void*), void* ctx) {
    // The firmware's table interleaves group markers: start (0x81, "<group>") before the first
    // variable of a group and stop (0x80, "stop_<group>") after its last one.
    std::uint32_t crc = 0;
    const char* current = nullptr;
    char stop_name[40];
    auto close = [&](const char* g) {
        const std::size_t gl = std::strlen(g);
        const std::size_t n = gl < sizeof stop_name - 6 ? gl : sizeof stop_name - 6;
        std::memcpy(stop_name, "stop_", 5);
        std::memcpy(stop_name + 5, g, n);
        crc = crtp::tocCrcAppend(crc, crtp::kTocGroupStop, std::string_view(stop_name, 5 + n));
    };
    for (std::size_t i = 0; i < count; ++i) {
        const char* g = group(i, ctx);
        if (current == nullptr || std::strcmp(current, g) != 0) {
            if (current != nullptr) {
                close(current);
            }
            crc = crtp::tocCrcAppend(crc, crtp::kTocGroupStart, g);
            current = g;
        }
        crc = crtp::tocCrcAppend(crc, type(i, ctx), name(i, ctx));
    }
    if (current != nullptr) {
        close(current);
    }
    return crc;
}

ParamTable::ParamTable(Vehicle& vehicle, ServiceParams& service)
    : vehicle_(vehicle), service_(service) {
    crc_ = chainCrc(
        count(),
        [](std::size_t i, void* c) {
            return static_cast<ParamTable*>(c)->entry(static_cast<std::uint16_t>(i)).group;
        },
        [](std::size_t i, void* c) {
            return static_cast<ParamTable*>(c)->entry(static_cast<std::uint16_t>(i)).name;
        },
        [](std::size_t i, void* c) {
            return static_cast<ParamTable*>(c)->entry(static_cast<std::uint16_t>(i)).type;
        },
        this);
}

ParamEntry ParamTable::entry(std::uint16_t id) const {
    ParamEntry e;
    if (id < paramCount()) {
        const ParamDescriptor& d = paramAt(id);
        e.group = d.group;
        e.name = d.name;
        e.type = crtpTypeOf(d);
        e.index = id;
    } else if (id < count()) {
        const ServiceParamDescriptor& d = serviceParamAt(id - paramCount());
        e.group = d.group;
        e.name = d.name;
        e.type = d.type;
        e.service = true;
        e.index = id - paramCount();
    }
    return e;
}

int ParamTable::find(std::string_view group, std::string_view name) const {
    for (std::size_t i = 0; i < count(); ++i) {
        const ParamEntry e = entry(static_cast<std::uint16_t>(i));
        if (group == e.group && name == e.name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

crtp::ParamValue ParamTable::read(std::uint16_t id) const {
    const ParamEntry e = entry(id);
    if (!valid(id)) {
        return {};
    }
    const float v = e.service ? serviceGet(service_, serviceParamAt(e.index))
                              : getParam(vehicle_.params(), paramAt(e.index));
    return encodeFloatAs(e.type, v);
}

crtp::ParamValue ParamTable::defaultValue(std::uint16_t id) const {
    const ParamEntry e = entry(id);
    if (!valid(id)) {
        return {};
    }
    static const ServiceParams kServiceDefaults{};
    const float v = e.service ? serviceGet(kServiceDefaults, serviceParamAt(e.index))
                              : defaultParam(paramAt(e.index));
    return encodeFloatAs(e.type, v);
}

ParamWriteResult ParamTable::write(std::uint16_t id, const crtp::ParamValue& value) {
    if (!valid(id)) {
        return ParamWriteResult::Unknown;
    }
    const ParamEntry e = entry(id);
    if (crtp::paramReadOnly(e.type)) {
        return ParamWriteResult::ReadOnly;
    }
    if (value.size != crtp::paramValueSize(e.type)) {
        return ParamWriteResult::BadSize;
    }
    const float v = floatOf(e.type, value);
    refusal_ = {};
    const bool flying = isAirborne(vehicle_.state());
    if (e.service) {
        const ServiceParamDescriptor& d = serviceParamAt(e.index);
        if (!(v >= d.min && v <= d.max)) {
            return ParamWriteResult::Refused;
        }
        if (flying && serviceParamGroundOnly(d) && v != serviceGet(service_, d)) {
            refusal_.status = ParamStatus::GroundOnly;
            return ParamWriteResult::RefusedInFlight;
        }
        serviceSet(service_, d, v);
        return ParamWriteResult::Ok;
    }
    const ParamDescriptor& d = paramAt(e.index);
    if (flying) {
        const ParamStatus s =
            checkFlightWrite(vehicle_.params(), d, v, &refusal_.band_lo, &refusal_.band_hi);
        if (s != ParamStatus::Ok && v >= d.min && v <= d.max) {
            refusal_.status = s;
            return ParamWriteResult::RefusedInFlight;
        }
    }
    char full[64];
    const std::size_t gl = std::strlen(d.group);
    const std::size_t nl = std::strlen(d.name);
    if (gl + nl + 2 > sizeof full) {
        return ParamWriteResult::Refused;
    }
    std::memcpy(full, d.group, gl);
    full[gl] = '.';
    std::memcpy(full + gl + 1, d.name, nl + 1);
    return vehicle_.setParam(full, v) == ParamStatus::Ok ? ParamWriteResult::Ok
                                                         : ParamWriteResult::Refused;
}

}  // namespace ns::fw
