// ManualFlightController::tick's steps on hand-made gamepad states (no SDL): which pad counts as
// lost, and that a held vehicle still gets its setpoint every tick.
#include <gtest/gtest.h>

#include "app/station/gamepad/manual_flight_controller.hpp"

namespace ns::station {
namespace {

using Kind = ManualFlightEvent::Kind;
constexpr float kDt = 0.01f;

GamepadState pad(int32_t instance_id, uint64_t sequence) {
    GamepadState s;
    s.connected = true;
    s.instance_id = instance_id;
    s.name = "test pad";
    s.sequence = sequence;
    return s;  // sticks centred, nothing pressed
}

struct Flight {
    std::vector<Kind> events;
    int setpoints = 0;
    ManualFlightController ctl;

    Flight() : ctl(ManualFlightController::Config{}, callbacks()) {
        ctl.setTargets({"cf1"});
        ctl.setTarget("cf1");
    }
    ManualFlightController::Callbacks callbacks() {
        ManualFlightController::Callbacks c;
        c.start_pose = [](const std::string&) {
            return std::optional<ManualFlightController::StartPose>(
                ManualFlightController::StartPose{ns::Vec3(0.0f, 0.0f, 0.5f), 0.0f});
        };
        c.setpoint = [this](const std::string&, const ns::Setpoint&) { ++setpoints; };
        c.event = [this](const ManualFlightEvent& e) { events.push_back(e.kind); };
        return c;
    }
    bool saw(Kind k) const { return std::find(events.begin(), events.end(), k) != events.end(); }
};

TEST(ManualFlightSteps, ThePadManualWasEngagedWithKeepsFlying) {
    Flight f;
    f.ctl.tick(kDt, pad(3, 1));
    ASSERT_TRUE(f.ctl.engage());
    EXPECT_EQ(f.ctl.mode(), ManualMode::Engaged);
    f.ctl.tick(kDt, pad(3, 2));
    EXPECT_EQ(f.ctl.mode(), ManualMode::Engaged);
    EXPECT_FALSE(f.saw(Kind::GamepadLost));
    EXPECT_EQ(f.setpoints, 1);
}

TEST(ManualFlightSteps, AnotherPadCountsAsLostAndTheHeldVehicleStillGetsSetpoints) {
    Flight f;
    f.ctl.tick(kDt, pad(3, 1));
    ASSERT_TRUE(f.ctl.engage());
    // A re-plug (or a second pad taking over) gets another instance id.
    f.ctl.tick(kDt, pad(4, 2));
    EXPECT_EQ(f.ctl.mode(), ManualMode::Holding);
    EXPECT_TRUE(f.saw(Kind::GamepadLost));
    EXPECT_EQ(f.setpoints, 1);
    f.ctl.tick(kDt, pad(4, 3));
    EXPECT_EQ(f.ctl.mode(), ManualMode::Holding);
    EXPECT_EQ(f.setpoints, 2);
    // Engaging again takes the new pad.
    ASSERT_TRUE(f.ctl.engage());
    f.ctl.tick(kDt, pad(4, 4));
    EXPECT_EQ(f.ctl.mode(), ManualMode::Engaged);
}

TEST(ManualFlightSteps, NothingIsStreamedWithManualOff) {
    Flight f;
    f.ctl.tick(kDt, pad(3, 1));
    f.ctl.tick(kDt, pad(3, 2));
    EXPECT_EQ(f.ctl.mode(), ManualMode::Off);
    EXPECT_EQ(f.setpoints, 0);
    EXPECT_TRUE(f.saw(Kind::GamepadConnected));
}

}  // namespace
}  // namespace ns::station
