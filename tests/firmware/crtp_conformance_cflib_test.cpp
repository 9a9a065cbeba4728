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
#include <map>
#include <set>
#include <string>

#include "cflib_replay.hpp"

namespace ns::fw {
namespace {

using namespace ns::cflib;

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
