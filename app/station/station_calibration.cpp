// The engine's calibration service (station_calibration.hpp): extra telemetry for the
// procedures, the marker calibration taken over by the station, the procedures' own motion, the
// mocap frame correction.
#include "app/station/station_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "app/station/station_connect.hpp"
#include "app/station/station_flight.hpp"
#include "app/station/station_params.hpp"
#include "core/calib/marker_calibration.hpp"

namespace ns::station {

namespace {
// Extra telemetry faster than this would crowd out the status blocks and the setpoints.
constexpr uint16_t kMinExtraPeriod_ms = 10;
// Sanity bounds for a procedure's own motion: well inside what the vehicles' attitude loop
// follows (about 20° of tilt), yet beyond go-to's comfortable 1 m/s².
constexpr double kMaxAccel_m_s2 = 3.5;
constexpr double kMaxSpeed_m_s = 1.5;
// A path must start where the vehicle hovers, within this.
constexpr double kMaxJump_m = 0.02;
constexpr double kMotionCheckStep_s = 0.01;  // how finely the path is checked
}  // namespace

// --- extra telemetry
// ------------------------------------------------------------------------------

std::optional<StationMessage> CalibrationService::extraTelemetryRefusal(
    const std::vector<StationVehicle*>& vs, const std::vector<std::string>& variables) {
    for (const StationVehicle* v : vs) {
        if (!v->progress.ready() || !v->logs || !v->logs->toc()) {
            return stationMessage(MessageId::ExtraNotConnected, {v->spec.name});
        }
        for (const std::string& n : variables) {
            if (v->logs->toc()->find(n) == nullptr) {
                return stationMessage(MessageId::ExtraNoVariable, {v->spec.name, n});
            }
        }
    }
    return std::nullopt;
}

CommandResult CalibrationService::startExtraTelemetry(const std::vector<std::string>& names,
                                                      const std::vector<std::string>& variables,
                                                      uint16_t period_ms,
                                                      StationEngine::TelemetryStarted done,
                                                      const std::string& owner) {
    std::vector<StationVehicle*> vs;
    if (CommandResult r = ctx_.select(names, vs); !r.ok) {
        return r;
    }
    if (variables.empty() || period_ms < kMinExtraPeriod_ms) {
        return CommandResult::fail(stationMessage(MessageId::ExtraBadRequest));
    }
    if (const auto why = extraTelemetryRefusal(vs, variables)) {
        return CommandResult::fail(*why);
    }
    stopExtraTelemetry(names, owner);
    std::vector<ns::radio::LogVariable> vars;
    for (const std::string& n : variables) {
        vars.push_back({n, std::nullopt});
    }
    for (StationVehicle* v : vs) {
        StationVehicle* raw = v;
        auto id = std::make_shared<ns::radio::LogConfigId>(0);
        const std::string name = v->spec.name;
        const ns::radio::LogStatus s = v->logs->add(
            vars, period_ms, *id,
            [this, raw, id, name, done](const ns::radio::LogResult& added) {
                ctx_.post([this, raw, id, name, done, added] {
                    if (!added.ok()) {
                        if (done) {
                            done(name, "creating the log block: " + added.detail);
                        }
                        return;
                    }
                    raw->logs->start(*id, [this, name, done](const ns::radio::LogResult& sr) {
                        ctx_.post([name, done, sr] {
                            if (done) {
                                done(name, sr.ok() ? std::string() : "starting it: " + sr.detail);
                            }
                        });
                    });
                });
            },
            connect_.packetsTo(*raw));
        if (s != ns::radio::LogStatus::Ok) {
            return CommandResult::fail(
                stationMessage(MessageId::ExtraFailed, {name, ns::radio::toString(s)}));
        }
        extra_logs_[{owner, name}] = *id;
    }
    return {};
}

void CalibrationService::stopExtraTelemetry(const std::vector<std::string>& names,
                                            const std::string& owner) {
    for (auto it = extra_logs_.begin(); it != extra_logs_.end();) {
        const std::string& name = it->first.second;
        const bool wanted =
            it->first.first == owner &&
            (names.empty() || std::find(names.begin(), names.end(), name) != names.end());
        StationVehicle* v = wanted ? ctx_.find(name) : nullptr;
        if (v == nullptr) {
            ++it;
            continue;
        }
        if (v->logs) {
            v->logs->remove(it->second, [](const ns::radio::LogResult&) {});
        }
        it = extra_logs_.erase(it);
    }
}

std::vector<StationEngine::LogTocVariable> CalibrationService::logToc(
    const std::string& vehicle) const {
    std::vector<StationEngine::LogTocVariable> out;
    const StationVehicle* v = ctx_.find(vehicle);
    if (v == nullptr || !v->logs || !v->logs->toc()) {
        return out;
    }
    for (const auto& e : v->logs->toc()->entries()) {
        out.push_back({e.fullName(), e.type});
    }
    return out;
}

// --- marker calibration
// ---------------------------------------------------------------------------

CommandResult CalibrationService::setMarkerCalibration(const std::string& vehicle,
                                                       const ns::Quat& q_bm,
                                                       std::function<void(CommandResult)> done) {
    StationVehicle* v = ctx_.find(vehicle);
    if (v == nullptr) {
        return CommandResult::fail(stationMessage(MessageId::MarkerNoVehicle, {vehicle}));
    }
    if (!q_bm.coeffs().allFinite() || std::fabs(q_bm.norm() - 1.0f) > 1e-3f) {
        return CommandResult::fail(stationMessage(MessageId::MarkerNotUnit));
    }
    if (!v->is_radio) {
        return CommandResult::fail(stationMessage(MessageId::MarkerNotRadio, {vehicle}));
    }
    if (!ctx_.config.apply_marker_calibration) {
        return CommandResult::fail(stationMessage(MessageId::MarkerOff));
    }
    const ns::Quat q = q_bm.normalized();
    v->spec.q_bm = q;
    v->spec.has_marker_calibration = true;
    ctx_.poses.forwarder().setMarkerCalibration(v->spec.mocap_id, q);
    ctx_.event(v, stationMessage(MessageId::MarkerApplied));
    if (!v->progress.ready() || !v->params) {
        if (done) {
            const StationMessage note = stationMessage(MessageId::MarkerZeroedLater, {vehicle});
            done({true, englishText(note), note});
        }
        return {};
    }
    writeMarkerCalibrationParams(vehicle, std::move(done));
    return {};
}

void CalibrationService::writeMarkerCalibrationParams(const std::string& vehicle,
                                                      std::function<void(CommandResult)> done) {
    // Applied once: the vehicle's own q_bm and its ground level calibration off.
    const std::vector<std::pair<std::string, double>> writes = {{"calib.qbmRoll", 0.0},
                                                                {"calib.qbmPitch", 0.0},
                                                                {"calib.qbmYaw", 0.0},
                                                                {"calib.onGround", 0.0}};
    struct Pending {
        int left = 0;
        std::string failed;
    };
    auto pending = std::make_shared<Pending>();
    pending->left = static_cast<int>(writes.size());
    for (const auto& [name, value] : writes) {
        const std::string n = name;
        const CommandResult r = params_.setParam(
            vehicle, n, value, [pending, n, done, vehicle](const ns::radio::ParamResult& p) {
                if (!p.ok()) {
                    pending->failed += (pending->failed.empty() ? "" : ", ") + n;
                }
                if (--pending->left == 0 && done) {
                    done(pending->failed.empty()
                             ? CommandResult{}
                             : CommandResult::fail(stationMessage(MessageId::MarkerWriteFailedAgain,
                                                                  {vehicle, pending->failed})));
                }
            });
        if (!r.ok) {
            --pending->left;
            pending->failed += (pending->failed.empty() ? "" : ", ") + n;
        }
    }
    if (pending->left == 0 && done) {
        done(CommandResult::fail(
            stationMessage(MessageId::MarkerWriteFailed, {vehicle, pending->failed})));
    }
}

// --- the procedures' motion
// -----------------------------------------------------------------------

bool CalibrationService::insideMotionLimits(const Trajectory& tr, double t) const {
    for (double s = t; s <= tr.end() + 1e-9; s += kMotionCheckStep_s) {
        const PlannedPoint p = tr.sample(s);
        // Written so that a NaN fails too.
        if (!flight_.insideFlightBounds(p.p) || !(p.a.norm() <= kMaxAccel_m_s2) ||
            !(p.v.norm() <= kMaxSpeed_m_s)) {
            return false;
        }
    }
    return true;
}

std::optional<StationMessage> CalibrationService::motionRefusal(const PlannedPath& path,
                                                                const StationVehicle* v,
                                                                const Trajectory& tr,
                                                                double t) const {
    if (v == nullptr || !v->spec.enabled) {
        return stationMessage(MessageId::MotionNoVehicle, {path.vehicle});
    }
    if (path.trajectory.empty()) {
        return stationMessage(MessageId::MotionTwoPaths, {path.vehicle});
    }
    if (v->pilot.mode != PilotMode::Hovering && v->pilot.mode != PilotMode::Moving) {
        return stationMessage(MessageId::NotHovering, {path.vehicle}, {modeMessage(v->pilot.mode)});
    }
    if ((tr.sample(t).p - flight_.currentSetpoint(*v, t).p).norm() > kMaxJump_m) {
        return stationMessage(MessageId::MotionNotAtStart, {path.vehicle});
    }
    if (!insideMotionLimits(tr, t)) {
        return stationMessage(MessageId::MotionTooFast, {path.vehicle});
    }
    return std::nullopt;
}

CommandResult CalibrationService::flyCalibrationMotion(const std::vector<PlannedPath>& paths) {
    const double t = ctx_.seconds();
    std::vector<StationMessage> problems;
    std::map<StationVehicle*, Trajectory> plans;
    for (const PlannedPath& path : paths) {
        StationVehicle* v = ctx_.find(path.vehicle);
        if (v != nullptr && v->spec.enabled && plans.count(v)) {
            problems.push_back(stationMessage(MessageId::MotionTwoPaths, {path.vehicle}));
            continue;
        }
        // The same segments, starting now.
        Trajectory tr(t);
        for (const QuinticSegment& s : path.trajectory.segments()) {
            tr.append(s);
        }
        if (const auto why = motionRefusal(path, v, tr, t)) {
            problems.push_back(*why);
            continue;
        }
        plans[v] = tr;
    }
    if (!problems.empty()) {
        return CommandResult::fail(stationMessage(MessageId::MotionRefused, {}, problems));
    }
    std::vector<PlannedPath> all;
    for (auto& v : ctx_.vehicles) {
        if (!v->spec.enabled) {
            continue;
        }
        if (auto it = plans.find(v.get()); it != plans.end()) {
            all.push_back({v->spec.name, it->second});
        } else if (auto o = flight_.obstaclePath(*v, t)) {
            all.push_back({v->spec.name, std::move(*o)});
        }
    }
    if (const auto c = checkSeparation(all, ctx_.config.min_separation_m)) {
        return CommandResult::fail(
            stationMessage(MessageId::MotionRefused, {}, {conflictMessage(*c)}));
    }
    for (auto& [v, tr] : plans) {
        flight_.startPlan(*v, tr, t);
    }
    return {};
}

Roster CalibrationService::currentRoster() const {
    Roster r;
    for (const auto& v : ctx_.vehicles) {
        r.vehicles.push_back(v->spec);
    }
    return r;
}

// --- the mocap frame (the mocap thread)
// -----------------------------------------------------------

void CalibrationService::setFrameCorrection(const ns::Quat& q) {
    std::lock_guard lock(frame_mutex_);
    frame_correction_ = q.normalized();
    has_frame_correction_ = !frame_correction_.isApprox(ns::Quat::Identity(), 1e-7f);
}

ns::Quat CalibrationService::frameCorrection() const {
    std::lock_guard lock(frame_mutex_);
    return frame_correction_;
}

void CalibrationService::setMocapObserver(StationEngine::MocapObserver observer) {
    std::lock_guard lock(frame_mutex_);
    mocap_observer_ = std::move(observer);
}

MocapFrame CalibrationService::calibrateFrame(const MocapFrame& raw) {
    MocapFrame f = raw;
    StationEngine::MocapObserver observer;
    {
        std::lock_guard lock(frame_mutex_);
        if (has_frame_correction_) {
            for (RigidBodyPose& b : f.bodies) {
                b.position_m = frame_correction_ * b.position_m;
                b.q_mv = (frame_correction_ * b.q_mv).normalized();
            }
        }
        observer = mocap_observer_;
    }
    if (observer) {
        observer(f);
    }
    return f;
}

}  // namespace ns::station
