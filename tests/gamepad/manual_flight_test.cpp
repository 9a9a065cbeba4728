// Stick input → setpoint on the wire, headless with SDL's virtual gamepad.
#include "app/station/gamepad/manual_flight_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "app/station/gamepad/gamepad_input.hpp"
#include "app/station/gamepad/setpoint_wire.hpp"
#include "tests/gamepad/virtual_pad.hpp"

namespace ns::station {
namespace {

using test::VirtualPad;
using Kind = ManualFlightEvent::Kind;

constexpr float kDt = 0.01f;  // 100 Hz, the station's gamepad timer

// Independent of ManualPilot: deadband, rescale, (1−e)u + e·u³.
float expectedShape(float v, float db = 0.05f, float e = 0.3f) {
    const float u = (std::fabs(v) - db) / (1.0f - db);
    if (u <= 0.0f) {
        return 0.0f;
    }
    return std::copysign((1.0f - e) * u + e * u * u * u, v);
}

struct Recorder {
    std::vector<std::pair<std::string, ns::Setpoint>> setpoints;
    std::vector<std::optional<std::string>> estops;
    std::vector<std::string> takeoffs, lands;
    std::vector<std::pair<std::string, ManualMode>> modes;
    std::vector<ManualFlightEvent> events;
    std::optional<ManualFlightController::StartPose> pose =
        ManualFlightController::StartPose{ns::Vec3(1.0f, 2.0f, 0.5f), 0.0f};

    ManualFlightController::Callbacks callbacks() {
        ManualFlightController::Callbacks c;
        c.estop = [this](const std::optional<std::string>& t) { estops.push_back(t); };
        c.takeoff = [this](const std::string& t) { takeoffs.push_back(t); };
        c.land = [this](const std::string& t) { lands.push_back(t); };
        c.setpoint = [this](const std::string& t, const ns::Setpoint& sp) {
            setpoints.emplace_back(t, sp);
        };
        c.start_pose = [this](const std::string&) { return pose; };
        c.mode_changed = [this](const std::string& t, ManualMode m) { modes.emplace_back(t, m); };
        c.event = [this](const ManualFlightEvent& e) { events.push_back(e); };
        return c;
    }
    bool saw(Kind k) const {
        for (const auto& e : events) {
            if (e.kind == k) {
                return true;
            }
        }
        return false;
    }
};

class ManualFlight : public ::testing::Test {
protected:
    void SetUp() override {
        setenv("SDL_VIDEODRIVER", "dummy", 0);
        GamepadInput::Config c;
        c.user_mappings_path.clear();
        input = std::make_unique<GamepadInput>(c);
        ASSERT_TRUE(input->open());
        ASSERT_TRUE(pad.attachController());
        ctl = std::make_unique<ManualFlightController>(ManualFlightController::Config{},
                                                       rec.callbacks());
        ctl->setTargets({"cf1", "cf2", "cf3"});
        ASSERT_TRUE(ctl->setTarget("cf1"));
        tick();
        ASSERT_TRUE(ctl->gamepadConnected());
    }

    void tick(int n = 1) {
        for (int i = 0; i < n; ++i) {
            input->poll();
            ctl->tick(kDt, input->activeState());
        }
    }
    void tap(GamepadButton b) {
        pad.setButton(b, true);
        tick();
        pad.setButton(b, false);
        tick();
    }

    VirtualPad pad;
    std::unique_ptr<GamepadInput> input;
    Recorder rec;
    std::unique_ptr<ManualFlightController> ctl;
};

TEST_F(ManualFlight, SticksMoveTheSetpointAtTheExpectedSpeedAndDirection) {
    tap(GamepadButton::RightShoulder);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    EXPECT_TRUE(rec.saw(Kind::Engaged));
    ASSERT_FALSE(rec.modes.empty());
    EXPECT_EQ(rec.modes.back(), std::make_pair(std::string("cf1"), ManualMode::Engaged));
    const ns::Vec3 start = ctl->setpoint().position_m;
    EXPECT_TRUE(start.isApprox(ns::Vec3(1.0f, 2.0f, 0.5f)));

    // Right stick fully forward for 1 s: +x at the full 1.5 m/s, nothing else moves.
    pad.setAxis(GamepadAxis::RightY, -1.0f);
    rec.setpoints.clear();
    tick(100);
    ASSERT_EQ(rec.setpoints.size(), 100u);
    const ns::Setpoint& sp = rec.setpoints.back().second;
    EXPECT_EQ(rec.setpoints.back().first, "cf1");
    EXPECT_NEAR(sp.velocity_m_s.x(), 1.5f, 1e-4f);
    EXPECT_NEAR(sp.position_m.x() - start.x(), 1.5f, 1e-3f);
    EXPECT_NEAR(sp.position_m.y(), start.y(), 1e-6f);
    EXPECT_NEAR(sp.position_m.z(), start.z(), 1e-6f);

    // Half right, half up, half yaw left: −y, +z, counter-clockwise at the shaped speeds.
    pad.setAxis(GamepadAxis::RightY, 0.0f);
    pad.setAxis(GamepadAxis::RightX, 0.5f);
    pad.setAxis(GamepadAxis::LeftY, -0.5f);
    pad.setAxis(GamepadAxis::LeftX, -0.5f);
    tick();
    const ns::Vec3 p0 = ctl->setpoint().position_m;
    const float yaw0 = ctl->setpoint().yaw_rad;
    tick(50);
    const ns::Setpoint& s2 = ctl->setpoint();
    const float k = expectedShape(0.5f);
    ns::ManualPilot::Config defaults;
    EXPECT_NEAR(s2.velocity_m_s.y(), -k * defaults.max_speed_m_s, 2e-4f);
    EXPECT_NEAR(s2.velocity_m_s.z(), k * defaults.max_vertical_speed_m_s, 2e-4f);
    EXPECT_NEAR(s2.velocity_m_s.x(), 0.0f, 1e-6f);
    EXPECT_NEAR(s2.yaw_rate_rad_s, k * defaults.max_yaw_rate_rad_s, 2e-4f);
    EXPECT_NEAR(s2.position_m.y() - p0.y(), -k * defaults.max_speed_m_s * 0.5f, 1e-3f);
    EXPECT_NEAR(s2.position_m.z() - p0.z(), k * defaults.max_vertical_speed_m_s * 0.5f, 1e-3f);
    EXPECT_NEAR(s2.yaw_rad - yaw0, k * defaults.max_yaw_rate_rad_s * 0.5f, 1e-3f);

    // The monitor shows the same numbers the pilot used.
    const AxisMonitorSnapshot& m = ctl->monitor();
    EXPECT_NEAR(m.sticks[1].raw, -0.5f, 1e-4f);
    EXPECT_NEAR(m.sticks[1].shaped, -k, 1e-4f);
    EXPECT_NEAR(m.sticks[1].command, -k * defaults.max_speed_m_s, 1e-4f);
}

TEST_F(ManualFlight, StickInputReachesTheWireAndDecodesBack) {
    tap(GamepadButton::RightShoulder);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    pad.setAxis(GamepadAxis::RightY, -0.8f);
    pad.setAxis(GamepadAxis::LeftX, 0.6f);  // yaw clockwise
    tick(40);
    const ns::Setpoint sp = rec.setpoints.back().second;
    ASSERT_GT(sp.velocity_m_s.x(), 0.5f);
    ASSERT_LT(sp.yaw_rate_rad_s, -0.3f);

    const auto pkt = encodeFullStateSetpoint(sp);
    ASSERT_TRUE(pkt);
    EXPECT_EQ(ns::crtp::genericSetpointType(*pkt), ns::crtp::GenericType::FullState);
    const auto back = decodeFullStateSetpoint(*pkt);
    ASSERT_TRUE(back);
    // int16 mm, mm/s and milli-rad/s on the wire.
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(back->position_m[i], sp.position_m[i], 0.6e-3f);
        EXPECT_NEAR(back->velocity_m_s[i], sp.velocity_m_s[i], 0.6e-3f);
    }
    EXPECT_NEAR(back->yaw_rate_rad_s, sp.yaw_rate_rad_s, 0.6e-3f);
    EXPECT_NEAR(back->yaw_rad, sp.yaw_rad, 2e-3f);  // compressed quaternion

    const auto pos = ns::crtp::decodePositionSetpoint(encodePositionSetpoint(sp));
    ASSERT_TRUE(pos);
    EXPECT_FLOAT_EQ(pos->x_m, sp.position_m.x());
    EXPECT_NEAR(ns::degToRad(pos->yaw_deg), sp.yaw_rad, 1e-5f);

    // A setpoint the int16 fields cannot carry is refused, not wrapped.
    ns::Setpoint far = sp;
    far.position_m.x() = 40.0f;
    EXPECT_FALSE(encodeFullStateSetpoint(far));
}

TEST_F(ManualFlight, OffCentreStickAtEngageCommandsNothingUntilCentred) {
    pad.setAxis(GamepadAxis::LeftY, -0.9f);  // throttle pushed up when manual mode starts
    tick();
    tap(GamepadButton::RightShoulder);
    ASSERT_EQ(ctl->mode(), ManualMode::WaitingForCentre);
    EXPECT_TRUE(rec.saw(Kind::WaitingForCentre));
    rec.setpoints.clear();
    tick(100);
    ASSERT_EQ(rec.setpoints.size(), 100u);  // streamed: the vehicle holds, it is not left alone
    for (const auto& [t, sp] : rec.setpoints) {
        EXPECT_EQ(sp.velocity_m_s.norm(), 0.0f);
        EXPECT_TRUE(sp.position_m.isApprox(ns::Vec3(1.0f, 2.0f, 0.5f)));
    }
    pad.setAxis(GamepadAxis::LeftY, 0.0f);
    tick();
    EXPECT_EQ(ctl->mode(), ManualMode::Engaged);
    EXPECT_TRUE(rec.saw(Kind::Centred));
    pad.setAxis(GamepadAxis::LeftY, -0.9f);
    tick(10);
    EXPECT_GT(ctl->setpoint().velocity_m_s.z(), 0.5f);  // now it climbs
}

TEST_F(ManualFlight, EStopFiresOnTheDownEdgeWithManualOff) {
    ctl->clearTarget();
    pad.setButton(GamepadButton::B, true);
    tick();
    ASSERT_EQ(rec.estops.size(), 1u);         // on the press, not on the release
    EXPECT_FALSE(rec.estops[0].has_value());  // no target: all vehicles
    tick(20);                                 // held: no repeats
    EXPECT_EQ(rec.estops.size(), 1u);
    pad.setButton(GamepadButton::B, false);
    tick();
    EXPECT_EQ(rec.estops.size(), 1u);

    // With a target but manual off it stops that vehicle.
    ASSERT_TRUE(ctl->setTarget("cf2"));
    tap(GamepadButton::B);
    ASSERT_EQ(rec.estops.size(), 2u);
    EXPECT_EQ(rec.estops[1], std::optional<std::string>("cf2"));

    // A tap shorter than one poll still stops.
    pad.setButton(GamepadButton::B, true);
    SDL_JoystickUpdate();
    pad.setButton(GamepadButton::B, false);
    tick();
    EXPECT_EQ(rec.estops.size(), 3u);
}

TEST_F(ManualFlight, EStopInManualEndsStreamingAndIgnoresOtherButtons) {
    tap(GamepadButton::RightShoulder);
    pad.setAxis(GamepadAxis::RightY, -1.0f);
    tick(10);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    pad.setButton(GamepadButton::B, true);
    pad.setButton(GamepadButton::Y, true);  // takeoff in the same instant: not acted on
    rec.setpoints.clear();
    tick();
    EXPECT_EQ(rec.estops.size(), 1u);
    EXPECT_EQ(rec.estops[0], std::optional<std::string>("cf1"));
    EXPECT_TRUE(rec.takeoffs.empty());
    EXPECT_EQ(ctl->mode(), ManualMode::Off);
    EXPECT_EQ(rec.modes.back().second, ManualMode::Off);
    tick(10);
    EXPECT_TRUE(rec.setpoints.empty());
}

TEST_F(ManualFlight, EStopAllOptionIgnoresTheTarget) {
    ManualFlightController::Config c;
    c.estop_all = true;
    ctl = std::make_unique<ManualFlightController>(c, rec.callbacks());
    ctl->setTargets({"cf1"});
    ctl->setTarget("cf1");
    tick();
    tap(GamepadButton::B);
    ASSERT_EQ(rec.estops.size(), 1u);
    EXPECT_FALSE(rec.estops[0].has_value());
}

TEST_F(ManualFlight, UnplugWhileFlyingHoldsTheSetpoint) {
    tap(GamepadButton::RightShoulder);
    pad.setAxis(GamepadAxis::RightY, -1.0f);
    tick(30);
    ASSERT_GT(ctl->setpoint().velocity_m_s.x(), 1.0f);
    pad.detach();  // the stick was still pushed
    rec.setpoints.clear();
    tick();
    EXPECT_EQ(ctl->mode(), ManualMode::Holding);
    EXPECT_TRUE(rec.saw(Kind::GamepadLost));
    EXPECT_FALSE(ctl->gamepadConnected());
    const ns::Vec3 held = ctl->setpoint().position_m;
    tick(100);
    ASSERT_EQ(rec.setpoints.size(), 101u);  // still streamed, so the vehicle is not left alone
    for (const auto& [t, sp] : rec.setpoints) {
        EXPECT_EQ(t, "cf1");
        EXPECT_EQ(sp.velocity_m_s.norm(), 0.0f);
        EXPECT_EQ(sp.yaw_rate_rad_s, 0.0f);
        EXPECT_TRUE(sp.position_m.isApprox(held));
    }

    // Re-plugged with the stick still pushed: nothing happens until engage, then the centring
    // rule applies again.
    VirtualPad again;
    ASSERT_TRUE(again.attachController());
    again.setAxis(GamepadAxis::RightY, -1.0f);
    tick(5);
    EXPECT_EQ(ctl->mode(), ManualMode::Holding);
    EXPECT_TRUE(rec.saw(Kind::GamepadConnected));
    again.setButton(GamepadButton::RightShoulder, true);
    tick();
    EXPECT_EQ(ctl->mode(), ManualMode::WaitingForCentre);
    tick(10);
    EXPECT_EQ(ctl->setpoint().velocity_m_s.norm(), 0.0f);
}

TEST_F(ManualFlight, StaleStateIsTreatedAsLost) {
    tap(GamepadButton::RightShoulder);
    pad.setAxis(GamepadAxis::RightY, -1.0f);
    tick(5);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    const GamepadState frozen = input->activeState();  // nobody polls any more
    for (int i = 0; i < 20; ++i) {
        ctl->tick(kDt, frozen);
    }
    EXPECT_EQ(ctl->mode(), ManualMode::Engaged);  // 0.2 s: still within stale_after_s
    for (int i = 0; i < 10; ++i) {
        ctl->tick(kDt, frozen);
    }
    EXPECT_EQ(ctl->mode(), ManualMode::Holding);
    EXPECT_EQ(ctl->setpoint().velocity_m_s.norm(), 0.0f);
}

TEST_F(ManualFlight, SwitchingTargetIsExplicitAndDisengages) {
    tap(GamepadButton::RightShoulder);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    tap(GamepadButton::DpadRight);
    EXPECT_EQ(ctl->target(), std::optional<std::string>("cf2"));
    EXPECT_EQ(ctl->mode(), ManualMode::Off);
    const auto off = std::make_pair(std::string("cf1"), ManualMode::Off);
    EXPECT_NE(std::find(rec.modes.begin(), rec.modes.end(), off), rec.modes.end());
    rec.setpoints.clear();
    tick(10);
    EXPECT_TRUE(rec.setpoints.empty());  // the new target is not flown until engaged
    tap(GamepadButton::RightShoulder);
    tick(3);
    ASSERT_FALSE(rec.setpoints.empty());
    for (const auto& [t, sp] : rec.setpoints) {
        EXPECT_EQ(t, "cf2");
    }
    tap(GamepadButton::DpadLeft);
    EXPECT_EQ(ctl->target(), std::optional<std::string>("cf1"));
    tap(GamepadButton::DpadLeft);
    EXPECT_EQ(ctl->target(), std::optional<std::string>("cf3"));  // wraps
    EXPECT_FALSE(ctl->setTarget("cf9"));
    ctl->setTargets({"cf1"});  // cf3 left the roster
    EXPECT_FALSE(ctl->target().has_value());
}

TEST_F(ManualFlight, TargetButtonsRefusedWhileManualWhenConfigured) {
    ManualFlightController::Config c;
    c.switch_target_while_manual = false;
    ctl->setConfig(c);
    tap(GamepadButton::RightShoulder);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    tap(GamepadButton::DpadRight);
    EXPECT_EQ(ctl->target(), std::optional<std::string>("cf1"));
    EXPECT_EQ(ctl->mode(), ManualMode::Engaged);  // still flying cf1
    EXPECT_TRUE(rec.saw(Kind::SwitchRefused));
    tap(GamepadButton::RightShoulder);  // stop first ...
    ASSERT_EQ(ctl->mode(), ManualMode::Off);
    tap(GamepadButton::DpadRight);  // ... then the switch goes through
    EXPECT_EQ(ctl->target(), std::optional<std::string>("cf2"));
}

TEST_F(ManualFlight, TakeoffLandAndEngageRefusals) {
    tap(GamepadButton::Y);
    ASSERT_EQ(rec.takeoffs.size(), 1u);
    EXPECT_EQ(rec.takeoffs[0], "cf1");

    rec.pose.reset();  // the station says: not flying
    tap(GamepadButton::RightShoulder);
    EXPECT_EQ(ctl->mode(), ManualMode::Off);
    EXPECT_TRUE(rec.saw(Kind::EngageRefused));

    rec.pose = ManualFlightController::StartPose{ns::Vec3(0.0f, 0.0f, 1.0f), 0.5f};
    tap(GamepadButton::RightShoulder);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    EXPECT_NEAR(ctl->setpoint().yaw_rad, 0.5f, 1e-6f);
    tap(GamepadButton::A);
    ASSERT_EQ(rec.lands.size(), 1u);
    EXPECT_EQ(ctl->mode(), ManualMode::Off);  // landing hands the vehicle back

    // The API path, as the keyboard uses it: land from manual (here from Holding) stops the
    // manual setpoints before the land command.
    tap(GamepadButton::RightShoulder);
    ASSERT_EQ(ctl->mode(), ManualMode::Engaged);
    EXPECT_FALSE(ctl->takeoff());  // not while manual
    pad.detach();
    tick();
    ASSERT_EQ(ctl->mode(), ManualMode::Holding);
    rec.setpoints.clear();
    EXPECT_TRUE(ctl->land());
    EXPECT_EQ(ctl->mode(), ManualMode::Off);
    EXPECT_EQ(rec.lands.size(), 2u);
    tick(5);
    EXPECT_TRUE(rec.setpoints.empty());

    ctl->clearTarget();
    EXPECT_FALSE(ctl->engage());
    EXPECT_FALSE(ctl->takeoff());
    EXPECT_FALSE(ctl->land());
    EXPECT_EQ(rec.takeoffs.size(), 1u);  // no target, no takeoff
}

TEST_F(ManualFlight, EngageButtonToggles) {
    tap(GamepadButton::RightShoulder);
    EXPECT_EQ(ctl->mode(), ManualMode::Engaged);
    tap(GamepadButton::RightShoulder);
    EXPECT_EQ(ctl->mode(), ManualMode::Off);
    EXPECT_TRUE(rec.saw(Kind::Disengaged));
}

TEST(ManualFlightNoPad, NoGamepadNoManualButEStopApiWorks) {
    Recorder rec;
    ManualFlightController ctl(ManualFlightController::Config{}, rec.callbacks());
    ctl.setTargets({"cf1"});
    ctl.setTarget("cf1");
    GamepadState none;
    ctl.tick(kDt, none);
    EXPECT_FALSE(ctl.engage());
    EXPECT_TRUE(rec.saw(Kind::EngageRefused));
    ctl.estop();
    ASSERT_EQ(rec.estops.size(), 1u);
    EXPECT_EQ(rec.estops[0], std::optional<std::string>("cf1"));
}

}  // namespace
}  // namespace ns::station
