#include "core/crtp/log.hpp"

#include <bit>
#include <cmath>

#include "core/crtp/fp16.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t ch(LogPortChannel c) {
    return static_cast<uint8_t>(c);
}
constexpr uint8_t cmd(LogControl c) {
    return static_cast<uint8_t>(c);
}

bool tocTypeValid(uint8_t type) {
    return logTypeValid(type);
}

void putLe(uint32_t v, std::size_t n, std::span<uint8_t> out) {
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = static_cast<uint8_t>(v >> (8 * i));
    }
}

uint32_t getLe(std::span<const uint8_t> in, std::size_t n) {
    uint32_t v = 0;
    for (std::size_t i = 0; i < n; ++i) {
        v |= static_cast<uint32_t>(in[i]) << (8 * i);
    }
    return v;
}

// C's float→int32 conversion with its undefined cases (NaN, out of range) made defined.
int32_t truncToInt32(float v) {
    if (std::isnan(v)) {
        return 0;
    }
    if (v >= 2147483648.0f) {
        return INT32_MAX;
    }
    if (v <= -2147483648.0f) {
        return INT32_MIN;
    }
    return static_cast<int32_t>(v);
}

Packet blockOnly(LogControl c, uint8_t block_id) {
    Packet p;
    Writer(p, Port::Log, ch(LogPortChannel::Control), kLinkBitsHost).u8(cmd(c)).u8(block_id);
    return p;
}

Decoded<uint8_t> decodeBlockOnly(const Packet& p, LogControl c) {
    DecodeError e = checkCommand(p, Port::Log, ch(LogPortChannel::Control), cmd(c));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 2);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<uint8_t>(e);
    }
    return decodeOk(p.data[1]);
}

std::optional<Packet> encodeVars(LogControl c, uint8_t block_id,
                                 std::span<const LogBlockVar> vars) {
    if (vars.size() > kLogMaxVarsPerPacket) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, Port::Log, ch(LogPortChannel::Control), kLinkBitsHost);
    w.u8(cmd(c)).u8(block_id);
    for (const LogBlockVar& v : vars) {
        if (!logTypeValid(v.format & 0x0F)) {
            return std::nullopt;
        }
        w.u8(v.format).u16(v.var_id);
    }
    return p;
}

Decoded<LogBlockVars> decodeVars(const Packet& p, LogControl c) {
    const DecodeError e = checkCommand(p, Port::Log, ch(LogPortChannel::Control), cmd(c));
    if (e != DecodeError::Ok) {
        return decodeFail<LogBlockVars>(e);
    }
    if (p.size < 2) {
        return decodeFail<LogBlockVars>(DecodeError::TooShort);
    }
    if ((p.size - 2) % 3 != 0) {
        return decodeFail<LogBlockVars>(DecodeError::BadLength);
    }
    Reader r(p);
    r.u8();
    LogBlockVars m;
    m.block_id = r.u8();
    m.count = static_cast<uint8_t>((p.size - 2) / 3);  // ≤ 9 since size ≤ 30
    for (uint8_t i = 0; i < m.count; ++i) {
        m.vars[i].format = r.u8();
        m.vars[i].var_id = r.u16();
        if (!logTypeValid(m.vars[i].format & 0x0F)) {
            return decodeFail<LogBlockVars>(DecodeError::OutOfRange);
        }
    }
    return decodeOk(m);
}

}  // namespace

std::size_t logTypeSize(uint8_t code) {
    switch (code) {
        case 1:
        case 4:
            return 1;
        case 2:
        case 5:
        case 8:
            return 2;
        case 3:
        case 6:
        case 7:
            return 4;
        default:
            return 0;
    }
}

std::size_t putLogValue(LogType type, float value, std::span<uint8_t> out) {
    const std::size_t n = logTypeSize(type);
    if (n == 0 || out.size() < n) {
        return 0;
    }
    switch (type) {
        case LogType::Float:
            putLe(std::bit_cast<uint32_t>(value), 4, out);
            break;
        case LogType::Fp16:
            putLe(halfFromFloat(value), 2, out);
            break;
        default:
            putLe(static_cast<uint32_t>(truncToInt32(value)), n, out);
            break;
    }
    return n;
}

std::size_t putLogValueInt(LogType type, int32_t value, std::span<uint8_t> out) {
    const std::size_t n = logTypeSize(type);
    if (n == 0 || out.size() < n) {
        return 0;
    }
    switch (type) {
        case LogType::Float:
            putLe(std::bit_cast<uint32_t>(static_cast<float>(value)), 4, out);
            break;
        case LogType::Fp16:
            putLe(halfFromFloat(static_cast<float>(value)), 2, out);
            break;
        default:
            putLe(static_cast<uint32_t>(value), n, out);
            break;
    }
    return n;
}

std::optional<float> getLogValue(LogType type, std::span<const uint8_t> in) {
    const std::size_t n = logTypeSize(type);
    if (n == 0 || in.size() < n) {
        return std::nullopt;
    }
    const uint32_t raw = getLe(in, n);
    switch (type) {
        case LogType::Uint8:
        case LogType::Uint16:
        case LogType::Uint32:
            return static_cast<float>(raw);
        case LogType::Int8:
            return static_cast<float>(static_cast<int8_t>(raw));
        case LogType::Int16:
            return static_cast<float>(static_cast<int16_t>(raw));
        case LogType::Int32:
            return static_cast<float>(static_cast<int32_t>(raw));
        case LogType::Float:
            return std::bit_cast<float>(raw);
        case LogType::Fp16:
            return floatFromHalf(static_cast<uint16_t>(raw));
    }
    return std::nullopt;
}

bool unpackLogValues(std::span<const uint8_t> values, std::span<const LogType> types,
                     std::span<float> out) {
    if (out.size() < types.size()) {
        return false;
    }
    std::size_t pos = 0;
    for (std::size_t i = 0; i < types.size(); ++i) {
        const std::size_t n = logTypeSize(types[i]);
        if (n == 0 || pos + n > values.size()) {
            return false;
        }
        const auto v = getLogValue(types[i], values.subspan(pos, n));
        if (!v) {
            return false;
        }
        out[i] = *v;
        pos += n;
    }
    return pos == values.size();
}

// --- TOC ---
Packet encodeLogTocInfoRequest() {
    return detail::encodeTocInfoRequest(Port::Log);
}
Decoded<Empty> decodeLogTocInfoRequest(const Packet& p) {
    return detail::decodeTocInfoRequest(p, Port::Log);
}
Packet encodeLogTocInfo(const TocInfo& info) {
    return detail::encodeTocInfo(Port::Log, info, true);
}
Decoded<TocInfo> decodeLogTocInfo(const Packet& p) {
    return detail::decodeTocInfo(p, Port::Log, true);
}
Packet encodeLogTocItemRequest(uint16_t id) {
    return detail::encodeTocItemRequest(Port::Log, id);
}
Decoded<uint16_t> decodeLogTocItemRequest(const Packet& p) {
    return detail::decodeTocItemRequest(p, Port::Log);
}
std::optional<Packet> encodeLogTocItem(const TocItem& item) {
    return detail::encodeTocItem(Port::Log, item, tocTypeValid);
}
Packet encodeLogTocItemNotFound() {
    return detail::encodeTocItemNotFound(Port::Log);
}
Decoded<TocItemReply> decodeLogTocItem(const Packet& p) {
    return detail::decodeTocItem(p, Port::Log, tocTypeValid);
}

// --- control ---
std::optional<Packet> encodeLogCreateBlock(uint8_t block_id, std::span<const LogBlockVar> vars) {
    return encodeVars(LogControl::CreateBlockV2, block_id, vars);
}
std::optional<Packet> encodeLogAppendBlock(uint8_t block_id, std::span<const LogBlockVar> vars) {
    return encodeVars(LogControl::AppendBlockV2, block_id, vars);
}
Decoded<LogBlockVars> decodeLogCreateBlock(const Packet& p) {
    return decodeVars(p, LogControl::CreateBlockV2);
}
Decoded<LogBlockVars> decodeLogAppendBlock(const Packet& p) {
    return decodeVars(p, LogControl::AppendBlockV2);
}

Packet encodeLogDeleteBlock(uint8_t block_id) {
    return blockOnly(LogControl::DeleteBlock, block_id);
}
Decoded<uint8_t> decodeLogDeleteBlock(const Packet& p) {
    return decodeBlockOnly(p, LogControl::DeleteBlock);
}
Packet encodeLogStopBlock(uint8_t block_id) {
    return blockOnly(LogControl::StopBlock, block_id);
}
Decoded<uint8_t> decodeLogStopBlock(const Packet& p) {
    return decodeBlockOnly(p, LogControl::StopBlock);
}

Packet encodeLogReset() {
    Packet p;
    Writer(p, Port::Log, ch(LogPortChannel::Control), kLinkBitsHost).u8(cmd(LogControl::Reset));
    return p;
}

Decoded<Empty> decodeLogReset(const Packet& p) {
    DecodeError e = checkCommand(p, Port::Log, ch(LogPortChannel::Control), cmd(LogControl::Reset));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return Decoded<Empty>{e, {}};
}

std::optional<Packet> encodeLogStartBlock(uint8_t block_id, uint16_t period_ms) {
    const unsigned units = (period_ms + 5u) / 10u;
    if (period_ms != 0 && (units == 0 || units > 255)) {
        return std::nullopt;
    }
    Packet p;
    Writer(p, Port::Log, ch(LogPortChannel::Control), kLinkBitsHost)
        .u8(cmd(LogControl::StartBlock))
        .u8(block_id)
        .u8(static_cast<uint8_t>(units));
    return p;
}

Decoded<LogBlockStart> decodeLogStartBlock(const Packet& p) {
    DecodeError e =
        checkCommand(p, Port::Log, ch(LogPortChannel::Control), cmd(LogControl::StartBlock));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 3);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<LogBlockStart>(e);
    }
    return decodeOk(LogBlockStart{p.data[1], static_cast<uint16_t>(p.data[2] * 10u)});
}

Packet encodeLogStartBlockV2(uint8_t block_id, uint16_t period_ms) {
    Packet p;
    Writer(p, Port::Log, ch(LogPortChannel::Control), kLinkBitsHost)
        .u8(cmd(LogControl::StartBlockV2))
        .u8(block_id)
        .u16(period_ms);
    return p;
}

Decoded<LogBlockStart> decodeLogStartBlockV2(const Packet& p) {
    DecodeError e =
        checkCommand(p, Port::Log, ch(LogPortChannel::Control), cmd(LogControl::StartBlockV2));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 4);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<LogBlockStart>(e);
    }
    return decodeOk(LogBlockStart{p.data[1], static_cast<uint16_t>(p.data[2] | (p.data[3] << 8))});
}

Packet encodeLogControlReply(const LogControlReply& m) {
    Packet p;
    Writer(p, Port::Log, ch(LogPortChannel::Control), kLinkBitsVehicle)
        .u8(cmd(m.command))
        .u8(m.block_id)
        .u8(m.result);
    return p;
}

Decoded<LogControlReply> decodeLogControlReply(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Log, ch(LogPortChannel::Control));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 3);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<LogControlReply>(e);
    }
    const uint8_t c = p.data[0];
    if (c < cmd(LogControl::DeleteBlock) || c > cmd(LogControl::StartBlockV2)) {
        return decodeFail<LogControlReply>(DecodeError::WrongCommand);
    }
    return decodeOk(LogControlReply{static_cast<LogControl>(c), p.data[1], p.data[2]});
}

// --- data ---
std::optional<Packet> encodeLogData(uint8_t block_id, uint32_t timestamp_ms,
                                    std::span<const uint8_t> values) {
    if (values.size() > kLogMaxBlockBytes) {
        return std::nullopt;
    }
    Packet p;
    Writer(p, Port::Log, ch(LogPortChannel::Data), kLinkBitsVehicle)
        .u8(block_id)
        .u24(timestamp_ms & 0xFFFFFFu)
        .bytes(values);
    return p;
}

Decoded<LogData> decodeLogData(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Log, ch(LogPortChannel::Data));
    if (e != DecodeError::Ok) {
        return decodeFail<LogData>(e);
    }
    if (p.size < 4) {
        return decodeFail<LogData>(DecodeError::TooShort);
    }
    Reader r(p);
    LogData m;
    m.block_id = r.u8();
    m.timestamp_ms = r.u24();
    m.values.assign(r.restBytes());  // ≤ 26 by construction of a valid packet
    return decodeOk(m);
}

}  // namespace ns::crtp
