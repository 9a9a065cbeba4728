#include "app/station/gamepad/gamepad_types.hpp"

namespace ns::station {

namespace {

constexpr std::array<std::string_view, kGamepadAxisCount> kAxisNames{
    "leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};

constexpr std::array<std::string_view, kGamepadButtonCount> kButtonNames{"a",
                                                                         "b",
                                                                         "x",
                                                                         "y",
                                                                         "back",
                                                                         "guide",
                                                                         "start",
                                                                         "leftstick",
                                                                         "rightstick",
                                                                         "leftshoulder",
                                                                         "rightshoulder",
                                                                         "dpup",
                                                                         "dpdown",
                                                                         "dpleft",
                                                                         "dpright",
                                                                         "misc1",
                                                                         "paddle1",
                                                                         "paddle2",
                                                                         "paddle3",
                                                                         "paddle4",
                                                                         "touchpad"};

}  // namespace

std::string_view axisName(GamepadAxis a) {
    return kAxisNames[static_cast<int>(a)];
}

std::string_view buttonName(GamepadButton b) {
    return kButtonNames[static_cast<int>(b)];
}

std::optional<GamepadAxis> axisFromName(std::string_view name) {
    for (int i = 0; i < kGamepadAxisCount; ++i) {
        if (kAxisNames[i] == name) {
            return static_cast<GamepadAxis>(i);
        }
    }
    return std::nullopt;
}

std::optional<GamepadButton> buttonFromName(std::string_view name) {
    for (int i = 0; i < kGamepadButtonCount; ++i) {
        if (kButtonNames[i] == name) {
            return static_cast<GamepadButton>(i);
        }
    }
    return std::nullopt;
}

float normaliseAxis(int16_t raw) {
    // Asymmetric int16 range: scale each side on its own so both ends reach exactly ±1.
    return raw >= 0 ? static_cast<float>(raw) / 32767.0f : static_cast<float>(raw) / 32768.0f;
}

}  // namespace ns::station
