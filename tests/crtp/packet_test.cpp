#include "core/crtp/packet.hpp"

#include <gtest/gtest.h>

#include <array>

#include "core/crtp/wire.hpp"
#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

TEST(CrtpPacket, HeaderFieldsFollowTheReferenceBitLayout) {
    // port bits 7..4, link bits 3..2, channel 1..0
    EXPECT_EQ(makeHeader(Port::Param, 1, kLinkBitsHost), 0x2D);
    EXPECT_EQ(makeHeader(Port::Link, 3, 0x00), 0xF3);
    EXPECT_EQ(makeHeader(Port::SetpointHl, 0, kLinkBitsHost), 0x8C);
    EXPECT_EQ(makeHeader(Port::Platform, 1, kLinkBitsVehicle), 0xD1);
    // A channel above 3 must not spill into the link bits (the firmware macro's quirk).
    EXPECT_EQ(makeHeader(Port::Console, 7, 0x00), 0x03);

    Packet p;
    p.header = 0x6E;  // port 6, link bits 0b11, channel 2
    EXPECT_EQ(p.port(), Port::Localization);
    EXPECT_EQ(p.channel(), 2);
    EXPECT_EQ(p.linkBits(), 0x0C);
    p.setLinkBits(0x04);
    EXPECT_EQ(p.header, 0x66);
    EXPECT_EQ(p.port(), Port::Localization);
}

TEST(CrtpPacket, PortNumbersMatchTheAllocationTable) {
    EXPECT_EQ(static_cast<int>(Port::Console), 0);
    EXPECT_EQ(static_cast<int>(Port::Param), 2);
    EXPECT_EQ(static_cast<int>(Port::Setpoint), 3);
    EXPECT_EQ(static_cast<int>(Port::Mem), 4);
    EXPECT_EQ(static_cast<int>(Port::Log), 5);
    EXPECT_EQ(static_cast<int>(Port::Localization), 6);
    EXPECT_EQ(static_cast<int>(Port::SetpointGeneric), 7);
    EXPECT_EQ(static_cast<int>(Port::SetpointHl), 8);
    EXPECT_EQ(static_cast<int>(Port::Supervisor), 9);
    EXPECT_EQ(static_cast<int>(Port::Platform), 13);
    EXPECT_EQ(static_cast<int>(Port::Link), 15);
    EXPECT_EQ(kMaxPayload, 30u);
    EXPECT_EQ(kProtocolVersion, 12);
}

TEST(CrtpPacket, NullPacketIsPort15Channel3WithAnyLinkBits) {
    for (uint8_t h : {0xF3, 0xF7, 0xFB, 0xFF}) {
        Packet p;
        p.header = h;
        EXPECT_TRUE(p.isNull()) << int(h);
        EXPECT_TRUE(isNullHeader(h));
    }
    for (uint8_t h : {0xF0, 0xF1, 0xF2, 0xE3, 0x73, 0x33}) {
        Packet p;
        p.header = h;
        EXPECT_FALSE(p.isNull()) << int(h);
    }
}

TEST(CrtpPacket, WireBytesRoundTripAndBoundsAreEnforced) {
    const std::array<uint8_t, 4> bytes{0x3C, 1, 2, 3};
    const auto p = packetFromBytes(bytes);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->header, 0x3C);
    EXPECT_EQ(p->size, 3);
    std::array<uint8_t, kMaxWireBytes> out{};
    ASSERT_EQ(packetToBytes(*p, out), 4u);
    EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), out.begin()));

    EXPECT_FALSE(packetFromBytes(std::span<const uint8_t>{}));
    std::array<uint8_t, 32> too_long{};
    EXPECT_FALSE(packetFromBytes(too_long));
    EXPECT_TRUE(packetFromBytes(std::span<const uint8_t>(too_long.data(), 31)));

    Packet bad;
    bad.size = 31;
    EXPECT_EQ(packetToBytes(bad, out), 0u);
    EXPECT_EQ(bad.payload().size(), kMaxPayload);  // never past the buffer
    EXPECT_EQ(checkRoute(bad, Port::Console, 0), DecodeError::BadSize);
}

TEST(CrtpWire, WriterPacksLittleEndianAndRefusesOverflow) {
    Packet p;
    Writer w(p, Port::Log, 2, 0);
    w.u8(0xAB).u16(0x1234).u24(0x56789A).u32(0xDEADBEEF).f32(1.0f).i16(-2);
    ASSERT_TRUE(w.ok());
    EXPECT_EQ(test::wire(p),
              (std::vector<uint8_t>{0x52, 0xAB, 0x34, 0x12, 0x9A, 0x78, 0x56, 0xEF, 0xBE, 0xAD,
                                    0xDE, 0x00, 0x00, 0x80, 0x3F, 0xFE, 0xFF}));
    Packet q;
    Writer w2(q, Port::Log, 2, 0);
    for (int i = 0; i < 7; ++i) {
        w2.u32(0);
    }
    EXPECT_TRUE(w2.ok());
    w2.u32(0);  // 32 bytes would not fit
    EXPECT_FALSE(w2.ok());
    EXPECT_EQ(q.size, 28);
    w2.u8(1);  // latched: nothing more is written
    EXPECT_EQ(q.size, 28);
}

TEST(CrtpWire, ReaderNeverReadsPastTheEnd) {
    const std::array<uint8_t, 3> b{1, 2, 3};
    Reader r{std::span<const uint8_t>(b)};
    EXPECT_EQ(r.u16(), 0x0201);
    EXPECT_EQ(r.u16(), 0);  // only one byte left
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.u8(), 0);  // stays failed

    const std::array<uint8_t, 4> s{'a', 'b', 0, 'c'};
    Reader r2{std::span<const uint8_t>(s)};
    Name n;
    EXPECT_TRUE(r2.cstring(n));
    EXPECT_EQ(n.view(), "ab");
    EXPECT_FALSE(r2.cstring(n));  // "c" has no terminator
}

}  // namespace
}  // namespace ns::crtp
