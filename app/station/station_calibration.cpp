// StationEngine's calibration hooks (declared in station_engine.hpp): extra telemetry for the
// procedures, the marker calibration taken over by the station, the mocap frame correction.
#include <algorithm>
#include <cmath>
#include <map>

#include "app/station/station_engine.hpp"
#include "app/station/station_internal.hpp"
#include "core/calib/marker_calibration.hpp"

namespace ns::station {

CommandResult StationEngine::startExtraTelemetry(const std::vector<std::string>& names,
                                                 const std::vector<std::string>& variables,
                                                 uint16_t period_ms, TelemetryStarted done) {
    std::vector<Vehicle*> vs;
    if (CommandResult r = select(names, vs); !r.ok) {
        return r;
    }
    if (variables.empty() || period_ms < 10) {
        return CommandResult::fail("extra telemetry: no variables, or a period below 10 ms");
    }
    for (Vehicle* v : vs) {
        if (!v->progress.ready() || !v->logs || !v->logs->toc()) {
            return CommandResult::fail("extra telemetry: " + v->spec.name + " is not connected");
        }
        for (const std::string& n : variables) {
            if (v->logs->toc()->find(n) == nullptr) {
                return CommandResult::fail("extra telemetry: " + v->spec.name + " has no " + n +
                                           " in its log TOC");
            }
        }
    }
    stopExtraTelemetry(names);
    std::vector<ns::radio::LogVariable> vars;
    for (const std::string& n : variables) {
        vars.push_back({n, std::nullopt});
    }
    for (Vehicle* v : vs) {
        Vehicle* raw = v;
        auto id = std::make_shared<ns::radio::LogConfigId>(0);
        const std::string name = v->spec.name;
        const ns::radio::LogStatus s = v->logs->add(
            vars, period_ms, *id,
            [this, raw, id, name, done](const ns::radio::LogResult& added) {
                post([this, raw, id, name, done, added] {
                    if (!added.ok()) {
                        if (done) {
                            done(name, "creating the log block: " + added.detail);
                        }
                        return;
                    }
                    raw->logs->start(*id, [this, name, done](const ns::radio::LogResult& sr) {
                        post([name, done, sr] {
                            if (done) {
                                done(name, sr.ok() ? std::string() : "starting it: " + sr.detail);
                            }
                        });
                    });
                });
            },
            [this, raw](const ns::radio::LogPacket& p) {
                const Nanos arrived = now();
                post([this, raw, p, arrived] { onLogPacket(*raw, p, arrived); });
            });
        if (s != ns::radio::LogStatus::Ok) {
            return CommandResult::fail("extra telemetry: " + name + ": " + ns::radio::toString(s));
        }
        extraLogs_[name] = *id;
    }
    return {};
}

void StationEngine::stopExtraTelemetry(const std::vector<std::string>& names) {
    for (auto it = extraLogs_.begin(); it != extraLogs_.end();) {
        const bool wanted =
            names.empty() || std::find(names.begin(), names.end(), it->first) != names.end();
        Vehicle* v = wanted ? find(it->first) : nullptr;
        if (v == nullptr) {
            ++it;
            continue;
        }
        if (v->logs) {
            v->logs->remove(it->second, [](const ns::radio::LogResult&) {});
        }
        it = extraLogs_.erase(it);
    }
}

CommandResult StationEngine::setMarkerCalibration(const std::string& vehicle, const ns::Quat& q_bm,
                                                  std::function<void(CommandResult)> done) {
    Vehicle* v = find(vehicle);
    if (v == nullptr) {
        return CommandResult::fail("marker calibration: no vehicle " + vehicle);
    }
    if (!q_bm.coeffs().allFinite() || std::fabs(q_bm.norm() - 1.0f) > 1e-3f) {
        return CommandResult::fail("marker calibration: not a unit quaternion");
    }
    if (!v->isRadio) {
        return CommandResult::fail("marker calibration: " + vehicle +
                                   " is not a radio vehicle; put the q_bm in the roster and "
                                   "restart the station");
    }
    if (!config_.applyMarkerCalibration) {
        return CommandResult::fail(
            "marker calibration: this station does not apply q_bm "
            "(StationConfig::applyMarkerCalibration is off)");
    }
    const ns::Quat q = q_bm.normalized();
    v->spec.q_bm = q;
    v->spec.hasMarkerCalibration = true;
    poses_->forwarder().setMarkerCalibration(v->spec.mocapId, q);
    event(v, "marker calibration applied by the station");

    // Applied once: the vehicle's own q_bm and its ground level calibration off.
    const std::vector<std::pair<std::string, double>> writes = {{"calib.qbmRoll", 0.0},
                                                                {"calib.qbmPitch", 0.0},
                                                                {"calib.qbmYaw", 0.0},
                                                                {"calib.onGround", 0.0}};
    if (!v->progress.ready() || !v->params) {
        if (done) {
            done({true, vehicle + " not connected: its calib.qbm* are zeroed at the next connect"});
        }
        return {};
    }
    struct Pending {
        int left = 0;
        std::string failed;
    };
    auto pending = std::make_shared<Pending>();
    pending->left = static_cast<int>(writes.size());
    for (const auto& [name, value] : writes) {
        const std::string n = name;
        const CommandResult r =
            setParam(vehicle, n, value, [pending, n, done, vehicle](const ns::radio::ParamResult& p) {
                if (!p.ok()) {
                    pending->failed += (pending->failed.empty() ? "" : ", ") + n;
                }
                if (--pending->left == 0 && done) {
                    done(pending->failed.empty()
                             ? CommandResult{}
                             : CommandResult::fail(vehicle + ": writing " + pending->failed +
                                                   " failed; the vehicle may apply q_bm again"));
                }
            });
        if (!r.ok) {
            --pending->left;
            pending->failed += (pending->failed.empty() ? "" : ", ") + n;
        }
    }
    if (pending->left == 0 && done) {
        done(CommandResult::fail(vehicle + ": writing " + pending->failed + " failed"));
    }
    return {};
}

CommandResult StationEngine::flyCalibrationMotion(const std::vector<PlannedPath>& paths) {
    // Sanity bounds for a procedure's own motion: well inside what the vehicles' attitude loop
    // follows (about 20° of tilt), yet beyond go-to's comfortable 1 m/s².
    constexpr double kMaxAccel_m_s2 = 3.5;
    constexpr double kMaxSpeed_m_s = 1.5;
    constexpr double kMaxJump_m = 0.02;
    const double t = seconds();
    std::vector<std::string> problems;
    std::map<Vehicle*, Trajectory> plans;
    for (const PlannedPath& path : paths) {
        Vehicle* v = find(path.vehicle);
        if (v == nullptr || !v->spec.enabled) {
            problems.push_back(path.vehicle + ": no such enabled vehicle");
            continue;
        }
        if (plans.count(v) || path.trajectory.empty()) {
            problems.push_back(path.vehicle + ": two paths, or an empty one");
            continue;
        }
        if (v->mode != PilotMode::Hovering && v->mode != PilotMode::Moving) {
            problems.push_back(path.vehicle + ": " + toString(v->mode) + ", not hovering");
            continue;
        }
        // The same segments, starting now.
        Trajectory tr(t);
        for (const Segment& s : path.trajectory.segments()) {
            tr.append(s);
        }
        if ((tr.sample(t).p - currentSetpoint(*v, t).p).norm() > kMaxJump_m) {
            problems.push_back(path.vehicle + ": the path does not start where it hovers");
            continue;
        }
        bool inside = true;
        for (double s = t; s <= tr.end() + 1e-9 && inside; s += 0.01) {
            const TrajectoryPoint p = tr.sample(s);
            inside = p.p.allFinite() && (p.p.array() >= config_.boundsMin_m.array()).all() &&
                     (p.p.array() <= config_.boundsMax_m.array()).all() &&
                     p.p.z() >= config_.minFlightHeight_m && p.a.norm() <= kMaxAccel_m_s2 &&
                     p.v.norm() <= kMaxSpeed_m_s;
        }
        if (!inside) {
            problems.push_back(path.vehicle + ": the path leaves the flight bounds or is too fast");
            continue;
        }
        plans[v] = tr;
    }
    if (!problems.empty()) {
        return CommandResult::fail("calibration motion refused: " + joinNames(problems));
    }
    std::vector<PlannedPath> all;
    for (auto& v : vehicles_) {
        if (!v->spec.enabled) {
            continue;
        }
        if (auto it = plans.find(v.get()); it != plans.end()) {
            all.push_back({v->spec.name, it->second});
        } else if (auto o = obstaclePath(*v, t)) {
            all.push_back({v->spec.name, std::move(*o)});
        }
    }
    if (const auto c = checkSeparation(all, config_.minSeparation_m)) {
        return CommandResult::fail("calibration motion refused: " + c->message());
    }
    for (auto& [v, tr] : plans) {
        startPlan(*v, tr, t);
    }
    return {};
}

Roster StationEngine::currentRoster() const {
    Roster r;
    for (const auto& v : vehicles_) {
        r.vehicles.push_back(v->spec);
    }
    return r;
}

void StationEngine::setFrameCorrection(const ns::Quat& q) {
    std::lock_guard lock(calibrationMutex_);
    frameCorrection_ = q.normalized();
    hasFrameCorrection_ = !frameCorrection_.isApprox(ns::Quat::Identity(), 1e-7f);
}

ns::Quat StationEngine::frameCorrection() const {
    std::lock_guard lock(calibrationMutex_);
    return frameCorrection_;
}

void StationEngine::setMocapObserver(MocapObserver observer) {
    std::lock_guard lock(calibrationMutex_);
    mocapObserver_ = std::move(observer);
}

MocapFrame StationEngine::calibrateFrame(const MocapFrame& raw) {
    MocapFrame f = raw;
    MocapObserver observer;
    {
        std::lock_guard lock(calibrationMutex_);
        if (hasFrameCorrection_) {
            for (RigidBodyPose& b : f.bodies) {
                b.position_m = frameCorrection_ * b.position_m;
                b.q_mv = (frameCorrection_ * b.q_mv).normalized();
            }
        }
        observer = mocapObserver_;
    }
    if (observer) {
        observer(f);
    }
    return f;
}

}  // namespace ns::station
