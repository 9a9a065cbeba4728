#include "core/flight/state_machine.hpp"

#include <cmath>

namespace ns {

const char* flightStateName(FlightState s) {
    switch (s) {
        case FlightState::Idle:
            return "Idle";
        case FlightState::TakingOff:
            return "TakingOff";
        case FlightState::Flying:
            return "Flying";
        case FlightState::CollisionReaction:
            return "CollisionReaction";
        case FlightState::Landing:
            return "Landing";
        case FlightState::Landed:
            return "Landed";
        case FlightState::Emergency:
            return "Emergency";
    }
    return "?";
}

const char* flightEventName(FlightEventType t) {
    switch (t) {
        case FlightEventType::TakeoffStarted:
            return "TAKEOFF_STARTED";
        case FlightEventType::TakeoffComplete:
            return "TAKEOFF_COMPLETE";
        case FlightEventType::LandingStarted:
            return "LANDING_STARTED";
        case FlightEventType::LandingDetected:
            return "LANDING_DETECTED";
        case FlightEventType::LandingTimeout:
            return "LANDING_TIMEOUT";
        case FlightEventType::CollisionDetected:
            return "COLLISION_DETECTED";
        case FlightEventType::CollisionReactionEnded:
            return "COLLISION_REACTION_ENDED";
        case FlightEventType::SetpointTimeout:
            return "SETPOINT_TIMEOUT";
        case FlightEventType::EmergencyStop:
            return "EMERGENCY_STOP";
        case FlightEventType::Reset:
            return "RESET";
    }
    return "?";
}

void FlightStateMachine::reset() {
    const Config keep = config;
    *this = FlightStateMachine(keep);
}

bool FlightStateMachine::motorsEnabled() const {
    switch (state_) {
        case FlightState::TakingOff:
        case FlightState::Flying:
        case FlightState::CollisionReaction:
        case FlightState::Landing:
            return true;
        default:
            return false;
    }
}

bool FlightStateMachine::command(FlightCommand cmd) {
    bool valid = false;
    switch (cmd) {
        case FlightCommand::Takeoff:
            valid = state_ == FlightState::Idle || state_ == FlightState::Landed;
            profile_pending_ = profile_pending_ && !valid;  // a plain take-off: the ramp
            break;
        case FlightCommand::Land:
            valid = state_ == FlightState::TakingOff || state_ == FlightState::Flying ||
                    state_ == FlightState::CollisionReaction;
            break;
        case FlightCommand::EmergencyStop:
            // Safety first: no waiting for the next step, and it wins over anything pending.
            has_pending_ = false;
            enter(FlightState::Emergency);
            emit(FlightEventType::EmergencyStop);
            return true;
        case FlightCommand::Reset:
            valid = state_ == FlightState::Emergency || state_ == FlightState::Landed ||
                    state_ == FlightState::Idle;
            break;
    }
    if (valid) {
        pending_ = cmd;
        has_pending_ = true;
    }
    return valid;
}

bool FlightStateMachine::commandTakeoffTo(float z_m, float duration_s) {
    if (!command(FlightCommand::Takeoff)) {
        return false;
    }
    profile_z_ = z_m;
    profile_s_ = duration_s > 0.1f ? duration_s : 0.1f;
    profile_pending_ = true;
    return true;
}

void FlightStateMachine::setSetpoint(const Setpoint& sp) {
    gs_ = sp;
    gs_time_s_ = time_s_;
    gs_timed_out_ = false;
}

void FlightStateMachine::enter(FlightState s) {
    state_ = s;
    state_since_s_ = time_s_;
    landing_held_s_ = 0.0f;
    if (s != FlightState::CollisionReaction) {
        offset_.setZero();
    }
}

void FlightStateMachine::emit(FlightEventType type, const Vec3& direction, float value) {
    FlightEvent e;
    e.type = type;
    e.state = state_;
    e.time_s = time_s_;
    e.direction = direction;
    e.value = value;
    if (event_count_ == kEventCapacity) {
        // Keep the newest: drop the oldest and count it so the log can say so.
        event_head_ = (event_head_ + 1) % kEventCapacity;
        --event_count_;
        ++events_dropped_;
    }
    events_[(event_head_ + event_count_) % kEventCapacity] = e;
    ++event_count_;
}

bool FlightStateMachine::popEvent(FlightEvent& out) {
    if (event_count_ == 0) {
        return false;
    }
    out = events_[event_head_];
    event_head_ = (event_head_ + 1) % kEventCapacity;
    --event_count_;
    return true;
}

Setpoint FlightStateMachine::holdAt(const Vec3& p, float yaw) const {
    Setpoint sp;
    sp.position_m = p;
    sp.yaw_rad = yaw;
    return sp;
}

void FlightStateMachine::applyPendingCommand(const FlightInputs& in) {
    if (!has_pending_) {
        return;
    }
    has_pending_ = false;
    switch (pending_) {
        case FlightCommand::Takeoff:
            if (state_ != FlightState::Idle && state_ != FlightState::Landed) {
                return;
            }
            origin_ = in.position_m;
            hold_yaw_ = in.yaw_rad;
            ramp_z_ = origin_.z();
            if (profile_pending_) {
                profile_z_ = std::fmax(profile_z_, origin_.z() + 0.05f);
            } else {
                profile_s_ = 0.0f;
            }
            profile_pending_ = false;
            hover_ = profile_s_ > 0.0f ? Vec3(origin_.x(), origin_.y(), profile_z_)
                                       : origin_ + Vec3(0.0f, 0.0f, config.takeoff_height_m);
            takeoff_cmd_s_ = time_s_;
            gs_time_s_ = -1.0f;  // a setpoint streamed before take-off is stale
            enter(FlightState::TakingOff);
            emit(FlightEventType::TakeoffStarted);
            return;
        case FlightCommand::Land:
            if (motorsEnabled() && state_ != FlightState::Landing) {
                startLanding();
            }
            return;
        case FlightCommand::Reset:
            if (state_ == FlightState::Emergency || state_ == FlightState::Landed ||
                state_ == FlightState::Idle) {
                enter(FlightState::Idle);
                emit(FlightEventType::Reset);
            }
            return;
        case FlightCommand::EmergencyStop:
            return;  // handled in command()
    }
}

void FlightStateMachine::startLanding() {
    // Descend from where the vehicle is being told to be now, so nothing jumps.
    const Setpoint from = out_;
    hover_ = from.position_m;
    hold_yaw_ = from.yaw_rad;
    ramp_z_ = from.position_m.z();
    floor_reached_s_ = -1.0f;
    enter(FlightState::Landing);
    emit(FlightEventType::LandingStarted);
}

Setpoint FlightStateMachine::baseFlyingSetpoint() const {
    const bool have_gs = gs_time_s_ >= takeoff_cmd_s_ && gs_time_s_ >= 0.0f;
    if (have_gs && !gs_timed_out_) {
        return gs_;
    }
    if (have_gs) {
        // Timed out and told to hover: hold the last commanded point, no feed-forward.
        return holdAt(gs_.position_m, gs_.yaw_rad);
    }
    return holdAt(hover_, hold_yaw_);
}

void FlightStateMachine::checkSetpointTimeout() {
    // The hook for a commander watchdog: only in the states that follow the ground station.
    if (config.setpoint_timeout_s <= 0.0f || gs_time_s_ < takeoff_cmd_s_ || gs_time_s_ < 0.0f ||
        gs_timed_out_) {
        return;
    }
    if (time_s_ - gs_time_s_ <= config.setpoint_timeout_s) {
        return;
    }
    switch (config.setpoint_timeout_action) {
        case SetpointTimeoutAction::Ignore:
            return;
        case SetpointTimeoutAction::Hover:
            gs_timed_out_ = true;
            emit(FlightEventType::SetpointTimeout);
            return;
        case SetpointTimeoutAction::Land:
            gs_timed_out_ = true;
            emit(FlightEventType::SetpointTimeout);
            startLanding();
            return;
    }
}

bool FlightStateMachine::acceptLanding(float dt_s, const FlightInputs& in) {
    if (!in.landing_detected) {
        landing_held_s_ = 0.0f;
        return false;
    }
    if (time_s_ - takeoff_cmd_s_ < config.landing_grace_s) {
        return false;  // f̂_e may still hold the ground force from before take-off
    }
    if (state_ == FlightState::Landing) {
        return true;
    }
    if (!config.landing_in_flight || time_s_ - airborne_s_ < config.landing_grace_s) {
        return false;
    }
    // Something carrying the vehicle keeps it at or above its setpoint; an upward f̂_e while it
    // sags below the setpoint is a thrust or model error, not a support.
    if (in.position_m.z() < out_.position_m.z() - config.landing_support_margin_m) {
        landing_held_s_ = 0.0f;
        return false;
    }
    landing_held_s_ += dt_s;
    return landing_held_s_ >= config.landing_hold_in_flight_s;
}

bool FlightStateMachine::acceptCollision(const FlightInputs& in) const {
    if (!in.collision.detected) {
        return false;
    }
    if (state_ != FlightState::Flying && state_ != FlightState::CollisionReaction) {
        return false;  // the lift-off and touch-down transients are not collisions
    }
    return time_s_ - airborne_s_ >= config.collision_grace_s;
}

void FlightStateMachine::startCollisionReaction(const CollisionEvent& c) {
    // A second bump during the reaction restarts it with the new direction.
    enter(FlightState::CollisionReaction);
    offset_ = config.collision_offset_m * c.direction;
    emit(FlightEventType::CollisionDetected, c.direction, c.magnitude_N);
}

void FlightStateMachine::stepTakeoff(float dt_s) {
    bool done = false;
    if (profile_s_ > 0.0f) {
        // s(τ) = 35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷: rest to rest, jerk-free at both ends.
        const float T = profile_s_;
        const float tau = std::fmin((time_s_ - takeoff_cmd_s_) / T, 1.0f);
        const float t2 = tau * tau, t3 = t2 * tau;
        const float s = t2 * t2 * (35.0f + tau * (-84.0f + tau * (70.0f - 20.0f * tau)));
        const float ds = t3 * (140.0f + tau * (-420.0f + tau * (420.0f - 140.0f * tau)));
        const float dds = t2 * (420.0f + tau * (-1680.0f + tau * (2100.0f - 840.0f * tau)));
        const float dz = profile_z_ - origin_.z();
        ramp_z_ = origin_.z() + dz * s;
        out_ = holdAt(Vec3(origin_.x(), origin_.y(), ramp_z_), hold_yaw_);
        done = tau >= 1.0f;
        if (!done) {
            out_.velocity_m_s.z() = dz * ds / T;
            out_.accel_m_s2.z() = dz * dds / (T * T);
        }
    } else {
        const float target = origin_.z() + config.takeoff_height_m;
        ramp_z_ = std::fmin(target, ramp_z_ + config.takeoff_speed_m_s * dt_s);
        out_ = holdAt(Vec3(origin_.x(), origin_.y(), ramp_z_), hold_yaw_);
        done = ramp_z_ >= target;
        if (!done) {
            out_.velocity_m_s.z() = config.takeoff_speed_m_s;
        }
    }
    if (done) {
        airborne_s_ = time_s_;
        enter(FlightState::Flying);
        emit(FlightEventType::TakeoffComplete);
    }
}

const Setpoint& FlightStateMachine::step(float dt_s, const FlightInputs& in) {
    if (dt_s > 0.0f) {
        time_s_ += dt_s;
    }
    applyPendingCommand(in);

    // Detected landings end every airborne state that trusts them.
    if (motorsEnabled() && state_ != FlightState::TakingOff && acceptLanding(dt_s, in)) {
        enter(FlightState::Landed);
        emit(FlightEventType::LandingDetected);
    }
    if (acceptCollision(in)) {
        startCollisionReaction(in.collision);
    }

    switch (state_) {
        case FlightState::Idle:
        case FlightState::Landed:
        case FlightState::Emergency:
            // Motors off: track where the vehicle is, so the firmware's filters start from there.
            out_ = holdAt(in.position_m, in.yaw_rad);
            break;

        case FlightState::TakingOff:
            stepTakeoff(dt_s);
            break;

        case FlightState::Flying:
            checkSetpointTimeout();
            if (state_ == FlightState::Landing) {
                out_ = holdAt(hover_, hold_yaw_);
                break;
            }
            out_ = baseFlyingSetpoint();
            break;

        case FlightState::CollisionReaction: {
            checkSetpointTimeout();
            if (state_ == FlightState::Landing) {
                out_ = holdAt(hover_, hold_yaw_);
                break;
            }
            if (timeInState_s() >= config.collision_hold_s) {
                enter(FlightState::Flying);
                emit(FlightEventType::CollisionReactionEnded);
                out_ = baseFlyingSetpoint();
                break;
            }
            out_ = baseFlyingSetpoint();
            const float base_z = out_.position_m.z();
            out_.position_m += offset_;
            // A push from above must not drive the vehicle into the floor.
            const float min_z = std::fmin(base_z, origin_.z() + config.collision_min_height_m);
            out_.position_m.z() = std::fmax(out_.position_m.z(), min_z);
            break;
        }

        case FlightState::Landing: {
            const float floor_z = std::fmin(config.land_floor_z_m, hover_.z());
            ramp_z_ = std::fmax(floor_z, ramp_z_ - config.land_speed_m_s * dt_s);
            out_ = holdAt(Vec3(hover_.x(), hover_.y(), ramp_z_), hold_yaw_);
            if (ramp_z_ > floor_z) {
                out_.velocity_m_s.z() = -config.land_speed_m_s;
            } else if (floor_reached_s_ < 0.0f) {
                floor_reached_s_ = time_s_;
            }
            if (floor_reached_s_ >= 0.0f && config.land_timeout_s > 0.0f &&
                time_s_ - floor_reached_s_ >= config.land_timeout_s) {
                enter(FlightState::Landed);
                emit(FlightEventType::LandingTimeout);
                out_ = holdAt(in.position_m, in.yaw_rad);
            }
            break;
        }
    }
    return out_;
}

}  // namespace ns
