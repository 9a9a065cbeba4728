#pragma once
// What bitcraze's Python client puts on the wire and how it reads the answers, built and parsed by
// hand (not with core/crtp, so a layout error in the shared codec cannot hide itself). Shared by
// the conformance tests over the CRTP router (tests/firmware) and over serve (tests/sim).
//
// A replay `R` is anything with `Bytes ask(const crtp::Packet&, const Bytes& expected)`: cflib's
// send_packet(pk, expected_reply), the payload of the one answer on the request's port and
// channel that starts with `expected` (empty when none came).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/crtp/packet.hpp"

namespace ns::cflib {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kPortCommander = 3, kPortParam = 2, kPortMem = 4, kPortLog = 5,
                              kPortHl = 8, kPortPlatform = 13, kPortLink = 15;
inline constexpr std::uint8_t kEio = 5, kEnoexec = 8;

// Log and param TOC type ids (cflib LogTocElement.types / ParamTocElement.types, stock log.h and
// param.h).
inline constexpr std::uint8_t kLogUint8 = 1, kLogUint16 = 2, kLogInt8 = 4, kLogFloat = 7;
inline constexpr std::uint8_t kParamUint8 = 0x08, kParamReadOnly = 0x40;

// cflib's CRTPPacket.set_header: port << 4 | both link bits | channel.
inline crtp::Packet cflibPacket(std::uint8_t port, std::uint8_t channel, const Bytes& data) {
    crtp::Packet p;
    p.header = static_cast<std::uint8_t>(port << 4 | 0x0C | channel);
    p.size = static_cast<std::uint8_t>(data.size());
    std::copy(data.begin(), data.end(), p.data.begin());
    return p;
}

inline crtp::Packet cflibPacket(crtp::Port port, std::uint8_t channel, const Bytes& data) {
    return cflibPacket(static_cast<std::uint8_t>(port), channel, data);
}

inline Bytes payloadOf(const crtp::Packet& p) {
    return Bytes(p.data.begin(), p.data.begin() + std::min<std::size_t>(p.size, p.data.size()));
}

inline std::uint16_t le16(const Bytes& b, std::size_t at) {
    return static_cast<std::uint16_t>(b.at(at) | b.at(at + 1) << 8);
}
inline std::uint32_t le32(const Bytes& b, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        v |= static_cast<std::uint32_t>(b.at(at + i)) << (8 * i);
    }
    return v;
}
inline float leFloat(const Bytes& b, std::size_t at) {
    return std::bit_cast<float>(le32(b, at));
}
inline void put32(Bytes& b, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
}
inline void putFloat(Bytes& b, float v) {
    put32(b, std::bit_cast<std::uint32_t>(v));
}
inline Bytes lohi(std::uint16_t id) {
    return {static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(id >> 8)};
}

inline Bytes cat(Bytes a, const Bytes& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}
inline Bytes le32Bytes(std::uint32_t v) {
    Bytes b;
    put32(b, v);
    return b;
}

struct TocEntry {
    std::uint16_t id = 0;
    std::uint8_t type = 0;
    std::string group, name;
    Bytes value;  // params only, when read: the bytes after the status
    std::string full() const { return group + "." + name; }
};

inline const TocEntry* findEntry(const std::vector<TocEntry>& toc, const std::string& full) {
    const auto it =
        std::find_if(toc.begin(), toc.end(), [&](const TocEntry& e) { return e.full() == full; });
    return it == toc.end() ? nullptr : &*it;
}

// TOC v2 item as log.c / param_logic.c send it: [2, id u16, type, group NUL, name NUL] and
// nothing after the name's NUL (cflib's log TOC parser drops the last byte as that NUL).
inline TocEntry parseTocItemV2(const Bytes& b, std::uint16_t id) {
    TocEntry e;
    EXPECT_GE(b.size(), 6u);
    if (b.size() < 6) {
        return e;
    }
    e.id = le16(b, 1);
    EXPECT_EQ(e.id, id);
    e.type = b[3];
    const auto nul1 = std::find(b.begin() + 4, b.end(), 0);
    EXPECT_NE(nul1, b.end());
    if (nul1 == b.end()) {
        return e;
    }
    e.group.assign(b.begin() + 4, nul1);
    const auto nul2 = std::find(nul1 + 1, b.end(), 0);
    EXPECT_EQ(nul2 + 1, b.end()) << e.group << ": bytes after the name's NUL";
    e.name.assign(nul1 + 1, nul2);
    EXPECT_FALSE(e.group.empty());
    EXPECT_FALSE(e.name.empty());
    return e;
}

// PlatformService.fetch_platform_informations: link source, then the protocol version.
template <class R>
int platformStage(R& c) {
    const Bytes source = c.ask(cflibPacket(kPortLink, 1, {0}), {});
    EXPECT_EQ(source.size(), 30u);  // crtpservice.c: CRTP_MAX_DATA_SIZE
    EXPECT_EQ(
        std::string(source.begin(), source.begin() + std::min<std::size_t>(18, source.size())),
        "Bitcraze Crazyflie");
    const Bytes version = c.ask(cflibPacket(kPortPlatform, 1, {0}), {0});
    EXPECT_EQ(version.size(), 5u);  // platformservice.c: [0, int32 version]
    if (version.size() != 5) {
        return -1;
    }
    const auto v = static_cast<std::int32_t>(le32(version, 1));
    EXPECT_EQ(version[1], v);  // cflib reads data[1] only
    return v;
}

// Log.refresh_toc: RESET (control channel), then TOC v2 info and every item.
template <class R>
std::vector<TocEntry> logStage(R& c) {
    const Bytes reset = c.ask(cflibPacket(kPortLog, 1, {5}), {5});
    EXPECT_EQ(reset.size(), 3u);  // log.c: [cmd, block id, result]
    EXPECT_EQ(reset.size() == 3 ? reset[2] : 0xFF, 0);
    const Bytes info = c.ask(cflibPacket(kPortLog, 0, {3}), {3});
    EXPECT_EQ(info.size(), 9u);  // [3, count u16, crc u32, max blocks, max ops]
    if (info.size() != 9) {
        return {};
    }
    EXPECT_EQ(info[7], 16);
    EXPECT_EQ(info[8], 128);
    std::vector<TocEntry> toc;
    const std::set<std::uint8_t> cflib_types = {1, 2, 3, 4, 5, 6, 7, 8};  // LogTocElement.types
    for (std::uint16_t id = 0; id < le16(info, 1); ++id) {
        const Bytes lo_hi = lohi(id);
        const Bytes item =
            c.ask(cflibPacket(kPortLog, 0, {2, lo_hi[0], lo_hi[1]}), {2, lo_hi[0], lo_hi[1]});
        toc.push_back(parseTocItemV2(item, id));
        EXPECT_TRUE(cflib_types.count(toc.back().type)) << toc.back().name;
    }
    return toc;
}

struct MemoryEntry {
    std::uint8_t id = 0, type = 0;
    std::uint32_t size = 0;
};

// Memory.refresh: the count, then the info of every id in turn (crtp_mem.c).
template <class R>
std::vector<MemoryEntry> memoryStage(R& c) {
    const Bytes count = c.ask(cflibPacket(kPortMem, 0, {1}), {1});
    EXPECT_EQ(count.size(), 2u);  // [1, count]
    if (count.size() != 2) {
        return {};
    }
    std::vector<MemoryEntry> mems;
    for (std::uint8_t id = 0; id < count[1]; ++id) {
        const Bytes info = c.ask(cflibPacket(kPortMem, 0, {2, id}), {2, id});
        // [2, id, type, size u32, serial]: at least 8 serial bytes (stock pads), at most 12.
        EXPECT_GE(info.size(), 15u);
        EXPECT_LE(info.size(), 19u);
        if (info.size() < 15) {
            return mems;
        }
        mems.push_back({id, info[2], le32(info, 3)});
    }
    return mems;
}

inline std::size_t paramValueBytes(std::uint8_t type) {
    return std::size_t{1} << (type & 0x03);  // param.h: the low two bits are the size
}

// Param.refresh_toc: TOC v2 info and items, the extended types of flagged entries, then (with
// `read_values`) request_update_of_all_params, one read per entry.
template <class R>
std::vector<TocEntry> paramStage(R& c, bool read_values = true) {
    const Bytes info = c.ask(cflibPacket(kPortParam, 0, {3}), {3});
    EXPECT_EQ(info.size(), 7u);  // [3, count u16, crc u32]
    if (info.size() != 7) {
        return {};
    }
    // ParamTocElement.types: the low nibble must be one of these or cflib raises.
    const std::set<std::uint8_t> cflib_types = {0, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11};
    std::vector<TocEntry> toc;
    for (std::uint16_t id = 0; id < le16(info, 1); ++id) {
        const Bytes lo_hi = lohi(id);
        toc.push_back(parseTocItemV2(
            c.ask(cflibPacket(kPortParam, 0, {2, lo_hi[0], lo_hi[1]}), {2, lo_hi[0], lo_hi[1]}),
            id));
        EXPECT_TRUE(cflib_types.count(toc.back().type & 0x0F)) << toc.back().name;
    }
    for (const TocEntry& e : toc) {
        if (e.type & 0x10) {  // _ExtendedTypeFetcher, MISC_GET_EXTENDED_TYPE_V2 (protocol ≥ 11)
            const Bytes lo_hi = lohi(e.id);
            const Bytes ext =
                c.ask(cflibPacket(kPortParam, 3, {7, lo_hi[0], lo_hi[1]}), {7, lo_hi[0], lo_hi[1]});
            EXPECT_EQ(ext.size(), 5u) << e.name;  // [7, id u16, status 0, extended type]
        }
    }
    for (TocEntry& e : toc) {
        if (!read_values) {
            break;
        }
        const Bytes value = c.ask(cflibPacket(kPortParam, 1, lohi(e.id)), lohi(e.id));
        // [id u16, status 0, value]: cflib strips the status and struct.unpack()s the rest,
        // which raises unless its length is exactly the type's.
        EXPECT_EQ(value.size(), 3 + paramValueBytes(e.type)) << e.full();
        EXPECT_EQ(value.size() > 2 ? value[2] : 0xFF, 0) << e.full();
        if (value.size() > 3) {
            e.value.assign(value.begin() + 3, value.end());
        }
    }
    return toc;
}

// ---- Requests of cflib's helpers, byte for byte ----

// Param.set_value → _ParamUpdater: [id u16, value] on the write channel; the answer echoes the
// id (param_logic.c sends the packet back with the value now stored).
inline crtp::Packet paramWrite(std::uint16_t id, const Bytes& value) {
    Bytes b = lohi(id);
    b.insert(b.end(), value.begin(), value.end());
    return cflibPacket(kPortParam, 2, b);
}

// LogVariable.get_storage_and_fetch_byte: fetch | stored << 4, stored = fetch when the client
// names a type (every cfclient block), the TOC type when it names none (add_config resolves it).
struct LogVar {
    std::uint16_t id = 0;
    std::uint8_t fetch = 0;
};
inline crtp::Packet logCreateV2(std::uint8_t block, const std::vector<LogVar>& vars) {
    Bytes b = {6, block};  // CMD_CREATE_BLOCK_V2 on CHAN_SETTINGS
    for (const LogVar& v : vars) {
        b.push_back(static_cast<std::uint8_t>(v.fetch | v.fetch << 4));
        b.push_back(static_cast<std::uint8_t>(v.id));
        b.push_back(static_cast<std::uint8_t>(v.id >> 8));
    }
    return cflibPacket(kPortLog, 1, b);
}
// LogConfig: period = int(period_in_ms / 10).
inline crtp::Packet logStart(std::uint8_t block, int period_ms) {
    return cflibPacket(kPortLog, 1, {3, block, static_cast<std::uint8_t>(period_ms / 10)});
}
inline crtp::Packet logStop(std::uint8_t block) {
    return cflibPacket(kPortLog, 1, {4, block});
}
inline crtp::Packet logDelete(std::uint8_t block) {
    return cflibPacket(kPortLog, 1, {2, block});
}

// cflib's LogTocElement.get_size_from_id.
inline std::size_t logTypeBytes(std::uint8_t type) {
    switch (type) {
        case 1:
        case 4:
            return 1;
        case 2:
        case 5:
        case 8:
            return 2;
        default:
            return 4;
    }
}

// HighLevelCommander, port 8 channel 0.
inline crtp::Packet hlTakeoffOrLand(std::uint8_t command, float height_m, float duration_s,
                                    std::uint8_t group_mask, float yaw_rad, bool use_current_yaw) {
    Bytes b = {command, group_mask};  // '<BBff?f'
    putFloat(b, height_m);
    putFloat(b, yaw_rad);
    b.push_back(use_current_yaw ? 1 : 0);
    putFloat(b, duration_s);
    return cflibPacket(kPortHl, 0, b);
}
// takeoff(h, d): yaw defaults to 0.0, so use_current_yaw is False.
inline crtp::Packet hlTakeoff(float height_m, float duration_s, std::uint8_t group_mask = 0) {
    return hlTakeoffOrLand(7, height_m, duration_s, group_mask, 0.0f, false);
}
inline crtp::Packet hlLand(float height_m, float duration_s, std::uint8_t group_mask = 0) {
    return hlTakeoffOrLand(8, height_m, duration_s, group_mask, 0.0f, false);
}
inline crtp::Packet hlStop(std::uint8_t group_mask = 0) {
    return cflibPacket(kPortHl, 0, {3, group_mask});
}
// define_trajectory: '<BBBBIB' command, id, location MEM (1), type, offset, n_pieces.
inline crtp::Packet hlDefineTrajectory(std::uint8_t id, std::uint32_t offset, std::uint8_t pieces,
                                       std::uint8_t type = 0) {
    Bytes b = {6, id, 1, type};
    put32(b, offset);
    b.push_back(pieces);
    return cflibPacket(kPortHl, 0, b);
}
// start_trajectory (protocol ≥ 10): '<BBBBBBf' command 13, group mask, relative position,
// relative yaw, reversed, id, time scale.
inline crtp::Packet hlStartTrajectory2(std::uint8_t id, float time_scale, bool relative_position,
                                       std::uint8_t group_mask = 0) {
    Bytes b = {13, group_mask, static_cast<std::uint8_t>(relative_position ? 1 : 0), 0, 0, id};
    putFloat(b, time_scale);
    return cflibPacket(kPortHl, 0, b);
}

// Crazyflie.close_link → commander.send_setpoint(0, 0, 0, 0): '<fffH' roll, -pitch, yawrate,
// thrust on port 3 channel 0 (14 zero bytes: the ints pack as +0.0), then the link closes.
inline crtp::Packet closeLinkSetpoint() {
    return cflibPacket(kPortCommander, 0, Bytes(14, 0));
}

// commander.send_notify_setpoint_stop(ms): '<BI' on port 7 (generic commander), channel 1
// (meta commands), type 0: hands the priority back to the high-level commander.
inline crtp::Packet notifySetpointStop(std::uint32_t remain_valid_ms = 0) {
    Bytes b = {0};
    put32(b, remain_valid_ms);
    return cflibPacket(7, 1, b);
}

// Poly4D.pack: '<ffffffff' for x, y, z, yaw, then '<f' duration (132 bytes).
inline Bytes packPiece(const std::array<std::array<float, 8>, 4>& axes, float duration_s) {
    Bytes b;
    for (const auto& axis : axes) {
        for (float v : axis) {
            putFloat(b, v);
        }
    }
    putFloat(b, duration_s);
    return b;
}

}  // namespace ns::cflib
