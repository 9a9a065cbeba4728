// GamepadInput against SDL virtual joysticks: headless, no hardware.
#include "app/station/gamepad/gamepad_input.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/gamepad/virtual_pad.hpp"

namespace ns::station {
namespace {

using test::SdlJoystickScope;
using test::VirtualPad;

GamepadInput::Config noUserFile() {
    GamepadInput::Config c;
    c.user_mappings_path.clear();
    return c;
}

bool hasEvent(const std::vector<GamepadEvent>& ev, GamepadEvent::Kind k, int32_t id) {
    return std::any_of(ev.begin(), ev.end(),
                       [&](const GamepadEvent& e) { return e.kind == k && e.instance_id == id; });
}

TEST(GamepadInput, OpensHeadless) {
    setenv("SDL_VIDEODRIVER", "dummy", 0);
    GamepadInput in(noUserFile());
    std::string err;
    ASSERT_TRUE(in.open(&err)) << err;
    EXPECT_TRUE(in.isOpen());
    EXPECT_FALSE(in.activeState().connected);
    in.close();
    EXPECT_FALSE(in.isOpen());
}

TEST(GamepadInput, HotPlugReadAndUnplug) {
    GamepadInput in(noUserFile());
    ASSERT_TRUE(in.open());
    in.poll();
    VirtualPad pad;
    ASSERT_TRUE(pad.attachController("Test Pad"));
    auto ev = in.poll();
    ASSERT_TRUE(hasEvent(ev, GamepadEvent::Kind::Added, pad.instanceId()));
    ASSERT_EQ(in.activeDevice(), pad.instanceId());  // auto-selected
    GamepadState s = in.activeState();
    EXPECT_TRUE(s.connected);
    EXPECT_EQ(s.name, "Test Pad");
    EXPECT_EQ(s.guid, pad.guid());
    EXPECT_EQ(s.guid.size(), 32u);
    EXPECT_FALSE(in.mappingFor(pad.instanceId()).empty());

    pad.setAxis(GamepadAxis::LeftY, -1.0f);
    pad.setAxis(GamepadAxis::RightX, 0.5f);
    pad.setButton(GamepadButton::A, true);
    const uint64_t before = s.sequence;
    in.poll();
    s = in.activeState();
    EXPECT_GT(s.sequence, before);
    EXPECT_FLOAT_EQ(s.axis(GamepadAxis::LeftY), -1.0f);
    EXPECT_NEAR(s.axis(GamepadAxis::RightX), 0.5f, 1e-4f);
    EXPECT_EQ(s.axis(GamepadAxis::LeftX), 0.0f);
    EXPECT_TRUE(s.button(GamepadButton::A));
    EXPECT_TRUE(s.pressedSincePoll(GamepadButton::A));
    EXPECT_FALSE(s.button(GamepadButton::B));
    in.poll();
    s = in.activeState();
    EXPECT_TRUE(s.button(GamepadButton::A));
    EXPECT_FALSE(s.pressedSincePoll(GamepadButton::A));  // still held: no new press

    const int32_t id = pad.instanceId();
    pad.detach();
    ev = in.poll();
    EXPECT_TRUE(hasEvent(ev, GamepadEvent::Kind::Removed, id));
    EXPECT_FALSE(in.activeDevice().has_value());
    EXPECT_FALSE(in.activeState().connected);
    EXPECT_TRUE(in.devices().empty());
}

TEST(GamepadInput, TapShorterThanAPollIsCounted) {
    GamepadInput in(noUserFile());
    ASSERT_TRUE(in.open());
    VirtualPad pad;
    ASSERT_TRUE(pad.attachController());
    in.poll();
    pad.setButton(GamepadButton::B, true);
    SDL_JoystickUpdate();                    // SDL samples the press...
    pad.setButton(GamepadButton::B, false);  // ...and the release comes before our poll
    in.poll();
    const GamepadState s = in.activeState();
    EXPECT_FALSE(s.button(GamepadButton::B));
    EXPECT_TRUE(s.pressedSincePoll(GamepadButton::B));
}

TEST(GamepadInput, SecondPadDoesNotStealTheActiveOne) {
    GamepadInput in(noUserFile());
    ASSERT_TRUE(in.open());
    VirtualPad a, b;
    ASSERT_TRUE(a.attachController("A"));
    in.poll();
    ASSERT_TRUE(b.attachController("B"));
    in.poll();
    EXPECT_EQ(in.devices().size(), 2u);
    EXPECT_EQ(in.activeDevice(), a.instanceId());
    EXPECT_TRUE(in.setActiveDevice(b.instanceId()));
    EXPECT_EQ(in.activeState().name, "B");
    EXPECT_FALSE(in.setActiveDevice(12345));
}

TEST(GamepadInput, UnmappedJoystickBecomesUsableWithAUserMapping) {
    GamepadInput in(noUserFile());
    ASSERT_TRUE(in.open());
    VirtualPad pad;
    ASSERT_TRUE(pad.attachUnknown("Odd Stick", 0x1234, 0x0001));
    auto ev = in.poll();
    ASSERT_TRUE(hasEvent(ev, GamepadEvent::Kind::UnmappedAdded, pad.instanceId()));
    auto devs = in.devices();
    ASSERT_EQ(devs.size(), 1u);
    EXPECT_FALSE(devs[0].mapped);
    EXPECT_EQ(devs[0].guid, pad.guid());
    EXPECT_EQ(devs[0].joystick_axes, 4);
    EXPECT_FALSE(in.activeState().connected);  // an unmapped joystick never drives anything

    // Swapped on purpose so the mapping, not an identity default, decides what reads where.
    const std::string line =
        pad.guid() + ",Odd Stick (user),a:b3,b:b2,leftx:a1,lefty:a0,rightx:a3,righty:a2,";
    std::string err;
    EXPECT_EQ(in.addMapping(line, &err), 1) << err;
    ev = in.poll();
    ASSERT_TRUE(hasEvent(ev, GamepadEvent::Kind::Added, pad.instanceId()));
    devs = in.devices();
    ASSERT_EQ(devs.size(), 1u);
    EXPECT_TRUE(devs[0].mapped);
    EXPECT_EQ(in.activeState().name, "Odd Stick (user)");

    pad.setRawAxis(0, -1.0f);
    pad.setRawButton(2, true);
    in.poll();
    const GamepadState s = in.activeState();
    EXPECT_FLOAT_EQ(s.axis(GamepadAxis::LeftY), -1.0f);
    EXPECT_EQ(s.axis(GamepadAxis::LeftX), 0.0f);
    EXPECT_TRUE(s.button(GamepadButton::B));
    EXPECT_FALSE(s.button(GamepadButton::X));

    EXPECT_EQ(in.addMapping("not a mapping", &err), -1);
    EXPECT_FALSE(err.empty());
}

TEST(GamepadInput, UserMappingsFileAndEnvironmentAreHonoured) {
    // The GUIDs of virtual joysticks follow from vendor, product and name; make them first in a
    // throwaway SDL session so the environment can be set before SDL reads it (at joystick init).
    std::string file_guid, env_guid;
    {
        SdlJoystickScope probe;
        ASSERT_TRUE(probe.ok());
        VirtualPad f, e;
        ASSERT_TRUE(f.attachUnknown("File Stick", 0x1234, 0x0002));
        ASSERT_TRUE(e.attachUnknown("Env Stick", 0x1234, 0x0003));
        file_guid = f.guid();
        env_guid = e.guid();
    }
    // SDL reads SDL_GAMECONTROLLERCONFIG itself, at a higher priority than files and the API.
    setenv("SDL_GAMECONTROLLERCONFIG",
           (env_guid + ",From Env,a:b0,b:b1,leftx:a0,lefty:a1,").c_str(), 1);
    SdlJoystickScope sdl;
    unsetenv("SDL_GAMECONTROLLERCONFIG");
    ASSERT_TRUE(sdl.ok());
    VirtualPad from_file, from_env;  // present before GamepadInput starts
    ASSERT_TRUE(from_file.attachUnknown("File Stick", 0x1234, 0x0002));
    ASSERT_TRUE(from_env.attachUnknown("Env Stick", 0x1234, 0x0003));
    ASSERT_EQ(from_file.guid(), file_guid);

    const auto dir = std::filesystem::temp_directory_path() / "ns_gamepad_db_test";
    std::filesystem::create_directories(dir);
    const auto db = dir / "gamecontrollerdb.txt";
    {
        // SDL's file loader takes only lines for this platform.
        std::ofstream out(db);
        out << "# user mappings\n"
            << file_guid << ",From File,a:b0,b:b1,leftx:a0,lefty:a1,platform:Linux,\n"
            << env_guid << ",Env Loses,a:b0,b:b1,leftx:a0,lefty:a1,platform:Linux,\n"
            << "ffffffffffffffffffffffffffffffff,Other OS,a:b0,platform:Windows,\n";
    }
    GamepadInput::Config c;
    c.user_mappings_path = db.string();
    GamepadInput in(c);
    ASSERT_TRUE(in.open());
    const auto ev = in.poll();
    // SDL counts new GUIDs only: the env GUID was known already, the Windows line is skipped.
    EXPECT_EQ(in.userMappingsLoaded(), 1);
    EXPECT_TRUE(hasEvent(ev, GamepadEvent::Kind::Added, from_file.instanceId()));
    EXPECT_EQ(in.state(from_file.instanceId()).name, "From File");
    EXPECT_EQ(in.state(from_env.instanceId()).name, "From Env");
    std::filesystem::remove_all(dir);
}

TEST(GamepadInput, DefaultUserMappingsPathIsInTheConfigFolder) {
    const std::string p = GamepadInput::defaultUserMappingsPath();
    EXPECT_NE(p.find("nanoswarm/gamecontrollerdb.txt"), std::string::npos) << p;
}

}  // namespace
}  // namespace ns::station
