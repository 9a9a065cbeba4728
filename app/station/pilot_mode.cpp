#include "app/station/pilot_mode.hpp"

namespace ns::station {

const char* toString(PilotMode m) {
    switch (m) {
        case PilotMode::Grounded:
            return "grounded";
        case PilotMode::TakingOff:
            return "taking off";
        case PilotMode::Hovering:
            return "hovering";
        case PilotMode::Moving:
            return "moving";
        case PilotMode::Landing:
            return "landing";
        case PilotMode::Touchdown:
            return "touchdown";
        case PilotMode::Manual:
            return "manual";
        case PilotMode::Trajectory:
            return "trajectory";
        case PilotMode::Stopped:
            return "stopped";
        case PilotMode::LinkLost:
            return "link lost";
    }
    return "?";
}

bool flying(PilotMode m) {
    return m == PilotMode::Hovering || m == PilotMode::Moving || m == PilotMode::Landing ||
           m == PilotMode::Manual || m == PilotMode::Trajectory;
}

PilotModeState enterMode(PilotModeState state, PilotMode mode, double now_s) {
    state.mode = mode;
    state.since_s = now_s;
    return state;
}

PilotModeState enterTakeoff(PilotModeState state, double now_s, double climb_s,
                            const PilotTimings& timings) {
    state = enterMode(state, PilotMode::TakingOff, now_s);
    state.takeoff_duration_s = climb_s;
    state.deadline_s = now_s + climb_s + timings.takeoff_timeout_s;
    return state;
}

PilotModeState enterTouchdown(PilotModeState state, double now_s, const PilotTimings& timings) {
    state = enterMode(state, PilotMode::Touchdown, now_s);
    state.deadline_s = now_s + timings.touchdown_timeout_s;
    ++state.land_requests;
    return state;
}

namespace {

bool onTheGround(ns::FlightState s) {
    return s == ns::FlightState::Landed || s == ns::FlightState::Idle ||
           s == ns::FlightState::Emergency;
}

// Streaming needs a link; without one the vehicle's watchdog is in charge.
SetpointAction streamPlanUnlessLost(const PilotFacts& f) {
    return f.link_lost ? SetpointAction::Keep : SetpointAction::StreamPlan;
}

PilotStep stepTakingOff(const PilotModeState& s, const PilotFacts& f) {
    const double climbEnd_s = s.since_s + s.takeoff_duration_s;
    const bool airborne = f.flight_state == ns::FlightState::Flying;
    const bool done = airborne && (f.planner_hovering || f.now_s >= climbEnd_s);
    const bool blind = !f.flight_state && f.now_s >= climbEnd_s + kBlindTakeoffMargin_s;
    PilotStep out{s, {}};
    if (done || blind) {
        out.state = enterMode(s, PilotMode::Hovering, f.now_s);
        out.actions.hold = HoldAt::TakeoffGoal;
        out.actions.note = PilotNote::Airborne;
        out.actions.setpoints = streamPlanUnlessLost(f);
    } else if (f.now_s > s.deadline_s) {
        out.state.mode = PilotMode::Grounded;
        out.actions.note = PilotNote::TakeoffIncomplete;
    }
    return out;
}

PilotStep stepTouchdown(const PilotModeState& s, const PilotFacts& f, const PilotTimings& timings) {
    PilotStep out{s, {}};
    if (f.flight_state && onTheGround(*f.flight_state)) {
        out.state = enterMode(s, PilotMode::Grounded, f.now_s);
        out.state.land_requests = 0;
        out.actions.note = PilotNote::Landed;
    } else if (f.now_s > s.deadline_s) {
        if (s.land_requests < kMaxLandRequests) {
            out.state = enterTouchdown(s, f.now_s, timings);
            out.actions.hand_over_landing = true;
            out.actions.note = PilotNote::LandAgain;
        } else {
            out.state.mode = PilotMode::Grounded;
            out.state.land_requests = 0;  // the next landing gets its own requests
            out.actions.note = PilotNote::TouchdownAssumed;
        }
    } else if (!f.flight_state && f.now_s > s.since_s + kBlindTouchdown_s) {
        out.state.mode = PilotMode::Grounded;
        out.state.land_requests = 0;
    }
    return out;
}

// The link is back and the vehicle's state is known: find out what its watchdog did.
PilotStep stepLinkBack(const PilotModeState& s, const PilotFacts& f, const PilotTimings& timings,
                       ns::FlightState vehicle) {
    PilotStep out{s, {}};
    if (onTheGround(vehicle)) {
        out.state.mode = PilotMode::Grounded;
        out.actions.note = PilotNote::WatchdogLanded;
    } else if (vehicle == ns::FlightState::Landing) {
        // Its own landing runs (the watchdog's): wait for the touch-down without a request.
        out.state = enterMode(s, PilotMode::Touchdown, f.now_s);
        out.state.deadline_s = f.now_s + timings.touchdown_timeout_s;
        out.state.land_requests = 0;
    } else if (vehicle == ns::FlightState::TakingOff) {
        // Nobody asked for a take-off: a setpoint queued before the outage, most likely.
        out.state = enterTouchdown(s, f.now_s, timings);
        out.actions.hand_over_landing = true;
        out.actions.note = PilotNote::TakeoffAfterOutage;
    } else if (f.outage_s > timings.watchdog_land_s) {
        // Past cmdrWdt.landTmo the watchdog has started its landing: airborne now means
        // something other than us flies it.
        out.state = enterTouchdown(s, f.now_s, timings);
        out.actions.hand_over_landing = true;
        out.actions.note = PilotNote::AirborneAfterLongOutage;
    } else {
        // Holding where the watchdog stopped it: resume from there.
        out.state = enterMode(s, PilotMode::Hovering, f.now_s);
        out.actions.hold = HoldAt::WhereItIs;
        out.actions.note = PilotNote::LinkBackHovering;
    }
    return out;
}

PilotStep stepLinkLost(const PilotModeState& s, const PilotFacts& f, const PilotTimings& timings) {
    if (!f.link_up || !f.flight_state) {
        return {s, {}};  // wait for the link, then for fresh telemetry
    }
    return stepLinkBack(s, f, timings, *f.flight_state);
}

PilotStep stepStreaming(const PilotModeState& s, const PilotFacts& f, const PilotTimings& timings) {
    PilotStep out{s, {}};
    if (s.mode == PilotMode::Moving && f.plan_finished) {
        out.state = enterMode(s, PilotMode::Hovering, f.now_s);
    }
    if (s.mode == PilotMode::Landing && f.plan_finished) {
        out.state = enterTouchdown(s, f.now_s, timings);
        out.actions.hand_over_landing = true;
        return out;
    }
    out.actions.setpoints = streamPlanUnlessLost(f);
    return out;
}

// The vehicle's planner flies it; at the end of the plan the station streams the end point.
PilotStep stepTrajectory(const PilotModeState& s, const PilotFacts& f) {
    PilotStep out{s, {}};
    if (f.plan_finished) {
        out.state = enterMode(s, PilotMode::Hovering, f.now_s);
        out.actions.setpoints = streamPlanUnlessLost(f);
    }
    return out;
}

}  // namespace

PilotStep stepPilotMode(const PilotModeState& state, const PilotFacts& facts,
                        const PilotTimings& timings) {
    switch (state.mode) {
        case PilotMode::Grounded:
        case PilotMode::Stopped:
            return {state, {std::nullopt, false, SetpointAction::StopStreaming, std::nullopt}};
        case PilotMode::TakingOff:
            return stepTakingOff(state, facts);
        case PilotMode::Touchdown:
            return stepTouchdown(state, facts, timings);
        case PilotMode::LinkLost:
            return stepLinkLost(state, facts, timings);
        case PilotMode::Manual:
            return {state, {std::nullopt, false, SetpointAction::StreamManual, std::nullopt}};
        case PilotMode::Trajectory:
            return stepTrajectory(state, facts);
        case PilotMode::Hovering:
        case PilotMode::Moving:
        case PilotMode::Landing:
            break;
    }
    return stepStreaming(state, facts, timings);
}

}  // namespace ns::station
