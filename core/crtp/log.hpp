#pragma once
// Port 5, logging, TOC v2 (docs/crtp.md, docs/protocol.md). Channels: 0 TOC, 1 block control, 2
// data. Block ids are 8-bit, variable ids 16-bit. A block carries at most 26 data bytes.
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/crtp/packet.hpp"
#include "core/crtp/toc.hpp"
#include "core/crtp/wire.hpp"

namespace ns::crtp {

enum class LogPortChannel : uint8_t { Toc = 0, Control = 1, Data = 2 };

enum class LogControl : uint8_t {
    DeleteBlock = 0x02,
    StartBlock = 0x03,  // period in 10 ms units (u8)
    StopBlock = 0x04,
    Reset = 0x05,
    CreateBlockV2 = 0x06,
    AppendBlockV2 = 0x07,
    StartBlockV2 = 0x08,  // period in ms (u16)
};

// Log type codes (§6.2) — numbered differently from the param types.
enum class LogType : uint8_t {
    Uint8 = 1,
    Uint16 = 2,
    Uint32 = 3,
    Int8 = 4,
    Int16 = 5,
    Int32 = 6,
    Float = 7,
    Fp16 = 8,
};

inline constexpr std::size_t kLogMaxBlockBytes = 26;
inline constexpr std::size_t kLogMaxVarsPerPacket = 9;  // 2 + 9 × 3 = 29 bytes
inline constexpr uint8_t kLogMaxBlocks = 16;
inline constexpr uint8_t kLogMaxOps = 128;
inline constexpr uint8_t kLogErrNoEnt = 2;
inline constexpr uint8_t kLogErrTooBig = 7;
inline constexpr uint8_t kLogErrNoExec = 8;
inline constexpr uint8_t kLogErrNoMem = 12;
inline constexpr uint8_t kLogErrExist = 17;

constexpr bool logTypeValid(uint8_t code) {
    return code >= 1 && code <= 8;
}
// 0 for an invalid code.
std::size_t logTypeSize(uint8_t code);
inline std::size_t logTypeSize(LogType t) {
    return logTypeSize(static_cast<uint8_t>(t));
}

// Value conversion as the stock firmware's log task does it: a float sent as an integer type is
// truncated toward zero into an int32 (saturating, NaN → 0) and its low bytes are sent, so an
// out-of-range value wraps like the firmware's; FP16 is IEEE half. Writes logTypeSize bytes.
std::size_t putLogValue(LogType type, float value, std::span<uint8_t> out);
// Integer storage sent as any type (exact for integer targets, like the firmware).
std::size_t putLogValueInt(LogType type, int32_t value, std::span<uint8_t> out);
std::optional<float> getLogValue(LogType type, std::span<const uint8_t> in);

// Splits a data payload into values per `types`; false unless the sizes add up exactly.
bool unpackLogValues(std::span<const uint8_t> values, std::span<const LogType> types,
                     std::span<float> out);

// --- channel 0: TOC (types are LogType codes) ---
Packet encodeLogTocInfoRequest();
Decoded<Empty> decodeLogTocInfoRequest(const Packet& p);
Packet encodeLogTocInfo(const TocInfo& info);  // [0x03, count, crc, max blocks, max ops]
Decoded<TocInfo> decodeLogTocInfo(const Packet& p);
Packet encodeLogTocItemRequest(uint16_t id);
Decoded<uint16_t> decodeLogTocItemRequest(const Packet& p);
std::optional<Packet> encodeLogTocItem(const TocItem& item);
Packet encodeLogTocItemNotFound();
Decoded<TocItemReply> decodeLogTocItem(const Packet& p);

// --- channel 1: control ---
struct LogBlockVar {
    uint8_t format = 0;  // low nibble: type to send, high nibble: storage type (cflib)
    uint16_t var_id = 0;

    static constexpr uint8_t makeFormat(LogType send, LogType stored) {
        return static_cast<uint8_t>(static_cast<uint8_t>(send) |
                                    (static_cast<uint8_t>(stored) << 4));
    }
    constexpr LogType sendType() const { return static_cast<LogType>(format & 0x0F); }
};

struct LogBlockVars {  // create / append
    uint8_t block_id = 0;
    uint8_t count = 0;
    std::array<LogBlockVar, kLogMaxVarsPerPacket> vars{};
};

struct LogBlockStart {
    uint8_t block_id = 0;
    uint16_t period_ms = 0;  // 0 = sample once
};

struct LogControlReply {
    LogControl command = LogControl::Reset;
    uint8_t block_id = 0;
    uint8_t result = 0;  // 0 or errno
};

// nullopt: more than 9 variables, or a send type that is not a log type.
std::optional<Packet> encodeLogCreateBlock(uint8_t block_id, std::span<const LogBlockVar> vars);
std::optional<Packet> encodeLogAppendBlock(uint8_t block_id, std::span<const LogBlockVar> vars);
Decoded<LogBlockVars> decodeLogCreateBlock(const Packet& p);
Decoded<LogBlockVars> decodeLogAppendBlock(const Packet& p);

Packet encodeLogDeleteBlock(uint8_t block_id);
Decoded<uint8_t> decodeLogDeleteBlock(const Packet& p);
Packet encodeLogStopBlock(uint8_t block_id);
Decoded<uint8_t> decodeLogStopBlock(const Packet& p);
Packet encodeLogReset();
Decoded<Empty> decodeLogReset(const Packet& p);

// Legacy START_BLOCK (what cflib sends): period rounded to the nearest 10 ms unit; 0 (sample
// once) or 5..2554 ms. Anything else is refused (nullopt) rather than silently changed.
std::optional<Packet> encodeLogStartBlock(uint8_t block_id, uint16_t period_ms);
Decoded<LogBlockStart> decodeLogStartBlock(const Packet& p);  // period_ms = units × 10
Packet encodeLogStartBlockV2(uint8_t block_id, uint16_t period_ms);
Decoded<LogBlockStart> decodeLogStartBlockV2(const Packet& p);

Packet encodeLogControlReply(const LogControlReply& m);
Decoded<LogControlReply> decodeLogControlReply(const Packet& p);

// --- channel 2: data ---
struct LogData {
    uint8_t block_id = 0;
    uint32_t timestamp_ms = 0;  // 24-bit, ms since boot, wraps every ~4.66 h
    ByteBuffer<kLogMaxBlockBytes> values;
};
// nullopt if the values exceed 26 bytes. The timestamp is taken modulo 2^24.
std::optional<Packet> encodeLogData(uint8_t block_id, uint32_t timestamp_ms,
                                    std::span<const uint8_t> values);
Decoded<LogData> decodeLogData(const Packet& p);

}  // namespace ns::crtp
