#include "app/station/calibration_procedure.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "app/station/calibration_marker_fit.hpp"
#include "app/station/calibration_store.hpp"
#include "core/calib/frame_alignment.hpp"
#include "core/calib/marker_calibration.hpp"
#include "core/math/quaternion.hpp"

namespace ns::station {

namespace {

constexpr double kPi = 3.14159265358979;
constexpr double kRadToDeg = 180.0 / kPi;

double angleDeg(const ns::Quat& q) {
    return static_cast<double>(ns::quatToRotationVector(q.normalized()).norm()) * kRadToDeg;
}

// The motion, leg by leg. Rocking along a horizontal direction tilts the body about the
// perpendicular axis (≈ 14° at 2.5 m/s²): that is what fixes q_bm's yaw, which shows only in
// how tilts look from the marker (the residual of a yaw error δ is δ e_z × θ, θ the tilt). Go-to's
// 1 m/s² would tilt 6° and leave the yaw at the mocap noise's mercy. Yaw turns align body z with
// marker z (q_bm's roll and pitch). The directions are in the world; at the second heading they
// cross the body differently again. The motion ends half a turn from the start heading, which
// the frame alignment needs.
struct Leg {
    bool rock = false;
    float dir_x = 0.0f, dir_y = 0.0f;  // rock: the world direction
    float yaw = 0.0f;                // turn: the heading from the start heading
};
std::vector<Leg> legsFor(const CalibrationOptions& o) {
    const float q = static_cast<float>(kPi / 2.0);
    const float h = static_cast<float>(std::sqrt(0.5));
    if (!o.marker) {
        return {{false, 0, 0, q}, {false, 0, 0, 2 * q}};
    }
    return {{true, 1, 0, 0},  {true, 0, 1, 0},      {false, 0, 0, q},    {true, h, h, q},
            {true, h, -h, q}, {false, 0, 0, 2 * q}, {true, 1, 0, 2 * q}, {true, 0, 1, 2 * q}};
}

// Rest-to-rest swings between ±amplitude along `dir` from `home`, each timed for the peak
// acceleration (a quintic over d in T peaks at 5.774 d/T²), starting and ending at home.
Trajectory rockingPath(const PlannedPoint& home, const ns::Vec3& dir, const CalibrationOptions& o) {
    const double A = o.rock_amplitude_m;
    auto duration = [&](double d) {
        return std::max(0.3, std::sqrt(5.774 * d / std::max(0.1, o.rock_accel_m_s2)));
    };
    std::vector<double> stops;
    for (int i = 0; i < 2 * std::max(1, o.rock_cycles); ++i) {
        stops.push_back(i % 2 == 0 ? A : -A);
    }
    stops.push_back(0.0);
    Trajectory tr(0.0);
    PlannedPoint from = home;
    from.v.setZero();
    from.a.setZero();
    double at = 0.0;
    for (const double s : stops) {
        const ns::Vec3 to = home.p + static_cast<float>(s) * dir;
        tr.append(QuinticSegment::plan(from, to, home.yaw_rad, duration(std::fabs(s - at))));
        from.p = to;
        at = s;
    }
    return tr;
}

// Writes a parameter back, trying again if the vehicle does not confirm (a restore must not be
// lost to one dropped packet). Outlives the procedure: it only needs the engine, which runs the
// reply.
void restoreParam(StationEngine& engine, const std::string& vehicle, const std::string& param,
                  double value, int tries) {
    engine.setParam(vehicle, param, value,
                    [&engine, vehicle, param, value, tries](const ns::radio::ParamResult& r) {
                        if (!r.ok() && tries > 1) {
                            restoreParam(engine, vehicle, param, value, tries - 1);
                        }
                    });
}

const char* const kImuVars[6] = {"acc.x", "acc.y", "acc.z", "gyro.x", "gyro.y", "gyro.z"};

// Where a log variable goes in a Partial (the last match, as the names are distinct).
std::optional<int> imuVariableIndex(const std::string& variable) {
    std::optional<int> k;
    for (int i = 0; i < 6; ++i) {
        if (variable == kImuVars[i]) {
            k = i;
        }
    }
    return k;
}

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
    setLambda(false);
    engine_.setMocapObserver({});
    if (subscribed_) {
        engine_.telemetry().unsubscribe(token_);
    }
    if (const std::vector<std::string> names = trackNames(); !names.empty()) {
        engine_.stopExtraTelemetry(names);
    }
}

double CalibrationProcedure::seconds() const {
    return std::chrono::duration<double>(engine_.now()).count();
}

std::vector<std::string> CalibrationProcedure::trackNames() const {
    std::vector<std::string> names;
    for (const Track& t : tracks_) {
        names.push_back(t.name);
    }
    return names;
}

namespace {

// Why a vehicle cannot take part, if it cannot: the motion needs it connected, on the ground and
// seen by the motion capture.
std::optional<StationMessage> refusalFor(const std::string& name, const VehicleStatus* status,
                                         const VehicleSpec* spec) {
    if (status == nullptr || spec == nullptr || !status->enabled) {
        return stationMessage(MessageId::CalibNoEnabledVehicle, {name});
    }
    if (!status->connect.ready()) {
        return stationMessage(MessageId::CalibNotConnected, {name});
    }
    if (status->mode != PilotMode::Grounded) {
        return stationMessage(MessageId::CalibNotOnGround, {name}, {modeMessage(status->mode)});
    }
    if (!status->has_pose || status->mocap_lost) {
        return stationMessage(MessageId::CalibNotSeen, {name});
    }
    return std::nullopt;
}

}  // namespace

CommandResult CalibrationProcedure::chooseTracks() {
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
        return CommandResult::fail(stationMessage(MessageId::CalibNoVehicles));
    }
    if (static_cast<int>(names.size()) > ns::FrameAlignment::kMaxVehicles) {
        return CommandResult::fail(stationMessage(MessageId::CalibTooMany));
    }
    std::vector<Track> tracks;
    for (const std::string& n : names) {
        const auto it = std::find_if(all.begin(), all.end(), [&](auto& s) { return s.name == n; });
        const VehicleStatus* status = it == all.end() ? nullptr : &*it;
        const VehicleSpec* spec = roster.find(n);
        if (const auto why = refusalFor(n, status, spec)) {
            return CommandResult::fail(*why);
        }
        Track t;
        t.name = n;
        t.index = status->index;
        t.body = spec->mocap_id;
        tracks.push_back(std::move(t));
    }
    // Only a complete set replaces the tracks: a refusal leaves the procedure untouched.
    tracks_ = std::move(tracks);
    return {};
}

void CalibrationProcedure::attachToEngine() {
    token_ =
        engine_.telemetry().subscribe([this](const TelemetryHub::Batch& b) { onTelemetry(b); });
    subscribed_ = true;
    // The observer runs on the mocap thread and may outlive the procedure: it holds the inbox
    // weakly and only queues frames for tick().
    std::weak_ptr<MocapInbox> weak = inbox_;
    engine_.setMocapObserver([weak](const MocapFrame& f) {
        if (auto in = weak.lock()) {
            std::lock_guard lock(in->mutex);
            in->frames.emplace_back(std::chrono::duration<double>(f.received).count(), f);
            ++in->count;
        }
    });
}

CommandResult CalibrationProcedure::startImuTelemetry() {
    return engine_.startExtraTelemetry(trackNames(), calibrationTelemetryVariables(),
                                       options_.telemetry_period_ms,
                                       [this](const std::string& vehicle, std::string error) {
                                           if (!error.empty()) {
                                               fail("telemetry for " + vehicle + ": " + error);
                                               return;
                                           }
                                           for (Track& t : tracks_) {
                                               if (t.name == vehicle) {
                                                   t.telemetry_started = true;
                                               }
                                           }
                                       });
}

void CalibrationProcedure::readOldLambdas() {
    // The old setpoint filter, to restore after the motion. A vehicle without the parameter
    // (or that does not answer) keeps its own and rocks more gently.
    std::weak_ptr<int> alive = alive_;
    for (std::size_t k = 0; k < tracks_.size(); ++k) {
        engine_.readParam(tracks_[k].name, "posFilt.lamSp",
                          [this, alive, k](const ns::radio::ParamResult& p) {
                              if (alive.lock() && p.ok() && p.value && k < tracks_.size()) {
                                  tracks_[k].lambda0 = p.value->toDouble();
                              }
                          });
    }
}

CommandResult CalibrationProcedure::start() {
    if (stage_ != CalibrationStage::Idle) {
        return CommandResult::fail(stationMessage(MessageId::CalibStarted));
    }
    if (!options_.marker && !options_.frame) {
        return CommandResult::fail(stationMessage(MessageId::CalibNothing));
    }
    if (const CommandResult r = chooseTracks(); !r.ok) {
        return r;
    }
    attachToEngine();
    if (const CommandResult r = startImuTelemetry(); !r.ok) {
        fail(r.message);
        return r;
    }
    if (options_.marker && options_.setpoint_lambda_rad_s > 0.0) {
        readOldLambdas();
    }
    enter(CalibrationStage::StartingTelemetry);
    return {};
}

void CalibrationProcedure::enter(CalibrationStage s) {
    stage_ = s;
    stage_start_s_ = seconds();
    std::lock_guard lock(state_mutex_);
    progress_.stage = s;
    progress_.stage_fraction = 0.0;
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
    std::lock_guard lock(state_mutex_);
    progress_.error = why;
}

// Ends the procedure's hold on the vehicles: whatever it took off lands, and mocap frames stop
// coming to it.
void CalibrationProcedure::landAndDetach() {
    setLambda(false);
    if (flew_) {
        engine_.land(trackNames());
    }
    engine_.setMocapObserver({});
}

// The motion's setpoint filter (motion) or each vehicle's old one. Replies land in the tracks
// (engine thread), unless the procedure is gone by then.
void CalibrationProcedure::setLambda(bool motion) {
    if (!(options_.setpoint_lambda_rad_s > 0.0)) {
        return;
    }
    std::weak_ptr<int> alive = alive_;
    for (std::size_t k = 0; k < tracks_.size(); ++k) {
        Track& t = tracks_[k];
        // Restored once asked for, confirmed or not: the write may have landed unconfirmed.
        if (!t.lambda0 || (!motion && !t.lambda_asked)) {
            continue;
        }
        if (!motion) {
            t.lambda_asked = t.lambda_set = false;
            restoreParam(engine_, t.name, "posFilt.lamSp", *t.lambda0, 3);
            continue;
        }
        t.lambda_asked = true;
        engine_.setParam(t.name, "posFilt.lamSp", options_.setpoint_lambda_rad_s,
                         [this, alive, k](const ns::radio::ParamResult& r) {
                             if (alive.lock() && r.ok() && k < tracks_.size()) {
                                 tracks_[k].lambda_set = true;
                             }
                         });
    }
    if (motion) {
        lambda_asked_s_ = seconds();
    }
}

// The motion waits for the filter change (2 s at most: without it the fit still works, on
// smaller tilts and with a larger σ).
bool CalibrationProcedure::lambdaReady(double now) const {
    if (!(options_.setpoint_lambda_rad_s > 0.0) || !lambda_asked_s_ ||
        now - *lambda_asked_s_ > 2.0) {
        return true;
    }
    return std::all_of(tracks_.begin(), tracks_.end(),
                       [](const Track& t) { return !t.lambda0 || t.lambda_set; });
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
    std::lock_guard lock(state_mutex_);
    return progress_;
}

std::optional<CalibrationReport> CalibrationProcedure::report() const {
    std::lock_guard lock(state_mutex_);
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
        const std::optional<int> k = imuVariableIndex(s.variable);
        if (!k) {
            continue;
        }
        Partial& p = t->partial[s.vehicle_time_ms];
        p.t_s = s.station_time_s;
        p.v[*k] = s.value;
        p.mask |= 1u << *k;
        if (p.mask == 0x3Fu) {
            ImuSample m;
            m.t_s = p.t_s;
            m.acc = ns::Vec3(static_cast<float>(p.v[0]), static_cast<float>(p.v[1]),
                             static_cast<float>(p.v[2]));
            // gyro.* is in deg/s, as bitcraze logs it (docs/stock-surface.md).
            m.gyro = ns::degToRad(1.0f) * ns::Vec3(static_cast<float>(p.v[3]),
                                                   static_cast<float>(p.v[4]),
                                                   static_cast<float>(p.v[5]));
            if (m.acc.allFinite() && m.gyro.allFinite() &&
                (t->imu.empty() || m.t_s > t->imu.back().t_s)) {
                t->imu.push_back(m);
            }
            t->partial.erase(s.vehicle_time_ms);
        }
        // Incomplete samples older than a second will not complete (a lost packet half).
        while (!t->partial.empty() && t->partial.begin()->first + 1000 < s.vehicle_time_ms) {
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
    std::lock_guard lock(state_mutex_);
    progress_.mocap_frames = count;
    progress_.imu_samples = imu;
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
    CommandResult r;
    if (l.rock) {
        std::vector<PlannedPath> paths;
        for (const Track& t : tracks_) {
            const auto s = engine_.status(t.name);
            PlannedPoint home = s ? s->setpoint : PlannedPoint{};
            home.p = t.home;
            paths.push_back(
                {t.name, rockingPath(home, ns::Vec3(l.dir_x, l.dir_y, 0.0f), options_)});
        }
        r = engine_.flyCalibrationMotion(paths);
    } else {
        std::vector<GoToTarget> targets;
        for (const Track& t : tracks_) {
            targets.push_back({t.name, t.home,
                               static_cast<float>(std::remainder(
                                   static_cast<double>(t.yaw0_rad + l.yaw), 2.0 * kPi))});
        }
        r = engine_.goTo(targets);
    }
    if (!r.ok) {
        fail("motion: " + r.message);
        return false;
    }
    ++leg_;
    leg_sent_s_ = seconds();
    return true;
}

std::optional<std::string> CalibrationProcedure::lostVehicle() const {
    for (const Track& t : tracks_) {
        const auto s = engine_.status(t.name);
        if (s && (s->link == ns::radio::LinkState::Lost || s->mode == PilotMode::Stopped ||
                  s->mode == PilotMode::LinkLost)) {
            return t.name + ": " + (s->mode == PilotMode::Stopped ? "stopped" : "link lost");
        }
    }
    return std::nullopt;
}

bool CalibrationProcedure::stageTimedOut(double in_stage) const {
    // Timed stages end by themselves; the motion has a timeout per leg; Result and Applying
    // wait for the user and the vehicles' replies.
    const bool timed = stage_ == CalibrationStage::StillBefore ||
                       stage_ == CalibrationStage::StillAfter ||
                       stage_ == CalibrationStage::Settling;
    return !timed && stage_ != CalibrationStage::Result && stage_ != CalibrationStage::Applying &&
           stage_ != CalibrationStage::Motion && in_stage > options_.stage_timeout_s;
}

double CalibrationProcedure::stageFraction(double in_stage) const {
    switch (stage_) {
        case CalibrationStage::StillBefore:
        case CalibrationStage::StillAfter:
            return in_stage / options_.still_s;
        case CalibrationStage::Settling:
            return in_stage / options_.settle_s;
        case CalibrationStage::Motion:
            return static_cast<double>(leg_) / static_cast<double>(legsFor(options_).size());
        default:
            return 0.0;
    }
}

void CalibrationProcedure::tickStartingTelemetry() {
    // 20 samples of each: the stream is running, not just its first packet.
    const bool ready = std::all_of(tracks_.begin(), tracks_.end(), [](const Track& t) {
        return t.telemetry_started && t.imu.size() >= 20 && t.poses.size() >= 20;
    });
    if (ready) {
        enter(CalibrationStage::StillBefore);
        still_before_.begin_s = seconds();
    }
}

bool CalibrationProcedure::tickStillBefore(double now, double in_stage) {
    if (in_stage >= options_.still_s) {
        still_before_.end_s = now;
        const CommandResult r = engine_.takeoff(trackNames(), options_.height_m);
        if (!r.ok) {
            fail("take-off: " + r.message);
            return false;
        }
        flew_ = true;
        enter(CalibrationStage::TakingOff);
    }
    return true;
}

void CalibrationProcedure::tickTakingOff() {
    if (!allModes(PilotMode::Hovering)) {
        return;
    }
    // The motion is planned around where each vehicle hovers and the heading it has there.
    for (Track& t : tracks_) {
        const auto s = engine_.status(t.name);
        t.home = s->setpoint.p;
        t.yaw0_rad = s->setpoint.yaw_rad;
    }
    enter(CalibrationStage::Motion);
    motion_.begin_s = seconds();
    leg_ = 0;
    leg_sent_s_ = seconds() - 1.0;  // the first leg as soon as the filter is set
    if (options_.marker) {
        setLambda(true);
    }
}

void CalibrationProcedure::updateLiveResidual(double now) {
    // A coarse fit every 3 s: enough for the wizard's live figure, cheap enough for the tick.
    if (!options_.marker || now - last_live_s_ < 3.0) {
        return;
    }
    last_live_s_ = now;
    motion_.end_s = now;
    std::optional<double> worst;
    for (const Track& t : tracks_) {
        const VehicleCalibrationResult r = estimateMarker(t, nullptr, true);
        if (r.pairs > 0) {
            worst = std::max(worst.value_or(0.0), r.residual_deg);
        }
    }
    live_residual_deg_ = worst;
}

bool CalibrationProcedure::tickMotion(double now) {
    if (now - leg_sent_s_ > options_.stage_timeout_s) {
        fail("timed out: motion");
        return false;
    }
    updateLiveResidual(now);
    // The next leg once every vehicle has finished the last one (and half a second has passed,
    // so a mode that has not switched yet is not mistaken for the end of the leg).
    if (!(now - leg_sent_s_ >= 0.5 && allModes(PilotMode::Hovering) && lambdaReady(now))) {
        return true;
    }
    if (leg_ < legsFor(options_).size()) {
        return commandLeg();
    }
    motion_.end_s = now;
    setLambda(false);
    const CommandResult r = engine_.land(trackNames());
    if (!r.ok) {
        fail("landing: " + r.message);
        return false;
    }
    enter(CalibrationStage::Landing);
    return true;
}

void CalibrationProcedure::tickLanding() {
    // Down means the station's mode and the vehicle's own state machine agree: the second still
    // phase must not begin while the motors still run.
    bool down = allModes(PilotMode::Grounded);
    for (const Track& t : tracks_) {
        const auto s = engine_.status(t.name);
        down = down && s && s->flight_state &&
               (*s->flight_state == ns::FlightState::Landed ||
                *s->flight_state == ns::FlightState::Idle);
    }
    if (down) {
        flew_ = false;
        enter(CalibrationStage::Settling);
    }
}

void CalibrationProcedure::tickSettling(double in_stage) {
    if (in_stage >= options_.settle_s) {
        enter(CalibrationStage::StillAfter);
        still_after_.begin_s = seconds();
    }
}

void CalibrationProcedure::tickStillAfter(double now, double in_stage) {
    if (in_stage >= options_.still_s) {
        still_after_.end_s = now;
        engine_.stopExtraTelemetry(trackNames());
        engine_.setMocapObserver({});
        CalibrationReport r = estimate();
        enter(CalibrationStage::Result);
        std::lock_guard lock(state_mutex_);
        report_ = std::move(r);
    }
}

bool CalibrationProcedure::advanceStage(double now, double in_stage) {
    switch (stage_) {
        case CalibrationStage::StartingTelemetry:
            tickStartingTelemetry();
            return true;
        case CalibrationStage::StillBefore:
            return tickStillBefore(now, in_stage);
        case CalibrationStage::TakingOff:
            tickTakingOff();
            return true;
        case CalibrationStage::Motion:
            return tickMotion(now);
        case CalibrationStage::Landing:
            tickLanding();
            return true;
        case CalibrationStage::Settling:
            tickSettling(in_stage);
            return true;
        case CalibrationStage::StillAfter:
            tickStillAfter(now, in_stage);
            return true;
        default:
            return true;
    }
}

void CalibrationProcedure::publishProgress(double fraction) {
    // Each stage's share of the whole run, Idle to Result: the stages before the current one
    // count in full, the current one by its fraction; from Applying on the run is complete.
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
    std::lock_guard lock(state_mutex_);
    progress_.stage_fraction = std::clamp(fraction, 0.0, 1.0);
    progress_.overall = std::clamp(overall, 0.0, 1.0);
    progress_.live_residual_deg = live_residual_deg_;
}

void CalibrationProcedure::tick() {
    if (finished() || stage_ == CalibrationStage::Idle) {
        return;
    }
    drainMocap();
    const double now = seconds();
    const double in_stage = now - stage_start_s_;
    if (const auto why = lostVehicle()) {
        fail(*why);
        return;
    }
    if (stageTimedOut(in_stage)) {
        fail(std::string("timed out: ") + toString(stage_));
        return;
    }
    // Taken before the step, of the stage the tick began in: on a stage change the new stage
    // shows it until the next tick.
    const double fraction = stageFraction(in_stage);
    // A failed step has already set the progress (fail()).
    if (advanceStage(now, in_stage)) {
        publishProgress(fraction);
    }
}

namespace {

// The largest 1σ of a covariance, in degrees: the worst-determined direction.
double worstSigmaDeg(const Eigen::Matrix3d& covariance) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(covariance);
    return std::sqrt(std::max(0.0, e.eigenvalues()[2])) * kRadToDeg;
}

}  // namespace

bool CalibrationProcedure::isStill(double t_s) const {
    return still_before_.contains(t_s) || still_after_.contains(t_s);
}

ns::MarkerCalibration CalibrationProcedure::stillPhases(const Track& t) const {
    ns::MarkerCalibration still;
    for (const ImuSample& m : t.imu) {
        if (isStill(m.t_s)) {
            if (const auto q = poseAt(t, m.t_s)) {
                still.addStill(m.acc, m.gyro, *q);
            }
        }
    }
    return still;
}

MarkerFitResult CalibrationProcedure::fitMotion(const Track& t, const ns::Vec3& gyroBias_rad_s,
                                                bool live) const {
    // The motion's samples and frames, in order (frames a little beyond it: the lag).
    std::vector<MarkerFitImu> imu;
    for (const ImuSample& m : t.imu) {
        if (motion_.contains(m.t_s)) {
            imu.push_back({m.t_s, m.gyro.cast<double>()});
        }
    }
    std::vector<MarkerFitPose> poses;
    const Interval around{motion_.begin_s - options_.max_lag_s - 0.1,
                          motion_.end_s + options_.max_lag_s + 0.1};
    for (const PoseAt& p : t.poses) {
        if (around.contains(p.t_s)) {
            poses.push_back({p.t_s, p.q_mv.cast<double>().normalized()});
        }
    }
    MarkerFitOptions fo;
    fo.window_s = options_.window_s;
    fo.cluster_windows = options_.cluster_windows;
    fo.max_lag_s = options_.max_lag_s;
    if (live) {
        // The live figure only: a coarser lag search, fewer rounds.
        fo.lag_step_s = 0.02;
        fo.iterations = 2;
    }
    return fitMarkerCalibration(imu, poses, Eigen::Quaterniond::Identity(),
                                gyroBias_rad_s.cast<double>(), fo);
}

namespace {

// The fit's figures in the report's units.
void reportFit(const MarkerFitResult& fit, VehicleCalibrationResult& out) {
    out.q_bm = fit.q_bm.cast<float>().normalized();
    out.pairs = fit.frames;
    out.rejected = fit.rejected;
    out.residual_deg = fit.residual_rad * kRadToDeg;
    out.confidence_deg = fit.worstSigma_rad() * kRadToDeg;
    const Eigen::Vector3d sd = fit.sigma_rad() * kRadToDeg;
    out.sigma_roll_deg = sd.x();
    out.sigma_pitch_deg = sd.y();
    out.sigma_yaw_deg = sd.z();
    out.crb_sigma_deg = worstSigmaDeg(fit.crb_covariance);
    out.robust_sigma_deg = worstSigmaDeg(fit.robust_covariance);
    out.lag_ms = fit.lag_s * 1e3;
    out.lag_sigma_ms = fit.lag_sigma_s * 1e3;
}

}  // namespace

void CalibrationProcedure::judgeMarkerFit(const MarkerFitResult& fit,
                                          const ns::MarkerCalibration& still,
                                          VehicleCalibrationResult& out) const {
    const double max_sigma_rad = options_.max_sigma_deg / kRadToDeg;
    const bool enough_still = out.still_samples >= still.config.min_still_samples;
    const bool fits = fit.residual_rad <= still.config.max_residual_rad;
    const bool sure = fit.worstSigma_rad() <= max_sigma_rad;
    out.valid = enough_still && fits && sure;
    if (!out.valid) {
        out.problem = !enough_still ? "too few still samples"
                      : !fits       ? "the residual is too large (did the vehicle touch something?)"
                                    : "the motion did not excite every axis well enough";
    }
}

VehicleCalibrationResult CalibrationProcedure::estimateMarker(const Track& t, ns::Quat* q_bm_used,
                                                              bool live) const {
    VehicleCalibrationResult out;
    out.vehicle = t.name;
    const Roster roster = engine_.currentRoster();
    if (const VehicleSpec* spec = roster.find(t.name); spec && spec->has_marker_calibration) {
        out.had_previous = true;
        out.previous_q_bm = spec->q_bm;
    }
    // What the frame alignment uses when this run gives no valid q_bm.
    const ns::Quat fallback_q_bm = out.had_previous ? out.previous_q_bm : ns::Quat::Identity();
    const ns::MarkerCalibration still = stillPhases(t);
    const ns::MarkerCalibrationResult still_r = still.estimate();
    out.still_samples = still.stillSamples();
    const MarkerFitResult fit = fitMotion(t, still.gyroBias_rad_s(), live);
    if (q_bm_used) {
        *q_bm_used = fallback_q_bm;
    }
    if (!fit.ok) {
        out.problem = "too little motion in the data";
        out.pairs = fit.frames;
        return out;
    }
    reportFit(fit, out);
    if (out.still_samples > 0) {
        // The still phases' gravity gives q_bm's roll and pitch independently of the fit.
        const ns::Vec3 z_fit = out.q_bm * ns::Vec3::UnitZ();
        const ns::Vec3 z_grav = still_r.gravity_q_bm * ns::Vec3::UnitZ();
        out.gravity_disagreement_deg =
            std::acos(std::clamp(static_cast<double>(z_fit.dot(z_grav)), -1.0, 1.0)) * kRadToDeg;
    }
    out.angle_deg = angleDeg(out.q_bm);
    out.change_deg = angleDeg(out.previous_q_bm.conjugate() * out.q_bm);
    judgeMarkerFit(fit, still, out);
    if (q_bm_used) {
        *q_bm_used = out.valid ? out.q_bm : fallback_q_bm;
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
            if (const VehicleSpec* s = roster.find(t.name); s && s->has_marker_calibration) {
                q_bm = s->q_bm;
                v.had_previous = true;
                v.previous_q_bm = s->q_bm;
            }
            v.problem = "not estimated";
        }
        if (options_.frame) {
            for (const ImuSample& m : t.imu) {
                if (isStill(m.t_s)) {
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
            rep.vehicles[j].accel_body_term_m_s2 = fa.bodyTerm_m_s2(static_cast<int>(j));
        }
    }
    return rep;
}

CommandResult CalibrationProcedure::accept(std::function<void(CommandResult)> done) {
    if (stage_ != CalibrationStage::Result || !report_) {
        return CommandResult::fail(stationMessage(MessageId::CalibNoResult));
    }
    const CalibrationReport rep = *report_;
    if (!rep.anythingToApply()) {
        return CommandResult::fail(stationMessage(MessageId::CalibNothingValid));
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
            std::lock_guard lock(state_mutex_);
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
        if (!options_.roster_path.empty()) {
            try {
                saveRoster(engine_.currentRoster(), options_.roster_path);
            } catch (const std::exception& e) {
                note(std::string("saving the roster: ") + e.what());
            }
        }
    }
    if (options_.frame && rep.frame.valid) {
        engine_.setFrameCorrection(rep.frame.q_correction);
        if (!options_.frame_correction_path.empty()) {
            try {
                saveFrameCorrection(options_.frame_correction_path, rep.frame.q_correction);
            } catch (const std::exception& e) {
                note(std::string("saving the frame correction: ") + e.what());
            }
        }
    }
    finish();
    return {};
}

}  // namespace ns::station
