#pragma once
// Who tells the vehicle where to be, and what happens when nobody does.
//
// Sources and priorities as in the stock firmware (docs/crtp.md, docs/protocol.md): the high-level
// commander (priority 1) and low-level CRTP setpoints (ports 3 and 7, priority 2). A low-level
// setpoint stops the high-level planner; the planner takes over again only after the meta
// command "notify setpoint stop". The vehicle is position controlled (paper section 3), so every
// setpoint type ends up as a position setpoint with feed-forward:
//   position / full state   passed through (the vehicle extrapolates between packets);
//   velocity, hover         integrated onboard into a moving position reference;
//   attitude types          (RPYT, z-distance, alt-hold, manual, CPPM) drive a kinematic
//                           reference: tilt → horizontal acceleration g·tan, thrust → vertical
//                           acceleration through the vehicle's mass and motor limits, with a
//                           small drag (cmdrWdt.attDrag) so a levelled stick stops.
// On the ground, the motors start only on an explicit take-off (docs/protocol.md, "Take-off
// rule"): a high-level take-off, or a low-level STREAM that asks to lift off — at least
// kStreamPackets setpoints of a flyable kind, none more than cmdrWdt.holdTmo after the one
// before, spanning at least kStreamSpan_ms, every one asking for more than 0.1 m of height (or
// climbing, or more than hover thrust). One stale packet (cflib's close_link sends a zero
// RPYT) or a backlog flushed at once after a reconnect is no stream. A thrust setpoint at or
// below hover thrust never starts the motors. The vehicle joins the stream when the onboard
// take-off completes.
//
// Validation (docs/protocol.md, "Flight volume"): setpoints outside the flight volume
// (safety.*), or faster than safety.maxSpeed, are refused (dropped, with a console line; they
// do not feed the watchdog), high-level commands outside it are answered kErrInval (EINVAL) —
// never clamped.
//
// Watchdog (docs/protocol.md): in the air, under low-level control, no setpoint for
// cmdrWdt.holdTmo (0.5 s) → hold the current position; for cmdrWdt.landTmo (2 s) → land with
// the onboard landing (descent + landing detection, not a motor cut). Under the high-level
// commander the planner refreshes the setpoint itself, so the same timings apply to silence of
// the link (no uplink packet at all, polls included) when cmdrWdt.hlLink = 1 and the transport
// reports activity. Without pose the vehicle's own pose failsafe levels out and descends.
#include <cstdint>

#include "firmware/services/console.hpp"
#include "firmware/services/hl_planner.hpp"
#include "firmware/services/hl_trajectory.hpp"
#include "firmware/services/service_params.hpp"
#include "firmware/services/supervisor.hpp"
#include "firmware/vehicle.hpp"

namespace ns::fw {

enum class CommandSource : std::uint8_t { None = 0, HighLevel = 1, Crtp = 2 };
enum class WatchdogState : std::uint8_t { Ok = 0, Hold = 1, Landing = 2 };
enum class HlState : std::uint8_t {
    Idle = 0,         // no plan
    TakeoffWait = 1,  // the onboard take-off climbs; then a segment to the requested height
    Moving = 2,       // a segment (go-to, take-off tail)
    Hovering = 3,     // at the end of a segment
    Landing = 4,      // the descent segment of a land command
    Touchdown = 5,    // the onboard landing (descent + landing detection) finishes it
    Stopped = 6,      // STOP: motors off, planner disabled until the next take-off
    Trajectory = 7,   // an uploaded trajectory (START_TRAJECTORY); then Hovering at its end
};

// An attitude-type command. Angles right-handed in the body frame: roll > 0 lowers the right
// side (moves −y), pitch > 0 lowers the nose (moves +x). Wire formats with the legacy pitch
// sign are converted by the commander service.
struct AttitudeCommand {
    enum class Vertical : std::uint8_t { Thrust, Height, Speed };
    float roll_rad = 0.0f;
    float pitch_rad = 0.0f;
    bool rates = false;  // roll/pitch are rates (rad/s)
    float yaw_rate_rad_s = 0.0f;
    Vertical vertical = Vertical::Thrust;
    float thrust_frac = 0.0f;  // of the vehicle's total maximum thrust
    float z_m = 0.0f;
    float vz_m_s = 0.0f;
};

class Commander {
public:
    static constexpr float kTakeoffTrigger_m = 0.1f;
    static constexpr std::uint8_t kOk = 0;
    static constexpr std::uint8_t kErrNotIdle = 1;  // the planner's "not in a state for this"
    static constexpr std::uint8_t kErrBusy = 16;    // EBUSY: the supervisor blocks
    // EINVAL (newlib's 22, the errno family the stock high-level commander answers with):
    // an argument outside the flight volume or the speed limit, or not a number.
    static constexpr std::uint8_t kErrInval = 22;
    // The take-off stream rule (see above).
    static constexpr int kStreamPackets = 3;
    static constexpr std::uint32_t kStreamSpan_ms = 200;
    // Peak speed of the 7th-order rest-to-rest segment: 35/16 · distance / duration.
    static constexpr float kSegmentPeakFactor = 2.1875f;

    Commander(Vehicle& vehicle, Supervisor& supervisor, Console& console,
              const ServiceParams& params);

    // --- low-level setpoints (CRTP priority) ---
    void stop(std::uint32_t now_ms);
    void position(const Setpoint& sp, std::uint32_t now_ms);  // position, full state
    void velocityWorld(const Vec3& v_m_s, float yaw_rate_rad_s, std::uint32_t now_ms);
    void hover(float vx_body_m_s, float vy_body_m_s, float yaw_rate_rad_s, float z_m,
               std::uint32_t now_ms);
    void attitude(const AttitudeCommand& cmd, std::uint32_t now_ms);
    void notifySetpointStop(std::uint32_t now_ms);

    // --- high-level commander; return the CRTP result byte ---
    std::uint8_t hlTakeoff(float height_m, float yaw_rad, bool use_current_yaw, float duration_s,
                           std::uint32_t now_ms);
    std::uint8_t hlLand(float height_m, float yaw_rad, bool use_current_yaw, float duration_s,
                        std::uint32_t now_ms);
    std::uint8_t hlGoTo(bool relative, bool linear, const Vec3& p_m, float yaw_rad,
                        float duration_s, std::uint32_t now_ms);
    std::uint8_t hlStop(std::uint32_t now_ms);
    // Flies `pieces` (copied) from the current setpoint; every point, sampled every
    // kTrajectoryCheck_s, must lie in the flight volume and within safety.maxSpeed, or the
    // start is refused with kErrInval and a console line. Flying only (kErrNotIdle otherwise).
    std::uint8_t hlStartTrajectory(std::span<const crtp::Poly4dPiece> pieces,
                                   const TrajectoryStart& how, std::uint32_t now_ms);
    static constexpr float kTrajectoryCheck_s = 0.01f;

    // --- link ---
    void onLinkActivity(std::uint32_t now_ms) { link_ms_ = now_ms; }
    // Whether the transport reports continuous activity (radio polls); UDP clients send nothing
    // while idle, so there the high-level link watchdog stays off.
    void setLinkWatchdog(bool enabled) { link_wdt_ = enabled; }

    // Once per tick, before Vehicle::tick.
    void tick(std::uint32_t now_ms);

    Console& console() { return console_; }
    CommandSource source() const { return source_; }
    WatchdogState watchdog() const { return wdt_; }
    float watchdogAge_s() const { return wdt_age_s_; }
    HlState hlState() const { return hl_; }
    bool hlActive() const;
    bool hlFinished() const { return hl_ == HlState::Hovering || hl_ == HlState::Idle; }
    bool hlDisabled() const { return hl_ == HlState::Stopped; }
    // The setpoint most recently given to the vehicle (for tests and telemetry).
    const Setpoint& lastSetpoint() const { return last_sp_; }
    std::uint32_t setpointsFed() const { return fed_; }
    bool thrustLocked() const { return thrust_locked_; }
    void unlockThrust() { thrust_locked_ = false; }
    // Setpoints refused by the validation (out of the volume, too fast, not finite).
    std::uint32_t refusedSetpoints() const { return refused_; }
    // One console line with the flight volume and the speed limit (at boot).
    void printFlightVolume();
    // Inside the flight volume (safety.*) and finite: what every goal must be.
    bool insideVolume(const Vec3& p) const { return vehicle_.insideVolume(p); }
    // The same check with the console line of a refusal ("CMD: <what> refused: outside the
    // flight volume (z ..., limit ...)"), for every point a command would fly to, e.g. each
    // piece of an uploaded trajectory before it starts.
    bool checkGoal(const char* what, const Vec3& p) { return checkPoint(what, p); }

private:
    enum class LowMode : std::uint8_t { None, Stop, Position, Velocity, Hover, Attitude };

    bool enterLowLevel(std::uint32_t now_ms);
    void takeOverHighLevel();
    bool hlAllowed() const { return source_ != CommandSource::Crtp || relaxed_; }
    bool grounded() const;
    bool following() const;  // the state machine follows external setpoints now
    bool startTakeoff(bool high_level);
    bool autoTakeoff();  // a low-level stream asking to lift off
    // The take-off stream rule: one setpoint that does (or does not) ask to lift off.
    void noteLiftoff(bool asks, std::uint32_t now_ms);
    bool liftoffStream() const;
    // Validation; false (with a console line) refuses.
    bool checkPoint(const char* what, const Vec3& p);
    bool checkHeight(const char* what, float z_m);
    bool checkSpeed(const char* what, float speed_m_s);
    bool checkSetpoint(const Setpoint& sp);
    bool checkTrajectory(const PiecewiseTrajectory& t);
    void refuseLine(const char* what, const char* why, const char* axis, float value, float limit);
    void holdInsideVolume();
    float hoverThrustFrac() const;
    void softStop();
    // `smooth`: a point of an uploaded trajectory, tracked as it is (Vehicle::onSetpoint).
    void feed(const TrajectoryPoint& p, bool smooth = false);
    TrajectoryPoint currentPoint(std::uint32_t now_ms) const;
    TrajectoryPoint estimatePoint() const;
    void initReference(const TrajectoryPoint& from);
    void integrateReference(float dt_s);
    void runWatchdog(std::uint32_t now_ms);
    void runLowLevel(std::uint32_t now_ms);
    void runHighLevel(std::uint32_t now_ms);
    // The high-level states' steps (runHighLevel dispatches on hl_).
    bool leftHighLevel();
    void runTrajectory(std::uint32_t now_ms);
    void runTakeoffWait(std::uint32_t now_ms);
    void runSegment(std::uint32_t now_ms);
    void runLandingSegment(std::uint32_t now_ms);
    void planSegment(const TrajectoryPoint& from, const Vec3& p1, float yaw1, float duration_s,
                     bool linear, HlState state, std::uint32_t now_ms);
    float segmentTime(std::uint32_t now_ms) const {
        return static_cast<float>(now_ms - seg_start_ms_) * 0.001f;
    }

    Vehicle& vehicle_;
    Supervisor& supervisor_;
    Console& console_;
    const ServiceParams& params_;

    CommandSource source_ = CommandSource::None;
    bool relaxed_ = false;  // notify-setpoint-stop: the high-level commander may take over
    std::uint32_t now_ms_ = 0;
    std::uint32_t last_ll_ms_ = 0;
    std::uint32_t link_ms_ = 0;
    bool link_wdt_ = false;

    LowMode mode_ = LowMode::None;
    Setpoint ll_sp_{};
    bool ll_new_ = false;
    Vec3 cmd_v_ = Vec3::Zero();  // velocity (world) or hover (body xy) command
    float cmd_z_ = 0.0f;
    float cmd_yaw_rate_ = 0.0f;
    AttitudeCommand att_{};
    float att_roll_ = 0.0f, att_pitch_ = 0.0f;  // integrated in rate mode
    TrajectoryPoint ref_{};
    bool ref_valid_ = false;
    float ground_z_ = 0.0f;
    bool thrust_locked_ = true;  // RPYT: zero thrust until a zero-thrust packet arrived

    WatchdogState wdt_ = WatchdogState::Ok;
    float wdt_age_s_ = 0.0f;

    HlState hl_ = HlState::Idle;
    Segment segment_;
    PiecewiseTrajectory trajectory_;            // HlState::Trajectory
    PiecewiseTrajectory trajectory_candidate_;  // checked before it replaces trajectory_
    std::uint32_t seg_start_ms_ = 0;
    Vec3 takeoff_goal_ = Vec3::Zero();
    float takeoff_yaw_ = 0.0f;
    bool takeoff_current_yaw_ = true;
    float takeoff_duration_s_ = 0.0f;
    std::uint32_t takeoff_ms_ = 0;
    bool takeoff_pending_ = false;
    // Set when the watchdog landed the vehicle: a stale low-level setpoint arriving after the link
    // returns must not launch it again; an explicit take-off (HL) or notify-stop re-arms.
    bool wdt_lockout_ = false;
    // Take-off stream rule: the run of lift-off setpoints so far.
    int lift_count_ = 0;
    std::uint32_t lift_first_ms_ = 0;
    std::uint32_t lift_last_ms_ = 0;
    std::uint32_t refused_ = 0;
    std::uint32_t refuse_line_ms_ = 0;
    bool refuse_line_any_ = false;
    bool edge_reported_ = false;

    FlightState prev_state_ = FlightState::Idle;
    Setpoint last_sp_{};
    std::uint32_t fed_ = 0;
};

}  // namespace ns::fw
