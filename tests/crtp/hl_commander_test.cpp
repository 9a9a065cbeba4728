#include "core/crtp/hl_commander.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using test::wire;
using V = std::vector<uint8_t>;

TEST(CrtpHl, GroupMaskRule) {
    EXPECT_TRUE(hlGroupMaskApplies(0, 0));  // mask 0 = everybody
    EXPECT_TRUE(hlGroupMaskApplies(0, 0x04));
    EXPECT_FALSE(hlGroupMaskApplies(0x01, 0));  // default vehicle mask 0: only mask-0 commands
    EXPECT_TRUE(hlGroupMaskApplies(0x06, 0x04));
    EXPECT_FALSE(hlGroupMaskApplies(0x03, 0x04));
}

TEST(CrtpHl, TakeoffLandV1Layout) {
    const Packet t = encodeHlTakeoff(HlTakeoffLand{0x02, 1.0f, 2.0f});
    EXPECT_EQ(wire(t), (V{0x8C, 0x01, 0x02, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x40}));
    const auto d = decodeHlTakeoff(t);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->group_mask, 2);
    EXPECT_EQ(d->height_m, 1.0f);
    EXPECT_EQ(d->duration_s, 2.0f);
    const Packet l = encodeHlLand(HlTakeoffLand{0, 0.0f, 3.0f});
    EXPECT_EQ(l.data[0], 2);
    EXPECT_EQ(decodeHlLand(l)->duration_s, 3.0f);
    EXPECT_EQ(decodeHlTakeoff(l).error, DecodeError::WrongCommand);
    EXPECT_EQ(hlCommandOf(l), HlCommand::Land);
    EXPECT_EQ(hlGroupMaskOf(t), 2);
}

TEST(CrtpHl, TakeoffLand2WithYaw) {
    const Packet t = encodeHlTakeoff2(HlTakeoffLand2{0x01, 0.5f, 1.0f, true, 2.0f});
    // cmd, mask, height f, yaw f, useCurrentYaw u8, duration f = 15 bytes
    EXPECT_EQ(wire(t), (V{0x8C, 0x07, 0x01, 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x80, 0x3F, 0x01,
                          0x00, 0x00, 0x00, 0x40}));
    const auto d = decodeHlTakeoff2(t);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->yaw_rad, 1.0f);
    EXPECT_TRUE(d->use_current_yaw);
    const auto l = decodeHlLand2(encodeHlLand2(HlTakeoffLand2{0, 0.05f, -1.0f, false, 4.0f}));
    ASSERT_TRUE(l);
    EXPECT_EQ(l->height_m, 0.05f);
    EXPECT_EQ(l->yaw_rad, -1.0f);
    EXPECT_FALSE(l->use_current_yaw);
    // Negative duration or NaN height: rejected.
    EXPECT_EQ(decodeHlTakeoff2(test::withFloatAt(t, 11, -1.0f)).error, DecodeError::OutOfRange);
    EXPECT_EQ(decodeHlTakeoff2(test::withFloatAt(t, 2, NAN)).error, DecodeError::NotFinite);
}

TEST(CrtpHl, TakeoffLandWithVelocity) {
    const HlTakeoffLandVelocity m{0, 0.3f, true, 0.2f, false, 0.4f};
    const Packet t = encodeHlTakeoffWithVelocity(m);
    EXPECT_EQ(t.size, 16);
    EXPECT_EQ(t.data[0], 9);
    EXPECT_EQ(t.data[6], 1);  // heightIsRelative after the height float
    const auto d = decodeHlTakeoffWithVelocity(t);
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->height_is_relative);
    EXPECT_EQ(d->velocity_m_s, 0.4f);
    const auto l = decodeHlLandWithVelocity(encodeHlLandWithVelocity(m));
    ASSERT_TRUE(l);
    EXPECT_EQ(l->yaw_rad, 0.2f);
}

TEST(CrtpHl, StopAndGroupMask) {
    EXPECT_EQ(wire(encodeHlStop(HlGroupMask{0x05})), (V{0x8C, 0x03, 0x05}));
    EXPECT_EQ(decodeHlStop(encodeHlStop(HlGroupMask{0x05}))->group_mask, 5);
    EXPECT_EQ(wire(encodeHlSetGroupMask(HlGroupMask{0x80})), (V{0x8C, 0x00, 0x80}));
    EXPECT_EQ(decodeHlSetGroupMask(encodeHlSetGroupMask(HlGroupMask{0x80}))->group_mask, 0x80);
}

TEST(CrtpHl, GoToV1AndV2Layouts) {
    const HlGoTo m{0x01, true, true, 1.0f, -1.0f, 0.5f, 0.0f, 2.0f};
    const Packet v1 = encodeHlGoTo(m);
    EXPECT_EQ(wire(v1),
              (V{0x8C, 0x04, 0x01, 0x01, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x80, 0xBF,
                 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40}));
    const Packet v2 = encodeHlGoTo2(m);
    EXPECT_EQ(wire(v2),
              (V{0x8C, 0x0C, 0x01, 0x01, 0x01, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x80, 0xBF,
                 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40}));
    const auto d1 = decodeHlGoTo(v1);
    ASSERT_TRUE(d1);
    EXPECT_FALSE(d1->linear);  // v1 has no linear flag
    EXPECT_TRUE(d1->relative);
    EXPECT_EQ(d1->y_m, -1.0f);
    const auto d2 = decodeHlGoTo2(v2);
    ASSERT_TRUE(d2);
    EXPECT_TRUE(d2->linear);
    EXPECT_EQ(d2->z_m, 0.5f);
    EXPECT_EQ(d2->duration_s, 2.0f);
    EXPECT_EQ(decodeHlGoTo2(test::withFloatAt(v2, 8, NAN)).error, DecodeError::NotFinite);
}

TEST(CrtpHl, SpiralAndTrajectories) {
    const auto s =
        decodeHlSpiral(encodeHlSpiral(HlSpiral{0, true, false, 3.0f, 0.5f, 1.0f, 0.2f, 5.0f}));
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->sideways);
    EXPECT_EQ(s->rf_m, 1.0f);
    EXPECT_EQ(encodeHlSpiral(HlSpiral{}).size, 24);

    const HlStartTrajectory st{0x02, true, true, false, 4, 1.5f};
    const Packet p1 = encodeHlStartTrajectory(st);
    EXPECT_EQ(wire(p1), (V{0x8C, 0x05, 0x02, 0x01, 0x00, 0x04, 0x00, 0x00, 0xC0, 0x3F}));
    const Packet p2 = encodeHlStartTrajectory2(st);
    EXPECT_EQ(wire(p2), (V{0x8C, 0x0D, 0x02, 0x01, 0x01, 0x00, 0x04, 0x00, 0x00, 0xC0, 0x3F}));
    EXPECT_EQ(decodeHlStartTrajectory2(p2)->trajectory_id, 4);
    EXPECT_TRUE(decodeHlStartTrajectory2(p2)->relative_yaw);
    EXPECT_FALSE(decodeHlStartTrajectory(p1)->relative_yaw);
    EXPECT_EQ(decodeHlStartTrajectory(test::withFloatAt(p1, 5, 0.0f)).error,
              DecodeError::OutOfRange);

    const Packet def = encodeHlDefineTrajectory(HlDefineTrajectory{3, 1, 0, 0x100, 12});
    EXPECT_EQ(wire(def), (V{0x8C, 0x06, 0x03, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x0C}));
    EXPECT_EQ(decodeHlDefineTrajectory(def)->offset, 0x100u);
    EXPECT_FALSE(hlGroupMaskOf(def));
}

TEST(CrtpHl, ReplyEchoesThreeRequestBytesAndResult) {
    const Packet req = encodeHlTakeoff2(HlTakeoffLand2{0x01, 0.5f, 0.0f, false, 2.0f});
    const Packet rep = encodeHlReply(req, 16);
    EXPECT_EQ(wire(rep), (V{0x80, 0x07, 0x01, 0x00, 16}));
    const auto d = decodeHlReply(rep);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->command, 7);
    EXPECT_EQ(d->result, 16);
    // A 2-byte request (stop) pads with zero.
    EXPECT_EQ(wire(encodeHlReply(encodeHlStop(HlGroupMask{9}), 0)),
              (V{0x80, 0x03, 0x09, 0x00, 0x00}));
}

}  // namespace
}  // namespace ns::crtp
