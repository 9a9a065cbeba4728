#pragma once
// The glue between the gamepad and ONE vehicle (the target): the paper's manual mode
// (section 4.2) — sticks move the desired position through ns::ManualPilot, the station
// streams the resulting setpoints and the vehicle's third-order filter smooths them.
//
// Rules it enforces:
// - exactly one target, named; switching it is explicit (setTarget / next / previous, API or
//   button) and always ends manual mode on the old target;
// - manual mode starts only through ManualPilot::engage, so a stick that is off-centre at that
//   moment commands nothing until it has been centred;
// - the e-stop button fires on its button-down edge in every mode, before anything else is
//   looked at — with no target it stops every vehicle;
// - gamepad unplugged, replaced or no longer polled while manual → the setpoint is frozen
//   (velocity zero) and kept streaming, and GamepadLost is reported. Only an explicit engage
//   (with centred sticks) resumes.
//
// Single-threaded: tick() and every call on the thread that polls GamepadInput. Callbacks run
// inside those calls.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/station/gamepad/action_mapping.hpp"
#include "app/station/gamepad/axis_monitor.hpp"
#include "app/station/gamepad/gamepad_types.hpp"
#include "core/pilot/manual_pilot.hpp"

namespace ns::station {

enum class ManualMode : uint8_t {
    Off,               // no setpoints from the gamepad
    WaitingForCentre,  // manual, holding the start point until every stick is centred
    Engaged,           // manual, sticks move the setpoint
    Holding,           // gamepad lost while manual: frozen setpoint, still streamed
};
std::string_view manualModeName(ManualMode m);

struct ManualFlightEvent {
    enum class Kind : uint8_t {
        TargetChanged,
        Engaged,
        WaitingForCentre,
        Centred,  // WaitingForCentre → Engaged
        Disengaged,
        EngageRefused,
        GamepadLost,
        GamepadConnected,
        EStop,
        Takeoff,
        Land,
        SwitchRefused,  // a target button while manual, with switch_target_while_manual off
    };
    Kind kind = Kind::TargetChanged;
    std::string target;   // empty: none / all
    std::string message;  // operator-facing, says what happened and what to do
};

using SetpointSink = std::function<void(const std::string& target, const ns::Setpoint& sp)>;

class ManualFlightController {
public:
    struct Config {
        // Speeds (1.5 m/s by default), yaw rate, bounds, heading frame, centre tolerance. The
        // deadband/expo here are ignored: the mapping's per-axis ones shape the sticks, and the
        // pilot (and its centring test) sees the shaped values.
        ns::ManualPilot::Config pilot;
        bool estop_all = false;       // true: the e-stop button stops every vehicle, target or not
        float stale_after_s = 0.25f;  // the same GamepadState::sequence for this long → lost
        // False: the next/previous-target buttons are refused while manual mode is on (the GUI
        // wants an explicit stop first); true: they end manual mode on the old target.
        bool switch_target_while_manual = true;
    };
    struct StartPose {
        ns::Vec3 position_m = ns::Vec3::Zero();
        float yaw_rad = 0.0f;
    };
    struct Callbacks {
        std::function<void(const std::optional<std::string>& target)> estop;  // nullopt: all
        std::function<void(const std::string& target)> takeoff;
        std::function<void(const std::string& target)> land;
        SetpointSink setpoint;  // every tick while WaitingForCentre, Engaged or Holding
        // Where manual mode starts: the vehicle's current setpoint when it is flying (so
        // engaging makes no jump). nullopt refuses, e.g. the vehicle is not flying.
        std::function<std::optional<StartPose>(const std::string& target)> start_pose;
        // The station starts streaming on a mode other than Off and stops (handing the vehicle
        // back to its high-level commander) on Off.
        std::function<void(const std::string& target, ManualMode mode)> mode_changed;
        std::function<void(const ManualFlightEvent&)> event;
    };

    ManualFlightController();
    ManualFlightController(Config config, Callbacks callbacks);

    void setCallbacks(Callbacks callbacks) { cb_ = std::move(callbacks); }
    const Config& config() const { return config_; }
    // Speeds and limits apply from the next tick; the shaping stays the mapping's.
    void setConfig(const Config& config);
    void setMapping(const ActionMapping& mapping) { mapping_ = mapping; }
    const ActionMapping& mapping() const { return mapping_; }

    // The vehicles next/previous cycle through (roster order). Dropping the target ends manual
    // mode and clears it.
    void setTargets(std::vector<std::string> ids);
    const std::vector<std::string>& targets() const { return targets_; }
    bool setTarget(const std::string& id);  // false if not in targets()
    void clearTarget();
    bool nextTarget();
    bool prevTarget();
    const std::optional<std::string>& target() const { return target_; }

    // Needs a target, a connected gamepad (as of the last tick) and a start pose.
    bool engage();
    void disengage();
    // The buttons' paths, for the keyboard and the GUI: anything else that commands the target
    // must come through here (or disengage() first), or manual setpoints would fight it.
    void estop();
    bool takeoff();  // target set and manual off
    bool land();     // ends manual mode first

    // One control step: buttons (e-stop first), connection, then the setpoint.
    void tick(float dt_s, const GamepadState& gamepad);

    ManualMode mode() const { return mode_; }
    bool manual() const { return mode_ != ManualMode::Off; }
    const ns::Setpoint& setpoint() const { return pilot_.setpoint(); }
    const AxisMonitorSnapshot& monitor() const { return monitor_; }
    bool gamepadConnected() const { return usable_; }

private:
    void setMode(ManualMode m);
    void report(ManualFlightEvent::Kind kind, std::string message);
    void endManual(const std::string& why);
    void switchTarget(std::optional<std::string> id);

    // The steps of tick(), in order.
    using ActionEdges = std::array<bool, kGamepadActionCount>;  // pressed since the last tick
    bool notePoll(float dt_s, const GamepadState& s);           // true: a new snapshot
    ActionEdges pressEdges(const GamepadState& s, bool fresh);
    void holdIfGamepadLost(const GamepadState& s);
    void actOnButtons(const ActionEdges& edges);
    void streamSetpoint(float dt_s, const GamepadState& s);

    Config config_;
    Callbacks cb_;
    ActionMapping mapping_;
    ns::ManualPilot pilot_;
    std::vector<std::string> targets_;
    std::optional<std::string> target_;
    ManualMode mode_ = ManualMode::Off;
    GamepadState last_;
    bool usable_ = false;                    // connected and fresh
    std::optional<int32_t> engaged_device_;  // the pad manual mode was engaged with
    uint64_t last_sequence_ = 0;
    float same_sequence_s_ = 0.0f;
    std::array<bool, kGamepadActionCount> was_pressed_{};
    AxisMonitorSnapshot monitor_;
};

}  // namespace ns::station
