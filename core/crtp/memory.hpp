#pragma once
// Port 4: the memory subsystem (docs/crtp.md, docs/protocol.md). Channel 0 lists the memories
// (count, then type / size / serial per id), channel 1 reads and channel 2 writes bytes of one
// memory by id and address. Read and write replies echo [id, address] and add a status byte:
// 0 or EIO (5) — the stock firmware has no other code on this port. Also the byte layout of a
// poly4d trajectory piece as it lies in the trajectory memory (type 0x12).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/crtp/packet.hpp"
#include "core/crtp/wire.hpp"

namespace ns::crtp {

enum class MemChannel : uint8_t {
    Info = 0,
    Read = 1,
    Write = 2,
};

enum class MemInfoCommand : uint8_t {
    Version = 0,  // named by cflib, never sent; the firmware ignores it
    Count = 1,
    Details = 2,
};

// Memory type codes of the info reply (stock mem.h; cflib memory_element.py).
namespace mem_type {
inline constexpr uint8_t kI2cEeprom = 0x00;
inline constexpr uint8_t kOneWire = 0x01;
inline constexpr uint8_t kLedDriver = 0x10;
inline constexpr uint8_t kLoco = 0x11;
inline constexpr uint8_t kTrajectory = 0x12;
inline constexpr uint8_t kLoco2 = 0x13;
inline constexpr uint8_t kLighthouse = 0x14;
inline constexpr uint8_t kTester = 0x15;
inline constexpr uint8_t kUsd = 0x16;
inline constexpr uint8_t kLedTiming = 0x17;
inline constexpr uint8_t kApp = 0x18;
inline constexpr uint8_t kDeckMemory = 0x19;
}  // namespace mem_type

inline constexpr uint8_t kMemStatusOk = 0;
inline constexpr uint8_t kMemStatusIoError = 5;  // EIO: any refused read or write
// The info reply always carries 8 serial bytes (zeros for memories without one): older clients
// read exactly 8, so the firmware pads shorter serials.
inline constexpr std::size_t kMemSerialBytes = 8;
inline constexpr std::size_t kMemMaxReadBytes = kMaxPayload - 6;   // 24 after [id, addr, status]
inline constexpr std::size_t kMemMaxWriteBytes = kMaxPayload - 5;  // 25 after [id, addr]
// cflib splits every read and write into chunks of this many bytes.
inline constexpr std::size_t kMemClientChunkBytes = 24;

// Channel 0, [1] → [1, count].
Packet encodeMemCountRequest();
Decoded<Empty> decodeMemCountRequest(const Packet& p);
struct MemCount {
    uint8_t count = 0;
};
Packet encodeMemCountReply(const MemCount& m);
Decoded<MemCount> decodeMemCountReply(const Packet& p);

// Channel 0, [2, id] → [2, id, type, size u32, serial × 8] (15 bytes).
struct MemInfoRequest {
    uint8_t id = 0;
};
Packet encodeMemInfoRequest(const MemInfoRequest& m);
Decoded<MemInfoRequest> decodeMemInfoRequest(const Packet& p);
struct MemInfo {
    uint8_t id = 0;
    uint8_t type = 0;
    uint32_t size_bytes = 0;
    std::array<uint8_t, kMemSerialBytes> serial{};
};
Packet encodeMemInfoReply(const MemInfo& m);
// Accepts up to 12 serial bytes (the firmware's maximum), keeps the first 8.
Decoded<MemInfo> decodeMemInfoReply(const Packet& p);

// Channel 1, [id, addr u32, length] → [id, addr u32, status, data × length] (data only when
// status is 0). Any length 0..255 decodes; the vehicle refuses more than kMemMaxReadBytes.
struct MemReadRequest {
    uint8_t id = 0;
    uint32_t address = 0;
    uint8_t length = 0;
};
Packet encodeMemReadRequest(const MemReadRequest& m);
Decoded<MemReadRequest> decodeMemReadRequest(const Packet& p);
struct MemReadReply {
    uint8_t id = 0;
    uint32_t address = 0;
    uint8_t status = kMemStatusOk;
    ByteBuffer<kMemMaxReadBytes> data;
};
std::optional<Packet> encodeMemReadReply(const MemReadReply& m);
Decoded<MemReadReply> decodeMemReadReply(const Packet& p);

// Channel 2, [id, addr u32, data × 0..25] → [id, addr u32, status].
struct MemWriteRequest {
    uint8_t id = 0;
    uint32_t address = 0;
    ByteBuffer<kMemMaxWriteBytes> data;
};
std::optional<Packet> encodeMemWriteRequest(const MemWriteRequest& m);
Decoded<MemWriteRequest> decodeMemWriteRequest(const Packet& p);
struct MemWriteReply {
    uint8_t id = 0;
    uint32_t address = 0;
    uint8_t status = kMemStatusOk;
};
Packet encodeMemWriteReply(const MemWriteReply& m);
Decoded<MemWriteReply> decodeMemWriteReply(const Packet& p);

// ---- Trajectory memory contents (stock pptraj.h `struct poly4d`, cflib Poly4D.pack) ----

inline constexpr uint32_t kTrajectoryMemoryBytes = 4096;
inline constexpr std::size_t kPolyCoefficients = 8;  // degree 7, ascending powers of t
// 4 axes × 8 float coefficients (x, y, z, yaw in rad), then the duration in s: 33 floats.
inline constexpr std::size_t kPoly4dBytes = (4 * kPolyCoefficients + 1) * 4;
inline constexpr std::size_t kPoly4dMaxPieces = kTrajectoryMemoryBytes / kPoly4dBytes;  // 31

struct Poly4dPiece {
    // axes[0..3] = x, y, z, yaw; axes[a][k] multiplies t^k (t from the piece's start).
    std::array<std::array<float, kPolyCoefficients>, 4> axes{};
    float duration_s = 0.0f;
};
// Little-endian floats, in the order above. Unpacking never rejects: the memory holds whatever
// a client wrote, and the planner decides what it can fly.
void packPoly4d(const Poly4dPiece& piece, std::span<uint8_t, kPoly4dBytes> out);
Poly4dPiece unpackPoly4d(std::span<const uint8_t, kPoly4dBytes> in);

}  // namespace ns::crtp
