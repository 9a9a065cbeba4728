#include "app/station/gamepad/binding_capture.hpp"

#include <cmath>

namespace ns::station {

void BindingCapture::start(GamepadAction action, const GamepadState& baseline) {
    action_ = action;
    device_ = baseline.connected ? baseline.instance_id : -1;
    rest_ = baseline.connected ? baseline.axes : std::array<float, kGamepadAxisCount>{};
    held_ = baseline.connected ? baseline.buttons : std::array<bool, kGamepadButtonCount>{};
}

std::optional<CapturedInput> BindingCapture::feed(const GamepadState& s) {
    if (!action_ || !s.connected) {
        return std::nullopt;
    }
    if (s.instance_id != device_) {
        // Another pad (or the first one plugged in): its own rest position is the reference.
        start(*action_, s);
        return std::nullopt;
    }
    for (int b = 0; b < kGamepadButtonCount; ++b) {
        if (held_[b] && !s.buttons[b]) {
            held_[b] = false;
        }
        if (!held_[b] && (s.buttons[b] || s.presses[b] > 0)) {
            action_.reset();
            return CapturedInput{InputSource::button(static_cast<GamepadButton>(b)), false};
        }
    }
    int best = -1;
    float best_travel = 0.0f;
    for (int a = 0; a < kGamepadAxisCount; ++a) {
        const float travel = std::fabs(s.axes[a] - rest_[a]);
        if (travel >= kMinTravel && std::fabs(s.axes[a]) >= kMinDeflection &&
            travel > best_travel) {
            best = a;
            best_travel = travel;
        }
    }
    if (best < 0) {
        return std::nullopt;
    }
    action_.reset();
    return CapturedInput{InputSource::axis(static_cast<GamepadAxis>(best)), s.axes[best] < 0.0f};
}

}  // namespace ns::station
