#pragma once
// Which gamepad input drives which manual-flight action, with per-axis deadband and expo. The
// shaping itself is ManualPilot::shape (core/pilot), run with each axis's own parameters.
//
// File format (YAML, resources/gamepad/default_mapping.yaml is the reference): one key per
// action, each `{source: <SDL axis or button name | none>, invert: bool, deadband: f, expo: f}`.
// Any source drives any action: a stick action bound to a button reads 0/1, a button action
// bound to an axis (a trigger) is pressed at ≥ 0.5.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/station/gamepad/gamepad_types.hpp"
#include "core/pilot/manual_pilot.hpp"

namespace ns::station {

enum class GamepadAction : uint8_t {
    X,    // forward (+x)
    Y,    // left (+y)
    Z,    // up
    Yaw,  // counter-clockwise
    Takeoff,
    Land,
    EStop,
    EngageManual,  // toggles manual mode
    NextTarget,
    PrevTarget,
};
inline constexpr int kGamepadActionCount = 10;

inline bool isStickAction(GamepadAction a) {
    return static_cast<int>(a) <= static_cast<int>(GamepadAction::Yaw);
}
std::string_view actionKey(GamepadAction a);    // file key: "x", "estop", "engage_manual", ...
std::string_view actionLabel(GamepadAction a);  // for the GUI: "Forward / back (x)", ...
std::optional<GamepadAction> actionFromKey(std::string_view key);

struct InputSource {
    enum class Kind : uint8_t { None, Axis, Button };
    Kind kind = Kind::None;
    uint8_t index = 0;  // GamepadAxis or GamepadButton

    static InputSource axis(GamepadAxis a) { return {Kind::Axis, static_cast<uint8_t>(a)}; }
    static InputSource button(GamepadButton b) { return {Kind::Button, static_cast<uint8_t>(b)}; }
    bool bound() const { return kind != Kind::None; }
    std::string_view name() const;  // "lefty", "b", "none"
    static std::optional<InputSource> fromName(std::string_view name);
    friend bool operator==(const InputSource&, const InputSource&) = default;
};

struct Binding {
    InputSource source;
    bool invert = false;
    float deadband = 0.05f;  // stick actions only
    float expo = 0.3f;       // stick actions only
    friend bool operator==(const Binding&, const Binding&) = default;
};

// A button action bound to an axis counts as pressed from this deflection on.
inline constexpr float kAxisPressThreshold = 0.5f;

// ManualPilot::shape with this deadband and expo.
float shapeStick(float value, float deadband, float expo);

class ActionMapping {
public:
    ActionMapping();  // the defaults (Mode 2: left stick z/yaw, right stick x/y)
    static ActionMapping defaults() { return ActionMapping(); }

    const Binding& binding(GamepadAction a) const { return bindings_[static_cast<int>(a)]; }
    Binding& binding(GamepadAction a) { return bindings_[static_cast<int>(a)]; }
    void setBinding(GamepadAction a, const Binding& b) { bindings_[static_cast<int>(a)] = b; }

    // The source's value with invert applied, in [−1, 1]; 0 when unbound or disconnected.
    float value(GamepadAction a, const GamepadState& s) const;
    // value() through deadband and expo (stick actions).
    float shaped(GamepadAction a, const GamepadState& s) const;
    ns::Sticks rawSticks(const GamepadState& s) const;
    ns::Sticks shapedSticks(const GamepadState& s) const;
    bool pressed(GamepadAction a, const GamepadState& s) const;
    // A button-down event since the previous poll (button sources only; axis sources have no
    // events, the caller compares with the previous pressed()).
    bool pressedSincePoll(GamepadAction a, const GamepadState& s) const;

    // Actions sharing one source (pairs, first < second). Shared sources are legal but the
    // editor shows them.
    std::vector<std::pair<GamepadAction, GamepadAction>> conflicts() const;
    // Empty when usable; otherwise why not. E-stop must be bound; shaping in range.
    std::string validate() const;

    std::string toYaml() const;
    // On failure returns nullopt and sets `error` to "line N: field F: what".
    static std::optional<ActionMapping> fromYaml(const std::string& text, std::string* error);
    static std::optional<ActionMapping> load(const std::string& path, std::string* error);
    bool save(const std::string& path, std::string* error) const;

    friend bool operator==(const ActionMapping&, const ActionMapping&) = default;

private:
    std::array<Binding, kGamepadActionCount> bindings_{};
};

// $XDG_CONFIG_HOME/nanoswarm (or ~/.config/nanoswarm): the user's gamepad.yaml and
// gamecontrollerdb.txt live here.
std::string gamepadConfigDir();
std::string defaultMappingPath();  // <config dir>/gamepad.yaml

}  // namespace ns::station
