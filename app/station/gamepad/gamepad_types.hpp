#pragma once
// What a gamepad looks like to the rest of the station, independent of SDL: the six axes and
// the buttons of SDL's GameController model (same order, same names as SDL's mapping strings,
// so a mapping file reads like a gamecontrollerdb line), and one device's state snapshot.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ns::station {

enum class GamepadAxis : uint8_t { LeftX, LeftY, RightX, RightY, TriggerLeft, TriggerRight };
inline constexpr int kGamepadAxisCount = 6;

enum class GamepadButton : uint8_t {
    A,
    B,
    X,
    Y,
    Back,
    Guide,
    Start,
    LeftStick,
    RightStick,
    LeftShoulder,
    RightShoulder,
    DpadUp,
    DpadDown,
    DpadLeft,
    DpadRight,
    Misc1,
    Paddle1,
    Paddle2,
    Paddle3,
    Paddle4,
    Touchpad,
};
inline constexpr int kGamepadButtonCount = 21;

// SDL's names: "leftx", "lefttrigger", "a", "dpup", ...
std::string_view axisName(GamepadAxis a);
std::string_view buttonName(GamepadButton b);
std::optional<GamepadAxis> axisFromName(std::string_view name);
std::optional<GamepadButton> buttonFromName(std::string_view name);

// SDL's stick convention: +x right, +y *down*; triggers rest at 0.
inline bool isTrigger(GamepadAxis a) {
    return a == GamepadAxis::TriggerLeft || a == GamepadAxis::TriggerRight;
}

// int16 SDL axis value → [−1, 1] (sticks) or [0, 1] (triggers).
float normaliseAxis(int16_t raw);

// One device at one poll.
struct GamepadState {
    bool connected = false;
    int32_t instance_id = -1;  // SDL's id, unique for the session; a re-plug gets a new one
    std::string name;
    std::string guid;  // 32 hex digits, the key of a gamecontrollerdb mapping line
    std::array<float, kGamepadAxisCount> axes{};
    std::array<bool, kGamepadButtonCount> buttons{};
    // Button-down events since the previous poll: a press shorter than a poll period still
    // counts (the e-stop must not depend on how long it was held).
    std::array<uint8_t, kGamepadButtonCount> presses{};
    // Counts polls. The same value on two ticks means nobody polled in between: the state is
    // stale and must not keep a vehicle flying.
    uint64_t sequence = 0;

    float axis(GamepadAxis a) const { return axes[static_cast<int>(a)]; }
    bool button(GamepadButton b) const { return buttons[static_cast<int>(b)]; }
    bool pressedSincePoll(GamepadButton b) const { return presses[static_cast<int>(b)] > 0; }
};

}  // namespace ns::station
