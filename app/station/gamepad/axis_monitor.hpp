#pragma once
// What the live axis monitor shows: per flight axis the bound input, its value after invert
// (raw), after deadband and expo (shaped) and the command that makes (m/s or rad/s); plus every
// device axis and button as SDL reports it.
#include <array>
#include <string>

#include "app/station/gamepad/action_mapping.hpp"
#include "app/station/gamepad/gamepad_types.hpp"
#include "core/pilot/manual_pilot.hpp"

namespace ns::station {

struct AxisMonitorRow {
    GamepadAction action = GamepadAction::X;
    InputSource source;
    float raw = 0.0f;
    float shaped = 0.0f;
    float command = 0.0f;  // m/s for x, y, z; rad/s for yaw (before the 3-D speed limit)
};

struct AxisMonitorSnapshot {
    bool connected = false;
    std::string device;
    std::array<AxisMonitorRow, 4> sticks{};  // x, y, z, yaw
    std::array<float, kGamepadAxisCount> device_axes{};
    std::array<bool, kGamepadButtonCount> device_buttons{};
    std::array<bool, kGamepadActionCount> actions_pressed{};
};

AxisMonitorSnapshot makeAxisMonitorSnapshot(const GamepadState& state, const ActionMapping& mapping,
                                            const ns::ManualPilot::Config& pilot);

}  // namespace ns::station
