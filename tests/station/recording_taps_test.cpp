// The recorder's taps (app/station/recording_taps.hpp): installed handlers get every frame and
// confirmed write; a removed (or partly empty) set is never called.
#include <gtest/gtest.h>

#include "app/station/recording_taps.hpp"

namespace ns::station {
namespace {

TEST(RecordingTaps, CallInstalledHandlersAndNothingOnceRemoved) {
    RecordingTaps taps;
    int frames = 0;
    std::string last;
    auto handlers = std::make_shared<RecordingTaps::Handlers>();
    handlers->mocap = [&](const MocapFrame&) { ++frames; };
    handlers->param = [&](const std::string& v, const std::string& p, double x) {
        last = v + " " + p + " " + std::to_string(static_cast<int>(x));
    };
    taps.mocap(MocapFrame{});  // nothing installed yet
    taps.set(handlers);
    taps.mocap(MocapFrame{});
    taps.param("cf1", "posCtl.kpX", 3.0);
    EXPECT_EQ(frames, 1);
    EXPECT_EQ(last, "cf1 posCtl.kpX 3");
    taps.set(nullptr);
    taps.mocap(MocapFrame{});
    taps.param("cf2", "posCtl.kpX", 4.0);
    EXPECT_EQ(frames, 1);
    EXPECT_EQ(last, "cf1 posCtl.kpX 3");
    auto only_mocap = std::make_shared<RecordingTaps::Handlers>();
    only_mocap->mocap = [&](const MocapFrame&) { ++frames; };
    taps.set(only_mocap);
    taps.param("cf3", "posCtl.kpX", 5.0);  // no param handler: ignored, no throw
    EXPECT_EQ(last, "cf1 posCtl.kpX 3");
}

}  // namespace
}  // namespace ns::station
