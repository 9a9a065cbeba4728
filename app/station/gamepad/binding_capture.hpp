#pragma once
// The editor's "press a button / move an axis to bind" step. Compares each fresh state with
// the one at start(): a button that goes down (one already held must first be released) or an
// axis moved well away from where it rested. For a stick action the direction moved is the
// action's positive direction ("push the stick forward for x"), which sets invert.
#include <optional>

#include "app/station/gamepad/action_mapping.hpp"
#include "app/station/gamepad/gamepad_types.hpp"

namespace ns::station {

struct CapturedInput {
    InputSource source;
    bool invert = false;
};

class BindingCapture {
public:
    static constexpr float kMinTravel = 0.6f;      // from the resting value
    static constexpr float kMinDeflection = 0.5f;  // absolute, so a drifting rest is no capture

    void start(GamepadAction action, const GamepadState& baseline);
    void cancel() { action_.reset(); }
    bool active() const { return action_.has_value(); }
    std::optional<GamepadAction> action() const { return action_; }

    // The input once the operator has used one; capture then ends.
    std::optional<CapturedInput> feed(const GamepadState& s);

private:
    std::optional<GamepadAction> action_;
    int32_t device_ = -1;
    std::array<float, kGamepadAxisCount> rest_{};
    std::array<bool, kGamepadButtonCount> held_{};
};

}  // namespace ns::station
