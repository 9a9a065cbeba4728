#include "app/station/gamepad/action_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace ns::station {
namespace {

GamepadState padState() {
    GamepadState s;
    s.connected = true;
    s.instance_id = 7;
    s.sequence = 1;
    return s;
}

std::filesystem::path repoRoot() {
    return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
}

TEST(ActionMapping, ShapingIsTheManualPilotsPerAxis) {
    for (float db : {0.0f, 0.05f, 0.2f}) {
        for (float expo : {0.0f, 0.3f, 1.0f}) {
            ns::ManualPilot::Config c;
            c.deadband = db;
            c.expo = expo;
            const ns::ManualPilot pilot(c);
            for (float v = -1.0f; v <= 1.0f; v += 0.05f) {
                EXPECT_EQ(shapeStick(v, db, expo), pilot.shape(v)) << db << " " << expo << " " << v;
            }
        }
    }
    // Each axis uses its own parameters: the same deflection shapes differently.
    ActionMapping m;
    m.binding(GamepadAction::X).deadband = 0.3f;
    m.binding(GamepadAction::Y).deadband = 0.0f;
    GamepadState s = padState();
    s.axes[static_cast<int>(GamepadAxis::RightY)] = -0.25f;
    s.axes[static_cast<int>(GamepadAxis::RightX)] = -0.25f;
    EXPECT_EQ(m.shaped(GamepadAction::X, s), 0.0f);  // inside x's deadband
    EXPECT_GT(m.shaped(GamepadAction::Y, s), 0.1f);
}

TEST(ActionMapping, DefaultsAreMode2WithSdlAxisSigns) {
    const ActionMapping m;
    GamepadState s = padState();
    // SDL: stick pushed forward reads negative y; pushed right reads positive x.
    s.axes[static_cast<int>(GamepadAxis::RightY)] = -1.0f;  // right stick forward
    s.axes[static_cast<int>(GamepadAxis::RightX)] = 1.0f;   // right stick right
    s.axes[static_cast<int>(GamepadAxis::LeftY)] = -1.0f;   // left stick up
    s.axes[static_cast<int>(GamepadAxis::LeftX)] = -1.0f;   // left stick left
    const ns::Sticks raw = m.rawSticks(s);
    EXPECT_EQ(raw.x, 1.0f);    // forward
    EXPECT_EQ(raw.y, -1.0f);   // right is −y
    EXPECT_EQ(raw.z, 1.0f);    // up
    EXPECT_EQ(raw.yaw, 1.0f);  // left is counter-clockwise
    const ns::Sticks shaped = m.shapedSticks(s);
    EXPECT_FLOAT_EQ(shaped.x, 1.0f);  // full stick still reaches full after deadband and expo
    EXPECT_EQ(m.validate(), "");
    EXPECT_TRUE(m.conflicts().empty());
}

TEST(ActionMapping, DisconnectedReadsNothing) {
    const ActionMapping m;
    GamepadState s = padState();
    s.axes.fill(1.0f);
    s.buttons.fill(true);
    s.connected = false;
    for (int i = 0; i < kGamepadActionCount; ++i) {
        EXPECT_EQ(m.value(static_cast<GamepadAction>(i), s), 0.0f);
        EXPECT_FALSE(m.pressed(static_cast<GamepadAction>(i), s));
    }
}

TEST(ActionMapping, ButtonActionOnATriggerAndStickActionOnAButton) {
    ActionMapping m;
    m.setBinding(GamepadAction::EStop, {InputSource::axis(GamepadAxis::TriggerRight)});
    m.setBinding(GamepadAction::Z, {InputSource::button(GamepadButton::X)});
    GamepadState s = padState();
    s.axes[static_cast<int>(GamepadAxis::TriggerRight)] = 0.4f;
    EXPECT_FALSE(m.pressed(GamepadAction::EStop, s));
    s.axes[static_cast<int>(GamepadAxis::TriggerRight)] = 0.6f;
    EXPECT_TRUE(m.pressed(GamepadAction::EStop, s));
    EXPECT_FALSE(m.pressedSincePoll(GamepadAction::EStop, s));  // axes have no events
    EXPECT_EQ(m.value(GamepadAction::Z, s), 0.0f);
    s.buttons[static_cast<int>(GamepadButton::X)] = true;
    EXPECT_EQ(m.value(GamepadAction::Z, s), 1.0f);
}

TEST(ActionMapping, TapBetweenPollsCountsAsPressed) {
    const ActionMapping m;
    GamepadState s = padState();
    s.presses[static_cast<int>(GamepadButton::B)] = 1;  // down and up again since last poll
    EXPECT_FALSE(m.pressed(GamepadAction::EStop, s));
    EXPECT_TRUE(m.pressedSincePoll(GamepadAction::EStop, s));
    EXPECT_FALSE(m.pressedSincePoll(GamepadAction::Land, s));
}

TEST(ActionMapping, YamlRoundTripKeepsEveryField) {
    ActionMapping m;
    m.setBinding(GamepadAction::X, {InputSource::axis(GamepadAxis::LeftY), false, 0.125f, 0.7f});
    m.setBinding(GamepadAction::Yaw,
                 {InputSource::axis(GamepadAxis::TriggerLeft), true, 0.0f, 1.0f});
    m.setBinding(GamepadAction::Takeoff, {InputSource::button(GamepadButton::Start)});
    m.setBinding(GamepadAction::NextTarget, {});
    m.setBinding(GamepadAction::EStop, {InputSource::button(GamepadButton::Paddle2)});
    ASSERT_NE(m, ActionMapping::defaults());
    std::string err;
    const auto back = ActionMapping::fromYaml(m.toYaml(), &err);
    ASSERT_TRUE(back) << err;
    EXPECT_EQ(*back, m);

    const auto dir = std::filesystem::temp_directory_path() / "ns_gamepad_mapping_test" / "sub";
    std::filesystem::remove_all(dir.parent_path());
    const std::string path = (dir / "gamepad.yaml").string();
    ASSERT_TRUE(m.save(path, &err)) << err;  // creates the missing folders
    const auto loaded = ActionMapping::load(path, &err);
    ASSERT_TRUE(loaded) << err;
    EXPECT_EQ(*loaded, m);
    std::filesystem::remove_all(dir.parent_path());
}

TEST(ActionMapping, ShippedDefaultFileIsTheBuiltInDefault) {
    std::string err;
    const auto m =
        ActionMapping::load((repoRoot() / "resources/gamepad/default_mapping.yaml").string(), &err);
    ASSERT_TRUE(m) << err;
    EXPECT_EQ(*m, ActionMapping::defaults());
}

TEST(ActionMapping, MissingActionsKeepDefaults) {
    std::string err;
    const auto m = ActionMapping::fromYaml("land: {source: x}\n", &err);
    ASSERT_TRUE(m) << err;
    EXPECT_EQ(m->binding(GamepadAction::Land).source, InputSource::button(GamepadButton::X));
    EXPECT_EQ(m->binding(GamepadAction::EStop),
              ActionMapping::defaults().binding(GamepadAction::EStop));
}

TEST(ActionMapping, ErrorsNameLineAndField) {
    std::string err;
    EXPECT_FALSE(
        ActionMapping::fromYaml("version: 1\nx: {source: righty}\nland: {source: wheel}\n", &err));
    EXPECT_NE(err.find("line 3"), std::string::npos) << err;
    EXPECT_NE(err.find("land.source"), std::string::npos) << err;
    EXPECT_NE(err.find("wheel"), std::string::npos) << err;

    EXPECT_FALSE(ActionMapping::fromYaml("x: {source: righty}\n\nyaw: {invert: maybe}\n", &err));
    EXPECT_NE(err.find("line 3"), std::string::npos) << err;
    EXPECT_NE(err.find("yaw.invert"), std::string::npos) << err;

    EXPECT_FALSE(ActionMapping::fromYaml("throttle: {source: lefty}\n", &err));
    EXPECT_NE(err.find("line 1"), std::string::npos) << err;
    EXPECT_NE(err.find("throttle"), std::string::npos) << err;

    EXPECT_FALSE(ActionMapping::fromYaml("land: {source: a, expo: 0.2}\n", &err));
    EXPECT_NE(err.find("land.expo"), std::string::npos) << err;

    EXPECT_FALSE(ActionMapping::fromYaml("x: [unclosed\n", &err));
    EXPECT_NE(err.find("line"), std::string::npos) << err;

    EXPECT_FALSE(ActionMapping::fromYaml("x: {deadband: 0.95}\n", &err));
    EXPECT_NE(err.find("x.deadband"), std::string::npos) << err;
    EXPECT_NE(err.find("line 1"), std::string::npos) << err;
}

TEST(ActionMapping, EStopMustStayBound) {
    std::string err;
    EXPECT_FALSE(ActionMapping::fromYaml("estop: {source: none}\n", &err));
    EXPECT_NE(err.find("estop"), std::string::npos);
    ActionMapping m;
    m.setBinding(GamepadAction::EStop, {});
    EXPECT_FALSE(m.validate().empty());
    const auto path = std::filesystem::temp_directory_path() / "ns_gamepad_unbound_estop.yaml";
    std::filesystem::remove(path);
    EXPECT_FALSE(m.save(path.string(), &err));
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ActionMapping, ConflictsListSharedInputs) {
    ActionMapping m;
    m.setBinding(GamepadAction::Land, {InputSource::button(GamepadButton::Y)});  // = takeoff
    const auto c = m.conflicts();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].first, GamepadAction::Takeoff);
    EXPECT_EQ(c[0].second, GamepadAction::Land);
}

TEST(ActionMapping, ConfigDirFollowsXdg) {
    const char* old = std::getenv("XDG_CONFIG_HOME");
    const std::string saved = old != nullptr ? old : "";
    setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(defaultMappingPath(), "/tmp/xdg-test/nanoswarm/gamepad.yaml");
    setenv("XDG_CONFIG_HOME", "relative/ignored", 1);
    EXPECT_EQ(gamepadConfigDir().find("relative"), std::string::npos);
    if (old != nullptr) {
        setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
    } else {
        unsetenv("XDG_CONFIG_HOME");
    }
}

}  // namespace
}  // namespace ns::station
