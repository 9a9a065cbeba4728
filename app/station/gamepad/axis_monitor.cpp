#include "app/station/gamepad/axis_monitor.hpp"

namespace ns::station {

AxisMonitorSnapshot makeAxisMonitorSnapshot(const GamepadState& state, const ActionMapping& mapping,
                                            const ns::ManualPilot::Config& pilot) {
    AxisMonitorSnapshot out;
    out.connected = state.connected;
    out.device = state.name;
    const float scale[4] = {pilot.max_speed_m_s, pilot.max_speed_m_s, pilot.max_vertical_speed_m_s,
                            pilot.max_yaw_rate_rad_s};
    for (int i = 0; i < 4; ++i) {
        const auto a = static_cast<GamepadAction>(i);
        AxisMonitorRow& r = out.sticks[i];
        r.action = a;
        r.source = mapping.binding(a).source;
        r.raw = mapping.value(a, state);
        r.shaped = mapping.shaped(a, state);
        r.command = r.shaped * scale[i];
    }
    if (state.connected) {
        out.device_axes = state.axes;
        out.device_buttons = state.buttons;
    }
    for (int i = 0; i < kGamepadActionCount; ++i) {
        out.actions_pressed[i] = mapping.pressed(static_cast<GamepadAction>(i), state);
    }
    return out;
}

}  // namespace ns::station
