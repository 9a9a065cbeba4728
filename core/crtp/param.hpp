#pragma once
// Port 2, parameters, TOC v2 with 16-bit ids (docs/crtp.md, docs/protocol.md). Channels: 0 TOC, 1
// read, 2 write, 3 misc. Values travel as raw little-endian bytes of the declared size.
#include <cstdint>
#include <optional>

#include "core/crtp/packet.hpp"
#include "core/crtp/toc.hpp"
#include "core/crtp/wire.hpp"

namespace ns::crtp {

enum class ParamChannel : uint8_t { Toc = 0, Read = 1, Write = 2, Misc = 3 };

enum class ParamMisc : uint8_t {
    SetByName = 0x00,
    ValueUpdated = 0x01,
    GetExtendedTypeV2 = 0x07,
    GetDefaultValueV2 = 0x08,
};

// Type byte (§5.2): bits 1..0 size (1 << n bytes), bit 2 float, bit 3 unsigned; flags above.
namespace param_type {
inline constexpr uint8_t kInt8 = 0x00;
inline constexpr uint8_t kInt16 = 0x01;
inline constexpr uint8_t kInt32 = 0x02;
inline constexpr uint8_t kInt64 = 0x03;
inline constexpr uint8_t kFp16 = 0x05;
inline constexpr uint8_t kFloat = 0x06;
inline constexpr uint8_t kDouble = 0x07;
inline constexpr uint8_t kUint8 = 0x08;
inline constexpr uint8_t kUint16 = 0x09;
inline constexpr uint8_t kUint32 = 0x0A;
inline constexpr uint8_t kUint64 = 0x0B;
inline constexpr uint8_t kValueMask = 0x0F;
inline constexpr uint8_t kExtended = 0x10;
inline constexpr uint8_t kCore = 0x20;
inline constexpr uint8_t kReadOnly = 0x40;
inline constexpr uint8_t kGroup = 0x80;
}  // namespace param_type

inline constexpr uint8_t kParamExtPersistent = 0x01;  // extended-type bit
inline constexpr uint8_t kErrNoEnt = 2;
inline constexpr uint8_t kErrAccess = 13;
inline constexpr uint8_t kErrInval = 22;

constexpr uint8_t paramValueType(uint8_t type) {
    return type & param_type::kValueMask;
}
constexpr bool paramReadOnly(uint8_t type) {
    return (type & param_type::kReadOnly) != 0;
}
constexpr std::size_t paramValueSize(uint8_t type) {
    return std::size_t{1} << (type & 0x03u);
}
// A variable's type byte (not a group marker) whose value type is one of the eleven codes.
bool paramTypeValid(uint8_t type);

using ParamValue = ByteBuffer<8>;
constexpr bool paramValueSizeValid(std::size_t n) {
    return n == 1 || n == 2 || n == 4 || n == 8;
}

// Numeric conversion for the ground side and the firmware's table. Integers round to nearest
// and saturate; NaN becomes 0. Double has no float-only representation here: nullopt.
std::optional<ParamValue> paramValueFromFloat(uint8_t type, float value);
std::optional<float> paramValueToFloat(uint8_t type, const ParamValue& value);

// --- channel 0: TOC ---
Packet encodeParamTocInfoRequest();
Decoded<Empty> decodeParamTocInfoRequest(const Packet& p);
Packet encodeParamTocInfo(uint16_t count, uint32_t crc);  // [0x03, count, crc]
Decoded<TocInfo> decodeParamTocInfo(const Packet& p);
Packet encodeParamTocItemRequest(uint16_t id);
Decoded<uint16_t> decodeParamTocItemRequest(const Packet& p);
// nullopt: invalid type, empty/non-printable name, or group + name over 24 characters.
std::optional<Packet> encodeParamTocItem(const TocItem& item);
Packet encodeParamTocItemNotFound();
Decoded<TocItemReply> decodeParamTocItem(const Packet& p);

// --- channel 1: read ---
struct ParamReadReply {
    uint16_t id = 0;
    uint8_t status = 0;  // 0 ok, else errno (ENOENT); value empty then
    ParamValue value;
};
Packet encodeParamReadRequest(uint16_t id);
Decoded<uint16_t> decodeParamReadRequest(const Packet& p);
std::optional<Packet> encodeParamReadReply(uint16_t id, const ParamValue& value);
Packet encodeParamReadError(uint16_t id, uint8_t error = kErrNoEnt);
Decoded<ParamReadReply> decodeParamReadReply(const Packet& p);

// --- channel 2: write; the reply echoes the request, an unknown id gets [id, ENOENT] (which
// looks like a 1-byte write of 2: tell them apart by the declared type), read-only: no reply ---
struct ParamWrite {
    uint16_t id = 0;
    ParamValue value;
};
std::optional<Packet> encodeParamWrite(uint16_t id, const ParamValue& value);
Decoded<ParamWrite> decodeParamWrite(const Packet& p);
Packet paramWriteReply(const Packet& request);  // the firmware's echo
Packet encodeParamWriteNotFound(uint16_t id);
Decoded<ParamWrite> decodeParamWriteReply(const Packet& p);  // same layout as the request

// --- channel 3: misc ---
struct ParamSetByName {
    Name group;
    Name name;
    uint8_t type = 0;  // compared by the firmware after removing CORE/RO/EXTENDED
    ParamValue value;  // exactly paramValueSize(type) bytes
};
struct ParamSetByNameReply {
    Name group;
    Name name;
    uint8_t result = 0;  // 0 ok, ENOENT, EINVAL type mismatch, EACCES read-only
};
std::optional<Packet> encodeParamSetByName(const ParamSetByName& m);
Decoded<ParamSetByName> decodeParamSetByName(const Packet& p);
std::optional<Packet> encodeParamSetByNameReply(const ParamSetByNameReply& m);
Decoded<ParamSetByNameReply> decodeParamSetByNameReply(const Packet& p);

struct ParamValueUpdated {
    uint16_t id = 0;
    ParamValue value;
};
std::optional<Packet> encodeParamValueUpdated(uint16_t id, const ParamValue& value);
Decoded<ParamValueUpdated> decodeParamValueUpdated(const Packet& p);

// GET_EXTENDED_TYPE_V2 [7, id] → [7, id, result, ext type if ok];
// GET_DEFAULT_VALUE_V2 [8, id] → [8, id, result, value if ok].
struct ParamMiscReply {
    uint16_t id = 0;
    uint8_t result = 0;
    ParamValue value;  // ext type (1 byte) or default value; empty unless result == 0
};
Packet encodeParamMiscRequest(ParamMisc command, uint16_t id);
Decoded<uint16_t> decodeParamMiscRequest(const Packet& p, ParamMisc command);
std::optional<Packet> encodeParamMiscReply(ParamMisc command, const ParamMiscReply& m);
Decoded<ParamMiscReply> decodeParamMiscReply(const Packet& p, ParamMisc command);

}  // namespace ns::crtp
