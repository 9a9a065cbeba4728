// Conformance with bitcraze's Python client: what cflib's Crazyflie.open_link sends, packet by
// packet, against the vehicle's CRTP router, and every answer checked byte by byte against the
// stock firmware's layouts (crtpservice.c, platformservice.c, log.c, crtp_mem.c,
// param_logic.c). Then a trajectory upload as cflib's TrajectoryMemory.write_data does it.
//
// Packets are built and answers parsed by hand here, not with core/crtp, so a layout error in
// the shared codec cannot hide itself. An answer is what cflib's send_packet(expected_reply)
// waits for: a packet on the request's port and channel whose payload starts with the expected
// bytes (Crazyflie._check_for_answers). cflib resends forever when none comes — the
// "Connecting…" hang of a vehicle that never answers the memory count.
#include <bit>
#include <cstring>
#include <initializer_list>
#include <map>
#include <set>
#include <string>

#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kPortParam = 2, kPortMem = 4, kPortLog = 5, kPortPlatform = 13,
                       kPortLink = 15;
constexpr std::uint8_t kEio = 5;

// cflib's CRTPPacket.set_header: port << 4 | both link bits | channel.
crtp::Packet cflibPacket(std::uint8_t port, std::uint8_t channel, const Bytes& data) {
    crtp::Packet p;
    p.header = static_cast<std::uint8_t>(port << 4 | 0x0C | channel);
    p.size = static_cast<std::uint8_t>(data.size());
    std::copy(data.begin(), data.end(), p.data.begin());
    return p;
}

std::uint16_t le16(const Bytes& b, std::size_t at) {
    return static_cast<std::uint16_t>(b.at(at) | b.at(at + 1) << 8);
}
std::uint32_t le32(const Bytes& b, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        v |= static_cast<std::uint32_t>(b.at(at + i)) << (8 * i);
    }
    return v;
}
void put32(Bytes& b, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
}

struct CflibReplay {
    // cflib's send_packet(pk, expected_reply): the payload of the one answer on the request's
    // port and channel that starts with `expected`; a failure (and empty) if none or several.
    Bytes ask(const crtp::Packet& request, const Bytes& expected) {
        f.take(request.port(), request.channel());
        f.send(request);
        f.tick();  // anything a service answers from its tick comes now
        std::vector<Bytes> answers;
        for (const crtp::Packet& p : f.take(request.port(), request.channel())) {
            Bytes b(p.data.begin(), p.data.begin() + p.size);
            if (b.size() >= expected.size() &&
                std::equal(expected.begin(), expected.end(), b.begin())) {
                answers.push_back(b);
            }
        }
        EXPECT_EQ(answers.size(), 1u)
            << "port " << int(request.port()) << " ch " << int(request.channel()) << " cmd "
            << (request.size ? int(request.data[0]) : -1);
        return answers.size() == 1 ? answers.front() : Bytes{};
    }

    test::RouterFixture f;
};

struct TocEntry {
    std::uint16_t id = 0;
    std::uint8_t type = 0;
    std::string group, name;
};

// TOC v2 item as log.c / param_logic.c send it: [2, id u16, type, group NUL, name NUL] and
// nothing after the name's NUL (cflib's log TOC parser drops the last byte as that NUL).
TocEntry parseTocItemV2(const Bytes& b, std::uint16_t id) {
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
int platformStage(CflibReplay& c) {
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
std::vector<TocEntry> logStage(CflibReplay& c) {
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
        const Bytes lo_hi = {static_cast<std::uint8_t>(id), static_cast<std::uint8_t>(id >> 8)};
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
std::vector<MemoryEntry> memoryStage(CflibReplay& c) {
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

std::size_t paramValueBytes(std::uint8_t type) {
    return std::size_t{1} << (type & 0x03);  // param.h: the low two bits are the size
}

// Param.refresh_toc: TOC v2 info and items, the extended types of flagged entries, then
// request_update_of_all_params (one read per entry).
std::vector<TocEntry> paramStage(CflibReplay& c) {
    const Bytes info = c.ask(cflibPacket(kPortParam, 0, {3}), {3});
    EXPECT_EQ(info.size(), 7u);  // [3, count u16, crc u32]
    if (info.size() != 7) {
        return {};
    }
    // ParamTocElement.types: the low nibble must be one of these or cflib raises.
    const std::set<std::uint8_t> cflib_types = {0, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11};
    std::vector<TocEntry> toc;
    for (std::uint16_t id = 0; id < le16(info, 1); ++id) {
        const auto lo = static_cast<std::uint8_t>(id), hi = static_cast<std::uint8_t>(id >> 8);
        toc.push_back(
            parseTocItemV2(c.ask(cflibPacket(kPortParam, 0, {2, lo, hi}), {2, lo, hi}), id));
        EXPECT_TRUE(cflib_types.count(toc.back().type & 0x0F)) << toc.back().name;
    }
    for (const TocEntry& e : toc) {
        if (e.type & 0x10) {  // _ExtendedTypeFetcher, MISC_GET_EXTENDED_TYPE_V2 (protocol ≥ 11)
            const auto lo = static_cast<std::uint8_t>(e.id),
                       hi = static_cast<std::uint8_t>(e.id >> 8);
            const Bytes ext = c.ask(cflibPacket(kPortParam, 3, {7, lo, hi}), {7, lo, hi});
            EXPECT_EQ(ext.size(), 5u) << e.name;  // [7, id u16, status 0, extended type]
        }
    }
    for (const TocEntry& e : toc) {
        const auto lo = static_cast<std::uint8_t>(e.id), hi = static_cast<std::uint8_t>(e.id >> 8);
        const Bytes value = c.ask(cflibPacket(kPortParam, 1, {lo, hi}), {lo, hi});
        // [id u16, status 0, value]: cflib strips the status and struct.unpack()s the rest,
        // which raises unless its length is exactly the type's.
        EXPECT_EQ(value.size(), 3 + paramValueBytes(e.type)) << e.group << "." << e.name;
        EXPECT_EQ(value.size() > 2 ? value[2] : 0xFF, 0) << e.group << "." << e.name;
    }
    return toc;
}

TEST(CrtpConformanceCflib, OpenLinkSequenceIsAnsweredAsStock) {
    CflibReplay c;
    const int version = platformStage(c);
    // cflib switches to the TOC v2 commands from protocol 4, to misc v2 from 11.
    EXPECT_GE(version, 11);

    const std::vector<TocEntry> log_toc = logStage(c);
    EXPECT_FALSE(log_toc.empty());

    const std::vector<MemoryEntry> mems = memoryStage(c);
    ASSERT_FALSE(mems.empty());
    int trajectories = 0;
    for (const MemoryEntry& m : mems) {
        if (m.type == 0x12) {  // MEM_TYPE_TRAJ: cflib builds a TrajectoryMemory for it
            ++trajectories;
            EXPECT_EQ(m.size, 4096u);  // crtp_commander_high_level.c TRAJECTORY_MEMORY_SIZE
        }
    }
    EXPECT_EQ(trajectories, 1);

    const std::vector<TocEntry> param_toc = paramStage(c);
    EXPECT_FALSE(param_toc.empty());
    std::set<std::string> names;
    for (const TocEntry& e : param_toc) {
        EXPECT_TRUE(names.insert(e.group + "." + e.name).second) << "duplicate " << e.name;
    }
    EXPECT_EQ(c.f.router.rejected(), 0u);
}

TEST(CrtpConformanceCflib, MemoryInfoCarriesTheStockSerialPadding) {
    CflibReplay c;
    const Bytes info = c.ask(cflibPacket(kPortMem, 0, {2, 0}), {2, 0});
    ASSERT_EQ(info.size(), 15u);  // the trajectory memory has no serial: 8 zero bytes
    EXPECT_EQ(info[2], 0x12);
    EXPECT_EQ(le32(info, 3), 4096u);
    EXPECT_TRUE(std::all_of(info.begin() + 7, info.end(), [](std::uint8_t b) { return b == 0; }));
}

// ---- Trajectory upload as cflib's TrajectoryMemory.write_data does it ----

// Poly4D.pack: '<ffffffff' for x, y, z, yaw, then '<f' duration (132 bytes).
Bytes packPiece(const std::array<std::array<float, 8>, 4>& axes, float duration_s) {
    Bytes b;
    for (const auto& axis : axes) {
        for (float v : axis) {
            put32(b, std::bit_cast<std::uint32_t>(v));
        }
    }
    put32(b, std::bit_cast<std::uint32_t>(duration_s));
    return b;
}

std::array<std::array<float, 8>, 4> pieceAxes(int piece) {
    std::array<std::array<float, 8>, 4> axes{};
    for (int a = 0; a < 4; ++a) {
        for (int k = 0; k < 8; ++k) {
            axes[a][k] = 0.001f * static_cast<float>((piece + 1) * 100 + a * 10 + k) *
                         (k % 2 ? -1.0f : 1.0f);
        }
    }
    return axes;
}

Bytes trajectoryBytes(int pieces) {
    Bytes data;
    for (int i = 0; i < pieces; ++i) {
        const Bytes piece = packPiece(pieceAxes(i), 0.25f + 0.01f * static_cast<float>(i));
        data.insert(data.end(), piece.begin(), piece.end());
    }
    return data;
}

// Memory.write → _WriteRequest: chunks of 24 bytes, [id, addr u32, data], each waiting for
// [id, addr u32, status]; a non-zero status ends the request (mem_write_failed_cb).
// Returns the address of the failed chunk, or nullopt when all were accepted.
std::optional<std::uint32_t> cflibWrite(CflibReplay& c, std::uint8_t id, std::uint32_t addr,
                                        const Bytes& data, std::uint8_t* failed_status = nullptr) {
    for (std::size_t done = 0; done < data.size(); done += 24) {
        const std::size_t n = std::min<std::size_t>(24, data.size() - done);
        const auto at = static_cast<std::uint32_t>(addr + done);
        Bytes head = {id};
        put32(head, at);
        Bytes pk = head;
        pk.insert(pk.end(), data.begin() + static_cast<std::ptrdiff_t>(done),
                  data.begin() + static_cast<std::ptrdiff_t>(done + n));
        const Bytes reply = c.ask(cflibPacket(kPortMem, 2, pk), head);
        EXPECT_EQ(reply.size(), 6u);  // crtp_mem.c: the head echoed, then the status
        if (reply.size() != 6) {
            return at;
        }
        if (reply[5] != 0) {
            if (failed_status) {
                *failed_status = reply[5];
            }
            return at;
        }
    }
    return std::nullopt;
}

// Memory.read → _ReadRequest: [id, addr u32, len ≤ 24], answer [id, addr u32, status, data].
std::optional<Bytes> cflibRead(CflibReplay& c, std::uint8_t id, std::uint32_t addr,
                               std::size_t length) {
    Bytes out;
    while (out.size() < length) {
        const auto n = static_cast<std::uint8_t>(std::min<std::size_t>(24, length - out.size()));
        const auto at = static_cast<std::uint32_t>(addr + out.size());
        Bytes head = {id};
        put32(head, at);
        Bytes pk = head;
        pk.push_back(n);
        const Bytes reply = c.ask(cflibPacket(kPortMem, 1, pk), head);
        if (reply.size() < 6 || reply[5] != 0) {
            EXPECT_EQ(reply.size(), 6u);  // a refused read carries no data
            return std::nullopt;
        }
        EXPECT_EQ(reply.size(), 6u + n);
        out.insert(out.end(), reply.begin() + 6, reply.end());
    }
    return out;
}

std::uint8_t trajectoryMemoryId(CflibReplay& c) {
    for (const MemoryEntry& m : memoryStage(c)) {
        if (m.type == 0x12) {
            return m.id;
        }
    }
    ADD_FAILURE() << "no trajectory memory";
    return 0;
}

TEST(CrtpConformanceCflib, TrajectoryUploadReadsBackIdenticallyAndReachesThePlanner) {
    CflibReplay c;
    const std::uint8_t id = trajectoryMemoryId(c);
    const Bytes data = trajectoryBytes(10);  // 1320 bytes: 55 chunks
    EXPECT_EQ(cflibWrite(c, id, 0, data), std::nullopt);
    const auto back = cflibRead(c, id, 0, data.size());
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, data);

    // The planner's view of the same bytes: the pieces with their floats in order.
    const TrajectoryMemory& mem = c.f.router.trajectoryMemory();
    EXPECT_TRUE(std::equal(data.begin(), data.end(), mem.bytes().begin()));
    for (int i = 0; i < 10; ++i) {
        const auto piece = mem.poly4d(0, static_cast<std::uint32_t>(i));
        ASSERT_TRUE(piece) << i;
        EXPECT_EQ(piece->axes, pieceAxes(i)) << i;
        EXPECT_EQ(piece->duration_s, 0.25f + 0.01f * static_cast<float>(i));
    }
    EXPECT_EQ(mem.writeCount(), 55u);
}

TEST(CrtpConformanceCflib, FullMemoryTakes31PiecesAndRefusesWritesPast4096WithEio) {
    CflibReplay c;
    const std::uint8_t id = trajectoryMemoryId(c);
    EXPECT_EQ(cflibWrite(c, id, 0, trajectoryBytes(31)), std::nullopt);  // 4092 bytes fit

    // 32 pieces (4224 bytes): the chunk at 4080 would end at 4104 and is refused whole with
    // EIO, the only error code of crtp_mem.c; cflib stops there.
    const auto before = cflibRead(c, id, 4080, 16);
    ASSERT_TRUE(before);
    std::uint8_t status = 0;
    EXPECT_EQ(cflibWrite(c, id, 0, trajectoryBytes(32), &status),
              std::optional<std::uint32_t>(4080));
    EXPECT_EQ(status, kEio);
    EXPECT_EQ(cflibRead(c, id, 4080, 16), before) << "a refused chunk must store nothing";

    // Exactly up to the end is fine; one byte past it, or an address past the end, is not.
    EXPECT_EQ(cflibWrite(c, id, 4072, Bytes(24, 0xAB)), std::nullopt);
    EXPECT_EQ(cflibWrite(c, id, 4073, Bytes(24, 0xAB)), std::optional<std::uint32_t>(4073));
    EXPECT_EQ(cflibWrite(c, id, 4096, Bytes(1, 0xAB)), std::optional<std::uint32_t>(4096));
    EXPECT_EQ(cflibWrite(c, id, 0xFFFFFFF0u, Bytes(24, 0xAB)),
              std::optional<std::uint32_t>(0xFFFFFFF0u));  // no 32-bit wrap into the buffer
    EXPECT_EQ(cflibRead(c, id, 4090, 24), std::nullopt);
    EXPECT_EQ(cflibRead(c, id, 4072, 24), std::optional<Bytes>(Bytes(24, 0xAB)));
}

}  // namespace
}  // namespace ns::fw
