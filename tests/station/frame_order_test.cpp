// app/station/frame_order.hpp: a repeat or a frame from the past is refused; a restarted
// server's low numbers are taken after the restart time, or at once after reset().
#include <gtest/gtest.h>

#include "app/station/frame_order.hpp"

namespace ns::station {
namespace {

using namespace std::chrono_literals;
using V = FrameOrder::Verdict;

TEST(FrameOrder, RepeatsAndOldFramesAreRefused) {
    FrameOrder order(1s);
    EXPECT_EQ(order.check(10, 0ms), V::New);
    EXPECT_EQ(order.check(10, 1ms), V::Repeat);
    EXPECT_EQ(order.check(12, 2ms), V::New);  // 11 lost: still in order
    EXPECT_EQ(order.check(11, 3ms), V::Backwards);
    EXPECT_EQ(order.check(12, 4ms), V::Repeat);
    EXPECT_EQ(order.check(13, 5ms), V::New);
}

TEST(FrameOrder, ARestartedServerIsFollowedAfterTheRestartTime) {
    FrameOrder order(1s);
    EXPECT_EQ(order.check(5000, 0ms), V::New);
    EXPECT_EQ(order.check(1, 10ms), V::Backwards);
    EXPECT_EQ(order.check(50, 900ms), V::Backwards);
    EXPECT_EQ(order.check(101, 1010ms), V::New);
    EXPECT_EQ(order.check(102, 1020ms), V::New);
    EXPECT_EQ(order.check(101, 1030ms), V::Backwards);
}

TEST(FrameOrder, AStrayOldFrameDoesNotStartTheRestartClockForLater) {
    FrameOrder order(1s);
    EXPECT_EQ(order.check(100, 0ms), V::New);
    EXPECT_EQ(order.check(99, 10ms), V::Backwards);
    EXPECT_EQ(order.check(101, 20ms), V::New);
    // Much later, one old frame again: refused, the earlier one does not count.
    EXPECT_EQ(order.check(98, 5000ms), V::Backwards);
}

TEST(FrameOrder, ResetTakesAnyNumber) {
    FrameOrder order(1s);
    EXPECT_EQ(order.check(100, 0ms), V::New);
    order.reset();
    EXPECT_EQ(order.check(1, 1ms), V::New);
}

}  // namespace
}  // namespace ns::station
