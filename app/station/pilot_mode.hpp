#pragma once
// The station's pilot mode of one vehicle, and the part of it that time and telemetry move: a pure
// transition function (state + what the vehicle and the link tell now → next state + what to do),
// so every transition is testable without a radio (tests/station/pilot_mode_test.cpp). The
// commands (take-off, land, go-to, e-stop, …) enter their modes through the small entry helpers
// below; the engine (station_flight.cpp) carries the actions out.
//
//   TakingOff ──Flying and (planner hovering or the climb's time is up)──▶ Hovering
//   TakingOff ──no telemetry, climb time + kBlindTakeoffMargin_s─────────▶ Hovering
//   TakingOff ──past the climb + takeoff_timeout_s──────────────────────────▶ Grounded
//   Moving    ──plan finished──▶ Hovering
//   Trajectory──plan finished──▶ Hovering (at the trajectory's end, streamed again)
//   Landing   ──plan finished──▶ Touchdown (LAND_2 hand-over)
//   Touchdown ──Landed/Idle/Emergency──▶ Grounded
//   Touchdown ──touchdown_timeout_s──▶ Touchdown again (up to kMaxLandRequests), then Grounded
//   Touchdown ──no telemetry for kBlindTouchdown_s──▶ Grounded
//   LinkLost  ──link back, the vehicle's state tells what its watchdog did──▶ Grounded /
//             Touchdown / Hovering (short outage) / a hand-over (it flies when it should not)
#include <cstdint>
#include <optional>

#include "core/flight/state_machine.hpp"

namespace ns::station {

enum class PilotMode : uint8_t {
    Grounded,   // on the ground; nothing is streamed
    TakingOff,  // the vehicle's onboard take-off runs
    Hovering,   // streaming a hold point
    Moving,     // streaming a trajectory (go-to, formation)
    Landing,    // streaming the descent
    Touchdown,  // the vehicle's onboard landing finishes it
    Manual,     // streaming the manual pilot's setpoint
    // Flying an uploaded trajectory on its own high-level commander: nothing is streamed, the
    // plan is where the trajectory puts it (station_trajectory.hpp).
    Trajectory,
    Stopped,   // e-stopped
    LinkLost,  // link lost in the air: the vehicle's watchdog holds, then lands
};
const char* toString(PilotMode m);
// In the air under the station's control: it streams setpoints, or (Trajectory) will again at
// the end.
bool flying(PilotMode m);

// Without telemetry (no fsm.state in the vehicle's log TOC, or none fresh) the take-off counts as
// done this long after its planned climb: the onboard planner has reached the height by then if
// the vehicle flies at all, and the station must start streaming before the vehicle's setpoint
// watchdog would act.
inline constexpr double kBlindTakeoffMargin_s = 0.5;
// In Touchdown without telemetry there is nothing to wait for: after this long (the LAND_2 from
// the hand-over height takes well under it) the vehicle counts as down.
inline constexpr double kBlindTouchdown_s = 3.0;
// LAND_2 requests (the hand-over and its repeats) before the station stops waiting for a
// confirmed touch-down: a lost request is repeated, a vehicle that never reports one is given up.
inline constexpr int kMaxLandRequests = 3;

// The timeouts of StationConfig the transitions use.
struct PilotTimings {
    double takeoff_timeout_s = 4.0;    // beyond the planned climb
    double touchdown_timeout_s = 6.0;  // per LAND_2 request
    double watchdog_land_s = 2.0;      // the vehicles' cmdrWdt.landTmo
};

struct PilotModeState {
    PilotMode mode = PilotMode::Grounded;
    double since_s = 0.0;     // when `mode` began (a give-up to Grounded keeps the old value)
    double deadline_s = 0.0;  // TakingOff, Touchdown: stop waiting after this
    double takeoff_duration_s = 0.0;  // TakingOff: the planned climb
    int land_requests = 0;            // LAND_2 requests since the last confirmed touch-down
};

// What the vehicle and its link tell at this tick.
struct PilotFacts {
    double now_s = 0.0;
    std::optional<ns::FlightState> flight_state;  // fsm.state, if fresh
    bool planner_hovering = false;                // hlCommander.state: the climb has ended
    bool link_up = false;        // connected (a UDP vehicle always counts as connected)
    bool link_lost = false;      // LinkState::Lost: nothing can be streamed
    bool plan_finished = false;  // the streamed plan has ended
    double outage_s = 0.0;      // LinkLost: how long the last outage lasted
};

// What happened, for the event log (the engine words it, station_flight.cpp).
enum class PilotNote : uint8_t {
    Airborne,
    TakeoffIncomplete,
    Landed,
    LandAgain,
    TouchdownAssumed,
    WatchdogLanded,
    TakeoffAfterOutage,
    AirborneAfterLongOutage,
    LinkBackHovering,
};

enum class HoldAt : uint8_t {
    TakeoffGoal,  // the take-off's target point
    WhereItIs,    // the mocap position, else the last setpoint
};

enum class SetpointAction : uint8_t {
    Keep,           // send nothing this tick, leave the streaming flag
    StopStreaming,  // on the ground: nothing is streamed
    StreamPlan,     // the plan's point for now
    StreamManual,   // the manual pilot's setpoint
};

struct PilotActions {
    std::optional<HoldAt> hold;    // replace the plan by a hold there, from now
    bool hand_over_landing = false;  // notify-setpoint-stop + LAND_2: the vehicle lands itself
    SetpointAction setpoints = SetpointAction::Keep;
    std::optional<PilotNote> note;
};

struct PilotStep {
    PilotModeState state;
    PilotActions actions;
};

// One tick of the pilot mode. Pure: no clock, no radio.
PilotStep stepPilotMode(const PilotModeState& state, const PilotFacts& facts,
                        const PilotTimings& timings);

// The entries of the commands and of the link handling.
PilotModeState enterMode(PilotModeState state, PilotMode mode, double now_s);
PilotModeState enterTakeoff(PilotModeState state, double now_s, double climb_s,
                            const PilotTimings& timings);
// The LAND_2 hand-over: one more land request, and a new touch-down deadline.
PilotModeState enterTouchdown(PilotModeState state, double now_s, const PilotTimings& timings);

}  // namespace ns::station
