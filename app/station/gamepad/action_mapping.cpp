#include "app/station/gamepad/action_mapping.hpp"

#include <yaml-cpp/yaml.h>
#include <QtGlobal>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ns::station {

namespace {

struct ActionText {
    std::string_view key;
    std::string_view label;
};

constexpr std::array<ActionText, kGamepadActionCount> kActions{{
    // Labels in English; the GUI shows them through actionText() (mapping_editor_model.hpp).
    {"x", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Forward / back (x)")},
    {"y", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Left / right (y)")},
    {"z", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Up / down (z)")},
    {"yaw", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Yaw (counter-clockwise)")},
    {"takeoff", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Take off")},
    {"land", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Land")},
    {"estop", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "E-stop")},
    {"engage_manual", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Manual mode on / off")},
    {"next_target", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Next vehicle")},
    {"prev_target", QT_TRANSLATE_NOOP("ns::station::GamepadAction", "Previous vehicle")},
}};

std::string lineOf(const YAML::Node& n) {
    // yaml-cpp marks are 0-based; an editor's lines are not.
    return "line " + std::to_string(n.Mark().line + 1);
}

// A scalar of type T or a message naming where and what was expected.
template <class T>
bool readScalar(const YAML::Node& n, T& out, const std::string& where, const char* expected,
                std::string& error) {
    try {
        if (n.IsScalar()) {
            out = n.as<T>();
            return true;
        }
    } catch (const YAML::Exception&) {
    }
    error = where + "expected " + expected;
    return false;
}

}  // namespace

std::string_view actionKey(GamepadAction a) {
    return kActions[static_cast<int>(a)].key;
}

std::string_view actionLabel(GamepadAction a) {
    return kActions[static_cast<int>(a)].label;
}

std::optional<GamepadAction> actionFromKey(std::string_view key) {
    for (int i = 0; i < kGamepadActionCount; ++i) {
        if (kActions[i].key == key) {
            return static_cast<GamepadAction>(i);
        }
    }
    return std::nullopt;
}

std::string_view InputSource::name() const {
    switch (kind) {
        case Kind::Axis:
            return axisName(static_cast<GamepadAxis>(index));
        case Kind::Button:
            return buttonName(static_cast<GamepadButton>(index));
        case Kind::None:
            break;
    }
    return "none";
}

std::optional<InputSource> InputSource::fromName(std::string_view name) {
    if (name == "none") {
        return InputSource{};
    }
    if (const auto a = axisFromName(name)) {
        return InputSource::axis(*a);
    }
    if (const auto b = buttonFromName(name)) {
        return InputSource::button(*b);
    }
    return std::nullopt;
}

float shapeStick(float value, float deadband, float expo) {
    ns::ManualPilot::Config c;
    c.deadband = deadband;
    c.expo = expo;
    return ns::ManualPilot(c).shape(value);
}

ActionMapping::ActionMapping() {
    // Mode 2, the common RC layout: left stick throttle/yaw, right stick pitch/roll. SDL's
    // stick y is positive *down* and x positive right, so all four are inverted.
    setBinding(GamepadAction::X, {InputSource::axis(GamepadAxis::RightY), true});
    setBinding(GamepadAction::Y, {InputSource::axis(GamepadAxis::RightX), true});
    setBinding(GamepadAction::Z, {InputSource::axis(GamepadAxis::LeftY), true});
    setBinding(GamepadAction::Yaw, {InputSource::axis(GamepadAxis::LeftX), true});
    setBinding(GamepadAction::Takeoff, {InputSource::button(GamepadButton::Y)});
    setBinding(GamepadAction::Land, {InputSource::button(GamepadButton::A)});
    setBinding(GamepadAction::EStop, {InputSource::button(GamepadButton::B)});
    setBinding(GamepadAction::EngageManual, {InputSource::button(GamepadButton::RightShoulder)});
    setBinding(GamepadAction::NextTarget, {InputSource::button(GamepadButton::DpadRight)});
    setBinding(GamepadAction::PrevTarget, {InputSource::button(GamepadButton::DpadLeft)});
}

float ActionMapping::value(GamepadAction a, const GamepadState& s) const {
    const Binding& b = binding(a);
    if (!s.connected) {
        return 0.0f;
    }
    float v = 0.0f;
    switch (b.source.kind) {
        case InputSource::Kind::Axis:
            v = s.axes[b.source.index];
            break;
        case InputSource::Kind::Button:
            v = s.buttons[b.source.index] ? 1.0f : 0.0f;
            break;
        case InputSource::Kind::None:
            return 0.0f;
    }
    return b.invert ? -v : v;
}

float ActionMapping::shaped(GamepadAction a, const GamepadState& s) const {
    const Binding& b = binding(a);
    return shapeStick(value(a, s), b.deadband, b.expo);
}

ns::Sticks ActionMapping::rawSticks(const GamepadState& s) const {
    return {value(GamepadAction::X, s), value(GamepadAction::Y, s), value(GamepadAction::Z, s),
            value(GamepadAction::Yaw, s)};
}

ns::Sticks ActionMapping::shapedSticks(const GamepadState& s) const {
    return {shaped(GamepadAction::X, s), shaped(GamepadAction::Y, s), shaped(GamepadAction::Z, s),
            shaped(GamepadAction::Yaw, s)};
}

bool ActionMapping::pressed(GamepadAction a, const GamepadState& s) const {
    return value(a, s) >= kAxisPressThreshold;
}

bool ActionMapping::pressedSincePoll(GamepadAction a, const GamepadState& s) const {
    const Binding& b = binding(a);
    return s.connected && b.source.kind == InputSource::Kind::Button && !b.invert &&
           s.presses[b.source.index] > 0;
}

std::vector<std::pair<GamepadAction, GamepadAction>> ActionMapping::conflicts() const {
    std::vector<std::pair<GamepadAction, GamepadAction>> out;
    for (int i = 0; i < kGamepadActionCount; ++i) {
        for (int j = i + 1; j < kGamepadActionCount; ++j) {
            if (bindings_[i].source.bound() && bindings_[i].source == bindings_[j].source) {
                out.emplace_back(static_cast<GamepadAction>(i), static_cast<GamepadAction>(j));
            }
        }
    }
    return out;
}

std::string ActionMapping::validate() const {
    if (!binding(GamepadAction::EStop).source.bound()) {
        return "estop: must be bound (the e-stop has to work from the gamepad)";
    }
    for (int i = 0; i < kGamepadActionCount; ++i) {
        const auto a = static_cast<GamepadAction>(i);
        if (!isStickAction(a)) {
            continue;
        }
        const Binding& b = bindings_[i];
        if (!(b.deadband >= 0.0f && b.deadband < 0.9f)) {
            return std::string(actionKey(a)) + ".deadband: must be in [0, 0.9)";
        }
        if (!(b.expo >= 0.0f && b.expo <= 1.0f)) {
            return std::string(actionKey(a)) + ".expo: must be in [0, 1]";
        }
    }
    return {};
}

std::string ActionMapping::toYaml() const {
    std::ostringstream out;
    out << "# nanoswarm gamepad action mapping (docs/gamepad.md). Sources are SDL GameController\n"
           "# names: leftx lefty rightx righty lefttrigger righttrigger, a b x y back guide start\n"
           "# leftstick rightstick leftshoulder rightshoulder dpup dpdown dpleft dpright misc1\n"
           "# paddle1..4 touchpad, or none. SDL stick y is positive down, x positive right.\n"
           "version: 1\n";
    for (int i = 0; i < kGamepadActionCount; ++i) {
        const auto a = static_cast<GamepadAction>(i);
        const Binding& b = bindings_[i];
        out << actionKey(a) << ": {source: " << b.source.name()
            << ", invert: " << (b.invert ? "true" : "false");
        if (isStickAction(a)) {
            // Enough digits that a float survives the round trip.
            out.precision(9);
            out << ", deadband: " << b.deadband << ", expo: " << b.expo;
        }
        out << "}\n";
    }
    return out.str();
}

namespace {

// The messages below name the line and the field ("line 4: field x.expo: ..."), so a user can
// find the mistake in the file; each reader returns the message, or nothing when all is well.

std::optional<std::string> readVersion(const YAML::Node& v) {
    std::string why;
    int version = 0;
    if (!readScalar(v, version, lineOf(v) + ": field version: ", "a number", why)) {
        return why;
    }
    if (version != 1) {
        return lineOf(v) + ": field version: only version 1 is known";
    }
    return std::nullopt;
}

// One field of an action's binding (`key` names the action), into `b`.
std::optional<std::string> readBindingField(const std::string& key, GamepadAction action,
                                            const YAML::Node& field, const YAML::Node& value,
                                            Binding& b) {
    std::string why;
    std::string fk;
    if (!readScalar(field, fk, lineOf(field) + ": field " + key + ": ", "a name", why)) {
        return why;
    }
    const std::string where = lineOf(value) + ": field " + key + "." + fk + ": ";
    if (fk == "source") {
        std::string name;
        if (!readScalar(value, name, where, "an input name", why)) {
            return why;
        }
        const auto src = InputSource::fromName(name);
        if (!src) {
            return where + "unknown input '" + name + "'";
        }
        b.source = *src;
        return std::nullopt;
    }
    if (fk == "invert") {
        if (!readScalar(value, b.invert, where, "true or false", why)) {
            return why;
        }
        return std::nullopt;
    }
    // Deadband and expo shape a stick; a button action has neither.
    if (fk == "deadband" && isStickAction(action)) {
        if (!readScalar(value, b.deadband, where, "a number", why)) {
            return why;
        }
        if (!(b.deadband >= 0.0f && b.deadband < 0.9f)) {
            return where + "must be in [0, 0.9)";
        }
        return std::nullopt;
    }
    if (fk == "expo" && isStickAction(action)) {
        if (!readScalar(value, b.expo, where, "a number", why)) {
            return why;
        }
        if (!(b.expo >= 0.0f && b.expo <= 1.0f)) {
            return where + "must be in [0, 1]";
        }
        return std::nullopt;
    }
    return where + "not a field of this action";
}

// One top-level entry: the version, or an action's binding into `m`.
std::optional<std::string> readEntry(const YAML::Node& name, const YAML::Node& v,
                                     ActionMapping& m) {
    std::string why;
    std::string key;
    if (!readScalar(name, key, lineOf(name) + ": ", "an action name", why)) {
        return why;
    }
    if (key == "version") {
        return readVersion(v);
    }
    const auto action = actionFromKey(key);
    if (!action) {
        return lineOf(name) + ": field " + key + ": not an action";
    }
    if (!v.IsMap()) {
        return lineOf(v) + ": field " + key + ": expected {source: ...}";
    }
    // Fields the entry leaves out keep the binding they had.
    Binding b = m.binding(*action);
    for (const auto& f : v) {
        if (auto error = readBindingField(key, *action, f.first, f.second, b)) {
            return error;
        }
    }
    m.setBinding(*action, b);
    return std::nullopt;
}

}  // namespace

std::optional<ActionMapping> ActionMapping::fromYaml(const std::string& text, std::string* error) {
    auto fail = [&](const std::string& why) -> std::optional<ActionMapping> {
        if (error != nullptr) {
            *error = why;
        }
        return std::nullopt;
    };
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        return fail("line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    if (!root.IsMap()) {
        return fail("line 1: the file must be a map of action: {source: ...}");
    }
    // Actions the file leaves out keep their defaults, so an old file still loads.
    ActionMapping m;
    for (const auto& kv : root) {
        if (auto why = readEntry(kv.first, kv.second, m)) {
            return fail(*why);
        }
    }
    if (const std::string invalid = m.validate(); !invalid.empty()) {
        return fail(invalid);
    }
    return m;
}

std::optional<ActionMapping> ActionMapping::load(const std::string& path, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        if (error != nullptr) {
            *error = path + ": cannot open";
        }
        return std::nullopt;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    std::string why;
    auto m = fromYaml(ss.str(), &why);
    if (!m && error != nullptr) {
        *error = path + ": " + why;
    }
    return m;
}

bool ActionMapping::save(const std::string& path, std::string* error) const {
    if (const std::string why = validate(); !why.empty()) {
        if (error != nullptr) {
            *error = why;
        }
        return false;
    }
    std::error_code ec;
    const auto dir = std::filesystem::path(path).parent_path();
    if (!dir.empty()) {
        std::filesystem::create_directories(dir, ec);  // a failure shows up as "cannot write"
    }
    // Write beside and rename, so a crash mid-write never leaves a half file behind.
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << toYaml();
        if (!out.flush()) {
            if (error != nullptr) {
                *error = tmp + ": cannot write";
            }
            return false;
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        if (error != nullptr) {
            *error = path + ": cannot replace";
        }
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

std::string gamepadConfigDir() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    if (xdg != nullptr && xdg[0] == '/') {  // the spec says a relative value is to be ignored
        return std::string(xdg) + "/nanoswarm";
    }
    const char* home = std::getenv("HOME");
    return std::string(home != nullptr ? home : ".") + "/.config/nanoswarm";
}

std::string defaultMappingPath() {
    return gamepadConfigDir() + "/gamepad.yaml";
}

}  // namespace ns::station
