#pragma once
// The flight state machine (paper sections 3.4 and 4.4): it turns the ground station's raw setpoint
// and the detectors' outputs into the setpoint the position controller tracks and the motor enable.
//
//   Idle, Landed       ──Takeoff──────────────▶ TakingOff (z ramps up from where it was commanded)
//   TakingOff          ──ramp at height───────▶ Flying (follows the ground-station setpoint)
//   Flying             ──COLLISION_DETECTED───▶ CollisionReaction (offset along c_d)
//   CollisionReaction  ──collision_hold_s─────▶ Flying
//   TakingOff, Flying, CollisionReaction ──Land──▶ Landing (z ramps down)
//   Landing, Flying, CollisionReaction ──LANDING_DETECTED──▶ Landed (motors off)
//   Landing            ──floor + timeout──────▶ Landed
//   Emergency ◀── EmergencyStop from any state; only Reset leaves it (to Idle).
//
// Landing detection is trusted only when it can mean a landing: never while taking off (the
// vehicle starts on the ground with f̂_e pointing up), in Landing after a grace time from the
// take-off command, and in Flying only after a grace time in the air, held for a while, and with
// the vehicle at or above its setpoint (something must be carrying it).
#include <cstdint>

#include "core/detect/collision_detector.hpp"
#include "core/flight/messages.hpp"

namespace ns {

enum class FlightState : uint8_t {
    Idle,
    TakingOff,
    Flying,
    CollisionReaction,
    Landing,
    Landed,
    Emergency,
};

// In the air or leaving/reaching it: the motors carry the vehicle (or may, while taking off), so
// what would be harmless on the ground (an estimator reset, a tumble, pose loss) is not.
inline constexpr bool isAirborne(FlightState s) {
    return s == FlightState::TakingOff || s == FlightState::Flying ||
           s == FlightState::CollisionReaction || s == FlightState::Landing;
}

enum class FlightCommand : uint8_t {
    Takeoff,        // from Idle or Landed
    Land,           // from TakingOff, Flying or CollisionReaction
    EmergencyStop,  // from any state; takes effect at once
    Reset,          // from Emergency, Landed or Idle: back to Idle
};

enum class FlightEventType : uint8_t {
    TakeoffStarted,
    TakeoffComplete,
    LandingStarted,
    LandingDetected,         // LANDING_DETECTED: motors off
    LandingTimeout,          // the setpoint reached the floor and nothing detected the landing
    CollisionDetected,       // COLLISION_DETECTED, direction = c_d
    CollisionReactionEnded,  // the offset is removed
    SetpointTimeout,
    EmergencyStop,
    Reset,
};

struct FlightEvent {
    FlightEventType type = FlightEventType::Reset;
    FlightState state = FlightState::Idle;  // the state after the event
    float time_s = 0.0f;                    // the state machine's clock (sum of dt)
    Vec3 direction = Vec3::Zero();          // CollisionDetected: c_d (world)
    float value = 0.0f;                     // CollisionDetected: ‖f_cH‖ in N
};

const char* flightStateName(FlightState state);
const char* flightEventName(FlightEventType type);

// What the state machine reads each position-loop step.
struct FlightInputs {
    Vec3 position_m = Vec3::Zero();  // estimated position p̂_b (world)
    float yaw_rad = 0.0f;            // estimated yaw
    bool landing_detected = false;   // LandingDetector::step() result
    CollisionEvent collision{};      // CollisionDetector::step() result
};

enum class SetpointTimeoutAction : uint8_t { Ignore, Hover, Land };

class FlightStateMachine {
public:
    struct Config {
        float takeoff_height_m = 0.6f;    // above the position where take-off was commanded
        float takeoff_speed_m_s = 0.5f;   // climb rate of the take-off setpoint
        float land_speed_m_s = 0.4f;      // descent rate of the landing setpoint
        float land_floor_z_m = -0.3f;     // the landing setpoint stops here (world z)
        float land_timeout_s = 5.0f;      // motors off this long after reaching the floor; 0: never
        float collision_offset_m = 0.2f;  // reaction offset along c_d
        float collision_hold_s = 3.0f;    // paper: back to Flying after 3 s
        float collision_min_height_m =
            0.1f;                        // the offset never takes the setpoint below origin + this
        float collision_grace_s = 0.5f;  // collisions ignored this long after take-off completes
        float landing_grace_s = 1.0f;    // landings ignored this long after the take-off command
        bool landing_in_flight = true;  // accept LANDING_DETECTED in Flying (e.g. set down by hand)
        float landing_hold_in_flight_s = 0.3f;  // ... if it holds this long ...
        float landing_support_margin_m =
            0.05f;  // ... and the vehicle is not this far below its setpoint
        float setpoint_timeout_s =
            0.0f;  // 0 disables; age of the ground-station setpoint in Flying
        SetpointTimeoutAction setpoint_timeout_action = SetpointTimeoutAction::Hover;
    } config;

    static constexpr int kEventCapacity = 16;

    FlightStateMachine() = default;
    explicit FlightStateMachine(const Config& c) : config(c) {}

    // Back to Idle with no setpoint and no pending events.
    void reset();
    // Returns false (and does nothing) when the command is not valid in the current state.
    // EmergencyStop acts at once; the others take effect at the next step(), which knows where
    // the vehicle is.
    bool command(FlightCommand cmd);
    // Takeoff to an absolute height in a given time (a high-level take-off) instead of the
    // configured ramp: a rest-to-rest 7th-order climb from where the vehicle is, so it reaches
    // z_m in duration_s with no detour over takeoff_height_m and no overshoot in the setpoint.
    // A target at or below the take-off point climbs by the configured minimum of 5 cm.
    bool commandTakeoffTo(float z_m, float duration_s);
    // The ground station's raw setpoint (p_d,0, feed-forward, yaw, yaw rate). Used in Flying once
    // one has arrived after the take-off command; until then the vehicle holds its take-off point.
    void setSetpoint(const Setpoint& sp);

    // One position-loop step. Returns the setpoint the position controller should track.
    const Setpoint& step(float dt_s, const FlightInputs& in);

    FlightState state() const { return state_; }
    // A commandTakeoffTo climb is running: its setpoint is smooth (position, velocity and
    // acceleration consistent), so the firmware may track it without filtering it again.
    bool takeoffProfileActive() const {
        return state_ == FlightState::TakingOff && profile_s_ > 0.0f;
    }
    bool motorsEnabled() const;
    const Setpoint& setpoint() const { return out_; }
    float time_s() const { return time_s_; }
    float timeInState_s() const { return time_s_ - state_since_s_; }
    const Vec3& takeoffOrigin() const { return origin_; }
    const Vec3& collisionOffset() const { return offset_; }

    // Events in order of occurrence, for the firmware's log.
    bool popEvent(FlightEvent& out);
    int pendingEvents() const { return event_count_; }
    int droppedEvents() const { return events_dropped_; }

private:
    void enter(FlightState s);
    void emit(FlightEventType type, const Vec3& direction = Vec3::Zero(), float value = 0.0f);
    void applyPendingCommand(const FlightInputs& in);
    void startLanding();
    Setpoint baseFlyingSetpoint() const;
    bool acceptLanding(float dt_s, const FlightInputs& in);
    bool acceptCollision(const FlightInputs& in) const;
    void startCollisionReaction(const CollisionEvent& c);
    void checkSetpointTimeout();
    Setpoint holdAt(const Vec3& p, float yaw) const;
    void stepTakeoff(float dt_s);

    FlightState state_ = FlightState::Idle;
    bool has_pending_ = false;
    FlightCommand pending_ = FlightCommand::Reset;

    float time_s_ = 0.0f;
    float state_since_s_ = 0.0f;
    float takeoff_cmd_s_ = 0.0f;  // when take-off was commanded
    float airborne_s_ = 0.0f;     // when TakingOff completed; Flying ↔ CollisionReaction keeps it

    Vec3 origin_ = Vec3::Zero();  // position at the take-off command
    float hold_yaw_ = 0.0f;
    Vec3 hover_ = Vec3::Zero();  // where Flying holds before a ground-station setpoint arrives
    float ramp_z_ = 0.0f;        // the take-off / landing setpoint z
    float profile_z_ = 0.0f;     // commandTakeoffTo: the target height ...
    float profile_s_ = 0.0f;     // ... and duration; 0: the configured ramp
    bool profile_pending_ = false;
    float floor_reached_s_ = -1.0f;

    Setpoint gs_{};            // latest ground-station setpoint
    float gs_time_s_ = -1.0f;  // when it arrived; < 0: never
    bool gs_timed_out_ = false;

    Vec3 offset_ = Vec3::Zero();  // collision reaction offset
    float landing_held_s_ = 0.0f;

    Setpoint out_{};

    FlightEvent events_[kEventCapacity];
    int event_head_ = 0;
    int event_count_ = 0;
    int events_dropped_ = 0;
};

}  // namespace ns
