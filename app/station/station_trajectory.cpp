#include "app/station/station_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "app/station/station_flight.hpp"
#include "app/station/trajectory_generator.hpp"
#include "core/crtp/setpoint_generic.hpp"

namespace ns::station {

namespace {

// hlCommander.state of a vehicle flying an uploaded trajectory (firmware/services/commander.hpp).
constexpr int kHlTrajectory = 7;

std::string format(const char* fmt, double a, double b, double c, double d) {
    char buf[160];
    std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
    return buf;
}

PlannedPoint toPlanned(const ns::trajectory::Poly4dState& s, const ns::Vec3& offset_m) {
    PlannedPoint p;
    p.p = s.p + offset_m;
    p.v = s.v;
    p.a = s.a;
    p.yaw_rad = s.yaw_rad;
    p.yaw_rate_rad_s = s.yaw_rate_rad_s;
    return p;
}

// TooClose names both vehicles ("a and b").
bool concerns(const TrajectoryIssue& issue, const std::string& name) {
    if (issue.kind != TrajectoryIssueKind::TooClose) {
        return issue.vehicle == name;
    }
    const std::string::size_type cut = issue.vehicle.find(" and ");
    return cut != std::string::npos &&
           (issue.vehicle.substr(0, cut) == name || issue.vehicle.substr(cut + 5) == name);
}

std::string describeHeld(const TrajectoryGenerateSpec& s) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s %.2f m at %.2f m/s, %.2f m high", toString(s.shape),
                  s.size_m, s.peak_speed_m_s, s.height_m);
    return buf;
}

}  // namespace

Trajectory followPlan(const PolyTrajectory& flown, const ns::Vec3& offset_m, double t_s,
                      double step_s) {
    Trajectory plan(t_s);
    const double end_s = flown.duration_s();
    PlannedPoint from = toPlanned(flown.sample(0.0), offset_m);
    for (double a = 0.0; a < end_s - 1e-9;) {
        const double b = std::min(end_s, a + step_s);
        const PlannedPoint to = toPlanned(flown.sample(b), offset_m);
        plan.append(QuinticSegment::between(from, to, b - a));
        from = to;
        a = b;
    }
    // Past the end the vehicle's planner holds the last point, at rest: so does the plan.
    plan.append(QuinticSegment::hold(from.p, from.yaw_rad));
    return plan;
}

TrajectoryService::TrajectoryService(StationContext& context, FlightService& flight)
    : ctx_(context), flight_(flight) {}

// --- what the station holds ----------------------------------------------------------------------

CommandResult TrajectoryService::hold(PolyTrajectory trajectory, std::string source) {
    HeldTrajectory h;
    h.summary = summarizeTrajectory(trajectory);
    h.trajectory = std::move(trajectory);
    h.source = std::move(source);
    h.generation = ++generation_;
    held_ = std::move(h);
    ctx_.event(nullptr,
               stationMessage(MessageId::TrajectoryHeld,
                              {held_->source, std::to_string(held_->trajectory.pieces.size())}));
    return {};
}

CommandResult TrajectoryService::load(const std::filesystem::path& file) {
    TrajectoryLoad l = loadTrajectoryFile(file);
    if (!l.ok()) {
        return CommandResult::fail(stationMessage(MessageId::TrajectoryFileProblem,
                                                  {file.filename().string(), l.error->describe()}));
    }
    return hold(std::move(l.trajectory), file.filename().string());
}

CommandResult TrajectoryService::generate(const TrajectoryGenerateSpec& spec) {
    GeneratedTrajectory g;
    if (spec.shape == TrajectoryShape::Figure8) {
        Figure8Spec f;
        f.width_m = spec.size_m;
        f.height_m = spec.size_m / 2.0;
        f.peak_speed_m_s = spec.peak_speed_m_s;
        g = generateFigure8(f);
    } else {
        CircleSpec c;
        c.radius_m = spec.size_m / 2.0;
        c.speed_m_s = spec.peak_speed_m_s;
        g = generateCircle(c);
    }
    if (!g.trajectory) {
        return CommandResult::fail(
            stationMessage(MessageId::NoShape, {std::string(toString(spec.shape)), g.error}));
    }
    if (!(spec.height_m > 0.0)) {
        return CommandResult::fail(stationMessage(MessageId::TrajectoryBelowGround));
    }
    const ns::Vec3 up(0.0f, 0.0f, static_cast<float>(spec.height_m));
    return hold(shifted(*g.trajectory, up), describeHeld(spec));
}

void TrajectoryService::unload() {
    if (held_) {
        ctx_.event(nullptr, stationMessage(MessageId::TrajectoryUnloaded));
    }
    held_.reset();
}

// --- the check -----------------------------------------------------------------------------------

TrajectoryLimits TrajectoryService::limits() const {
    TrajectoryLimits l;
    l.volume_min_m = ctx_.config.bounds_min_m;
    l.volume_min_m.z() =
        std::max(l.volume_min_m.z(), static_cast<float>(ctx_.config.min_flight_height_m));
    l.volume_max_m = ctx_.config.bounds_max_m;
    l.max_speed_m_s = ctx_.config.trajectory_max_speed_m_s;
    l.max_accel_m_s2 = ctx_.config.trajectory_max_accel_m_s2;
    return l;
}

ns::Vec3 TrajectoryService::startPoint(const StationVehicle& v, const PolyTrajectory& flown,
                                       double t) const {
    if (flying(v.pilot.mode)) {
        return flight_.currentSetpoint(v, t).p;
    }
    // On the ground: where it would hover after a take-off to the trajectory's first height.
    ns::Vec3 p = ctx_.mocapPosition(v).value_or(v.spec.initial_position_m);
    p.z() = flown.sample(0.0).p.z();
    return p;
}

TrajectoryCheckReport TrajectoryService::check(
    const std::vector<std::string>& names, const TrajectoryFlightOptions& how,
    const std::map<std::string, ns::Vec3>& offsets) const {
    TrajectoryCheckReport report;
    std::vector<StationVehicle*> sel;
    if (!held_) {
        report.summary = "no trajectory loaded";
        return report;
    }
    if (const CommandResult r = ctx_.select(names, sel); !r.ok) {
        report.summary = r.message;
        return report;
    }
    if (!(how.time_scale > 0.0) || !std::isfinite(how.time_scale)) {
        report.summary = "the time scale must be a positive number";
        return report;
    }
    const PolyTrajectory flown = asFlown(held_->trajectory, how);
    const double t = ctx_.seconds();
    std::vector<TrajectoryVehicle> flyers;
    for (const StationVehicle* v : sel) {
        ns::Vec3 offset = ns::Vec3::Zero();
        if (const auto it = offsets.find(v->spec.name); it != offsets.end()) {
            offset = it->second;
        } else if (how.relative) {
            offset = startPoint(*v, flown, t) - flown.sample(0.0).p;
        }
        flyers.push_back({v->spec.name, offset, 0.0});
    }
    report.issues = checkTrajectoryLimits(flown, flyers, limits());
    for (TrajectoryIssue& i :
         checkTrajectorySeparation(flown, flyers, ctx_.config.min_separation_m)) {
        report.issues.push_back(std::move(i));
    }
    std::size_t failed = 0;
    for (const TrajectoryVehicle& f : flyers) {
        TrajectoryVehicleCheck c{f.name, f.offset_m, true, {}};
        for (const TrajectoryIssue& i : report.issues) {
            if (concerns(i, f.name)) {
                c.ok = false;
                c.reason += (c.reason.empty() ? "" : "; ") + i.message;
            }
        }
        failed += c.ok ? 0 : 1;
        report.vehicles.push_back(std::move(c));
    }
    report.ok = failed == 0;
    const TrajectorySummary s = summarizeTrajectory(flown);
    report.summary =
        format("%.1f s, %.2f x %.2f m, peak %.2f m/s: ", s.duration_s,
               static_cast<double>(s.max_m.x() - s.min_m.x()),
               static_cast<double>(s.max_m.y() - s.min_m.y()), s.peak_speed_m_s) +
        (report.ok ? "all " + std::to_string(flyers.size()) + " pass"
                   : std::to_string(failed) + " of " + std::to_string(flyers.size()) + " fail");
    return report;
}

// --- upload --------------------------------------------------------------------------------------

std::vector<StationMessage> TrajectoryService::uploadProblems(
    const std::vector<StationVehicle*>& sel) const {
    std::vector<StationMessage> problems;
    for (const StationVehicle* v : sel) {
        const auto it = uploads_.find(v);
        if (v->is_radio && v->link != ns::radio::LinkState::Connected) {
            problems.push_back(stationMessage(MessageId::NoLink, {v->spec.name}));
        } else if (!v->progress.ready()) {
            problems.push_back(
                stationMessage(MessageId::NotConnected, {v->spec.name}, {v->progress.message()}));
        } else if (it != uploads_.end() && it->second.phase == TrajectoryUploadPhase::Uploading) {
            problems.push_back(stationMessage(MessageId::UploadRunning, {v->spec.name}));
        } else if (v->pilot.mode == PilotMode::Trajectory) {
            problems.push_back(stationMessage(MessageId::FlyingTrajectory, {v->spec.name}));
        }
    }
    return problems;
}

CommandResult TrajectoryService::upload(const std::vector<std::string>& names, Progress progress,
                                        Uploaded done) {
    if (!held_) {
        return CommandResult::fail(stationMessage(MessageId::UploadNoTrajectory));
    }
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    if (const auto problems = uploadProblems(sel); !problems.empty()) {
        return CommandResult::fail(stationMessage(MessageId::UploadRefused, {}, problems));
    }
    for (StationVehicle* v : sel) {
        uploadTo(*v, progress, done);
    }
    ctx_.event(nullptr, stationMessage(MessageId::Uploading, {std::to_string(sel.size())}));
    return {};
}

void TrajectoryService::uploadTo(StationVehicle& v, const Progress& progress,
                                 const Uploaded& done) {
    TrajectoryVehicleUpload& u = uploads_[&v];
    u.vehicle = v.spec.name;
    u.phase = TrajectoryUploadPhase::Uploading;
    u.progress = 0.0;
    u.defined.reset();  // the memory is being overwritten
    u.error.clear();
    StationVehicle* raw = &v;
    const uint64_t generation = held_->generation;
    auto onProgress = [this, raw, progress](std::size_t written, std::size_t total) {
        const double f = total > 0 ? static_cast<double>(written) / static_cast<double>(total) : 1;
        ctx_.post([this, raw, progress, f] {
            uploads_[raw].progress = f;
            if (progress) {
                progress(raw->spec.name, f);
            }
        });
    };
    auto onDone = [this, raw, generation, done](const ns::radio::TrajectoryUploadResult& r) {
        ctx_.post([this, raw, generation, done, r] { onUploaded(*raw, generation, r, done); });
    };
    const ns::radio::TrajectoryUploadStatus s =
        v.uploader->upload({held_->trajectory.pieces, kTrajectoryId, 0}, onProgress, onDone);
    if (s != ns::radio::TrajectoryUploadStatus::Ok) {
        ns::radio::TrajectoryUploadResult r;
        r.status = s;
        r.message = std::string("the upload could not begin (") + ns::radio::toString(s) + ")";
        onDone(r);
    }
}

void TrajectoryService::onUploaded(StationVehicle& v, uint64_t generation,
                                   const ns::radio::TrajectoryUploadResult& r,
                                   const Uploaded& done) {
    TrajectoryVehicleUpload& u = uploads_[&v];
    if (r.ok()) {
        u.phase = TrajectoryUploadPhase::Defined;
        u.progress = 1.0;
        u.defined = generation;
        ctx_.event(&v, stationMessage(MessageId::Uploaded));
    } else {
        u.phase = TrajectoryUploadPhase::Failed;
        u.error = r.message.empty() ? ns::radio::toString(r.status) : r.message;
        ctx_.event(&v, stationMessage(MessageId::UploadFailed, {u.error}));
    }
    if (done) {
        done(v.spec.name,
             r.ok() ? CommandResult{}
                    : CommandResult::fail(stationMessage(MessageId::Verbatim, {u.error})));
    }
}

std::vector<TrajectoryVehicleUpload> TrajectoryService::uploads() const {
    std::vector<TrajectoryVehicleUpload> out;
    for (const auto& v : ctx_.vehicles) {
        const auto it = uploads_.find(v.get());
        TrajectoryVehicleUpload u = it != uploads_.end() ? it->second : TrajectoryVehicleUpload{};
        u.vehicle = v->spec.name;
        out.push_back(std::move(u));
    }
    return out;
}

void TrajectoryService::onLinkUp(StationVehicle& v) {
    if (const auto it = uploads_.find(&v); it != uploads_.end() && it->second.defined) {
        it->second = TrajectoryVehicleUpload{};
        it->second.vehicle = v.spec.name;
    }
}

// --- start ---------------------------------------------------------------------------------------

std::vector<StationMessage> TrajectoryService::startProblems(
    const std::vector<StationVehicle*>& sel) const {
    std::vector<StationMessage> problems;
    for (const StationVehicle* v : sel) {
        const auto it = uploads_.find(v);
        const bool defined = it != uploads_.end() && it->second.defined == held_->generation;
        if (v->is_radio && v->link != ns::radio::LinkState::Connected) {
            problems.push_back(stationMessage(MessageId::NoLink, {v->spec.name}));
        } else if (v->pilot.mode != PilotMode::Hovering) {
            problems.push_back(stationMessage(MessageId::NotHovering, {v->spec.name},
                                              {modeMessage(v->pilot.mode)}));
        } else if (!defined) {
            problems.push_back(stationMessage(MessageId::NotUploaded, {v->spec.name}));
        }
    }
    return problems;
}

CommandResult TrajectoryService::start(const std::vector<std::string>& names,
                                       const TrajectoryFlightOptions& how) {
    if (!held_) {
        return CommandResult::fail(stationMessage(MessageId::StartNoTrajectory));
    }
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    if (const auto problems = startProblems(sel); !problems.empty()) {
        return CommandResult::fail(stationMessage(MessageId::StartRefused, {}, problems));
    }
    std::vector<std::string> selected;
    for (const StationVehicle* v : sel) {
        selected.push_back(v->spec.name);
    }
    // Checked again from where they are now: that is where a relative start puts it.
    const TrajectoryCheckReport report = check(selected, how, {});
    if (!report.ok) {
        std::vector<std::string> why;
        for (const TrajectoryIssue& i : report.issues) {
            why.push_back(i.message);
        }
        return CommandResult::fail(stationMessage(MessageId::StartRefusedWhy,
                                                  {why.empty() ? report.summary : joinNames(why)}));
    }
    ns::crtp::HlStartTrajectory m;
    m.trajectory_id = kTrajectoryId;
    m.time_scale = static_cast<float>(how.time_scale);
    m.relative_position = how.relative;
    m.reversed = how.reversed;
    const PolyTrajectory flown = asFlown(held_->trajectory, how);
    const double t = ctx_.seconds();
    for (std::size_t i = 0; i < sel.size(); ++i) {
        handOver(*sel[i], flown, report.vehicles[i].offset_m, t);
    }
    const std::vector<std::size_t> lanes = broadcastLanes(sel);
    for (const std::size_t lane : lanes) {
        ctx_.radio->scheduler(lane).startTrajectoryAll(m);
    }
    for (StationVehicle* v : sel) {
        if (!v->is_radio ||
            std::find(lanes.begin(), lanes.end(), v->ref.scheduler) == lanes.end()) {
            startUnicast(*v, m);
        }
    }
    ctx_.event(nullptr, stationMessage(lanes.empty() ? MessageId::TrajectoryStarted
                                                     : MessageId::TrajectoryStartedBroadcast,
                                       {joinNames(selected)}));
    return {};
}

std::vector<std::size_t> TrajectoryService::broadcastLanes(
    const std::vector<StationVehicle*>& sel) const {
    // As the take-off (station_flight.cpp): one broadcast where the whole channel flies it.
    std::vector<std::size_t> lanes;
    if (!ctx_.radio) {
        return lanes;
    }
    const std::set<const StationVehicle*> chosen(sel.begin(), sel.end());
    for (std::size_t s = 0; s < ctx_.radio->schedulerCount(); ++s) {
        std::size_t on_lane = 0, picked = 0;
        for (const auto& v : ctx_.vehicles) {
            if (v->spec.enabled && v->is_radio && v->ref.scheduler == s) {
                ++on_lane;
                picked += chosen.count(v.get());
            }
        }
        if (on_lane > 0 && picked == on_lane) {
            lanes.push_back(s);
        }
    }
    return lanes;
}

void TrajectoryService::handOver(StationVehicle& v, const PolyTrajectory& flown,
                                 const ns::Vec3& offset_m, double t) {
    // Stop streaming and give the vehicle back to its high-level commander. In the setpoint
    // slot, so the notify-stop replaces a full-state setpoint not sent yet instead of following
    // it (docs/protocol.md, "Low-level latch").
    const ns::crtp::Packet stop = ns::crtp::encodeNotifySetpointStop(0);
    if (v.is_radio) {
        ctx_.radio->submitSetpoint(v.ref, stop);
    } else {
        v.connection->send(stop, ns::radio::Priority::High);
    }
    v.streaming = false;
    v.plan = followPlan(flown, offset_m, t);
    v.pilot = enterMode(v.pilot, PilotMode::Trajectory, t);
    flights_[&v] = Flight{t, false};
}

void TrajectoryService::startUnicast(StationVehicle& v, const ns::crtp::HlStartTrajectory& m) {
    StationVehicle* raw = &v;
    auto done = [this, raw](const ns::radio::TrajectoryUploadResult& r) {
        ctx_.post([this, raw, r] {
            if (r.ok()) {
                flights_[raw].confirmed = true;
            } else if (raw->pilot.mode == PilotMode::Trajectory) {
                abandon(*raw, r.message.empty() ? ns::radio::toString(r.status) : r.message);
            }
        });
    };
    if (v.uploader->start(m, done) != ns::radio::TrajectoryUploadStatus::Ok) {
        abandon(v, "its uploader is busy");
    }
}

void TrajectoryService::advance(StationVehicle& v, double t) {
    const auto it = flights_.find(&v);
    if (it == flights_.end() || v.pilot.mode != PilotMode::Trajectory || it->second.confirmed) {
        return;
    }
    // Only what the vehicle said after the start counts.
    const auto s = v.latest.find("hlCommander.state");
    if (s != v.latest.end() && s->second.station_s > it->second.start_s) {
        if (static_cast<int>(s->second.value) == kHlTrajectory) {
            it->second.confirmed = true;
            return;
        }
    }
    if (t - it->second.start_s > kConfirm_s && s != v.latest.end()) {
        abandon(v, "its planner does not fly it (hlCommander.state " +
                       std::to_string(static_cast<int>(s->second.value)) + ")");
    }
}

void TrajectoryService::abandon(StationVehicle& v, const std::string& why) {
    // It did not start: it still holds where the trajectory begins, and the station streams
    // that point again before the vehicle's watchdog acts on the silence.
    const PlannedPoint at = v.plan.sample(v.plan.start());
    const double t = ctx_.seconds();
    v.plan = Trajectory(t);
    v.plan.append(QuinticSegment::hold(at.p, at.yaw_rad));
    v.pilot = enterMode(v.pilot, PilotMode::Hovering, t);
    flights_.erase(&v);
    ctx_.event(&v, stationMessage(MessageId::TrajectoryNotStarted, {why}));
}

}  // namespace ns::station
