#include "core/crtp/param.hpp"

#include <bit>
#include <cmath>

#include "core/crtp/fp16.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t ch(ParamChannel c) {
    return static_cast<uint8_t>(c);
}
constexpr uint8_t cmd(ParamMisc c) {
    return static_cast<uint8_t>(c);
}

bool validType(uint8_t type) {
    return paramTypeValid(type);
}

ParamValue leBytes(uint64_t v, std::size_t n) {
    ParamValue out;
    out.size = static_cast<uint8_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.bytes[i] = static_cast<uint8_t>(v >> (8 * i));
    }
    return out;
}

uint64_t fromLe(const ParamValue& v) {
    uint64_t r = 0;
    for (std::size_t i = 0; i < v.size; ++i) {
        r |= static_cast<uint64_t>(v.bytes[i]) << (8 * i);
    }
    return r;
}

int64_t roundSigned(float v, int64_t lo, int64_t hi) {
    if (std::isnan(v)) {
        return 0;
    }
    const float r = std::round(v);
    if (r <= static_cast<float>(lo)) {
        return lo;
    }
    if (r >= static_cast<float>(hi)) {
        return hi;
    }
    return static_cast<int64_t>(r);
}

uint64_t roundUnsigned(float v, uint64_t hi) {
    if (std::isnan(v) || v <= 0.0f) {
        return 0;
    }
    const float r = std::round(v);
    if (r >= static_cast<float>(hi)) {
        return hi;
    }
    return static_cast<uint64_t>(r);
}

// Remaining bytes as a value of a valid size (1, 2, 4, 8).
bool readValue(Reader& r, ParamValue& out) {
    const auto rest = r.restBytes();
    if (!paramValueSizeValid(rest.size())) {
        return false;
    }
    out.assign(rest);
    return true;
}

Decoded<uint16_t> idOnly(const Packet& p, ParamChannel c) {
    DecodeError e = checkRoute(p, Port::Param, ch(c));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 2);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<uint16_t>(e);
    }
    return decodeOk(static_cast<uint16_t>(p.data[0] | (p.data[1] << 8)));
}

// [id, value] on `c`, also the layout of value-updated after its command byte.
Decoded<ParamWrite> idAndValue(const Packet& p, ParamChannel c) {
    const DecodeError e = checkRoute(p, Port::Param, ch(c));
    if (e != DecodeError::Ok) {
        return decodeFail<ParamWrite>(e);
    }
    if (p.size < 3) {
        return decodeFail<ParamWrite>(DecodeError::TooShort);
    }
    if (p.size > 10) {
        return decodeFail<ParamWrite>(DecodeError::TooLong);
    }
    Reader r(p);
    ParamWrite m;
    m.id = r.u16();
    if (!readValue(r, m.value)) {
        return decodeFail<ParamWrite>(DecodeError::BadLength);
    }
    return decodeOk(m);
}

bool nameOk(const Name& n, bool allow_empty) {
    return (allow_empty || n.length > 0) && isPrintableName(n.view());
}

}  // namespace

bool paramTypeValid(uint8_t type) {
    if ((type & param_type::kGroup) != 0) {
        return false;
    }
    const uint8_t v = paramValueType(type);
    return v != 0x04 && v < 0x0C;  // 0x04 would be a 1-byte float; 0x0C.. are unsigned floats
}

std::optional<ParamValue> paramValueFromFloat(uint8_t type, float value) {
    using namespace param_type;
    switch (paramValueType(type)) {
        case kInt8:
            return leBytes(static_cast<uint64_t>(roundSigned(value, -128, 127)), 1);
        case kInt16:
            return leBytes(static_cast<uint64_t>(roundSigned(value, -32768, 32767)), 2);
        case kInt32:
            return leBytes(static_cast<uint64_t>(roundSigned(value, INT32_MIN, INT32_MAX)), 4);
        case kInt64:
            return leBytes(static_cast<uint64_t>(roundSigned(value, INT64_MIN, INT64_MAX)), 8);
        case kUint8:
            return leBytes(roundUnsigned(value, 0xFFu), 1);
        case kUint16:
            return leBytes(roundUnsigned(value, 0xFFFFu), 2);
        case kUint32:
            return leBytes(roundUnsigned(value, 0xFFFFFFFFu), 4);
        case kUint64:
            return leBytes(roundUnsigned(value, UINT64_MAX), 8);
        case kFp16:
            return leBytes(halfFromFloat(value), 2);
        case kFloat:
            return leBytes(std::bit_cast<uint32_t>(value), 4);
        default:
            return std::nullopt;
    }
}

std::optional<float> paramValueToFloat(uint8_t type, const ParamValue& value) {
    using namespace param_type;
    if (value.size != paramValueSize(type) || !paramTypeValid(type)) {
        return std::nullopt;
    }
    const uint64_t raw = fromLe(value);
    switch (paramValueType(type)) {
        case kInt8:
            return static_cast<float>(static_cast<int8_t>(raw));
        case kInt16:
            return static_cast<float>(static_cast<int16_t>(raw));
        case kInt32:
            return static_cast<float>(static_cast<int32_t>(raw));
        case kInt64:
            return static_cast<float>(static_cast<int64_t>(raw));
        case kUint8:
        case kUint16:
        case kUint32:
        case kUint64:
            return static_cast<float>(raw);
        case kFp16:
            return floatFromHalf(static_cast<uint16_t>(raw));
        case kFloat:
            return std::bit_cast<float>(static_cast<uint32_t>(raw));
        default:
            return std::nullopt;
    }
}

// --- TOC ---
Packet encodeParamTocInfoRequest() {
    return detail::encodeTocInfoRequest(Port::Param);
}
Decoded<Empty> decodeParamTocInfoRequest(const Packet& p) {
    return detail::decodeTocInfoRequest(p, Port::Param);
}
Packet encodeParamTocInfo(uint16_t count, uint32_t crc) {
    return detail::encodeTocInfo(Port::Param, TocInfo{count, crc, 0, 0}, false);
}
Decoded<TocInfo> decodeParamTocInfo(const Packet& p) {
    return detail::decodeTocInfo(p, Port::Param, false);
}
Packet encodeParamTocItemRequest(uint16_t id) {
    return detail::encodeTocItemRequest(Port::Param, id);
}
Decoded<uint16_t> decodeParamTocItemRequest(const Packet& p) {
    return detail::decodeTocItemRequest(p, Port::Param);
}
std::optional<Packet> encodeParamTocItem(const TocItem& item) {
    return detail::encodeTocItem(Port::Param, item, validType);
}
Packet encodeParamTocItemNotFound() {
    return detail::encodeTocItemNotFound(Port::Param);
}
Decoded<TocItemReply> decodeParamTocItem(const Packet& p) {
    return detail::decodeTocItem(p, Port::Param, validType);
}

// --- read ---
Packet encodeParamReadRequest(uint16_t id) {
    Packet p;
    Writer(p, Port::Param, ch(ParamChannel::Read), kLinkBitsHost).u16(id);
    return p;
}

Decoded<uint16_t> decodeParamReadRequest(const Packet& p) {
    return idOnly(p, ParamChannel::Read);
}

std::optional<Packet> encodeParamReadReply(uint16_t id, const ParamValue& value) {
    if (!paramValueSizeValid(value.size)) {
        return std::nullopt;
    }
    Packet p;
    Writer(p, Port::Param, ch(ParamChannel::Read), kLinkBitsVehicle)
        .u16(id)
        .u8(0)
        .bytes(value.view());
    return p;
}

Packet encodeParamReadError(uint16_t id, uint8_t error) {
    Packet p;
    Writer(p, Port::Param, ch(ParamChannel::Read), kLinkBitsVehicle).u16(id).u8(error);
    return p;
}

Decoded<ParamReadReply> decodeParamReadReply(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Param, ch(ParamChannel::Read));
    if (e != DecodeError::Ok) {
        return decodeFail<ParamReadReply>(e);
    }
    if (p.size < 3) {
        return decodeFail<ParamReadReply>(DecodeError::TooShort);
    }
    if (p.size > 11) {
        return decodeFail<ParamReadReply>(DecodeError::TooLong);
    }
    Reader r(p);
    ParamReadReply m;
    m.id = r.u16();
    m.status = r.u8();
    if (m.status != 0) {
        if (!r.atEnd()) {
            return decodeFail<ParamReadReply>(DecodeError::TooLong);
        }
        return decodeOk(m);
    }
    if (!readValue(r, m.value)) {
        return decodeFail<ParamReadReply>(DecodeError::BadLength);
    }
    return decodeOk(m);
}

// --- write ---
std::optional<Packet> encodeParamWrite(uint16_t id, const ParamValue& value) {
    if (!paramValueSizeValid(value.size)) {
        return std::nullopt;
    }
    Packet p;
    Writer(p, Port::Param, ch(ParamChannel::Write), kLinkBitsHost).u16(id).bytes(value.view());
    return p;
}

Decoded<ParamWrite> decodeParamWrite(const Packet& p) {
    return idAndValue(p, ParamChannel::Write);
}

Packet paramWriteReply(const Packet& request) {
    Packet p = request;
    p.setLinkBits(kLinkBitsVehicle);
    if (!p.sizeValid()) {
        p.size = 0;
    }
    return p;
}

Packet encodeParamWriteNotFound(uint16_t id) {
    Packet p;
    Writer(p, Port::Param, ch(ParamChannel::Write), kLinkBitsVehicle).u16(id).u8(kErrNoEnt);
    return p;
}

Decoded<ParamWrite> decodeParamWriteReply(const Packet& p) {
    return idAndValue(p, ParamChannel::Write);
}

// --- misc ---
std::optional<Packet> encodeParamSetByName(const ParamSetByName& m) {
    if (!nameOk(m.group, false) || !nameOk(m.name, false) ||
        m.value.size != paramValueSize(m.type)) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::Param, ch(ParamChannel::Misc), kLinkBitsHost);
    w.u8(cmd(ParamMisc::SetByName)).cstring(m.group.view()).cstring(m.name.view());
    w.u8(m.type).bytes(m.value.view());
    if (!w.ok()) {
        return std::nullopt;
    }
    return p;
}

Decoded<ParamSetByName> decodeParamSetByName(const Packet& p) {
    const DecodeError e =
        checkCommand(p, Port::Param, ch(ParamChannel::Misc), cmd(ParamMisc::SetByName));
    if (e != DecodeError::Ok) {
        return decodeFail<ParamSetByName>(e);
    }
    Reader r(p);
    r.u8();
    ParamSetByName m;
    if (!r.cstring(m.group) || !r.cstring(m.name)) {
        return decodeFail<ParamSetByName>(DecodeError::BadString);
    }
    if (!nameOk(m.group, false) || !nameOk(m.name, false)) {
        return decodeFail<ParamSetByName>(DecodeError::BadString);
    }
    m.type = r.u8();
    if (!r.ok()) {
        return decodeFail<ParamSetByName>(DecodeError::TooShort);
    }
    const std::size_t want = paramValueSize(m.type);
    if (r.remaining() < want) {
        return decodeFail<ParamSetByName>(DecodeError::TooShort);
    }
    if (r.remaining() > want) {
        return decodeFail<ParamSetByName>(DecodeError::TooLong);
    }
    m.value.assign(r.restBytes());
    return decodeOk(m);
}

std::optional<Packet> encodeParamSetByNameReply(const ParamSetByNameReply& m) {
    if (!nameOk(m.group, false) || !nameOk(m.name, false)) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::Param, ch(ParamChannel::Misc), kLinkBitsVehicle);
    w.u8(cmd(ParamMisc::SetByName)).cstring(m.group.view()).cstring(m.name.view()).u8(m.result);
    if (!w.ok()) {
        return std::nullopt;
    }
    return p;
}

Decoded<ParamSetByNameReply> decodeParamSetByNameReply(const Packet& p) {
    const DecodeError e =
        checkCommand(p, Port::Param, ch(ParamChannel::Misc), cmd(ParamMisc::SetByName));
    if (e != DecodeError::Ok) {
        return decodeFail<ParamSetByNameReply>(e);
    }
    Reader r(p);
    r.u8();
    ParamSetByNameReply m;
    if (!r.cstring(m.group) || !r.cstring(m.name) || !nameOk(m.group, false) ||
        !nameOk(m.name, false)) {
        return decodeFail<ParamSetByNameReply>(DecodeError::BadString);
    }
    m.result = r.u8();
    if (!r.ok()) {
        return decodeFail<ParamSetByNameReply>(DecodeError::TooShort);
    }
    if (!r.atEnd()) {
        return decodeFail<ParamSetByNameReply>(DecodeError::TooLong);
    }
    return decodeOk(m);
}

std::optional<Packet> encodeParamValueUpdated(uint16_t id, const ParamValue& value) {
    if (!paramValueSizeValid(value.size)) {
        return std::nullopt;
    }
    Packet p;
    Writer(p, Port::Param, ch(ParamChannel::Misc), kLinkBitsVehicle)
        .u8(cmd(ParamMisc::ValueUpdated))
        .u16(id)
        .bytes(value.view());
    return p;
}

Decoded<ParamValueUpdated> decodeParamValueUpdated(const Packet& p) {
    const DecodeError e =
        checkCommand(p, Port::Param, ch(ParamChannel::Misc), cmd(ParamMisc::ValueUpdated));
    if (e != DecodeError::Ok) {
        return decodeFail<ParamValueUpdated>(e);
    }
    if (p.size < 4) {
        return decodeFail<ParamValueUpdated>(DecodeError::TooShort);
    }
    if (p.size > 11) {
        return decodeFail<ParamValueUpdated>(DecodeError::TooLong);
    }
    Reader r(p);
    r.u8();
    ParamValueUpdated m;
    m.id = r.u16();
    if (!readValue(r, m.value)) {
        return decodeFail<ParamValueUpdated>(DecodeError::BadLength);
    }
    return decodeOk(m);
}

Packet encodeParamMiscRequest(ParamMisc command, uint16_t id) {
    Packet p;
    Writer(p, Port::Param, ch(ParamChannel::Misc), kLinkBitsHost).u8(cmd(command)).u16(id);
    return p;
}

Decoded<uint16_t> decodeParamMiscRequest(const Packet& p, ParamMisc command) {
    DecodeError e = checkCommand(p, Port::Param, ch(ParamChannel::Misc), cmd(command));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 3);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<uint16_t>(e);
    }
    return decodeOk(static_cast<uint16_t>(p.data[1] | (p.data[2] << 8)));
}

std::optional<Packet> encodeParamMiscReply(ParamMisc command, const ParamMiscReply& m) {
    const bool ext = command == ParamMisc::GetExtendedTypeV2;
    if (!ext && command != ParamMisc::GetDefaultValueV2) {
        return std::nullopt;
    }
    if (m.result == 0 && (ext ? m.value.size != 1 : !paramValueSizeValid(m.value.size))) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::Param, ch(ParamChannel::Misc), kLinkBitsVehicle);
    w.u8(cmd(command)).u16(m.id).u8(m.result);
    if (m.result == 0) {
        w.bytes(m.value.view());
    }
    return p;
}

Decoded<ParamMiscReply> decodeParamMiscReply(const Packet& p, ParamMisc command) {
    const bool ext = command == ParamMisc::GetExtendedTypeV2;
    if (!ext && command != ParamMisc::GetDefaultValueV2) {
        return decodeFail<ParamMiscReply>(DecodeError::WrongCommand);
    }
    const DecodeError e = checkCommand(p, Port::Param, ch(ParamChannel::Misc), cmd(command));
    if (e != DecodeError::Ok) {
        return decodeFail<ParamMiscReply>(e);
    }
    if (p.size < 4) {
        return decodeFail<ParamMiscReply>(DecodeError::TooShort);
    }
    Reader r(p);
    r.u8();
    ParamMiscReply m;
    m.id = r.u16();
    m.result = r.u8();
    if (m.result != 0) {
        if (!r.atEnd()) {
            return decodeFail<ParamMiscReply>(DecodeError::TooLong);
        }
        return decodeOk(m);
    }
    const std::size_t n = r.remaining();
    if (ext ? n != 1 : !paramValueSizeValid(n)) {
        return decodeFail<ParamMiscReply>(n == 0 ? DecodeError::TooShort : DecodeError::BadLength);
    }
    m.value.assign(r.restBytes());
    return decodeOk(m);
}

}  // namespace ns::crtp
