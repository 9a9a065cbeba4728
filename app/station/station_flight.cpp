#include "app/station/station_flight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>

#include "app/station/station_internal.hpp"
#include "core/calib/marker_calibration.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/crtp/supervisor.hpp"
#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace ns::station {

namespace {
// hlCommander.state values of the vehicle's planner (firmware/services/commander.hpp).
constexpr int kHlHovering = 3;
// A take-off asked for in less time than this still gets it: the planner's climb must stay gentle.
constexpr double kMinTakeoffClimb_s = 0.5;
// The computed climb time adds this to height / speed, for the planner's smooth start and stop.
constexpr double kTakeoffClimbMargin_s = 1.0;
// LAND_2's duration: the hand-over height plus this margin at land_speed_m_s, so the vehicle's own
// descent is a shade slower than the streamed one and never faster; and never shorter than the
// minimum.
constexpr double kTouchdownMargin_m = 0.05;
constexpr double kMinTouchdown_s = 0.5;
// A late tick must not integrate the manual pilot's sticks over the whole gap.
constexpr double kMaxManualStep_s = 0.1;
// hover(): a stop is never shorter than this, and the braking assumes at least this deceleration.
constexpr double kMinStop_s = 0.5;
constexpr double kMinStopDecel_m_s2 = 0.1;
}  // namespace

FlightService::FlightService(StationContext& context)
    : ctx_(context), pilot_(context.config.manual) {}

// --- flight commands
// ------------------------------------------------------------------------------

CommandResult FlightService::takeoff(const std::vector<std::string>& names, float height_m,
                                     std::optional<double> duration_s) {
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    if (!(height_m >= ctx_.config.min_flight_height_m) || height_m > ctx_.config.bounds_max_m.z()) {
        return CommandResult::fail(
            stationMessage(MessageId::TakeoffHeightOutside, {std::to_string(height_m)}));
    }
    std::vector<StationMessage> problems;
    const TakeoffStarts starts = takeoffStarts(sel, problems);
    if (!problems.empty()) {
        return CommandResult::fail(stationMessage(MessageId::TakeoffRefused, {}, problems));
    }
    const double climb_s = takeoffClimb_s(starts, height_m, duration_s);
    const std::set<std::size_t> broadcastLanes = broadcastTakeoff(starts, height_m, climb_s);
    for (const auto& [v, from] : starts) {
        const bool broadcast = v->is_radio && broadcastLanes.count(v->ref.scheduler) > 0;
        startTakeoff(*v, from, height_m, climb_s, broadcast);
    }
    return {};
}

FlightService::TakeoffStarts FlightService::takeoffStarts(const std::vector<StationVehicle*>& sel,
                                                          std::vector<StationMessage>& problems) {
    TakeoffStarts starts;
    for (StationVehicle* v : sel) {
        if (const auto why = stopReason(*v)) {
            problems.push_back(stationMessage(MessageId::VehicleReason, {v->spec.name}, {*why}));
        } else if (v->link != ns::radio::LinkState::Connected && v->is_radio) {
            problems.push_back(stationMessage(MessageId::NoLink, {v->spec.name}));
        } else if (const auto silent = silence(*v, ctx_.seconds())) {
            problems.push_back(stationMessage(MessageId::VehicleReason, {v->spec.name}, {*silent}));
        } else if (!v->progress.ready()) {
            problems.push_back(
                stationMessage(MessageId::NotConnected, {v->spec.name}, {v->progress.message()}));
        } else if (v->pilot.mode != PilotMode::Grounded) {
            problems.push_back(stationMessage(MessageId::NotOnTheGround, {v->spec.name},
                                              {modeMessage(v->pilot.mode)}));
        } else if (const auto p = ctx_.mocapPosition(*v)) {
            starts[v] = *p;
        } else {
            problems.push_back(stationMessage(MessageId::NotTracked, {v->spec.name}));
        }
    }
    return starts;
}

double FlightService::takeoffClimb_s(const TakeoffStarts& starts, float height_m,
                                     std::optional<double> duration_s) const {
    if (duration_s) {
        return std::max(*duration_s, kMinTakeoffClimb_s);
    }
    // The lowest vehicle sets the pace.
    double climb_s = 0.0;
    for (const auto& [v, p] : starts) {
        climb_s = std::max(
            climb_s, (height_m - p.z()) / ctx_.config.takeoff_speed_m_s + kTakeoffClimbMargin_s);
    }
    return climb_s;
}

std::set<std::size_t> FlightService::broadcastTakeoff(const TakeoffStarts& starts, float height_m,
                                                      double climb_s) {
    // Broadcast when every vehicle on a channel takes off (what Crazyswarm does); unicast to
    // the others.
    std::set<std::size_t> lanes;
    if (!ctx_.radio) {
        return lanes;
    }
    for (std::size_t s = 0; s < ctx_.radio->schedulerCount(); ++s) {
        std::size_t onLane = 0, chosen = 0;
        for (const auto& v : ctx_.vehicles) {
            if (v->spec.enabled && v->is_radio && v->ref.scheduler == s) {
                ++onLane;
                chosen += starts.count(v.get());
            }
        }
        if (onLane > 0 && chosen == onLane) {
            lanes.insert(s);
            ctx_.radio->scheduler(s).takeoffAll(height_m, static_cast<float>(climb_s));
        }
    }
    return lanes;
}

void FlightService::startTakeoff(StationVehicle& v, const ns::Vec3& from, float height_m,
                                 double climb_s, bool broadcast) {
    // Leave any low-level session first: a vehicle that last heard a low-level setpoint (ours
    // before a link loss, another client's close_link) keeps that priority, as stock does, and
    // would answer the take-off but wait (docs/protocol.md, "Low-level latch").
    ctx_.sendRequest(v, ns::crtp::encodeNotifySetpointStop(0));
    if (!broadcast) {
        ns::crtp::HlTakeoffLand2 m;
        m.height_m = height_m;
        m.use_current_yaw = true;
        m.duration_s = static_cast<float>(climb_s);
        ctx_.sendRequest(v, ns::crtp::encodeHlTakeoff2(m));
    }
    v.pilot = enterTakeoff(v.pilot, ctx_.seconds(), climb_s, pilotTimings());
    v.takeoff_goal = ns::Vec3(from.x(), from.y(), height_m);
    v.ground_z_m = from.z();
    v.plan = Trajectory();
    v.streaming = false;
    const auto b = ctx_.tracker.body(v.spec.mocap_id, ctx_.now());
    v.yaw_rad =
        b ? ns::quatToEuler(ns::applyMarkerCalibration(b->pose.q_mv, v.spec.q_bm)).z() : 0.0f;
    ctx_.event(&v, stationMessage(MessageId::TakingOffTo, {std::to_string(height_m)}));
}

CommandResult FlightService::goTo(const std::vector<GoToTarget>& targets,
                                  std::optional<double> duration_s) {
    if (targets.empty()) {
        return CommandResult::fail(stationMessage(MessageId::GoToWithoutTargets));
    }
    const double t = ctx_.seconds();
    std::vector<StationMessage> problems;
    const GoToMoves moves = goToMoves(targets, t, problems);
    if (!problems.empty()) {
        return CommandResult::fail(stationMessage(MessageId::GoToRefused, {}, problems));
    }
    const double needed_s = goToDuration_s(moves);
    if (duration_s && *duration_s + 1e-9 < needed_s) {
        return CommandResult::fail(stationMessage(
            MessageId::GoToTooShort, {fixedText(*duration_s, 2), fixedText(needed_s, 2)}));
    }
    const double move_s = duration_s.value_or(needed_s);
    std::map<StationVehicle*, Trajectory> plans;
    for (const auto& [v, m] : moves) {
        Trajectory tr(t);
        tr.append(QuinticSegment::plan(m.from, m.target.position_m,
                                       m.target.yaw_rad.value_or(m.from.yaw_rad), move_s));
        plans[v] = std::move(tr);
    }
    if (const auto clash = separationClash(plans, t)) {
        return CommandResult::fail(stationMessage(MessageId::GoToRefused, {}, {*clash}));
    }
    for (auto& [v, tr] : plans) {
        startPlan(*v, tr, t);
    }
    ctx_.event(nullptr, stationMessage(MessageId::GoToStarted,
                                       {std::to_string(plans.size()), fixedText(move_s, 1)}));
    return {};
}

FlightService::GoToMoves FlightService::goToMoves(const std::vector<GoToTarget>& targets, double t,
                                                  std::vector<StationMessage>& problems) {
    GoToMoves moves;
    for (const GoToTarget& g : targets) {
        StationVehicle* v = ctx_.find(g.vehicle);
        if (v == nullptr || !v->spec.enabled) {
            problems.push_back(stationMessage(MessageId::NoSuchEnabledVehicle, {g.vehicle}));
        } else if (moves.count(v)) {
            problems.push_back(stationMessage(MessageId::TwoTargets, {g.vehicle}));
        } else if (v->pilot.mode == PilotMode::LinkLost) {
            problems.push_back(stationMessage(MessageId::LinkLostWatchdogLands, {g.vehicle}));
        } else if (v->pilot.mode != PilotMode::Hovering && v->pilot.mode != PilotMode::Moving) {
            problems.push_back(
                stationMessage(MessageId::NotHovering, {g.vehicle}, {modeMessage(v->pilot.mode)}));
        } else if (const auto silent = silence(*v, t)) {
            problems.push_back(stationMessage(MessageId::VehicleReason, {g.vehicle}, {*silent}));
        } else if (!insideFlightBounds(g.position_m)) {
            problems.push_back(stationMessage(MessageId::TargetOutside, {g.vehicle}));
        } else {
            moves[v] = {currentSetpoint(*v, t), g};
        }
    }
    return moves;
}

std::optional<StationMessage> FlightService::stopReason(const StationVehicle& v) const {
    const auto sup = v.value("supervisor.info", ctx_.seconds());
    const bool locked =
        sup && (static_cast<uint16_t>(*sup) & ns::crtp::supervisor_bits::kIsLocked) != 0;
    if (v.pilot.mode == PilotMode::Stopped || locked) {
        return stationMessage(MessageId::EStoppedRebootFirst);
    }
    return std::nullopt;
}

std::optional<StationMessage> FlightService::silence(const StationVehicle& v, double t) const {
    if (v.link == ns::radio::LinkState::Lost) {
        return stationMessage(MessageId::LinkLost);
    }
    // Its status telemetry is what tells whether it does what the station thinks it does.
    if (!v.progress.ready() || ctx_.config.status_variables.empty()) {
        return std::nullopt;
    }
    // None yet (the first samples of a new session are on their way) is not silence.
    const auto age = v.reportAge_s(t);
    if (!age || *age <= ctx_.config.report_stale_s) {
        return std::nullopt;
    }
    return stationMessage(MessageId::NoReports, {fixedText(*age, 1)});
}

bool FlightService::insideFlightBounds(const ns::Vec3& p) const {
    return p.allFinite() && (p.array() >= ctx_.config.bounds_min_m.array()).all() &&
           (p.array() <= ctx_.config.bounds_max_m.array()).all() &&
           p.z() >= ctx_.config.min_flight_height_m;
}

double FlightService::goToDuration_s(const GoToMoves& moves) const {
    // One duration for everybody: synchronised moves keep the assignment's spacing.
    double needed_s = 0.0;
    for (const auto& [v, m] : moves) {
        const float yaw = m.target.yaw_rad.value_or(m.from.yaw_rad);
        const double yawChange_rad = std::fabs(
            std::remainder(static_cast<double>(yaw - m.from.yaw_rad), 2.0 * std::numbers::pi));
        needed_s = std::max(needed_s, minimumJerkDuration((m.target.position_m - m.from.p).norm(),
                                                          yawChange_rad, ctx_.config.limits));
        // A vehicle still moving needs room to turn round: at least its stopping time.
        needed_s = std::max(needed_s, 2.0 * m.from.v.norm() / ctx_.config.limits.max_accel_m_s2);
    }
    return needed_s;
}

std::optional<StationMessage> FlightService::separationClash(
    const std::map<StationVehicle*, Trajectory>& plans, double t) const {
    std::vector<PlannedPath> paths;
    for (const auto& v : ctx_.vehicles) {
        if (!v->spec.enabled) {
            continue;
        }
        if (const auto it = plans.find(v.get()); it != plans.end()) {
            paths.push_back({v->spec.name, it->second});
        } else if (auto o = obstaclePath(*v, t)) {
            // Everybody else is an obstacle where it is or goes.
            paths.push_back({v->spec.name, std::move(*o)});
        }
    }
    const auto c = checkSeparation(paths, ctx_.config.min_separation_m);
    if (!c) {
        return std::nullopt;
    }
    return stationMessage(MessageId::SeparationClash, {c->a, c->b, fixedText(c->distance_m, 2),
                                                       fixedText(std::max(0.0, c->time_s - t), 1)});
}

CommandResult FlightService::formation(const std::vector<std::string>& names,
                                       const FormationSpec& spec,
                                       std::optional<double> duration_s) {
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    const double t = ctx_.seconds();
    std::vector<ns::Vec3> starts;
    for (StationVehicle* v : sel) {
        starts.push_back(currentSetpoint(*v, t).p);
    }
    const std::vector<ns::Vec3> targets = formationTargets(spec, sel.size());
    const std::vector<std::size_t> assignment = assignTargets(starts, targets);
    std::vector<GoToTarget> go;
    for (std::size_t i = 0; i < sel.size(); ++i) {
        go.push_back({sel[i]->spec.name, targets[assignment[i]], std::nullopt});
    }
    CommandResult r = goTo(go, duration_s);
    if (r.ok) {
        ctx_.event(nullptr,
                   stationMessage(MessageId::FormationStarted, {std::to_string(sel.size())},
                                  {shapeMessage(spec.shape)}));
    }
    return r;
}

std::optional<Trajectory> FlightService::obstaclePath(const StationVehicle& v, double t) const {
    if (flying(v.pilot.mode) && !v.plan.empty()) {
        return v.plan;
    }
    std::optional<ns::Vec3> at;
    if (flying(v.pilot.mode) || v.pilot.mode == PilotMode::TakingOff ||
        v.pilot.mode == PilotMode::Touchdown) {
        at = v.pilot.mode == PilotMode::TakingOff ? v.takeoff_goal : v.last_setpoint.p;
    } else {
        at = ctx_.mocapPosition(v);
    }
    if (!at) {
        return std::nullopt;
    }
    Trajectory hold(t);
    hold.append(QuinticSegment::hold(*at, 0.0f));
    return hold;
}

void FlightService::startPlan(StationVehicle& v, const Trajectory& plan, double t) {
    v.plan = plan;
    v.pilot = enterMode(v.pilot, PilotMode::Moving, t);
    releaseManual(v);
}

void FlightService::releaseManual(const StationVehicle& v) {
    if (manual_vehicle_ == &v) {
        manual_vehicle_ = nullptr;
        pilot_.disengage();
    }
}

CommandResult FlightService::hover(const std::vector<std::string>& names) {
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    const double t = ctx_.seconds();
    for (StationVehicle* v : sel) {
        // A vehicle flying an uploaded trajectory is taken back from its planner by the
        // streamed stop (a low-level setpoint stops the planner, firmware/services/commander.hpp).
        if (v->pilot.mode != PilotMode::Moving && v->pilot.mode != PilotMode::Manual &&
            v->pilot.mode != PilotMode::Trajectory) {
            continue;
        }
        // Brake along the current motion instead of stopping dead.
        const PlannedPoint from = currentSetpoint(*v, t);
        const double stop_s = std::max(
            kMinStop_s,
            2.0 * from.v.norm() / std::max(kMinStopDecel_m_s2, ctx_.config.limits.max_accel_m_s2));
        const ns::Vec3 stop = from.p + from.v * static_cast<float>(0.5 * stop_s);
        Trajectory tr(t);
        tr.append(QuinticSegment::plan(from, stop, from.yaw_rad, stop_s));
        v->plan = tr;
        v->pilot = enterMode(v->pilot, PilotMode::Hovering, t);
        releaseManual(*v);
    }
    return {};
}

CommandResult FlightService::land(const std::vector<std::string>& names) {
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    const double t = ctx_.seconds();
    std::vector<std::string> landing;
    for (StationVehicle* v : sel) {
        if (v->pilot.mode == PilotMode::TakingOff) {
            // Not streamed yet: the vehicle's own landing takes it down from where it is.
            v->streaming = false;
            handOverLanding(*v);
            landing.push_back(v->spec.name);
            continue;
        }
        if (!flying(v->pilot.mode) || v->pilot.mode == PilotMode::Landing) {
            continue;
        }
        releaseManual(*v);
        v->plan = descentPlan(*v, t);
        v->pilot = enterMode(v->pilot, PilotMode::Landing, t);
        landing.push_back(v->spec.name);
    }
    if (!landing.empty()) {
        ctx_.event(nullptr, stationMessage(MessageId::Landing, {joinNames(landing)}));
    }
    return {};
}

Trajectory FlightService::descentPlan(const StationVehicle& v, double t) const {
    // Down to the hand-over height above where it took off, no faster than land_speed_m_s, and
    // never quicker than it can stop what it is doing now.
    const PlannedPoint from = currentSetpoint(v, t);
    const ns::Vec3 to(from.p.x(), from.p.y(),
                      v.ground_z_m + static_cast<float>(ctx_.config.land_handover_m));
    MotionLimits lim = ctx_.config.limits;
    lim.max_speed_m_s = std::min(lim.max_speed_m_s, ctx_.config.land_speed_m_s);
    const double descent_s = std::max(minimumJerkDuration((to - from.p).norm(), 0.0, lim),
                                      2.0 * from.v.norm() / lim.max_accel_m_s2);
    Trajectory tr(t);
    tr.append(QuinticSegment::plan(from, to, from.yaw_rad, descent_s));
    return tr;
}

void FlightService::handOverLanding(StationVehicle& v) {
    sendLandingHandOver(v);
    v.pilot = enterTouchdown(v.pilot, ctx_.seconds(), pilotTimings());
}

void FlightService::sendLandingHandOver(StationVehicle& v) {
    // Hand the vehicle back to its own commander (notify-setpoint-stop), which then lands it:
    // the LAND_2 segment to the ground and the onboard landing detection after it.
    ctx_.sendRequest(v, ns::crtp::encodeNotifySetpointStop(0));
    ns::crtp::HlTakeoffLand2 m;
    m.height_m = v.ground_z_m;
    m.use_current_yaw = true;
    m.duration_s = static_cast<float>(
        std::max(kMinTouchdown_s,
                 (ctx_.config.land_handover_m + kTouchdownMargin_m) / ctx_.config.land_speed_m_s));
    ctx_.sendRequest(v, ns::crtp::encodeHlLand2(m));
    v.streaming = false;
    v.plan = Trajectory();
}

CommandResult FlightService::emergencyStop(const std::vector<std::string>& names) {
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    const bool all = names.empty();
    if (all && ctx_.radio) {
        ctx_.radio->emergencyStopAll();
    }
    for (StationVehicle* v : sel) {
        if (!(all && v->is_radio)) {
            if (v->is_radio) {
                ctx_.radio->scheduler(v->ref.scheduler).emergencyStop(v->ref.id);
            } else {
                v->connection->send(ns::crtp::encodeLocEmergencyStop(),
                                    ns::radio::Priority::Emergency);
            }
        }
        v->pilot = enterMode(v->pilot, PilotMode::Stopped, ctx_.seconds());
        v->streaming = false;
        v->plan = Trajectory();
        releaseManual(*v);
    }
    ctx_.event(nullptr, all ? stationMessage(MessageId::EStopAll)
                            : stationMessage(MessageId::EStopSome, {joinNames(names)}));
    return {};
}

CommandResult FlightService::startManual(const std::string& name) {
    StationVehicle* v = ctx_.find(name);
    if (v == nullptr) {
        return CommandResult::fail(stationMessage(MessageId::NoSuchVehicle, {name}));
    }
    if (v->pilot.mode != PilotMode::Hovering && v->pilot.mode != PilotMode::Moving &&
        v->pilot.mode != PilotMode::Manual) {
        return CommandResult::fail(
            stationMessage(MessageId::NotHovering, {name}, {modeMessage(v->pilot.mode)}));
    }
    if (manual_vehicle_ != nullptr && manual_vehicle_ != v) {
        return CommandResult::fail(
            stationMessage(MessageId::ManualFliesOther, {manual_vehicle_->spec.name}));
    }
    const PlannedPoint sp = currentSetpoint(*v, ctx_.seconds());
    ns::Sticks s;
    {
        std::lock_guard lock(sticks_mutex_);
        s = sticks_;
        sticks_seq_seen_ = sticks_seq_;
    }
    sticks_fresh_s_ = ctx_.seconds();
    sticks_stale_ = false;
    ns::ManualPilot::Config c = ctx_.config.manual;
    c.bounds_min_m = ctx_.config.bounds_min_m.cwiseMax(
        ns::Vec3(-1e3f, -1e3f, static_cast<float>(ctx_.config.min_flight_height_m)));
    c.bounds_max_m = ctx_.config.bounds_max_m;
    pilot_ = ns::ManualPilot(c);
    const bool engaged = pilot_.engage(sp.p, sp.yaw_rad, s);
    manual_vehicle_ = v;
    v->pilot = enterMode(v->pilot, PilotMode::Manual, ctx_.seconds());
    v->plan = Trajectory();
    v->last_setpoint = sp;
    v->last_setpoint.v.setZero();
    v->last_setpoint.a.setZero();
    ctx_.event(v,
               stationMessage(engaged ? MessageId::ManualEngaged : MessageId::ManualCentreSticks));
    return {};
}

CommandResult FlightService::stopManual() {
    if (manual_vehicle_ == nullptr) {
        return CommandResult::fail(stationMessage(MessageId::ManualFliesNothing));
    }
    StationVehicle* v = manual_vehicle_;
    hover({v->spec.name});
    manual_vehicle_ = nullptr;
    pilot_.disengage();
    ctx_.event(v, stationMessage(MessageId::ManualOff));
    return {};
}

ns::Sticks FlightService::sticks() const {
    std::lock_guard lock(sticks_mutex_);
    return sticks_;
}

void FlightService::setSticks(const ns::Sticks& sticks) {
    std::lock_guard lock(sticks_mutex_);
    sticks_ = sticks;
    ++sticks_seq_;
}

void FlightService::stream(StationVehicle& v, const PlannedPoint& sp) {
    ns::crtp::FullState fs;
    for (int i = 0; i < 3; ++i) {
        fs.position_m[static_cast<std::size_t>(i)] = sp.p[i];
        fs.velocity_m_s[static_cast<std::size_t>(i)] = sp.v[i];
        fs.accel_m_s2[static_cast<std::size_t>(i)] = sp.a[i];
    }
    fs.attitude = ns::crtp::fromQuat(ns::quatFromYaw(sp.yaw_rad));
    fs.rate_rad_s = {0.0f, 0.0f, sp.yaw_rate_rad_s};
    const auto packet = ns::crtp::encodeFullState(fs);
    v.last_setpoint = sp;
    v.streaming = true;
    if (!packet) {
        return;  // out of the encodable range: the bounds check keeps us from here
    }
    bool sent = false;
    if (v.is_radio) {
        sent = ctx_.radio->submitSetpoint(v.ref, *packet);
    } else {
        sent = v.connection->send(*packet, ns::radio::Priority::Normal);
    }
    if (sent) {
        ++v.setpoints_sent;
    }
}

PlannedPoint FlightService::currentSetpoint(const StationVehicle& v, double t) const {
    if (v.pilot.mode == PilotMode::Manual) {
        return v.last_setpoint;
    }
    if (!v.plan.empty()) {
        return v.plan.sample(t);
    }
    return v.last_setpoint;
}

void FlightService::onLinkLost(StationVehicle& v) {
    if (!flying(v.pilot.mode) && v.pilot.mode != PilotMode::TakingOff &&
        v.pilot.mode != PilotMode::Touchdown) {
        return;
    }
    v.pilot = enterMode(v.pilot, PilotMode::LinkLost, ctx_.seconds());
    v.lost_at_s = v.pilot.since_s;
    v.streaming = false;
    // Setpoints still queued for it must not fly it when the link comes back: drop the link's
    // queue and overwrite the scheduler's pending setpoint with a harmless one
    // (notify-setpoint-stop changes nothing on a vehicle its watchdog has landed).
    if (v.is_radio) {
        ctx_.radio->link(v.ref).clearQueue();
        ctx_.radio->submitSetpoint(v.ref, ns::crtp::encodeNotifySetpointStop(0));
    }
    ctx_.event(&v, stationMessage(MessageId::InTheAirWithoutLink));
}

PilotTimings FlightService::pilotTimings() const {
    return {ctx_.config.takeoff_timeout_s, ctx_.config.touchdown_timeout_s,
            ctx_.config.watchdog_land_s};
}

void FlightService::advance(StationVehicle& v, double t) {
    const PilotStep step = stepPilotMode(v.pilot, pilotFacts(v, t), pilotTimings());
    v.pilot = step.state;
    carryOut(v, step.actions, t);
}

PilotFacts FlightService::pilotFacts(const StationVehicle& v, double t) const {
    PilotFacts f;
    f.now_s = t;
    f.flight_state = v.flightState(t);
    const auto planner = v.value("hlCommander.state", t);
    f.planner_hovering = planner && static_cast<int>(*planner) == kHlHovering;
    f.link_up = v.link == ns::radio::LinkState::Connected || !v.is_radio;
    f.link_lost = v.link == ns::radio::LinkState::Lost;
    f.plan_finished = v.plan.finished(t);
    f.outage_s = v.back_at_s - v.lost_at_s;
    return f;
}

void FlightService::carryOut(StationVehicle& v, const PilotActions& a, double t) {
    if (a.hold) {
        holdAt(v, *a.hold, t);
    }
    if (a.note) {
        ctx_.event(&v, noteText(v, *a.note, t));
    }
    if (a.hand_over_landing) {
        sendLandingHandOver(v);
    }
    switch (a.setpoints) {
        case SetpointAction::Keep:
            break;
        case SetpointAction::StopStreaming:
            v.streaming = false;
            break;
        case SetpointAction::StreamPlan:
            stream(v, v.plan.sample(t));
            break;
        case SetpointAction::StreamManual:
            flyManual(v, t);
            break;
    }
}

void FlightService::holdAt(StationVehicle& v, HoldAt where, double t) {
    v.plan = Trajectory(t);
    if (where == HoldAt::TakeoffGoal) {
        v.plan.append(QuinticSegment::hold(v.takeoff_goal, v.yaw_rad));
        return;
    }
    const auto p = ctx_.mocapPosition(v);
    v.plan.append(QuinticSegment::hold(p ? *p : v.last_setpoint.p, v.last_setpoint.yaw_rad));
}

StationMessage FlightService::noteText(const StationVehicle& v, PilotNote note, double t) const {
    switch (note) {
        case PilotNote::Airborne:
            return stationMessage(MessageId::AirborneHovering);
        case PilotNote::TakeoffIncomplete: {
            const auto fsm = v.flightState(t);
            return stationMessage(MessageId::TakeoffIncomplete,
                                  {fsm ? ns::flightStateName(*fsm) : "unknown"});
        }
        case PilotNote::Landed:
            return stationMessage(MessageId::Landed);
        case PilotNote::LandAgain:
            return stationMessage(MessageId::LandAgain);
        case PilotNote::TouchdownAssumed:
            return stationMessage(MessageId::TouchdownAssumed);
        case PilotNote::WatchdogLanded:
            return stationMessage(MessageId::WatchdogLanded);
        case PilotNote::TakeoffAfterOutage:
            return stationMessage(MessageId::TakeoffAfterOutage);
        case PilotNote::AirborneAfterLongOutage:
            return stationMessage(MessageId::AirborneAfterLongOutage);
        case PilotNote::LinkBackHovering:
            return stationMessage(MessageId::LinkBackHovering);
    }
    return stationMessage(MessageId::Verbatim, {"?"});
}

void FlightService::flyManual(StationVehicle& v, double t) {
    const ns::Sticks s = freshSticks(v, t);
    const double dt_s = last_tick_s_ ? t - *last_tick_s_ : 1.0 / ctx_.config.setpoint_rate_hz;
    const ns::Setpoint& sp =
        pilot_.step(static_cast<float>(std::clamp(dt_s, 0.0, kMaxManualStep_s)), s);
    PlannedPoint p;
    p.p = sp.position_m;
    p.v = sp.velocity_m_s;
    p.a = sp.accel_m_s2;
    p.yaw_rad = sp.yaw_rad;
    p.yaw_rate_rad_s = sp.yaw_rate_rad_s;
    stream(v, p);
}

ns::Sticks FlightService::freshSticks(StationVehicle& v, double t) {
    ns::Sticks s;
    bool fresh = false;
    {
        std::lock_guard lock(sticks_mutex_);
        s = sticks_;
        fresh = sticks_seq_ != sticks_seq_seen_;
        sticks_seq_seen_ = sticks_seq_;
    }
    if (fresh) {
        sticks_fresh_s_ = t;
        if (sticks_stale_) {
            sticks_stale_ = false;
            // Resume from the held point, and only through centred sticks: a stick held over
            // from before the stall must not fly off at once.
            const ns::Setpoint held = pilot_.setpoint();
            ctx_.event(&v, stationMessage(pilot_.engage(held.position_m, held.yaw_rad, s)
                                              ? MessageId::GamepadBackResumed
                                              : MessageId::GamepadBackCentre));
        }
    } else if (ctx_.config.manual_input_timeout_s > 0.0 && !sticks_stale_ &&
               t - sticks_fresh_s_ > ctx_.config.manual_input_timeout_s) {
        sticks_stale_ = true;
        pilot_.disengage();
        ctx_.event(&v, stationMessage(MessageId::GamepadStale));
    }
    return s;
}

}  // namespace ns::station
