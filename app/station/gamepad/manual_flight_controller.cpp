#include "app/station/gamepad/manual_flight_controller.hpp"

#include <algorithm>

namespace ns::station {

namespace {

ns::ManualPilot::Config pilotConfig(ns::ManualPilot::Config c) {
    // The mapping has already applied each axis's deadband and expo; shaping twice would
    // square the curve. With both 0, ManualPilot::shape is the identity.
    c.deadband = 0.0f;
    c.expo = 0.0f;
    return c;
}

}  // namespace

std::string_view manualModeName(ManualMode m) {
    switch (m) {
        case ManualMode::Off:
            return "off";
        case ManualMode::WaitingForCentre:
            return "centre the sticks";
        case ManualMode::Engaged:
            return "manual";
        case ManualMode::Holding:
            return "holding (gamepad lost)";
    }
    return "?";
}

ManualFlightController::ManualFlightController() : ManualFlightController(Config{}, Callbacks{}) {}

ManualFlightController::ManualFlightController(Config config, Callbacks callbacks)
    : config_(config), cb_(std::move(callbacks)), pilot_(pilotConfig(config.pilot)) {}

void ManualFlightController::report(ManualFlightEvent::Kind kind, std::string message) {
    if (cb_.event) {
        cb_.event(ManualFlightEvent{kind, target_.value_or(std::string()), std::move(message)});
    }
}

void ManualFlightController::setMode(ManualMode m) {
    if (m == mode_) {
        return;
    }
    mode_ = m;
    if (target_ && cb_.mode_changed) {
        cb_.mode_changed(*target_, m);
    }
}

void ManualFlightController::endManual(const std::string& why) {
    if (mode_ == ManualMode::Off) {
        return;
    }
    pilot_.disengage();
    setMode(ManualMode::Off);
    report(ManualFlightEvent::Kind::Disengaged, "manual mode off: " + why);
}

void ManualFlightController::switchTarget(std::optional<std::string> id) {
    if (id == target_) {
        return;
    }
    endManual("target switched");
    target_ = std::move(id);
    report(ManualFlightEvent::Kind::TargetChanged,
           target_ ? "gamepad flies " + *target_ : std::string("gamepad: no vehicle selected"));
}

void ManualFlightController::setConfig(const Config& config) {
    config_ = config;
    pilot_.config = pilotConfig(config.pilot);
}

void ManualFlightController::setTargets(std::vector<std::string> ids) {
    targets_ = std::move(ids);
    if (target_ && std::find(targets_.begin(), targets_.end(), *target_) == targets_.end()) {
        switchTarget(std::nullopt);
    }
}

bool ManualFlightController::setTarget(const std::string& id) {
    if (std::find(targets_.begin(), targets_.end(), id) == targets_.end()) {
        return false;
    }
    switchTarget(id);
    return true;
}

void ManualFlightController::clearTarget() {
    switchTarget(std::nullopt);
}

bool ManualFlightController::nextTarget() {
    if (targets_.empty()) {
        return false;
    }
    const auto it =
        target_ ? std::find(targets_.begin(), targets_.end(), *target_) : targets_.end();
    const std::size_t next =
        it == targets_.end()
            ? 0
            : (static_cast<std::size_t>(it - targets_.begin()) + 1) % targets_.size();
    switchTarget(targets_[next]);
    return true;
}

bool ManualFlightController::prevTarget() {
    if (targets_.empty()) {
        return false;
    }
    const auto it =
        target_ ? std::find(targets_.begin(), targets_.end(), *target_) : targets_.end();
    const std::size_t n = targets_.size();
    const std::size_t prev = it == targets_.end()
                                 ? n - 1
                                 : (static_cast<std::size_t>(it - targets_.begin()) + n - 1) % n;
    switchTarget(targets_[prev]);
    return true;
}

bool ManualFlightController::engage() {
    if (mode_ == ManualMode::WaitingForCentre || mode_ == ManualMode::Engaged) {
        return true;
    }
    if (!target_) {
        report(ManualFlightEvent::Kind::EngageRefused,
               "manual mode refused: select a vehicle first");
        return false;
    }
    if (!usable_) {
        report(ManualFlightEvent::Kind::EngageRefused,
               "manual mode refused: no gamepad — plug one in (or check its mapping)");
        return false;
    }
    std::optional<StartPose> pose;
    if (cb_.start_pose) {
        pose = cb_.start_pose(*target_);
    }
    if (!pose) {
        report(ManualFlightEvent::Kind::EngageRefused,
               "manual mode refused: " + *target_ + " is not flying — take off first");
        return false;
    }
    const bool centred =
        pilot_.engage(pose->position_m, pose->yaw_rad, mapping_.shapedSticks(last_));
    engaged_device_ = last_.instance_id;
    if (centred) {
        setMode(ManualMode::Engaged);
        report(ManualFlightEvent::Kind::Engaged, "manual: the sticks fly " + *target_);
    } else {
        setMode(ManualMode::WaitingForCentre);
        report(ManualFlightEvent::Kind::WaitingForCentre,
               "manual: centre all sticks — " + *target_ + " holds until then");
    }
    return true;
}

void ManualFlightController::disengage() {
    endManual("by the operator");
}

void ManualFlightController::estop() {
    const std::optional<std::string> who = (config_.estop_all || !target_) ? std::nullopt : target_;
    // Nothing runs before the stop itself.
    if (cb_.estop) {
        cb_.estop(who);
    }
    if (mode_ != ManualMode::Off) {
        pilot_.disengage();
        setMode(ManualMode::Off);
    }
    report(ManualFlightEvent::Kind::EStop, "e-stop: " + (who ? *who : std::string("all vehicles")) +
                                               " — motors off, reboot to fly");
}

bool ManualFlightController::takeoff() {
    if (!target_ || mode_ != ManualMode::Off) {
        return false;
    }
    if (cb_.takeoff) {
        cb_.takeoff(*target_);
    }
    report(ManualFlightEvent::Kind::Takeoff, "taking off " + *target_);
    return true;
}

bool ManualFlightController::land() {
    if (!target_) {
        return false;
    }
    endManual("landing");  // the high-level commander lands it; manual setpoints would fight
    if (cb_.land) {
        cb_.land(*target_);
    }
    report(ManualFlightEvent::Kind::Land, "landing " + *target_);
    return true;
}

bool ManualFlightController::notePoll(float dt_s, const GamepadState& s) {
    const bool fresh = s.sequence != last_sequence_;
    if (fresh) {
        last_sequence_ = s.sequence;
        same_sequence_s_ = 0.0f;
    } else if (dt_s > 0.0f) {
        same_sequence_s_ += dt_s;
    }
    return fresh;
}

ManualFlightController::ActionEdges ManualFlightController::pressEdges(const GamepadState& s,
                                                                       bool fresh) {
    // Edges only from a fresh poll: a re-read of the same snapshot carries no new presses.
    ActionEdges edges{};
    for (int i = 0; i < kGamepadActionCount; ++i) {
        const auto a = static_cast<GamepadAction>(i);
        const bool now = s.connected && mapping_.pressed(a, s);
        edges[i] =
            fresh && s.connected && (mapping_.pressedSincePoll(a, s) || (now && !was_pressed_[i]));
        was_pressed_[i] = now;
    }
    return edges;
}

void ManualFlightController::holdIfGamepadLost(const GamepadState& s) {
    // Another pad than the one manual mode was engaged with counts as lost too: its sticks
    // may rest anywhere.
    const bool flying_manual =
        mode_ == ManualMode::WaitingForCentre || mode_ == ManualMode::Engaged;
    if (flying_manual && (!usable_ || s.instance_id != engaged_device_)) {
        pilot_.disengage();  // freezes the point, zeroes the rates
        setMode(ManualMode::Holding);
        report(ManualFlightEvent::Kind::GamepadLost,
               "gamepad lost — " + target_.value_or("?") +
                   " holds its setpoint; reconnect and engage, or land it");
    }
}

void ManualFlightController::actOnButtons(const ActionEdges& edges) {
    auto edge = [&](GamepadAction a) { return edges[static_cast<int>(a)]; };
    const bool next = edge(GamepadAction::NextTarget);
    const bool prev = !next && edge(GamepadAction::PrevTarget);
    if ((next || prev) && manual() && !config_.switch_target_while_manual) {
        report(ManualFlightEvent::Kind::SwitchRefused,
               "target not switched: stop manual mode on " + target_.value_or("?") + " first");
    } else if (next) {
        nextTarget();
    } else if (prev) {
        prevTarget();
    }
    if (edge(GamepadAction::Land)) {
        land();
    } else if (edge(GamepadAction::Takeoff)) {
        takeoff();
    }
    if (edge(GamepadAction::EngageManual)) {
        if (mode_ == ManualMode::Off || mode_ == ManualMode::Holding) {
            engage();
        } else {
            disengage();
        }
    }
}

void ManualFlightController::streamSetpoint(float dt_s, const GamepadState& s) {
    if (mode_ == ManualMode::Off || !target_) {
        return;
    }
    if (mode_ == ManualMode::Holding) {
        // Centred sticks: the pilot keeps the frozen point.
        pilot_.step(dt_s, ns::Sticks{});
    } else {
        const bool was_waiting = pilot_.waitingForCentre();
        pilot_.step(dt_s, mapping_.shapedSticks(s));
        if (was_waiting && pilot_.engaged()) {
            setMode(ManualMode::Engaged);
            report(ManualFlightEvent::Kind::Centred,
                   "manual: sticks centred, the sticks fly " + *target_);
        }
    }
    if (cb_.setpoint) {
        cb_.setpoint(*target_, pilot_.setpoint());
    }
}

void ManualFlightController::tick(float dt_s, const GamepadState& s) {
    const bool fresh = notePoll(dt_s, s);
    const bool was_usable = usable_;
    usable_ = s.connected && same_sequence_s_ < config_.stale_after_s;
    const ActionEdges edges = pressEdges(s, fresh);
    last_ = s;
    monitor_ = makeAxisMonitorSnapshot(s, mapping_, config_.pilot);

    if (edges[static_cast<int>(GamepadAction::EStop)]) {
        estop();
        return;  // whatever else was pressed with it is not acted on
    }
    if (usable_ && !was_usable) {
        report(ManualFlightEvent::Kind::GamepadConnected, "gamepad: " + s.name);
    }
    holdIfGamepadLost(s);
    if (usable_) {
        actOnButtons(edges);
    }
    streamSetpoint(dt_s, s);
}

}  // namespace ns::station
