#include "core/crtp/localization.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using test::wire;
using V = std::vector<uint8_t>;

TEST(CrtpLoc, ExternalPositionLayout) {
    const Packet p = encodeExtPosition(ExtPosition{1.0f, -1.0f, 0.5f});
    EXPECT_EQ(wire(p),
              (V{0x6C, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x80, 0xBF, 0x00, 0x00, 0x00, 0x3F}));
    const auto d = decodeExtPosition(p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->y_m, -1.0f);
    for (std::size_t off : {0u, 4u, 8u}) {
        EXPECT_EQ(decodeExtPosition(test::withFloatAt(p, off, NAN)).error, DecodeError::NotFinite);
    }
}

TEST(CrtpLoc, ExternalPoseLayout) {
    const Packet p = encodeExtPose(ExtPose{1.0f, 2.0f, 0.5f, WireQuat{0, 0, 0, 1}});
    EXPECT_EQ(p.header, 0x6D);
    EXPECT_EQ(p.size, 29);
    EXPECT_EQ(wire(p), (V{0x6D, 0x08, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x40,
                          0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                          0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F}));
    const auto d = decodeExtPose(p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->q.w, 1.0f);
    EXPECT_EQ(decodeExtPose(test::withFloatAt(p, 25, NAN)).error, DecodeError::NotFinite);
    EXPECT_EQ(decodeExtPose(test::withFloatAt(p, 25, 0.0f)).error, DecodeError::OutOfRange);
    EXPECT_EQ(locGenericTypeOf(p), 8);
}

TEST(CrtpLoc, PackedPositionsLayout) {
    const std::array<PackedPosition, 2> items{PackedPosition{0x01, 1.0f, -0.5f, 0.25f},
                                              PackedPosition{0x0A, -32.768f, 32.767f, 0.0f}};
    const auto p = encodePackedPositions(items);
    ASSERT_TRUE(p);
    // ch 2, no type byte; id u8 + x, y, z int16 mm per 7-byte item.
    EXPECT_EQ(wire(*p), (V{0x6E, 0x01, 0xE8, 0x03, 0x0C, 0xFE, 0xFA, 0x00, 0x0A, 0x00, 0x80, 0xFF,
                           0x7F, 0x00, 0x00}));
    const auto d = decodePackedPositions(*p);
    ASSERT_TRUE(d);
    ASSERT_EQ(d->count, 2);
    EXPECT_EQ(d->items[1].id, 0x0A);
    EXPECT_FLOAT_EQ(d->items[0].y_m, -0.5f);
    EXPECT_FLOAT_EQ(d->items[1].x_m, -32.768f);

    std::array<PackedPosition, 5> five{};
    EXPECT_TRUE(encodePackedPositions(std::span(five).first(4)));
    EXPECT_FALSE(encodePackedPositions(five));
    EXPECT_FALSE(encodePackedPositions({}));
    const std::array<PackedPosition, 1> far{PackedPosition{1, 33.0f, 0, 0}};
    EXPECT_FALSE(encodePackedPositions(far));
    const std::array<PackedPosition, 1> nan{PackedPosition{1, NAN, 0, 0}};
    EXPECT_FALSE(encodePackedPositions(nan));
    EXPECT_EQ(decodePackedPositions(test::truncated(*p, 13)).error, DecodeError::BadLength);
    EXPECT_EQ(packedIdFromAddress(0xE7E7E7E70Aull), 0x0A);
}

TEST(CrtpLoc, PackedPosesLayoutAndQuaternion) {
    const float h = std::sqrt(0.5f);
    const std::array<PackedPose, 2> items{
        PackedPose{0x07, 1.0f, 2.0f, -0.001f, WireQuat{0, 0, 0, 1}},
        PackedPose{0x08, 0, 0, 0, WireQuat{0, 0, h, h}}};
    const auto p = encodePackedPoses(items);
    ASSERT_TRUE(p);
    // ch 1, type 9, then 11-byte items: id, x, y, z int16 mm, compressed quaternion u32.
    EXPECT_EQ(wire(*p),
              (V{0x6D, 0x09, 0x07, 0xE8, 0x03, 0xD0, 0x07, 0xFF, 0xFF, 0x00, 0x00, 0x00,
                 0xC0, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xFF, 0x01, 0x00, 0x80}));
    const auto d = decodePackedPoses(*p);
    ASSERT_TRUE(d);
    ASSERT_EQ(d->count, 2);
    EXPECT_EQ(d->items[0].id, 7);
    EXPECT_FLOAT_EQ(d->items[0].z_m, -0.001f);
    EXPECT_NEAR(d->items[1].q.z, h, 1e-3f);
    EXPECT_NEAR(d->items[1].q.w, h, 1e-3f);

    EXPECT_FALSE(encodePackedPoses(std::span(items).first(0)));
    const std::array<PackedPose, 3> three{};
    EXPECT_FALSE(encodePackedPoses(three));
    const std::array<PackedPose, 1> noq{PackedPose{1, 0, 0, 0, WireQuat{NAN, 0, 0, 1}}};
    EXPECT_FALSE(encodePackedPoses(noq));
    EXPECT_EQ(decodePackedPoses(test::truncated(*p, 20)).error, DecodeError::BadLength);
    Packet bad = *p;
    for (int i = 8; i < 12; ++i) {
        bad.data[i] = 0xFF;  // three stored components of 1/√2: no unit quaternion
    }
    EXPECT_EQ(decodePackedPoses(bad).error, DecodeError::OutOfRange);
}

TEST(CrtpLoc, LegacyEmergencyStop) {
    EXPECT_EQ(wire(encodeLocEmergencyStop()), (V{0x6D, 0x03}));
    EXPECT_EQ(wire(encodeLocEmergencyStopWatchdog()), (V{0x6D, 0x04}));
    EXPECT_TRUE(decodeLocEmergencyStop(encodeLocEmergencyStop()));
    EXPECT_TRUE(decodeLocEmergencyStopWatchdog(encodeLocEmergencyStopWatchdog()));
    EXPECT_EQ(decodeLocEmergencyStop(encodeLocEmergencyStopWatchdog()).error,
              DecodeError::WrongCommand);
}

}  // namespace
}  // namespace ns::crtp
