#include "core/crtp/packed_setpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using V = std::vector<uint8_t>;

PackedSetpoint make(uint8_t id, float x, float vx) {
    PackedSetpoint s;
    s.id = id;
    s.position_m = {x, -x, 1.0f};
    s.velocity_m_s = {vx, 0.0f, -vx};
    return s;
}

TEST(CrtpPackedSetpoint, LayoutAndRoundTrip) {
    const std::vector<PackedSetpoint> in = {make(1, 1.0f, 0.5f), make(2, -2.5f, 2.54f),
                                            make(3, 0.001f, -2.54f)};
    const auto p = encodePackedSetpoints(in);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->port(), Port::SetpointGeneric);
    EXPECT_EQ(p->channel(), kPackedSetpointChannel);
    EXPECT_EQ(p->size, 30);
    // Item 0: id 1, x = 1000 mm, y = -1000 mm, z = 1000 mm, v = 25, 0, -25 steps.
    EXPECT_EQ(V(p->data.begin(), p->data.begin() + 10),
              (V{0x01, 0xE8, 0x03, 0x18, 0xFC, 0xE8, 0x03, 25, 0, static_cast<uint8_t>(-25)}));
    const auto d = decodePackedSetpoints(*p);
    ASSERT_TRUE(d);
    ASSERT_EQ(d->count, 3);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(d->items[i].id, in[i].id);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(d->items[i].position_m[k], in[i].position_m[k], 0.0005f);
            EXPECT_NEAR(d->items[i].velocity_m_s[k], in[i].velocity_m_s[k], 0.0101f);
        }
    }
}

TEST(CrtpPackedSetpoint, EncoderRefusesWhatDoesNotFit) {
    EXPECT_FALSE(encodePackedSetpoints({}));
    const std::vector<PackedSetpoint> four(4, make(1, 0.0f, 0.0f));
    EXPECT_FALSE(encodePackedSetpoints(four));
    EXPECT_FALSE(encodePackedSetpoints(std::vector{make(1, 0, 0), make(1, 1, 0)}));  // same id
    EXPECT_FALSE(packedSetpointFits(make(1, 40.0f, 0.0f)));
    EXPECT_FALSE(packedSetpointFits(make(1, 0.0f, 2.6f)));
    EXPECT_FALSE(packedSetpointFits(make(1, NAN, 0.0f)));
    EXPECT_FALSE(encodePackedSetpoints(std::vector{make(1, 0.0f, 3.0f)}));
}

TEST(CrtpPackedSetpoint, DecoderChecksRouteLengthAndRanges) {
    Packet p = *encodePackedSetpoints(std::vector{make(7, 0.5f, 0.1f), make(8, 0.5f, 0.1f)});
    EXPECT_TRUE(decodePackedSetpoints(p));
    Packet q = p;
    q.size = 19;
    EXPECT_EQ(decodePackedSetpoints(q).error, DecodeError::BadLength);
    q.size = 9;
    EXPECT_EQ(decodePackedSetpoints(q).error, DecodeError::TooShort);
    q.size = 31;
    EXPECT_EQ(decodePackedSetpoints(q).error, DecodeError::BadSize);
    q = p;
    q.data[10] = 7;
    EXPECT_EQ(decodePackedSetpoints(q).error, DecodeError::OutOfRange);  // duplicate id
    q = p;
    q.data[9] = 0x80;
    EXPECT_EQ(decodePackedSetpoints(q).error, DecodeError::OutOfRange);  // step -128
    q = p;
    q.setHeader(Port::SetpointGeneric, 0, kLinkBitsHost);
    EXPECT_EQ(decodePackedSetpoints(q).error, DecodeError::WrongChannel);
}

}  // namespace
}  // namespace ns::crtp
