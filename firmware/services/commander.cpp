#include "firmware/services/commander.hpp"

#include <cmath>

#include "core/math/quaternion.hpp"
#include "firmware/services/text.hpp"

namespace ns::fw {
namespace {

constexpr float kTick_s = 0.001f;
constexpr float kMaxTiltRef_rad = 0.6f;        // attitude reference: at most ~34° of tilt
constexpr float kTakeoffTailMin_s = 0.5f;      // shortest segment after the onboard climb
constexpr float kTakeoffTailSpeed_m_s = 1.0f;  // ... and at most about this fast
constexpr std::uint32_t kTakeoffStartGrace_ms = 50;
constexpr float kTakeoffYawRate_rad_s = 1.0f;  // peak yaw rate of the turn after a take-off
constexpr float kLiftoffClimb_m_s = 0.05f;     // a vertical speed command that asks to lift off
constexpr std::uint32_t kRefuseLineEvery_ms = 1000;  // console lines of refusals, at most

bool finite3(const Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

Vec3 rotateYaw(const Vec3& v, float yaw) {
    const float c = std::cos(yaw), s = std::sin(yaw);
    return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}

}  // namespace

Commander::Commander(Vehicle& vehicle, Supervisor& supervisor, Console& console,
                     const ServiceParams& params)
    : vehicle_(vehicle), supervisor_(supervisor), console_(console), params_(params) {}

bool Commander::hlActive() const {
    if (source_ != CommandSource::HighLevel) {
        return false;
    }
    return hl_ != HlState::Idle && hl_ != HlState::Stopped;
}

bool Commander::grounded() const {
    const FlightState s = vehicle_.state();
    return s == FlightState::Idle || s == FlightState::Landed || s == FlightState::Emergency;
}

bool Commander::following() const {
    const FlightState s = vehicle_.state();
    return (s == FlightState::Flying || s == FlightState::CollisionReaction) &&
           !vehicle_.failsafeActive();
}

bool Commander::startTakeoff(bool high_level) {
    if (const char* why = supervisor_.flyBlocker()) {
        Line l;
        l.add("SUP: take-off refused: ").add(why).add("\n");
        console_.print(l.view());
        return false;
    }
    if (vehicle_.state() == FlightState::Emergency) {
        vehicle_.reset();  // after a STOP (not a lock: canFly checked that)
    }
    const bool ok = high_level ? vehicle_.takeoffTo(takeoff_goal_.z(), takeoff_duration_s_)
                               : vehicle_.takeoff();
    if (!ok) {
        console_.print("SUP: take-off refused: estimator not ready\n");
    }
    return ok;
}

bool Commander::autoTakeoff() {
    if (wdt_lockout_) {
        return false;  // landed by the watchdog: only an explicit take-off flies again
    }
    if (!supervisor_.canFly()) {
        // Said once a second at most: a stream keeps asking at its own rate.
        if (!refuse_line_any_ || now_ms_ - refuse_line_ms_ >= kRefuseLineEvery_ms) {
            refuse_line_any_ = true;
            refuse_line_ms_ = now_ms_;
            startTakeoff(false);  // prints why
        }
        return false;
    }
    lift_count_ = 0;
    return startTakeoff(false);
}

// --- the take-off stream rule -----------------------------------------------------------------

void Commander::noteLiftoff(bool asks, std::uint32_t now_ms) {
    const auto gap_ms = static_cast<std::uint32_t>(params_.wdt_hold_s * 1000.0f);
    if (!asks || (lift_count_ > 0 && now_ms - lift_last_ms_ > gap_ms)) {
        lift_count_ = 0;
    }
    if (!asks) {
        return;
    }
    if (lift_count_ == 0) {
        lift_first_ms_ = now_ms;
    }
    if (lift_count_ < 1000) {
        ++lift_count_;
    }
    lift_last_ms_ = now_ms;
}

bool Commander::liftoffStream() const {
    // Several packets that keep coming over a while: what a client flying the vehicle sends.
    // A single packet (a zero RPYT at close_link, a stale setpoint) has no span; a backlog
    // that a link flushes after a reconnect arrives within a few milliseconds.
    return lift_count_ >= kStreamPackets && lift_last_ms_ - lift_first_ms_ >= kStreamSpan_ms;
}

float Commander::hoverThrustFrac() const {
    const FlightParams& fp = vehicle_.params();
    const float max_N = 4.0f * fp.allocation.motor_max_N;
    return max_N > 0.0f ? fp.vehicle.mass_kg * kGravity_m_s2 / max_N : 1.0f;
}

// --- validation ----------------------------------------------------------------------------

void Commander::refuseLine(const char* what, const char* why, const char* axis, float value,
                           float limit) {
    if (refuse_line_any_ && now_ms_ - refuse_line_ms_ < kRefuseLineEvery_ms) {
        return;  // a refused stream: one line a second
    }
    refuse_line_any_ = true;
    refuse_line_ms_ = now_ms_;
    Line l;
    l.add("CMD: ").add(what).add(" refused: ").add(why);
    if (axis != nullptr) {
        l.add(" (").add(axis).add(" ").fixed(value, 2).add(", limit ").fixed(limit, 2).add(")");
    }
    l.add("\n");
    console_.print(l.view());
}

void Commander::printFlightVolume() {
    const SafetyConfig& c = vehicle_.params().safety;
    Line l;
    l.add("SAFE: volume x ")
        .fixed(c.x_min_m, 1)
        .add("..")
        .fixed(c.x_max_m, 1)
        .add(" y ")
        .fixed(c.y_min_m, 1)
        .add("..")
        .fixed(c.y_max_m, 1)
        .add(" z ")
        .fixed(c.z_min_m, 1)
        .add("..")
        .fixed(c.z_max_m, 1)
        .add(" m, max ")
        .fixed(c.max_speed_m_s, 1)
        .add(" m/s\n");
    console_.print(l.view());
}

bool Commander::checkPoint(const char* what, const Vec3& p) {
    if (!finite3(p)) {
        refuseLine(what, "not a number", nullptr, 0.0f, 0.0f);
        return false;
    }
    const SafetyConfig& c = vehicle_.params().safety;
    const float lo[3] = {c.x_min_m, c.y_min_m, c.z_min_m};
    const float hi[3] = {c.x_max_m, c.y_max_m, c.z_max_m};
    const char* const names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        if (p[i] < lo[i] || p[i] > hi[i]) {
            refuseLine(what, "outside the flight volume", names[i], p[i],
                       p[i] < lo[i] ? lo[i] : hi[i]);
            return false;
        }
    }
    return true;
}

bool Commander::checkHeight(const char* what, float z_m) {
    const SafetyConfig& c = vehicle_.params().safety;
    if (!std::isfinite(z_m)) {
        refuseLine(what, "not a number", nullptr, 0.0f, 0.0f);
        return false;
    }
    if (z_m < c.z_min_m || z_m > c.z_max_m) {
        refuseLine(what, "outside the flight volume", "z", z_m,
                   z_m < c.z_min_m ? c.z_min_m : c.z_max_m);
        return false;
    }
    return true;
}

bool Commander::checkSpeed(const char* what, float speed_m_s) {
    const float max = vehicle_.params().safety.max_speed_m_s;
    if (!(speed_m_s <= max)) {  // NaN too
        refuseLine(what, "too fast", "speed", speed_m_s, max);
        return false;
    }
    return true;
}

bool Commander::checkSetpoint(const Setpoint& sp) {
    const char* what = "setpoint";
    if (!checkPoint(what, sp.position_m) || !finite3(sp.velocity_m_s) ||
        !checkSpeed(what, sp.velocity_m_s.norm())) {
        return false;
    }
    const float amax = vehicle_.params().safety.max_accel_m_s2;
    const float a = sp.accel_m_s2.norm();
    if (!(a <= amax) || !std::isfinite(sp.yaw_rad) || !std::isfinite(sp.yaw_rate_rad_s)) {
        refuseLine(what, "acceleration or yaw out of range", "accel", a, amax);
        return false;
    }
    return true;
}

void Commander::holdInsideVolume() {
    // An integrated reference (velocity, hover, attitude modes) stops at the edge of the
    // volume; said on the console once per excursion.
    const SafetyConfig& c = vehicle_.params().safety;
    const float lo[3] = {c.x_min_m, c.y_min_m, c.z_min_m};
    const float hi[3] = {c.x_max_m, c.y_max_m, c.z_max_m};
    bool at_edge = false;
    for (int i = 0; i < 3; ++i) {
        if (ref_.p[i] < lo[i] || ref_.p[i] > hi[i]) {
            ref_.p[i] = clampf(ref_.p[i], lo[i], hi[i]);
            ref_.v[i] = 0.0f;
            ref_.a[i] = 0.0f;
            at_edge = true;
        }
    }
    if (at_edge && !edge_reported_) {
        console_.print("CMD: reference stopped at the flight-volume edge\n");
    }
    edge_reported_ = at_edge;
}

void Commander::softStop() {
    if (!grounded()) {
        vehicle_.emergencyStop();
        console_.print("CMD: stop, motors off\n");
    }
}

void Commander::feed(const TrajectoryPoint& p, bool smooth) {
    Setpoint sp;
    sp.position_m = p.p;
    sp.velocity_m_s = p.v;
    sp.accel_m_s2 = p.a;
    sp.yaw_rad = p.yaw;
    sp.yaw_rate_rad_s = p.yaw_rate;
    vehicle_.onSetpoint(sp, smooth);
    last_sp_ = sp;
    ++fed_;
}

TrajectoryPoint Commander::estimatePoint() const {
    TrajectoryPoint p;
    p.p = vehicle_.positionEstimate();
    p.yaw = vehicle_.telemetry().att_yaw;
    return p;
}

TrajectoryPoint Commander::currentPoint(std::uint32_t now_ms) const {
    if (hl_ == HlState::Moving || hl_ == HlState::Hovering || hl_ == HlState::Landing) {
        return segment_.eval(segmentTime(now_ms));
    }
    if (hl_ == HlState::Trajectory) {
        return trajectory_.eval(segmentTime(now_ms));
    }
    if (ref_valid_ &&
        (mode_ == LowMode::Velocity || mode_ == LowMode::Hover || mode_ == LowMode::Attitude)) {
        return ref_;
    }
    if (!grounded()) {
        // What the vehicle tracks now: the state machine's setpoint as it went into the loop.
        const TelemetryFrame& t = vehicle_.telemetry();
        TrajectoryPoint p;
        p.p = Vec3(t.sp_x, t.sp_y, t.sp_z);
        p.yaw = t.sp_yaw;
        return p;
    }
    return estimatePoint();
}

void Commander::initReference(const TrajectoryPoint& from) {
    ref_ = grounded() ? estimatePoint() : from;
    ref_.a.setZero();
    att_roll_ = 0.0f;
    att_pitch_ = 0.0f;
    ref_valid_ = true;
}

void Commander::takeOverHighLevel() {
    source_ = CommandSource::HighLevel;
    relaxed_ = false;
    // Nothing of the low-level session survives the hand-over: its reference, re-seeded in the
    // air, was what a later single RPYT on the ground took for a lift-off.
    mode_ = LowMode::None;
    ref_valid_ = false;
    ll_new_ = false;
    lift_count_ = 0;
}

// --- low level ------------------------------------------------------------------------------

bool Commander::enterLowLevel(std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (supervisor_.locked() || wdt_ == WatchdogState::Landing) {
        return false;  // a watchdog landing runs to the ground
    }
    if (hl_ != HlState::Idle && hl_ != HlState::Stopped) {
        hl_ = HlState::Idle;  // a low-level setpoint stops the planner
    }
    takeoff_pending_ = false;
    source_ = CommandSource::Crtp;
    relaxed_ = false;
    last_ll_ms_ = now_ms;
    wdt_ = WatchdogState::Ok;
    return true;
}

void Commander::stop(std::uint32_t now_ms) {
    if (!enterLowLevel(now_ms)) {
        return;
    }
    mode_ = LowMode::Stop;
    ref_valid_ = false;
    softStop();
}

void Commander::position(const Setpoint& sp, std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (!checkSetpoint(sp)) {
        ++refused_;
        return;  // refused: not obeyed, and no proof of a live client for the watchdog
    }
    if (!enterLowLevel(now_ms)) {
        return;
    }
    mode_ = LowMode::Position;
    ll_sp_ = sp;
    ll_new_ = true;
    ref_valid_ = false;
    noteLiftoff(sp.position_m.z() > ground_z_ + kTakeoffTrigger_m, now_ms);
}

void Commander::velocityWorld(const Vec3& v_m_s, float yaw_rate_rad_s, std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (!finite3(v_m_s) || !std::isfinite(yaw_rate_rad_s) ||
        !checkSpeed("velocity setpoint", v_m_s.norm())) {
        ++refused_;
        return;
    }
    const LowMode before = mode_;
    const TrajectoryPoint from = currentPoint(now_ms);  // before the planner is stopped
    if (!enterLowLevel(now_ms)) {
        return;
    }
    if (before != LowMode::Velocity || !ref_valid_) {
        initReference(from);
    }
    mode_ = LowMode::Velocity;
    cmd_v_ = v_m_s;
    cmd_yaw_rate_ = yaw_rate_rad_s;
    ll_new_ = true;
    noteLiftoff(v_m_s.z() > kLiftoffClimb_m_s, now_ms);
}

void Commander::hover(float vx_body_m_s, float vy_body_m_s, float yaw_rate_rad_s, float z_m,
                      std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (!std::isfinite(yaw_rate_rad_s) ||
        !checkSpeed("hover setpoint", std::hypot(vx_body_m_s, vy_body_m_s)) ||
        !checkHeight("hover setpoint", z_m)) {
        ++refused_;
        return;
    }
    const LowMode before = mode_;
    const TrajectoryPoint from = currentPoint(now_ms);
    if (!enterLowLevel(now_ms)) {
        return;
    }
    if (before != LowMode::Hover || !ref_valid_) {
        initReference(from);
    }
    mode_ = LowMode::Hover;
    cmd_v_ = Vec3(vx_body_m_s, vy_body_m_s, 0.0f);
    cmd_z_ = z_m;
    cmd_yaw_rate_ = yaw_rate_rad_s;
    ll_new_ = true;
    noteLiftoff(z_m > ground_z_ + kTakeoffTrigger_m, now_ms);
}

void Commander::attitude(const AttitudeCommand& cmd, std::uint32_t now_ms) {
    now_ms_ = now_ms;
    const bool finite = std::isfinite(cmd.roll_rad) && std::isfinite(cmd.pitch_rad) &&
                        std::isfinite(cmd.yaw_rate_rad_s) && std::isfinite(cmd.thrust_frac);
    bool ok = finite;
    if (ok && cmd.vertical == AttitudeCommand::Vertical::Height) {
        ok = checkHeight("z-distance setpoint", cmd.z_m);
    } else if (ok && cmd.vertical == AttitudeCommand::Vertical::Speed) {
        ok = checkSpeed("alt-hold setpoint", std::fabs(cmd.vz_m_s));
    }
    if (!ok) {
        ++refused_;
        return;
    }
    const LowMode before = mode_;
    const TrajectoryPoint from = currentPoint(now_ms);
    if (!enterLowLevel(now_ms)) {
        return;
    }
    if (before != LowMode::Attitude || !ref_valid_) {
        initReference(from);
    }
    mode_ = LowMode::Attitude;
    att_ = cmd;
    cmd_yaw_rate_ = cmd.yaw_rate_rad_s;
    ll_new_ = true;
    switch (cmd.vertical) {
        case AttitudeCommand::Vertical::Thrust:
            // Only more than hover thrust can lift the vehicle; idle or zero thrust never does.
            noteLiftoff(cmd.thrust_frac > hoverThrustFrac(), now_ms);
            break;
        case AttitudeCommand::Vertical::Height:
            noteLiftoff(cmd.z_m > ground_z_ + kTakeoffTrigger_m, now_ms);
            break;
        case AttitudeCommand::Vertical::Speed:
            noteLiftoff(cmd.vz_m_s > kLiftoffClimb_m_s, now_ms);
            break;
    }
    if (att_.vertical == AttitudeCommand::Vertical::Thrust && att_.thrust_frac <= 0.0f &&
        !grounded()) {
        // Zero thrust means motors off on a Crazyflie.
        mode_ = LowMode::Stop;
        ref_valid_ = false;
        softStop();
    }
}

void Commander::notifySetpointStop(std::uint32_t now_ms) {
    now_ms_ = now_ms;
    wdt_lockout_ = false;
    if (source_ != CommandSource::Crtp) {
        return;
    }
    // Relax the priority. A planner with a plan takes over now; otherwise the last low-level
    // setpoint stays in force (and ages, as on the stock firmware) until a high-level command.
    relaxed_ = true;
    if (hl_ != HlState::Idle && hl_ != HlState::Stopped) {
        takeOverHighLevel();
    }
}

void Commander::integrateReference(float dt_s) {
    const float g = kGravity_m_s2;
    const float drag = params_.att_ref_drag_1_s;
    ref_.yaw += cmd_yaw_rate_ * dt_s;
    ref_.yaw_rate = cmd_yaw_rate_;
    switch (mode_) {
        case LowMode::Velocity:
            ref_.v = cmd_v_;
            ref_.a.setZero();
            ref_.p += cmd_v_ * dt_s;
            break;
        case LowMode::Hover: {
            const Vec3 v = rotateYaw(cmd_v_, ref_.yaw);
            ref_.v = Vec3(v.x(), v.y(), 0.0f);
            ref_.a.setZero();
            ref_.p.x() += v.x() * dt_s;
            ref_.p.y() += v.y() * dt_s;
            ref_.p.z() = cmd_z_;
            break;
        }
        case LowMode::Attitude: {
            if (att_.rates) {
                att_roll_ =
                    clampf(att_roll_ + att_.roll_rad * dt_s, -kMaxTiltRef_rad, kMaxTiltRef_rad);
                att_pitch_ =
                    clampf(att_pitch_ + att_.pitch_rad * dt_s, -kMaxTiltRef_rad, kMaxTiltRef_rad);
            } else {
                att_roll_ = clampf(att_.roll_rad, -kMaxTiltRef_rad, kMaxTiltRef_rad);
                att_pitch_ = clampf(att_.pitch_rad, -kMaxTiltRef_rad, kMaxTiltRef_rad);
            }
            // Tilting the thrust vector: pitch (nose down) pushes +x, roll (right down) −y.
            const Vec3 a_body(g * std::tan(att_pitch_), -g * std::tan(att_roll_), 0.0f);
            const Vec3 a_xy = rotateYaw(a_body, ref_.yaw);
            Vec3 a(a_xy.x() - drag * ref_.v.x(), a_xy.y() - drag * ref_.v.y(), 0.0f);
            switch (att_.vertical) {
                case AttitudeCommand::Vertical::Thrust: {
                    const FlightParams& fp = vehicle_.params();
                    const float max_N = 4.0f * fp.allocation.motor_max_N;
                    a.z() = att_.thrust_frac * max_N / fp.vehicle.mass_kg - g - drag * ref_.v.z();
                    ref_.v.z() += a.z() * dt_s;
                    ref_.p.z() += ref_.v.z() * dt_s;
                    break;
                }
                case AttitudeCommand::Vertical::Height:
                    ref_.p.z() = att_.z_m;
                    ref_.v.z() = 0.0f;
                    break;
                case AttitudeCommand::Vertical::Speed:
                    ref_.v.z() = att_.vz_m_s;
                    ref_.p.z() += att_.vz_m_s * dt_s;
                    break;
            }
            ref_.v.x() += a.x() * dt_s;
            ref_.v.y() += a.y() * dt_s;
            ref_.p.x() += ref_.v.x() * dt_s;
            ref_.p.y() += ref_.v.y() * dt_s;
            ref_.a = a;
            break;
        }
        default:
            break;
    }
    if (ref_.p.z() < ground_z_) {
        ref_.p.z() = ground_z_;
        ref_.v.z() = std::fmax(ref_.v.z(), 0.0f);
        ref_.a.z() = std::fmax(ref_.a.z(), 0.0f);
    }
    holdInsideVolume();
}

void Commander::runLowLevel(std::uint32_t now_ms) {
    if (grounded() && mode_ != LowMode::Stop && mode_ != LowMode::None) {
        // On the ground only the take-off stream rule can start the motors, and only at a new
        // packet of the stream; no reference is integrated here (whatever it did on the floor
        // must not become a lift-off later).
        const bool fresh = ll_new_;
        ll_new_ = false;
        ref_valid_ = false;
        if (fresh && liftoffStream()) {
            autoTakeoff();
        }
        return;
    }
    switch (mode_) {
        case LowMode::Position:
            if (!ll_new_) {
                return;
            }
            ll_new_ = false;
            if (following()) {
                Setpoint sp = ll_sp_;
                vehicle_.onSetpoint(sp);
                last_sp_ = sp;
                ++fed_;
            }
            return;
        case LowMode::Velocity:
        case LowMode::Hover:
        case LowMode::Attitude: {
            if (!ref_valid_) {
                initReference(currentPoint(now_ms));
            }
            if (vehicle_.state() == FlightState::TakingOff) {
                return;  // the onboard climb runs; the reference restarts where it ends
            }
            integrateReference(kTick_s);
            if (following()) {
                feed(ref_);
            }
            return;
        }
        case LowMode::Stop:
        case LowMode::None:
            return;
    }
}

// --- high level -----------------------------------------------------------------------------

void Commander::planSegment(const TrajectoryPoint& from, const Vec3& p1, float yaw1,
                            float duration_s, bool linear, HlState state, std::uint32_t now_ms) {
    segment_.plan(from, p1, yaw1, duration_s, linear);
    seg_start_ms_ = now_ms;
    hl_ = state;
}

std::uint8_t Commander::hlTakeoff(float height_m, float yaw_rad, bool use_current_yaw,
                                  float duration_s, std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (hl_ == HlState::TakeoffWait) {
        return kOk;  // a repeat of the broadcast that started it
    }
    if (!grounded()) {
        return kErrNotIdle;
    }
    if (const char* why = supervisor_.flyBlocker()) {
        Line l;
        l.add("SUP: take-off refused: ").add(why).add("\n");
        console_.print(l.view());
        return kErrBusy;
    }
    const TrajectoryPoint here = estimatePoint();
    refuse_line_any_ = false;  // one command, one answer on the console
    if (!std::isfinite(duration_s) || duration_s < 0.0f || !std::isfinite(yaw_rad) ||
        !checkPoint("take-off", Vec3(here.p.x(), here.p.y(), height_m)) ||
        !checkSpeed("take-off", kSegmentPeakFactor * std::fabs(height_m - here.p.z()) /
                                    std::fmax(duration_s, Segment::kMinDuration_s))) {
        return kErrInval;
    }
    wdt_lockout_ = false;
    takeoff_goal_ = Vec3(here.p.x(), here.p.y(), height_m);
    takeoff_yaw_ = yaw_rad;
    takeoff_current_yaw_ = use_current_yaw;
    takeoff_duration_s_ = duration_s;
    takeoff_ms_ = now_ms;
    hl_ = HlState::TakeoffWait;
    takeoff_pending_ = true;
    if (!hlAllowed()) {
        // As stock since 2023 (its commander.c keeps the low-level priority until
        // commanderRelaxPriority): the take-off waits. Say so, or a re-run script sits silently.
        console_.print(
            "HL: take-off waits: low-level setpoints have priority, "
            "send notify-setpoint-stop\n");
        return kOk;
    }
    takeOverHighLevel();
    takeoff_pending_ = false;
    if (!startTakeoff(true)) {
        hl_ = HlState::Idle;
        return kErrBusy;
    }
    return kOk;
}

std::uint8_t Commander::hlLand(float height_m, float yaw_rad, bool use_current_yaw,
                               float duration_s, std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (grounded() || hl_ == HlState::Landing || hl_ == HlState::Touchdown) {
        return kOk;
    }
    refuse_line_any_ = false;
    const Vec3 here = vehicle_.positionEstimate();
    if (!std::isfinite(duration_s) || !std::isfinite(yaw_rad) || !checkHeight("land", height_m)) {
        return kErrInval;
    }
    if (finite3(here)) {
        // Too fast a descent is slowed to the speed limit, not refused: a landing must happen.
        const float need_s = kSegmentPeakFactor * std::fabs(here.z() - height_m) /
                             vehicle_.params().safety.max_speed_m_s;
        if (duration_s < need_s) {
            console_.print("HL: land slowed to safety.maxSpeed\n");
            duration_s = need_s;
        }
    }
    if (wdt_ == WatchdogState::Landing) {
        return kOk;  // already landing
    }
    if (hlAllowed()) {
        takeOverHighLevel();
    }
    if (vehicle_.state() == FlightState::TakingOff || vehicle_.state() == FlightState::Landing) {
        vehicle_.land();
        hl_ = HlState::Touchdown;
        return kOk;
    }
    const TrajectoryPoint from = currentPoint(now_ms);
    const float yaw = use_current_yaw ? from.yaw : yaw_rad;
    planSegment(from, Vec3(from.p.x(), from.p.y(), height_m), yaw, duration_s, false,
                HlState::Landing, now_ms);
    return kOk;
}

std::uint8_t Commander::hlGoTo(bool relative, bool linear, const Vec3& p_m, float yaw_rad,
                               float duration_s, std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (grounded() || hl_ == HlState::Touchdown || hl_ == HlState::TakeoffWait ||
        wdt_ == WatchdogState::Landing) {
        return kErrNotIdle;
    }
    if (hlAllowed()) {
        takeOverHighLevel();
    }
    const TrajectoryPoint from = currentPoint(now_ms);
    const Vec3 goal = relative ? Vec3(from.p + p_m) : p_m;
    const float yaw = relative ? from.yaw + yaw_rad : yaw_rad;
    refuse_line_any_ = false;
    const float T = std::fmax(duration_s, Segment::kMinDuration_s);
    const float peak = (linear ? 1.0f : kSegmentPeakFactor) * (goal - from.p).norm() / T;
    if (!std::isfinite(duration_s) || !std::isfinite(yaw) || !checkPoint("go-to", goal) ||
        !checkSpeed("go-to", peak)) {
        return kErrInval;
    }
    planSegment(from, goal, yaw, duration_s, linear, HlState::Moving, now_ms);
    return kOk;
}

std::uint8_t Commander::hlStop(std::uint32_t now_ms) {
    now_ms_ = now_ms;
    takeoff_pending_ = false;
    hl_ = HlState::Stopped;
    if (hlAllowed()) {
        source_ = CommandSource::HighLevel;
        softStop();
    }
    return kOk;
}

bool Commander::checkTrajectory(const PiecewiseTrajectory& t) {
    const char* what = "trajectory";
    const float T = t.duration_s();
    const int n = static_cast<int>(std::ceil(T / kTrajectoryCheck_s));
    for (int i = 0; i <= n; ++i) {
        // The last sample is the end itself, whatever the rounding of the step.
        const float ts = i == n ? T : static_cast<float>(i) * kTrajectoryCheck_s;
        const TrajectoryPoint p = t.eval(ts);
        if (!checkPoint(what, p.p) || !finite3(p.v) || !checkSpeed(what, p.v.norm()) ||
            !std::isfinite(p.yaw) || !std::isfinite(p.yaw_rate)) {
            return false;
        }
    }
    return true;
}

std::uint8_t Commander::hlStartTrajectory(std::span<const crtp::Poly4dPiece> pieces,
                                          const TrajectoryStart& how, std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (grounded() || hl_ == HlState::Touchdown || hl_ == HlState::TakeoffWait ||
        wdt_ == WatchdogState::Landing) {
        return kErrNotIdle;  // the take-off rule: a trajectory never lifts a vehicle off
    }
    const TrajectoryPoint from = currentPoint(now_ms);
    TrajectoryStart start = how;
    start.start_p = from.p;
    start.start_yaw = from.yaw;
    refuse_line_any_ = false;
    // Loaded into a scratch copy: a refused start leaves a flying trajectory untouched.
    PiecewiseTrajectory& candidate = trajectory_candidate_;
    if (!candidate.load(pieces, start)) {
        console_.print("HL: trajectory refused: no pieces, or a duration / time scale <= 0\n");
        return kErrInval;
    }
    if (!checkTrajectory(candidate)) {
        return kErrInval;
    }
    if (hlAllowed()) {
        takeOverHighLevel();
    }
    trajectory_ = candidate;
    seg_start_ms_ = now_ms;
    hl_ = HlState::Trajectory;
    return kOk;
}

void Commander::runHighLevel(std::uint32_t now_ms) {
    switch (hl_) {
        case HlState::Trajectory:
            runTrajectory(now_ms);
            return;
        case HlState::TakeoffWait:
            runTakeoffWait(now_ms);
            return;
        case HlState::Moving:
        case HlState::Hovering:
            runSegment(now_ms);
            return;
        case HlState::Landing:
            runLandingSegment(now_ms);
            return;
        case HlState::Touchdown:
            if (grounded()) {
                hl_ = HlState::Idle;
            }
            return;
        case HlState::Idle:
        case HlState::Stopped:
            return;
    }
}

// Not following the high-level commands (any more): back to Idle once on the ground.
bool Commander::leftHighLevel() {
    if (following()) {
        return false;
    }
    if (grounded()) {
        hl_ = HlState::Idle;
    }
    return true;
}

void Commander::runTrajectory(std::uint32_t now_ms) {
    if (leftHighLevel()) {
        return;
    }
    const float t = segmentTime(now_ms);
    feed(trajectory_.eval(t), true);  // tracked without the setpoint filter's lag
    if (trajectory_.finished(t)) {
        // Hover at the last point (stock: the planner holds the end of the trajectory).
        segment_.hold(trajectory_.eval(trajectory_.duration_s()));
        seg_start_ms_ = now_ms;
        hl_ = HlState::Hovering;
    }
}

void Commander::runTakeoffWait(std::uint32_t now_ms) {
    if (takeoff_pending_ && grounded()) {
        takeoff_pending_ = false;
        takeoff_ms_ = now_ms;
        if (!startTakeoff(true)) {
            hl_ = HlState::Idle;  // startTakeoff said why
        }
        return;
    }
    const FlightState s = vehicle_.state();
    if (s == FlightState::TakingOff) {
        return;
    }
    if (!following()) {
        // The state machine takes the command at its next position step (≤ 10 ms).
        if (grounded() && now_ms - takeoff_ms_ > kTakeoffStartGrace_ms) {
            hl_ = HlState::Idle;
        }
        return;
    }
    // The onboard climb went to the requested height in the requested time
    // (Vehicle::takeoffTo); hold there, turning to the requested yaw if one was asked.
    TrajectoryPoint from = currentPoint(now_ms);
    from.v.setZero();
    const float yaw = takeoff_current_yaw_ ? from.yaw : takeoff_yaw_;
    const float dz = std::fabs(takeoff_goal_.z() - from.p.z());
    const float turn_s =
        kSegmentPeakFactor * std::fabs(angleDiff(from.yaw, yaw)) / kTakeoffYawRate_rad_s;
    const float tail = std::fmax(kTakeoffTailMin_s + dz / kTakeoffTailSpeed_m_s, turn_s);
    planSegment(from, takeoff_goal_, yaw, tail, false, HlState::Moving, now_ms);
    feed(segment_.eval(0.0f));
}

void Commander::runSegment(std::uint32_t now_ms) {
    if (leftHighLevel()) {
        return;
    }
    const float t = segmentTime(now_ms);
    feed(segment_.eval(t));
    if (hl_ == HlState::Moving && segment_.finished(t)) {
        hl_ = HlState::Hovering;
    }
}

void Commander::runLandingSegment(std::uint32_t now_ms) {
    if (leftHighLevel()) {
        return;
    }
    const float t = segmentTime(now_ms);
    feed(segment_.eval(t));
    if (segment_.finished(t)) {
        vehicle_.land();  // the onboard landing detects the touch-down
        hl_ = HlState::Touchdown;
    }
}

// --- watchdog -------------------------------------------------------------------------------

void Commander::runWatchdog(std::uint32_t now_ms) {
    float age_s = 0.0f;
    if (source_ == CommandSource::Crtp) {
        age_s = static_cast<float>(now_ms - last_ll_ms_) * 0.001f;
    } else if (source_ == CommandSource::HighLevel && link_wdt_ && params_.wdt_hl_link != 0) {
        age_s = static_cast<float>(now_ms - link_ms_) * 0.001f;
    }
    wdt_age_s_ = age_s;
    if (grounded() || vehicle_.failsafeActive()) {
        wdt_ = WatchdogState::Ok;
        return;
    }
    if (wdt_ == WatchdogState::Ok && age_s > params_.wdt_hold_s) {
        wdt_ = WatchdogState::Hold;
        TrajectoryPoint hold = estimatePoint();
        if (source_ == CommandSource::HighLevel) {
            // The planner keeps refreshing the hold point.
            segment_.hold(hold);
            seg_start_ms_ = now_ms;
            hl_ = HlState::Hovering;
        } else {
            mode_ = LowMode::None;
            ref_valid_ = false;
            feed(hold);
        }
        console_.print(source_ == CommandSource::HighLevel ? "WDT: link lost, holding\n"
                                                           : "WDT: no setpoint, holding\n");
    }
    if (wdt_ == WatchdogState::Hold && age_s > params_.wdt_land_s) {
        wdt_ = WatchdogState::Landing;
        hl_ = HlState::Idle;
        mode_ = LowMode::None;
        vehicle_.land();
        wdt_lockout_ = true;
        console_.print("WDT: landing\n");
    }
}

void Commander::tick(std::uint32_t now_ms) {
    now_ms_ = now_ms;
    const FlightState s = vehicle_.state();
    if (grounded()) {
        const float z = vehicle_.positionEstimate().z();
        if (std::isfinite(z)) {
            ground_z_ = z;
        }
        const bool was_grounded = prev_state_ == FlightState::Idle ||
                                  prev_state_ == FlightState::Landed ||
                                  prev_state_ == FlightState::Emergency;
        if (!was_grounded) {
            // Just down: a stream must show itself again before it may lift the vehicle.
            lift_count_ = 0;
            ll_new_ = false;
        }
    }
    if (prev_state_ == FlightState::TakingOff && s != FlightState::TakingOff && ref_valid_) {
        // Join the stream where the onboard climb ended, not where the reference asked for it.
        ref_valid_ = false;
        initReference(currentPoint(now_ms));
    }
    if (supervisor_.locked()) {
        source_ = CommandSource::None;
        hl_ = HlState::Idle;
        mode_ = LowMode::None;
        wdt_ = WatchdogState::Ok;
        prev_state_ = s;
        return;
    }
    runWatchdog(now_ms);
    if (wdt_ == WatchdogState::Hold && source_ == CommandSource::HighLevel) {
        runHighLevel(now_ms);  // feeding the hold point
    } else if (wdt_ == WatchdogState::Ok) {
        if (source_ == CommandSource::Crtp) {
            runLowLevel(now_ms);
        } else if (source_ == CommandSource::HighLevel) {
            runHighLevel(now_ms);
        }
    }
    if (grounded() && source_ == CommandSource::HighLevel &&
        (hl_ == HlState::Idle || hl_ == HlState::Stopped)) {
        source_ = CommandSource::None;
    }
    prev_state_ = s;
}

}  // namespace ns::fw
