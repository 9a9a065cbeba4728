#include "app/station/calibration_procedure.hpp"

#include <algorithm>
#include <cmath>

#include "app/station/calibration_store.hpp"
#include "core/calib/frame_alignment.hpp"
#include "core/calib/marker_calibration.hpp"
#include "core/math/quaternion.hpp"

namespace station {

namespace {

constexpr double kPi = 3.14159265358979;
constexpr double kRadToDeg = 180.0 / kPi;

double angleDeg(const ns::Quat& q) {
    return static_cast<double>(ns::quatToRotationVector(q.normalized()).norm()) * kRadToDeg;
}

// The motion: offsets from the hover point (m) and yaw from the start heading (rad). Moves along
// x and y at two headings tilt the body about both of its horizontal axes (they fix q_bm's yaw);
// the yaw turns fix its roll and pitch. It ends half a turn from the start heading, which the
// frame alignment needs.
struct Leg {
    float dx, dy, dyaw;
};
std::vector<Leg> legsFor(const CalibrationOptions& o) {
    const float d = o.excursion_m;
    const float q = static_cast<float>(kPi / 2.0);
    if (!o.marker) {
        return {{0, 0, q}, {0, 0, 2 * q}};
    }
    return {{0, 0, q},     {d, 0, q},     {0, 0, q},     {0, d, q},     {0, 0, q}, {0, 0, 2 * q},
            {d, 0, 2 * q}, {0, 0, 2 * q}, {0, d, 2 * q}, {0, 0, 2 * q}, {0, 0, q}, {0, 0, 2 * q}};
}

const char* const kImuVars[6] = {"acc.x", "acc.y", "acc.z", "gyro.x", "gyro.y", "gyro.z"};

}  // namespace

const std::vector<std::string>& calibrationTelemetryVariables() {
    static const std::vector<std::string> v(std::begin(kImuVars), std::end(kImuVars));
    return v;
}

const char* toString(CalibrationStage s) {
    switch (s) {
        case CalibrationStage::Idle:
            return "idle";
        case CalibrationStage::StartingTelemetry:
            return "starting telemetry";
        case CalibrationStage::StillBefore:
            return "still (first heading)";
        case CalibrationStage::TakingOff:
            return "taking off";
        case CalibrationStage::Motion:
            return "motion";
        case CalibrationStage::Landing:
            return "landing";
        case CalibrationStage::Settling:
            return "settling";
        case CalibrationStage::StillAfter:
            return "still (second heading)";
        case CalibrationStage::Result:
            return "result";
        case CalibrationStage::Applying:
            return "applying";
        case CalibrationStage::Done:
            return "done";
        case CalibrationStage::Cancelled:
            return "cancelled";
        case CalibrationStage::Failed:
            return "failed";
    }
    return "?";
}

bool CalibrationReport::anythingToApply() const {
    return frame.valid || std::any_of(vehicles.begin(), vehicles.end(),
                                      [](const VehicleCalibrationResult& v) { return v.valid; });
}

CalibrationProcedure::CalibrationProcedure(StationEngine& engine, CalibrationOptions options)
    : engine_(engine), options_(std::move(options)) {}

CalibrationProcedure::~CalibrationProcedure() {
    engine_.setMocapObserver({});
    if (subscribed_) {
        engine_.telemetry().unsubscribe(token_);
    }
    std::vector<std::string> names;
    for (const Track& t : tracks_) {
        names.push_back(t.name);
    }
    if (!names.empty()) {
        engine_.stopExtraTelemetry(names);
    }
}

double CalibrationProcedure::seconds() const {
    return std::chrono::duration<double>(engine_.now()).count();
}

CommandResult CalibrationProcedure::start() {
    if (stage_ != CalibrationStage::Idle) {
        return CommandResult::fail("calibration: already started");
    }
    if (!options_.marker && !options_.frame) {
        return CommandResult::fail("calibration: nothing to calibrate");
    }
    const Roster roster = engine_.currentRoster();
    const auto all = engine_.status();
    std::vector<std::string> names = options_.vehicles;
    if (names.empty()) {
        for (const auto& s : all) {
            if (s.enabled) {
                names.push_back(s.name);
            }
        }
    }
    if (names.empty()) {
        return CommandResult::fail("calibration: no vehicles");
    }
    if (static_cast<int>(names.size()) > ns::FrameAlignment::kMaxVehicles) {
        return CommandResult::fail("calibration: at most 32 vehicles at a time");
    }
    std::vector<Track> tracks;
    for (const std::string& n : names) {
        const auto it = std::find_if(all.begin(), all.end(), [&](auto& s) { return s.name == n; });
        const VehicleSpec* spec = roster.find(n);
        if (it == all.end() || spec == nullptr || !it->enabled) {
            return CommandResult::fail("calibration: no enabled vehicle " + n);
        }
        if (!it->connect.ready()) {
            return CommandResult::fail("calibration: " + n + " is not connected");
        }
        if (it->mode != PilotMode::Grounded) {
            return CommandResult::fail("calibration: " + n + " must be on the ground (it is " +
                                       toString(it->mode) + ")");
        }
        if (!it->hasPose || it->mocapLost) {
            return CommandResult::fail("calibration: the motion capture does not see " + n);
        }
        Track t;
        t.name = n;
        t.index = it->index;
        t.body = spec->mocapId;
        tracks.push_back(std::move(t));
    }
    tracks_ = std::move(tracks);
    token_ =
        engine_.telemetry().subscribe([this](const TelemetryHub::Batch& b) { onTelemetry(b); });
    subscribed_ = true;
    std::weak_ptr<MocapInbox> weak = inbox_;
    engine_.setMocapObserver([weak](const MocapFrame& f) {
        if (auto in = weak.lock()) {
            std::lock_guard lock(in->mutex);
            in->frames.emplace_back(std::chrono::duration<double>(f.received).count(), f);
            ++in->count;
        }
    });
    const CommandResult r = engine_.startExtraTelemetry(
        names, calibrationTelemetryVariables(), options_.telemetryPeriod_ms,
        [this](const std::string& vehicle, std::string error) {
            if (!error.empty()) {
                fail("telemetry for " + vehicle + ": " + error);
                return;
            }
            for (Track& t : tracks_) {
                if (t.name == vehicle) {
                    t.telemetryStarted = true;
                }
            }
        });
    if (!r.ok) {
        fail(r.message);
        return r;
    }
    enter(CalibrationStage::StartingTelemetry);
    return {};
}

void CalibrationProcedure::enter(CalibrationStage s) {
    stage_ = s;
    stageStart_s_ = seconds();
    std::lock_guard lock(stateMutex_);
    progress_.stage = s;
    progress_.stageFraction = 0.0;
    progress_.detail = toString(s);
}

void CalibrationProcedure::fail(const std::string& why) {
    if (stage_ == CalibrationStage::Failed || stage_ == CalibrationStage::Cancelled ||
        stage_ == CalibrationStage::Done) {
        return;
    }
    error_ = why;
    landAndDetach();
    enter(CalibrationStage::Failed);
    std::lock_guard lock(stateMutex_);
    progress_.error = why;
}

// Ends the procedure's hold on the vehicles: whatever it took off lands, and mocap frames stop
// coming to it.
void CalibrationProcedure::landAndDetach() {
    if (flew_) {
        std::vector<std::string> names;
        for (const Track& t : tracks_) {
            names.push_back(t.name);
        }
        engine_.land(names);
    }
    engine_.setMocapObserver({});
}

void CalibrationProcedure::cancel() {
    if (finished()) {
        return;
    }
    landAndDetach();
    enter(CalibrationStage::Cancelled);
}

bool CalibrationProcedure::finished() const {
    return stage_ == CalibrationStage::Done || stage_ == CalibrationStage::Cancelled ||
           stage_ == CalibrationStage::Failed;
}

CalibrationProgress CalibrationProcedure::progress() const {
    std::lock_guard lock(stateMutex_);
    return progress_;
}

std::optional<CalibrationReport> CalibrationProcedure::report() const {
    std::lock_guard lock(stateMutex_);
    return report_;
}

void CalibrationProcedure::onTelemetry(const TelemetryHub::Batch& batch) {
    for (const TelemetrySample& s : batch) {
        Track* t = nullptr;
        for (Track& c : tracks_) {
            if (c.index == s.vehicle) {
                t = &c;
            }
        }
        if (t == nullptr) {
            continue;
        }
        int k = -1;
        for (int i = 0; i < 6; ++i) {
            if (s.variable == kImuVars[i]) {
                k = i;
            }
        }
        if (k < 0) {
            continue;
        }
        Partial& p = t->partial[s.vehicleTime_ms];
        p.t_s = s.stationTime_s;
        p.v[k] = s.value;
        p.mask |= 1u << k;
        if (p.mask == 0x3Fu) {
            ImuSample m;
            m.t_s = p.t_s;
            m.acc = ns::Vec3(static_cast<float>(p.v[0]), static_cast<float>(p.v[1]),
                             static_cast<float>(p.v[2]));
            m.gyro = ns::Vec3(static_cast<float>(p.v[3]), static_cast<float>(p.v[4]),
                              static_cast<float>(p.v[5]));
            if (m.acc.allFinite() && m.gyro.allFinite() &&
                (t->imu.empty() || m.t_s > t->imu.back().t_s)) {
                t->imu.push_back(m);
            }
            t->partial.erase(s.vehicleTime_ms);
        }
        // Incomplete samples older than a second will not complete (a lost packet half).
        while (!t->partial.empty() && t->partial.begin()->first + 1000 < s.vehicleTime_ms) {
            t->partial.erase(t->partial.begin());
        }
    }
}

void CalibrationProcedure::drainMocap() {
    std::vector<std::pair<double, MocapFrame>> frames;
    std::size_t count = 0;
    {
        std::lock_guard lock(inbox_->mutex);
        frames.swap(inbox_->frames);
        count = inbox_->count;
    }
    for (const auto& [t_s, f] : frames) {
        for (Track& t : tracks_) {
            const RigidBodyPose* b = f.find(t.body);
            if (b != nullptr && b->tracked && (t.poses.empty() || t_s > t.poses.back().t_s)) {
                t.poses.push_back({t_s, b->q_mv});
            }
        }
    }
    std::size_t imu = 0;
    for (const Track& t : tracks_) {
        imu += t.imu.size();
    }
    std::lock_guard lock(stateMutex_);
    progress_.mocapFrames = count;
    progress_.imuSamples = imu;
}

std::optional<ns::Quat> CalibrationProcedure::poseAt(const Track& t, double t_s) const {
    const auto& p = t.poses;
    const auto it = std::lower_bound(p.begin(), p.end(), t_s,
                                     [](const PoseAt& a, double v) { return a.t_s < v; });
    if (it == p.begin() || it == p.end()) {
        return std::nullopt;
    }
    const PoseAt& b = *it;
    const PoseAt& a = *(it - 1);
    if (b.t_s - a.t_s > 0.05) {
        return std::nullopt;  // a gap in the tracking: no pose to trust here
    }
    const float u = static_cast<float>((t_s - a.t_s) / (b.t_s - a.t_s));
    return a.q_mv.slerp(u, b.q_mv).normalized();
}

bool CalibrationProcedure::allModes(PilotMode m) const {
    for (const Track& t : tracks_) {
        const auto s = engine_.status(t.name);
        if (!s || s->mode != m) {
            return false;
        }
    }
    return true;
}

bool CalibrationProcedure::commandLeg() {
    const std::vector<Leg> legs = legsFor(options_);
    if (leg_ >= legs.size()) {
        return false;
    }
    const Leg& l = legs[leg_];
    std::vector<GoToTarget> targets;
    for (const Track& t : tracks_) {
        targets.push_back({t.name, t.home + ns::Vec3(l.dx, l.dy, 0.0f),
                           static_cast<float>(std::remainder(
                               static_cast<double>(t.yaw0_rad + l.dyaw), 2.0 * kPi))});
    }
    const CommandResult r = engine_.goTo(targets);
    if (!r.ok) {
        fail("motion: " + r.message);
        return false;
    }
    ++leg_;
    legSent_s_ = seconds();
    return true;
}

void CalibrationProcedure::tick() {
    if (finished() || stage_ == CalibrationStage::Idle) {
        return;
    }
    drainMocap();
    const double now = seconds();
    const double in_stage = now - stageStart_s_;
    std::vector<std::string> names;
    for (const Track& t : tracks_) {
        names.push_back(t.name);
    }
    for (const Track& t : tracks_) {
        const auto s = engine_.status(t.name);
        if (s && (s->link == radio::LinkState::Lost || s->mode == PilotMode::Stopped ||
                  s->mode == PilotMode::LinkLost)) {
            fail(t.name + ": " + (s->mode == PilotMode::Stopped ? "stopped" : "link lost"));
            return;
        }
    }
    const bool timed = stage_ == CalibrationStage::StillBefore ||
                       stage_ == CalibrationStage::StillAfter ||
                       stage_ == CalibrationStage::Settling;
    if (!timed && stage_ != CalibrationStage::Result && stage_ != CalibrationStage::Applying &&
        stage_ != CalibrationStage::Motion && in_stage > options_.stageTimeout_s) {
        fail(std::string("timed out: ") + toString(stage_));
        return;
    }
    double fraction = 0.0;
    switch (stage_) {
        case CalibrationStage::StartingTelemetry: {
            const bool ready = std::all_of(tracks_.begin(), tracks_.end(), [](const Track& t) {
                return t.telemetryStarted && t.imu.size() >= 20 && t.poses.size() >= 20;
            });
            if (ready) {
                enter(CalibrationStage::StillBefore);
                stillBefore_.begin_s = seconds();
            }
            break;
        }
        case CalibrationStage::StillBefore:
            fraction = in_stage / options_.still_s;
            if (in_stage >= options_.still_s) {
                stillBefore_.end_s = now;
                const CommandResult r = engine_.takeoff(names, options_.height_m);
                if (!r.ok) {
                    fail("take-off: " + r.message);
                    return;
                }
                flew_ = true;
                enter(CalibrationStage::TakingOff);
            }
            break;
        case CalibrationStage::TakingOff:
            if (allModes(PilotMode::Hovering)) {
                for (Track& t : tracks_) {
                    const auto s = engine_.status(t.name);
                    t.home = s->setpoint.p;
                    t.yaw0_rad = s->setpoint.yaw_rad;
                }
                enter(CalibrationStage::Motion);
                motion_.begin_s = seconds();
                leg_ = 0;
                commandLeg();
            }
            break;
        case CalibrationStage::Motion: {
            const std::size_t n = legsFor(options_).size();
            fraction = static_cast<double>(leg_) / static_cast<double>(n);
            if (now - legSent_s_ > options_.stageTimeout_s) {
                fail("timed out: motion");
                return;
            }
            if (options_.marker && now - lastLive_s_ >= 1.0) {
                lastLive_s_ = now;
                motion_.end_s = now;
                std::optional<double> worst;
                for (const Track& t : tracks_) {
                    const VehicleCalibrationResult r = estimateMarker(t, nullptr);
                    if (r.pairs > 0) {
                        worst = std::max(worst.value_or(0.0), r.residual_deg);
                    }
                }
                liveResidual_deg_ = worst;
            }
            if (now - legSent_s_ >= 0.5 && allModes(PilotMode::Hovering)) {
                if (leg_ >= n) {
                    motion_.end_s = now;
                    const CommandResult r = engine_.land(names);
                    if (!r.ok) {
                        fail("landing: " + r.message);
                        return;
                    }
                    enter(CalibrationStage::Landing);
                } else if (!commandLeg()) {
                    return;
                }
            }
            break;
        }
        case CalibrationStage::Landing: {
            bool down = allModes(PilotMode::Grounded);
            for (const Track& t : tracks_) {
                const auto s = engine_.status(t.name);
                down = down && s && s->flightState &&
                       (*s->flightState == ns::FlightState::Landed ||
                        *s->flightState == ns::FlightState::Idle);
            }
            if (down) {
                flew_ = false;
                enter(CalibrationStage::Settling);
            }
            break;
        }
        case CalibrationStage::Settling:
            fraction = in_stage / options_.settle_s;
            if (in_stage >= options_.settle_s) {
                enter(CalibrationStage::StillAfter);
                stillAfter_.begin_s = seconds();
            }
            break;
        case CalibrationStage::StillAfter:
            fraction = in_stage / options_.still_s;
            if (in_stage >= options_.still_s) {
                stillAfter_.end_s = now;
                engine_.stopExtraTelemetry(names);
                engine_.setMocapObserver({});
                CalibrationReport r = estimate();
                enter(CalibrationStage::Result);
                std::lock_guard lock(stateMutex_);
                report_ = std::move(r);
            }
            break;
        default:
            break;
    }
    static const double kWeights[] = {0, 0.02, 0.15, 0.08, 0.45, 0.08, 0.05, 0.15, 0.02};
    double overall = 0.0;
    const int si = static_cast<int>(stage_);
    for (int i = 1; i < si && i < 9; ++i) {
        overall += kWeights[i];
    }
    if (si < 9) {
        overall += kWeights[si] * std::clamp(fraction, 0.0, 1.0);
    } else {
        overall = 1.0;
    }
    std::lock_guard lock(stateMutex_);
    progress_.stageFraction = std::clamp(fraction, 0.0, 1.0);
    progress_.overall = std::clamp(overall, 0.0, 1.0);
    progress_.liveResidual_deg = liveResidual_deg_;
}

VehicleCalibrationResult CalibrationProcedure::estimateMarker(const Track& t,
                                                              ns::Quat* q_bm_used) const {
    VehicleCalibrationResult out;
    out.vehicle = t.name;
    const Roster roster = engine_.currentRoster();
    if (const VehicleSpec* spec = roster.find(t.name); spec && spec->hasMarkerCalibration) {
        out.hadPrevious = true;
        out.previous_q_bm = spec->q_bm;
    }
    ns::MarkerCalibration still;
    auto inside = [](const Interval& i, double s) { return s >= i.begin_s && s <= i.end_s; };
    for (const ImuSample& m : t.imu) {
        if (inside(stillBefore_, m.t_s) || inside(stillAfter_, m.t_s)) {
            if (const auto q = poseAt(t, m.t_s)) {
                still.addStill(m.acc, m.gyro, *q);
            }
        }
    }
    const ns::Vec3 bias = still.gyroBias_rad_s();
    // Motion samples, in order.
    std::vector<const ImuSample*> motion;
    for (const ImuSample& m : t.imu) {
        if (inside(motion_, m.t_s)) {
            motion.push_back(&m);
        }
    }
    // Windows anchored at one sample: the gyro integrated from the anchor (trapezoid), paired
    // with the marker's rotation from the anchor every pairStep_s. Long windows see whole tilt
    // excursions (several degrees) against the mocap's noise, which is what fixes q_bm's yaw.
    struct Window {
        ns::Quat anchor = ns::Quat::Identity();            // marker attitude at the anchor
        std::vector<std::pair<ns::Quat, ns::Quat>> pairs;  // (Δq_B, q_mv at the pair's end)
    };
    auto windowsAt = [&](double lag) {
        std::vector<Window> ws;
        std::size_t anchor = 0;
        while (anchor + 1 < motion.size()) {
            const auto q0 = poseAt(t, motion[anchor]->t_s + lag);
            Window w;
            ns::Quat dq = ns::Quat::Identity();
            double next_pair = motion[anchor]->t_s + options_.pairStep_s;
            std::size_t i = anchor;
            while (i + 1 < motion.size() &&
                   motion[i + 1]->t_s - motion[anchor]->t_s <= options_.window_s) {
                const ImuSample& a = *motion[i];
                const ImuSample& b = *motion[i + 1];
                const float dt = static_cast<float>(b.t_s - a.t_s);
                if (dt > 0.05f) {
                    break;  // a gap in the telemetry: start a new window
                }
                dq = ns::integrateBodyRate(dq, 0.5f * (a.gyro + b.gyro) - bias, dt);
                ++i;
                if (q0 && b.t_s >= next_pair) {
                    next_pair += options_.pairStep_s;
                    if (const auto q1 = poseAt(t, b.t_s + lag)) {
                        w.pairs.emplace_back(dq, *q1);
                    }
                }
            }
            if (q0 && !w.pairs.empty()) {
                w.anchor = *q0;
                ws.push_back(std::move(w));
            }
            anchor = i > anchor ? i : anchor + 1;
        }
        return ws;
    };
    auto fit = [&](const std::vector<Window>& ws) {
        ns::MarkerCalibration c = still;
        c.config.max_rotation_rad = ns::degToRad(static_cast<float>(options_.maxPairRotation_deg));
        for (const Window& w : ws) {
            for (const auto& [dq, q1] : w.pairs) {
                c.addRotation(ns::quatToRotationVector(dq), w.anchor, q1);
            }
        }
        return c.estimate();
    };
    // One mocap frame as the anchor would put its noise into every pair of the window. With a
    // q_bm estimate, every frame of the window says where the anchor was (q_mv(t) turned back
    // by the gyro's rotation seen through q_bm): their average replaces the single frame, and
    // the fit is repeated (alternating least squares, two rounds suffice).
    auto refineAnchors = [](std::vector<Window>& ws, const ns::Quat& q_bm) {
        for (Window& w : ws) {
            ns::Vec4 sum = w.anchor.coeffs();
            for (const auto& [dq, q1] : w.pairs) {
                ns::Quat a = (q1 * (q_bm * dq * q_bm.conjugate()).conjugate()).normalized();
                if (a.coeffs().dot(w.anchor.coeffs()) < 0.0f) {
                    a.coeffs() = -a.coeffs();
                }
                sum += a.coeffs();
            }
            ns::Quat mean;
            mean.coeffs() = sum.normalized();
            w.anchor = mean;
        }
    };
    ns::MarkerCalibrationResult best;
    double best_lag = 0.0;
    bool have = false;
    const int steps = static_cast<int>(std::ceil(options_.maxLag_s / 0.002));
    for (int k = -steps; k <= steps && !motion.empty(); ++k) {
        const double lag = 0.002 * k;
        const ns::MarkerCalibrationResult r = fit(windowsAt(lag));
        if (r.fit.pairs >= still.config.min_pairs &&
            (!have || r.fit.residual_rad < best.fit.residual_rad)) {
            best = r;
            best_lag = lag;
            have = true;
        }
    }
    if (have) {
        std::vector<Window> ws = windowsAt(best_lag);
        for (int round = 0; round < options_.anchorRounds; ++round) {
            refineAnchors(ws, best.q_bm);
            best = fit(ws);
        }
    }
    out.stillSamples = still.stillSamples();
    if (!have) {
        out.problem = "too little motion in the data";
        out.pairs = best.fit.pairs;
        return out;
    }
    out.valid = best.valid;
    out.q_bm = best.q_bm;
    out.pairs = best.fit.pairs;
    out.residual_deg = static_cast<double>(best.fit.residual_rad) * kRadToDeg;
    out.confidence_deg = static_cast<double>(best.fit.worstSigma_rad()) * kRadToDeg;
    out.sigmaRoll_deg = static_cast<double>(best.fit.sigma_rad.x()) * kRadToDeg;
    out.sigmaPitch_deg = static_cast<double>(best.fit.sigma_rad.y()) * kRadToDeg;
    out.sigmaYaw_deg = static_cast<double>(best.fit.sigma_rad.z()) * kRadToDeg;
    out.lag_ms = best_lag * 1e3;
    out.gravityDisagreement_deg = static_cast<double>(best.gravityDisagreement_rad) * kRadToDeg;
    out.angle_deg = angleDeg(out.q_bm);
    out.change_deg = angleDeg(out.previous_q_bm.conjugate() * out.q_bm);
    if (!out.valid) {
        out.problem = best.stillSamples < still.config.min_still_samples
                          ? "too few still samples"
                          : (best.fit.residual_rad > still.config.max_residual_rad
                                 ? "the residual is too large (did the vehicle touch something?)"
                                 : "the motion did not excite every axis well enough");
    }
    if (q_bm_used) {
        *q_bm_used =
            out.valid ? out.q_bm : (out.hadPrevious ? out.previous_q_bm : ns::Quat::Identity());
    }
    return out;
}

CalibrationReport CalibrationProcedure::estimate() const {
    CalibrationReport rep;
    ns::FrameAlignment fa;
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
        const Track& t = tracks_[j];
        ns::Quat q_bm = ns::Quat::Identity();
        VehicleCalibrationResult v;
        if (options_.marker) {
            v = estimateMarker(t, &q_bm);
        } else {
            v.vehicle = t.name;
            const Roster roster = engine_.currentRoster();
            if (const VehicleSpec* s = roster.find(t.name); s && s->hasMarkerCalibration) {
                q_bm = s->q_bm;
                v.hadPrevious = true;
                v.previous_q_bm = s->q_bm;
            }
            v.problem = "not estimated";
        }
        if (options_.frame) {
            for (const ImuSample& m : t.imu) {
                const bool still = (m.t_s >= stillBefore_.begin_s && m.t_s <= stillBefore_.end_s) ||
                                   (m.t_s >= stillAfter_.begin_s && m.t_s <= stillAfter_.end_s);
                if (still) {
                    if (const auto q = poseAt(t, m.t_s)) {
                        fa.addSample(static_cast<int>(j), m.acc,
                                     ns::applyMarkerCalibration(*q, q_bm));
                    }
                }
            }
        }
        rep.vehicles.push_back(std::move(v));
    }
    if (options_.frame) {
        const ns::FrameAlignmentResult r = fa.estimate();
        FrameAlignmentReport& f = rep.frame;
        f.estimated = true;
        f.valid = r.valid;
        f.previous = engine_.frameCorrection();
        f.q_correction = (r.q_correction * f.previous).normalized();
        f.tilt_deg = static_cast<double>(r.tilt_rad) * kRadToDeg;
        f.residual_deg = static_cast<double>(r.residual_rad) * kRadToDeg;
        f.confidence_deg = static_cast<double>(r.worstSigma_rad()) * kRadToDeg;
        f.observability = r.observability;
        f.vehicles = r.vehicles;
        f.samples = r.samples;
        if (!r.valid) {
            f.problem = r.observability < fa.config.min_observability
                            ? "the vehicles did not rest at two headings"
                            : (r.samples < fa.config.min_samples ? "too few still samples"
                                                                 : "too uncertain");
        }
        for (std::size_t j = 0; j < rep.vehicles.size(); ++j) {
            rep.vehicles[j].accelBodyTerm_m_s2 = fa.bodyTerm_m_s2(static_cast<int>(j));
        }
    }
    return rep;
}

CommandResult CalibrationProcedure::accept(std::function<void(CommandResult)> done) {
    if (stage_ != CalibrationStage::Result || !report_) {
        return CommandResult::fail("calibration: no result to accept");
    }
    const CalibrationReport rep = *report_;
    if (!rep.anythingToApply()) {
        return CommandResult::fail("calibration: nothing valid to apply");
    }
    enter(CalibrationStage::Applying);
    struct Pending {
        int left = 1;  // released at the end of this function
        std::string failed;
        std::function<void(CommandResult)> done;
    };
    auto pending = std::make_shared<Pending>();
    pending->done = std::move(done);
    auto finish = [this, pending] {
        if (--pending->left != 0) {
            return;
        }
        const CommandResult r =
            pending->failed.empty() ? CommandResult{} : CommandResult::fail(pending->failed);
        enter(r.ok ? CalibrationStage::Done : CalibrationStage::Failed);
        if (!r.ok) {
            std::lock_guard lock(stateMutex_);
            progress_.error = r.message;
        }
        if (pending->done) {
            pending->done(r);
        }
    };
    auto note = [pending](const std::string& why) {
        pending->failed += (pending->failed.empty() ? "" : "; ") + why;
    };
    if (options_.marker) {
        for (const VehicleCalibrationResult& v : rep.vehicles) {
            if (!v.valid) {
                continue;
            }
            ++pending->left;
            const CommandResult r =
                engine_.setMarkerCalibration(v.vehicle, v.q_bm, [finish, note](CommandResult c) {
                    if (!c.ok) {
                        note(c.message);
                    }
                    finish();
                });
            if (!r.ok) {
                note(r.message);
                --pending->left;
            }
        }
        if (!options_.rosterPath.empty()) {
            try {
                saveRoster(engine_.currentRoster(), options_.rosterPath);
            } catch (const std::exception& e) {
                note(std::string("saving the roster: ") + e.what());
            }
        }
    }
    if (options_.frame && rep.frame.valid) {
        engine_.setFrameCorrection(rep.frame.q_correction);
        if (!options_.frameCorrectionPath.empty()) {
            try {
                saveFrameCorrection(options_.frameCorrectionPath, rep.frame.q_correction);
            } catch (const std::exception& e) {
                note(std::string("saving the frame correction: ") + e.what());
            }
        }
    }
    finish();
    return {};
}

}  // namespace station
