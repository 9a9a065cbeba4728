#include "app/station/station_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "app/station/station_internal.hpp"
#include "core/calib/marker_calibration.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace ns::station {

namespace {
// hlCommander.state values of the vehicle's planner (firmware/services/commander.hpp).
constexpr int kHlHovering = 3;
}  // namespace

// --- flight commands
// ------------------------------------------------------------------------------

void StationEngine::sendRequest(Vehicle& v, const ns::crtp::Packet& p) {
    if (v.isRadio) {
        radio_->scheduler(v.ref.scheduler).sendRequest(v.ref.id, p, ns::radio::Priority::High);
    } else {
        v.connection->send(p, ns::radio::Priority::High);
    }
}

CommandResult StationEngine::takeoff(const std::vector<std::string>& names, float height_m,
                                     std::optional<double> duration_s) {
    std::vector<Vehicle*> sel;
    if (auto r = select(names, sel); !r.ok) {
        return r;
    }
    if (!(height_m >= config_.minFlightHeight_m) || height_m > config_.boundsMax_m.z()) {
        return CommandResult::fail("take-off height " + std::to_string(height_m) +
                                   " m is outside the flight bounds");
    }
    std::vector<std::string> problems;
    std::map<Vehicle*, ns::Vec3> start;
    for (Vehicle* v : sel) {
        if (v->link != ns::radio::LinkState::Connected && v->isRadio) {
            problems.push_back(v->spec.name + ": no link");
            continue;
        }
        if (!v->progress.ready()) {
            problems.push_back(v->spec.name + ": not connected (" + v->progress.describe() + ")");
            continue;
        }
        if (v->mode != PilotMode::Grounded) {
            problems.push_back(v->spec.name + ": " + toString(v->mode) + ", not on the ground");
            continue;
        }
        const auto p = mocapPosition(*v);
        if (!p) {
            problems.push_back(v->spec.name + ": not tracked by the motion capture");
            continue;
        }
        start[v] = *p;
    }
    if (!problems.empty()) {
        return CommandResult::fail("take-off refused: " + joinNames(problems));
    }
    double T = 0.0;
    for (auto& [v, p] : start) {
        T = std::max(T, (height_m - p.z()) / config_.takeoffSpeed_m_s + 1.0);
    }
    if (duration_s) {
        T = std::max(*duration_s, 0.5);
    }
    // Broadcast when every vehicle on a channel takes off (what Crazyswarm does); unicast to
    // the others.
    std::set<std::size_t> broadcast_lanes;
    if (radio_) {
        for (std::size_t s = 0; s < radio_->schedulerCount(); ++s) {
            std::size_t on_lane = 0, chosen = 0;
            for (auto& v : vehicles_) {
                if (v->spec.enabled && v->isRadio && v->ref.scheduler == s) {
                    ++on_lane;
                    chosen += start.count(v.get());
                }
            }
            if (on_lane > 0 && chosen == on_lane) {
                broadcast_lanes.insert(s);
                radio_->scheduler(s).takeoffAll(height_m, static_cast<float>(T));
            }
        }
    }
    const double t = seconds();
    for (auto& [v, p] : start) {
        // Leave any low-level session first: a vehicle that last heard a low-level setpoint (ours
        // before a link loss, another client's close_link) keeps that priority, as stock does, and
        // would answer the take-off but wait (docs/protocol.md, "Low-level latch").
        sendRequest(*v, ns::crtp::encodeNotifySetpointStop(0));
        if (!(v->isRadio && broadcast_lanes.count(v->ref.scheduler))) {
            ns::crtp::HlTakeoffLand2 m;
            m.height_m = height_m;
            m.use_current_yaw = true;
            m.duration_s = static_cast<float>(T);
            sendRequest(*v, ns::crtp::encodeHlTakeoff2(m));
        }
        v->mode = PilotMode::TakingOff;
        v->modeSince_s = t;
        v->modeDeadline_s = t + T + config_.takeoffTimeout_s;
        v->takeoffGoal = ns::Vec3(p.x(), p.y(), height_m);
        v->groundZ_m = p.z();
        v->plan = Trajectory();
        v->streaming = false;
        const auto b = tracker_.body(v->spec.mocapId, now());
        v->yaw_rad =
            b ? ns::quatToEuler(ns::applyMarkerCalibration(b->pose.q_mv, v->spec.q_bm)).z() : 0.0f;
        event(v, "taking off to " + std::to_string(height_m) + " m");
    }
    return {};
}

CommandResult StationEngine::goTo(const std::vector<GoToTarget>& targets,
                                  std::optional<double> duration_s) {
    if (targets.empty()) {
        return CommandResult::fail("go-to without targets");
    }
    const double t = seconds();
    std::vector<std::string> problems;
    std::map<Vehicle*, std::pair<TrajectoryPoint, GoToTarget>> movers;
    for (const GoToTarget& g : targets) {
        Vehicle* v = find(g.vehicle);
        if (v == nullptr || !v->spec.enabled) {
            problems.push_back(g.vehicle + ": no such (enabled) vehicle");
            continue;
        }
        if (movers.count(v)) {
            problems.push_back(g.vehicle + ": two targets");
            continue;
        }
        if (v->mode != PilotMode::Hovering && v->mode != PilotMode::Moving) {
            problems.push_back(g.vehicle + ": " + toString(v->mode) + ", not hovering");
            continue;
        }
        const ns::Vec3& p = g.position_m;
        if (!p.allFinite() || (p.array() < config_.boundsMin_m.array()).any() ||
            (p.array() > config_.boundsMax_m.array()).any() || p.z() < config_.minFlightHeight_m) {
            problems.push_back(g.vehicle + ": target outside the flight bounds");
            continue;
        }
        movers[v] = {currentSetpoint(*v, t), g};
    }
    if (!problems.empty()) {
        return CommandResult::fail("go-to refused: " + joinNames(problems));
    }
    // One duration for everybody: synchronised moves keep the assignment's spacing.
    double needed = 0.0;
    for (auto& [v, m] : movers) {
        const float yaw = m.second.yaw_rad.value_or(m.first.yaw_rad);
        const double dyaw = std::fabs(
            std::remainder(static_cast<double>(yaw - m.first.yaw_rad), 2.0 * 3.14159265358979));
        needed = std::max(needed, minimumJerkDuration((m.second.position_m - m.first.p).norm(),
                                                      dyaw, config_.limits));
        // A vehicle still moving needs room to turn round: at least its stopping time.
        needed = std::max(needed, 2.0 * m.first.v.norm() / config_.limits.maxAccel_m_s2);
    }
    double T = needed;
    if (duration_s) {
        if (*duration_s + 1e-9 < needed) {
            char buf[128];
            std::snprintf(buf, sizeof buf,
                          "go-to refused: %.2f s is too short, the limits need %.2f s", *duration_s,
                          needed);
            return CommandResult::fail(buf);
        }
        T = *duration_s;
    }
    std::map<Vehicle*, Trajectory> plans;
    std::vector<PlannedPath> paths;
    for (auto& v : vehicles_) {
        if (!v->spec.enabled) {
            continue;
        }
        auto it = movers.find(v.get());
        if (it != movers.end()) {
            const auto& [from, g] = it->second;
            Trajectory tr(t);
            tr.append(Segment::plan(from, g.position_m, g.yaw_rad.value_or(from.yaw_rad), T));
            plans[v.get()] = tr;
            paths.push_back({v->spec.name, tr});
            continue;
        }
        // Everybody else is an obstacle where it is or goes.
        if (auto o = obstaclePath(*v, t)) {
            paths.push_back({v->spec.name, std::move(*o)});
        }
    }
    if (const auto c = checkSeparation(paths, config_.minSeparation_m)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " (%.1f s into the move)", std::max(0.0, c->time_s - t));
        return CommandResult::fail("go-to refused: " + c->message() + buf);
    }
    for (auto& [v, tr] : plans) {
        startPlan(*v, tr, t);
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "go-to: %zu vehicle(s), %.1f s", plans.size(), T);
    event(nullptr, buf);
    return {};
}

CommandResult StationEngine::formation(const std::vector<std::string>& names,
                                       const FormationSpec& spec,
                                       std::optional<double> duration_s) {
    std::vector<Vehicle*> sel;
    if (auto r = select(names, sel); !r.ok) {
        return r;
    }
    const double t = seconds();
    std::vector<ns::Vec3> starts;
    for (Vehicle* v : sel) {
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
        event(nullptr, std::string("formation: ") + toString(spec.shape) + " of " +
                           std::to_string(sel.size()));
    }
    return r;
}

std::optional<Trajectory> StationEngine::obstaclePath(const Vehicle& v, double t) const {
    if (flying(v.mode) && !v.plan.empty()) {
        return v.plan;
    }
    std::optional<ns::Vec3> at;
    if (flying(v.mode) || v.mode == PilotMode::TakingOff || v.mode == PilotMode::Touchdown) {
        at = v.mode == PilotMode::TakingOff ? v.takeoffGoal : v.lastSetpoint.p;
    } else {
        at = mocapPosition(v);
    }
    if (!at) {
        return std::nullopt;
    }
    Trajectory hold(t);
    hold.append(Segment::hold(*at, 0.0f));
    return hold;
}

void StationEngine::startPlan(Vehicle& v, const Trajectory& plan, double t) {
    v.plan = plan;
    v.mode = PilotMode::Moving;
    v.modeSince_s = t;
    if (manualVehicle_ == &v) {
        manualVehicle_ = nullptr;
        pilot_.disengage();
    }
}

CommandResult StationEngine::hover(const std::vector<std::string>& names) {
    std::vector<Vehicle*> sel;
    if (auto r = select(names, sel); !r.ok) {
        return r;
    }
    const double t = seconds();
    for (Vehicle* v : sel) {
        if (v->mode != PilotMode::Moving && v->mode != PilotMode::Manual) {
            continue;
        }
        // Brake along the current motion instead of stopping dead.
        const TrajectoryPoint from = currentSetpoint(*v, t);
        const double stop_T =
            std::max(0.5, 2.0 * from.v.norm() / std::max(0.1, config_.limits.maxAccel_m_s2));
        const ns::Vec3 stop = from.p + from.v * static_cast<float>(0.5 * stop_T);
        Trajectory tr(t);
        tr.append(Segment::plan(from, stop, from.yaw_rad, stop_T));
        v->plan = tr;
        v->mode = PilotMode::Hovering;
        v->modeSince_s = t;
        if (manualVehicle_ == v) {
            manualVehicle_ = nullptr;
            pilot_.disengage();
        }
    }
    return {};
}

CommandResult StationEngine::land(const std::vector<std::string>& names) {
    std::vector<Vehicle*> sel;
    if (auto r = select(names, sel); !r.ok) {
        return r;
    }
    const double t = seconds();
    std::vector<std::string> landing;
    for (Vehicle* v : sel) {
        if (v->mode == PilotMode::TakingOff) {
            // Not streamed yet: the vehicle's own landing takes it down from where it is.
            v->streaming = false;
            handOverLanding(*v);
            landing.push_back(v->spec.name);
            continue;
        }
        if (!flying(v->mode) || v->mode == PilotMode::Landing) {
            continue;
        }
        if (manualVehicle_ == v) {
            manualVehicle_ = nullptr;
            pilot_.disengage();
        }
        const TrajectoryPoint from = currentSetpoint(*v, t);
        const ns::Vec3 to(from.p.x(), from.p.y(),
                          v->groundZ_m + static_cast<float>(config_.landHandover_m));
        MotionLimits lim = config_.limits;
        lim.maxSpeed_m_s = std::min(lim.maxSpeed_m_s, config_.landSpeed_m_s);
        const double T = std::max(minimumJerkDuration((to - from.p).norm(), 0.0, lim),
                                  2.0 * from.v.norm() / lim.maxAccel_m_s2);
        Trajectory tr(t);
        tr.append(Segment::plan(from, to, from.yaw_rad, T));
        v->plan = tr;
        v->mode = PilotMode::Landing;
        v->modeSince_s = t;
        landing.push_back(v->spec.name);
    }
    if (!landing.empty()) {
        event(nullptr, "landing: " + joinNames(landing));
    }
    return {};
}

void StationEngine::handOverLanding(Vehicle& v) {
    // Hand the vehicle back to its own commander (notify-setpoint-stop), which then lands it:
    // the LAND_2 segment to the ground and the onboard landing detection after it.
    sendRequest(v, ns::crtp::encodeNotifySetpointStop(0));
    ns::crtp::HlTakeoffLand2 m;
    m.height_m = v.groundZ_m;
    m.use_current_yaw = true;
    m.duration_s =
        static_cast<float>(std::max(0.5, (config_.landHandover_m + 0.05) / config_.landSpeed_m_s));
    sendRequest(v, ns::crtp::encodeHlLand2(m));
    const double t = seconds();
    v.streaming = false;
    v.plan = Trajectory();
    v.mode = PilotMode::Touchdown;
    v.modeSince_s = t;
    v.modeDeadline_s = t + config_.touchdownTimeout_s;
    ++v.landAttempts;
}

CommandResult StationEngine::emergencyStop(const std::vector<std::string>& names) {
    std::vector<Vehicle*> sel;
    if (auto r = select(names, sel); !r.ok) {
        return r;
    }
    const bool all = names.empty();
    if (all && radio_) {
        radio_->emergencyStopAll();
    }
    for (Vehicle* v : sel) {
        if (!(all && v->isRadio)) {
            if (v->isRadio) {
                radio_->scheduler(v->ref.scheduler).emergencyStop(v->ref.id);
            } else {
                v->connection->send(ns::crtp::encodeLocEmergencyStop(), ns::radio::Priority::Emergency);
            }
        }
        v->mode = PilotMode::Stopped;
        v->modeSince_s = seconds();
        v->streaming = false;
        v->plan = Trajectory();
        if (manualVehicle_ == v) {
            manualVehicle_ = nullptr;
            pilot_.disengage();
        }
    }
    event(nullptr, all ? "EMERGENCY STOP: all" : "EMERGENCY STOP: " + joinNames(names));
    return {};
}

CommandResult StationEngine::startManual(const std::string& name) {
    Vehicle* v = find(name);
    if (v == nullptr) {
        return CommandResult::fail(name + ": no such vehicle in the roster");
    }
    if (v->mode != PilotMode::Hovering && v->mode != PilotMode::Moving &&
        v->mode != PilotMode::Manual) {
        return CommandResult::fail(name + ": " + toString(v->mode) + ", not hovering");
    }
    if (manualVehicle_ != nullptr && manualVehicle_ != v) {
        return CommandResult::fail("the manual pilot flies " + manualVehicle_->spec.name +
                                   " already");
    }
    const TrajectoryPoint sp = currentSetpoint(*v, seconds());
    ns::Sticks s;
    {
        std::lock_guard lock(sticksMutex_);
        s = sticks_;
        sticksSeqSeen_ = sticksSeq_;
    }
    sticksFresh_s_ = seconds();
    sticksStale_ = false;
    ns::ManualPilot::Config c = config_.manual;
    c.bounds_min_m = config_.boundsMin_m.cwiseMax(
        ns::Vec3(-1e3f, -1e3f, static_cast<float>(config_.minFlightHeight_m)));
    c.bounds_max_m = config_.boundsMax_m;
    pilot_ = ns::ManualPilot(c);
    const bool engaged = pilot_.engage(sp.p, sp.yaw_rad, s);
    manualVehicle_ = v;
    v->mode = PilotMode::Manual;
    v->modeSince_s = seconds();
    v->plan = Trajectory();
    v->lastSetpoint = sp;
    v->lastSetpoint.v.setZero();
    v->lastSetpoint.a.setZero();
    event(v, engaged ? "manual pilot engaged" : "manual pilot: centre the sticks to engage");
    return {};
}

CommandResult StationEngine::stopManual() {
    if (manualVehicle_ == nullptr) {
        return CommandResult::fail("the manual pilot flies nothing");
    }
    Vehicle* v = manualVehicle_;
    hover({v->spec.name});
    manualVehicle_ = nullptr;
    pilot_.disengage();
    event(v, "manual pilot off");
    return {};
}

void StationEngine::setSticks(const ns::Sticks& sticks) {
    std::lock_guard lock(sticksMutex_);
    sticks_ = sticks;
    ++sticksSeq_;
}

CommandResult StationEngine::setParam(const std::string& vehicle, const std::string& param,
                                      double value, ParamDone done) {
    Vehicle* v = find(vehicle);
    if (v == nullptr || !v->params) {
        return CommandResult::fail(vehicle + ": no such (enabled) vehicle");
    }
    const ns::radio::ParamStatus s =
        v->params->write(param, value, [this, done, vehicle](const ns::radio::ParamResult& r) {
            if (const auto tap = recordingTap(); tap && tap->param && r.ok() && r.value) {
                tap->param(vehicle, r.name, r.value->toDouble());
            }
            if (done) {
                post([done, r] { done(r); });
            }
        });
    if (s != ns::radio::ParamStatus::Ok) {
        return CommandResult::fail(vehicle + ": " + param + ": " + ns::radio::toString(s));
    }
    return {};
}

CommandResult StationEngine::readParam(const std::string& vehicle, const std::string& param,
                                       ParamDone done) {
    Vehicle* v = find(vehicle);
    if (v == nullptr || !v->params) {
        return CommandResult::fail(vehicle + ": no such (enabled) vehicle");
    }
    const ns::radio::ParamStatus s = v->params->read(param, [this, done](const ns::radio::ParamResult& r) {
        if (done) {
            post([done, r] { done(r); });
        }
    });
    if (s != ns::radio::ParamStatus::Ok) {
        return CommandResult::fail(vehicle + ": " + param + ": " + ns::radio::toString(s));
    }
    return {};
}

CommandResult StationEngine::refreshTocs(const std::string& vehicle) {
    Vehicle* v = find(vehicle);
    if (v == nullptr || !v->params) {
        return CommandResult::fail(vehicle + ": no such (enabled) vehicle");
    }
    if (v->progress.stage != ConnectStage::Ready && v->progress.stage != ConnectStage::Failed) {
        return CommandResult::fail(vehicle + ": still connecting");
    }
    v->progress = ConnectProgress{};
    v->progress.stage = ConnectStage::Link;
    advanceConnect(*v);
    return {};
}

void StationEngine::stream(Vehicle& v, const TrajectoryPoint& sp) {
    ns::crtp::FullState fs;
    for (int i = 0; i < 3; ++i) {
        fs.position_m[static_cast<std::size_t>(i)] = sp.p[i];
        fs.velocity_m_s[static_cast<std::size_t>(i)] = sp.v[i];
        fs.accel_m_s2[static_cast<std::size_t>(i)] = sp.a[i];
    }
    fs.attitude = ns::crtp::fromQuat(ns::quatFromYaw(sp.yaw_rad));
    fs.rate_rad_s = {0.0f, 0.0f, sp.yawRate_rad_s};
    const auto packet = ns::crtp::encodeFullState(fs);
    v.lastSetpoint = sp;
    v.streaming = true;
    if (!packet) {
        return;  // out of the encodable range: the bounds check keeps us from here
    }
    bool sent = false;
    if (v.isRadio) {
        sent = radio_->submitSetpoint(v.ref, *packet);
    } else {
        sent = v.connection->send(*packet, ns::radio::Priority::Normal);
    }
    if (sent) {
        ++v.setpointsSent;
    }
}

void StationEngine::advanceFlight(Vehicle& v, double t) {
    const auto fsm = v.flightState(t);
    switch (v.mode) {
        case PilotMode::Grounded:
        case PilotMode::Stopped:
            v.streaming = false;
            return;
        case PilotMode::TakingOff: {
            const auto hl = v.value("hlCommander.state", t);
            const bool airborne = fsm && (*fsm == ns::FlightState::Flying);
            const double T = v.modeDeadline_s - config_.takeoffTimeout_s - v.modeSince_s;
            const bool done = airborne && ((hl && static_cast<int>(*hl) == kHlHovering) ||
                                           t >= v.modeSince_s + T);
            // Without telemetry, time alone decides.
            const bool blind = !fsm && t >= v.modeSince_s + T + 0.5;
            if (done || blind) {
                v.plan = Trajectory(t);
                v.plan.append(Segment::hold(v.takeoffGoal, v.yaw_rad));
                v.mode = PilotMode::Hovering;
                v.modeSince_s = t;
                event(&v, "airborne, hovering");
                break;
            }
            if (t > v.modeDeadline_s) {
                v.mode = PilotMode::Grounded;
                event(&v, "take-off did not complete (vehicle state " +
                              std::string(fsm ? ns::flightStateName(*fsm) : "unknown") + ")");
            }
            return;
        }
        case PilotMode::Touchdown: {
            const bool down =
                fsm && (*fsm == ns::FlightState::Landed || *fsm == ns::FlightState::Idle ||
                        *fsm == ns::FlightState::Emergency);
            if (down) {
                v.mode = PilotMode::Grounded;
                v.modeSince_s = t;
                v.landAttempts = 0;
                event(&v, "landed");
            } else if (t > v.modeDeadline_s) {
                if (v.landAttempts < 3) {
                    event(&v, "no touch-down yet, asking again");
                    handOverLanding(v);
                } else {
                    v.mode = PilotMode::Grounded;
                    event(&v, "touch-down not confirmed; assuming it is down");
                }
            } else if (!fsm && t > v.modeSince_s + 3.0) {
                v.mode = PilotMode::Grounded;  // no telemetry to wait for
            }
            return;
        }
        case PilotMode::LinkLost: {
            // Wait for the link; then find out what the watchdog did.
            if (v.link != ns::radio::LinkState::Connected && v.isRadio) {
                return;
            }
            if (!fsm) {
                return;  // no fresh telemetry yet
            }
            // Past cmdrWdt.landTmo the vehicle's watchdog has started its landing: anything
            // airborne after an outage that long was not asked for by us.
            const double outage = v.backAt_s - v.lostAt_s;
            const bool outlived_watchdog = outage > config_.watchdogLand_s;
            switch (*fsm) {
                case ns::FlightState::Landed:
                case ns::FlightState::Idle:
                case ns::FlightState::Emergency:
                    v.mode = PilotMode::Grounded;
                    event(&v, "down (its watchdog landed it)");
                    return;
                case ns::FlightState::Landing:
                    v.mode = PilotMode::Touchdown;
                    v.modeSince_s = t;
                    v.modeDeadline_s = t + config_.touchdownTimeout_s;
                    v.landAttempts = 0;
                    return;
                case ns::FlightState::TakingOff:
                    event(&v,
                          "taking off by itself after the outage (a stale setpoint?): landing it");
                    handOverLanding(v);
                    return;
                default:
                    break;
            }
            if (outlived_watchdog) {
                event(&v, "airborne after an outage its watchdog should have ended: landing it");
                handOverLanding(v);
                return;
            }
            // Holding where the watchdog stopped it: resume from there.
            const auto p = mocapPosition(v);
            v.plan = Trajectory(t);
            v.plan.append(Segment::hold(p ? *p : v.lastSetpoint.p, v.lastSetpoint.yaw_rad));
            v.mode = PilotMode::Hovering;
            v.modeSince_s = t;
            event(&v, "link back in time: hovering again");
            return;
        }
        case PilotMode::Manual: {
            ns::Sticks s;
            bool fresh = false;
            {
                std::lock_guard lock(sticksMutex_);
                s = sticks_;
                fresh = sticksSeq_ != sticksSeqSeen_;
                sticksSeqSeen_ = sticksSeq_;
            }
            if (fresh) {
                sticksFresh_s_ = t;
                if (sticksStale_) {
                    sticksStale_ = false;
                    // Resume from the held point, and only through centred sticks: a stick
                    // held over from before the stall must not fly off at once.
                    const ns::Setpoint held = pilot_.setpoint();
                    event(&v, pilot_.engage(held.position_m, held.yaw_rad, s)
                                  ? "gamepad input back: manual pilot resumed"
                                  : "gamepad input back: centre the sticks to resume");
                }
            } else if (config_.manualInputTimeout_s > 0.0 && !sticksStale_ &&
                       t - sticksFresh_s_ > config_.manualInputTimeout_s) {
                sticksStale_ = true;
                pilot_.disengage();
                event(&v, "gamepad input stale: holding position");
            }
            const double dt = lastTick_s_ < 0.0 ? 1.0 / config_.setpointRate_hz : t - lastTick_s_;
            const ns::Setpoint& sp = pilot_.step(static_cast<float>(std::clamp(dt, 0.0, 0.1)), s);
            TrajectoryPoint p;
            p.p = sp.position_m;
            p.v = sp.velocity_m_s;
            p.a = sp.accel_m_s2;
            p.yaw_rad = sp.yaw_rad;
            p.yawRate_rad_s = sp.yaw_rate_rad_s;
            stream(v, p);
            return;
        }
        case PilotMode::Hovering:
        case PilotMode::Moving:
        case PilotMode::Landing:
            break;
    }
    if (v.mode == PilotMode::Moving && v.plan.finished(t)) {
        v.mode = PilotMode::Hovering;
        v.modeSince_s = t;
    }
    if (v.mode == PilotMode::Landing && v.plan.finished(t)) {
        handOverLanding(v);
        return;
    }
    if (v.link == ns::radio::LinkState::Lost) {
        return;
    }
    stream(v, v.plan.sample(t));
}

}  // namespace ns::station
