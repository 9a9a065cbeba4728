// Port 4 (memory) layouts written from the stock firmware's crtp_mem.c and cflib's mem module,
// round trips, the strict lengths, and the poly4d piece layout of the trajectory memory.
#include <gtest/gtest.h>

#include <array>
#include <bit>

#include "core/crtp/memory.hpp"
#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using test::wire;
using V = std::vector<uint8_t>;

TEST(CrtpMemory, InfoChannelLayouts) {
    EXPECT_EQ(wire(encodeMemCountRequest()), (V{0x4C, 0x01}));
    EXPECT_TRUE(decodeMemCountRequest(encodeMemCountRequest()));
    EXPECT_EQ(wire(encodeMemCountReply({3})), (V{0x40, 0x01, 0x03}));
    EXPECT_EQ(decodeMemCountReply(encodeMemCountReply({3}))->count, 3);

    EXPECT_EQ(wire(encodeMemInfoRequest({2})), (V{0x4C, 0x02, 0x02}));
    EXPECT_EQ(decodeMemInfoRequest(encodeMemInfoRequest({2}))->id, 2);

    MemInfo info;
    info.id = 1;
    info.type = mem_type::kTrajectory;
    info.size_bytes = 4096;
    info.serial = {1, 2, 3, 4, 5, 6, 7, 8};
    const Packet rep = encodeMemInfoReply(info);
    EXPECT_EQ(wire(rep),
              (V{0x40, 0x02, 0x01, 0x12, 0x00, 0x10, 0x00, 0x00, 1, 2, 3, 4, 5, 6, 7, 8}));
    const auto d = decodeMemInfoReply(rep);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->type, 0x12);
    EXPECT_EQ(d->size_bytes, 4096u);
    EXPECT_EQ(d->serial, info.serial);
    // 12 serial bytes (the firmware's maximum) decode, keeping 8; fewer than 8 do not.
    EXPECT_TRUE(
        decodeMemInfoReply(test::extended(test::extended(test::extended(test::extended(rep))))));
    EXPECT_EQ(decodeMemInfoReply(test::extended(test::extended(
                                     test::extended(test::extended(test::extended(rep))))))
                  .error,
              DecodeError::TooLong);
    EXPECT_EQ(decodeMemInfoReply(test::truncated(rep, 14)).error, DecodeError::TooShort);
}

TEST(CrtpMemory, ReadAndWriteLayouts) {
    const Packet rr = encodeMemReadRequest({0, 0x01020304u, 24});
    EXPECT_EQ(wire(rr), (V{0x4D, 0x00, 0x04, 0x03, 0x02, 0x01, 24}));
    EXPECT_EQ(decodeMemReadRequest(rr)->address, 0x01020304u);
    EXPECT_EQ(decodeMemReadRequest(test::extended(rr)).error, DecodeError::TooLong);
    EXPECT_EQ(decodeMemReadRequest(test::truncated(rr, 5)).error, DecodeError::TooShort);

    MemReadReply ok;
    ok.id = 0;
    ok.address = 48;
    const std::array<uint8_t, 3> bytes{9, 8, 7};
    ok.data.assign(bytes);
    EXPECT_EQ(wire(*encodeMemReadReply(ok)), (V{0x41, 0x00, 48, 0, 0, 0, 0x00, 9, 8, 7}));
    EXPECT_EQ(decodeMemReadReply(*encodeMemReadReply(ok))->data, ok.data);
    MemReadReply eio;
    eio.address = 4090;
    eio.status = kMemStatusIoError;
    EXPECT_EQ(wire(*encodeMemReadReply(eio)), (V{0x41, 0x00, 0xFA, 0x0F, 0, 0, 0x05}));
    eio.data.assign(bytes);
    EXPECT_FALSE(encodeMemReadReply(eio));  // a failed read carries no data

    MemWriteRequest w;
    w.id = 0;
    w.address = 24;
    const std::array<uint8_t, 25> full{};
    w.data.assign(full);
    const auto wp = encodeMemWriteRequest(w);
    ASSERT_TRUE(wp);
    EXPECT_EQ(wp->header, 0x4E);
    EXPECT_EQ(wp->size, 30);
    EXPECT_EQ(decodeMemWriteRequest(*wp)->data.size, 25);
    EXPECT_EQ(decodeMemWriteRequest(test::truncated(*wp, 5))->data.size, 0);  // empty write
    EXPECT_EQ(decodeMemWriteRequest(test::truncated(*wp, 4)).error, DecodeError::TooShort);
    EXPECT_EQ(wire(encodeMemWriteReply({0, 24, kMemStatusIoError})),
              (V{0x42, 0x00, 24, 0, 0, 0, 0x05}));
    EXPECT_EQ(decodeMemWriteReply(encodeMemWriteReply({0, 24, 0}))->address, 24u);

    EXPECT_EQ(decodeMemWriteRequest(rr).error, DecodeError::WrongChannel);
    EXPECT_EQ(decodeMemReadRequest(test::withHeader(rr, 0x5D)).error, DecodeError::WrongPort);
}

TEST(CrtpMemory, Poly4dPieceIs33LittleEndianFloatsXyzYawThenDuration) {
    EXPECT_EQ(kPoly4dBytes, 132u);
    EXPECT_EQ(kPoly4dMaxPieces, 31u);
    Poly4dPiece piece;
    for (int a = 0; a < 4; ++a) {
        for (int k = 0; k < 8; ++k) {
            piece.axes[a][k] = static_cast<float>(a * 8 + k) + 0.5f;
        }
    }
    piece.duration_s = 1.25f;
    std::array<uint8_t, kPoly4dBytes> raw{};
    packPoly4d(piece, raw);
    auto floatAt = [&](std::size_t i) {
        uint32_t bits = 0;
        for (int b = 0; b < 4; ++b) {
            bits |= static_cast<uint32_t>(raw[4 * i + b]) << (8 * b);
        }
        return std::bit_cast<float>(bits);
    };
    EXPECT_EQ(floatAt(0), 0.5f);    // x^0
    EXPECT_EQ(floatAt(9), 9.5f);    // y^1
    EXPECT_EQ(floatAt(31), 31.5f);  // yaw^7
    EXPECT_EQ(floatAt(32), 1.25f);  // duration last
    const Poly4dPiece back = unpackPoly4d(raw);
    EXPECT_EQ(back.axes, piece.axes);
    EXPECT_EQ(back.duration_s, piece.duration_s);
}

}  // namespace
}  // namespace ns::crtp
