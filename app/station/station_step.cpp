// The engine's step test: the hovering vehicle's streamed setpoint jumps on one axis and back;
// the mocap position is recorded at every tick and both steps are scored (step_test.hpp).
#include "app/station/station_step.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "app/station/station_flight.hpp"

namespace ns::station {

struct StepTestService::Run {
    StepTestRequest request;
    StationEngine::StepTestDone done;
    std::size_t vehicle = 0;  // index into the engine's vehicles
    double plan_start_s = 0.0;
    ns::Vec3 home = ns::Vec3::Zero();
    ns::Vec3 stepped = ns::Vec3::Zero();
    std::optional<double> t_start_s;  // the jump out left (the first tick of the plan)
    std::optional<double> t_back_s;   // the jump back left
    std::optional<double> last_pose_s;
    double last_seen_s = 0.0;  // when a tracked pose was last recorded
    std::vector<StepSample> position;
    std::vector<StepSample> setpoint;
};

namespace {
constexpr double kMocapGap_s = 0.25;  // longer without a pose aborts the test
// The request's sane range: a step the attitude loop can take, a hold long enough to settle.
constexpr double kMinAmplitude_m = 0.01, kMaxAmplitude_m = 2.0;
constexpr double kMinHold_s = 0.5, kMaxHold_s = 20.0;
// A vehicle still drifting to its hover point faster than this would spoil the score.
constexpr float kMaxStartSpeed_m_s = 0.05f;
// The separation check sees each jump as a move this quick.
constexpr double kJumpAsMove_s = 0.5;
}  // namespace

StepTestService::StepTestService(StationContext& context, FlightService& flight)
    : ctx_(context), flight_(flight) {}

StepTestService::~StepTestService() = default;

std::optional<StationMessage> StepTestService::refusal(const StepTestRequest& request,
                                                       const StationVehicle* v) {
    if (v == nullptr || !v->spec.enabled) {
        return stationMessage(MessageId::NoSuchEnabledVehicle, {request.vehicle});
    }
    if (v->pilot.mode != PilotMode::Hovering) {
        return stationMessage(MessageId::StepNotHovering, {request.vehicle},
                              {modeMessage(v->pilot.mode)});
    }
    const double amplitude_m = std::fabs(request.amplitude_m);
    if (!(amplitude_m >= kMinAmplitude_m && amplitude_m <= kMaxAmplitude_m) ||
        !(request.hold_s >= kMinHold_s && request.hold_s <= kMaxHold_s)) {
        return stationMessage(MessageId::StepLimits);
    }
    if (!ctx_.mocapPosition(*v)) {
        return stationMessage(MessageId::StepNotTracked, {request.vehicle});
    }
    return std::nullopt;
}

CommandResult StepTestService::start(const StepTestRequest& request,
                                     StationEngine::StepTestDone done) {
    if (run_) {
        return CommandResult::fail(stationMessage(MessageId::StepRunning, {run_->request.vehicle}));
    }
    StationVehicle* v = ctx_.find(request.vehicle);
    if (const auto why = refusal(request, v)) {
        return CommandResult::fail(*why);
    }
    const double t = ctx_.seconds();
    const PlannedPoint from = flight_.currentSetpoint(*v, t);
    if (from.v.norm() > kMaxStartSpeed_m_s) {
        return CommandResult::fail(stationMessage(MessageId::StepStillMoving, {request.vehicle}));
    }
    ns::Vec3 to = from.p;
    to[static_cast<int>(request.axis)] += static_cast<float>(request.amplitude_m);
    if (!flight_.insideFlightBounds(to)) {
        return CommandResult::fail(stationMessage(MessageId::StepOutside));
    }
    if (const auto why = separationRefusal(*v, from, to, request.hold_s, t)) {
        return CommandResult::fail(*why);
    }
    // The real plan: a constant at the stepped point, then a hold at home — two jumps.
    PlannedPoint at;
    at.p = to;
    at.yaw_rad = from.yaw_rad;
    Trajectory plan(t);
    plan.append(QuinticSegment::plan(at, to, from.yaw_rad, request.hold_s));
    plan.append(QuinticSegment::hold(from.p, from.yaw_rad));
    flight_.startPlan(*v, plan, t);

    run_ = std::make_unique<Run>();
    run_->request = request;
    run_->done = std::move(done);
    run_->vehicle = v->index;
    run_->plan_start_s = t;
    run_->home = from.p;
    run_->stepped = to;
    run_->last_seen_s = t;
    char amplitude[32];
    std::snprintf(amplitude, sizeof amplitude, "%+.2f", request.amplitude_m);
    ctx_.event(v, stationMessage(MessageId::StepStarted, {amplitude, toString(request.axis),
                                                          fixedText(request.hold_s, 1)}));
    return {};
}

std::optional<StationMessage> StepTestService::separationRefusal(const StationVehicle& v,
                                                                 const PlannedPoint& from,
                                                                 const ns::Vec3& to, double hold_s,
                                                                 double t) const {
    // The separation check sees the jump as a quick move there and back.
    Trajectory sweep(t);
    sweep.append(QuinticSegment::plan(from, to, from.yaw_rad, kJumpAsMove_s));
    PlannedPoint at;
    at.p = to;
    at.yaw_rad = from.yaw_rad;
    sweep.append(QuinticSegment::plan(at, to, from.yaw_rad, hold_s - kJumpAsMove_s));
    sweep.append(QuinticSegment::plan(at, from.p, from.yaw_rad, kJumpAsMove_s));
    std::vector<PlannedPath> paths{{v.spec.name, sweep}};
    for (const auto& o : ctx_.vehicles) {
        if (o.get() == &v || !o->spec.enabled) {
            continue;
        }
        if (auto path = flight_.obstaclePath(*o, t)) {
            paths.push_back({o->spec.name, std::move(*path)});
        }
    }
    if (const auto c = checkSeparation(paths, ctx_.config.min_separation_m)) {
        return stationMessage(MessageId::StepSeparation, {}, {conflictMessage(*c)});
    }
    return std::nullopt;
}

void StepTestService::advance(double t) {
    if (!run_) {
        return;
    }
    Run& r = *run_;
    StationVehicle& v = *ctx_.vehicles[r.vehicle];
    if ((v.pilot.mode != PilotMode::Moving && v.pilot.mode != PilotMode::Hovering) ||
        v.plan.start() != r.plan_start_s) {
        finish(std::string("interrupted (") + toString(v.pilot.mode) + ")");
        return;
    }
    const int axis = static_cast<int>(r.request.axis);
    // The flight service has streamed this tick's setpoint already: the jumps leave now.
    if (!r.t_start_s) {
        r.t_start_s = t;
    }
    if (!r.t_back_s && t >= r.plan_start_s + r.request.hold_s) {
        r.t_back_s = t;
    }
    r.setpoint.push_back({t, static_cast<double>(v.last_setpoint.p[axis])});
    if (const auto b = ctx_.tracker.body(v.spec.mocap_id, ctx_.now()); b && !b->lost) {
        const double seen = toSeconds(b->seen);
        if (!r.last_pose_s || seen > *r.last_pose_s) {
            r.position.push_back({seen, static_cast<double>(b->pose.position_m[axis])});
            r.last_pose_s = seen;
        }
        r.last_seen_s = t;
    } else if (t - r.last_seen_s > kMocapGap_s) {
        finish("motion capture lost during the test");
        return;
    }
    if (r.t_back_s && t >= *r.t_back_s + r.request.hold_s) {
        finish("");
    }
}

StepTestResult StepTestService::score(const Run& run, std::string error) const {
    const double t = ctx_.seconds();
    StepTestResult res;
    res.request = run.request;
    res.error = std::move(error);
    res.t_start_s = run.t_start_s.value_or(t);
    res.t_back_s = run.t_back_s.value_or(t);
    res.t_end_s = t;
    const int axis = static_cast<int>(run.request.axis);
    const double home = run.home[axis], stepped = run.stepped[axis];
    res.out = analyzeStep(run.position, res.t_start_s, res.t_back_s, home, stepped,
                          run.request.settle_band_m);
    if (run.t_back_s) {
        res.back = analyzeStep(run.position, res.t_back_s, res.t_end_s, stepped, home,
                               run.request.settle_band_m);
    } else {
        res.back.error = "not reached";
    }
    for (const StepSample& s : run.position) {
        res.position.push_back({s.t_s - res.t_start_s, s.value_m});
    }
    for (const StepSample& s : run.setpoint) {
        res.setpoint.push_back({s.t_s - res.t_start_s, s.value_m});
    }
    res.ok = res.error.empty() && res.out.valid && res.back.valid;
    if (res.error.empty() && !res.ok) {
        res.error = !res.out.valid ? "step: " + res.out.error : "step back: " + res.back.error;
    }
    return res;
}

void StepTestService::report(const StationVehicle* v, const StepTestResult& res) {
    if (!res.ok) {
        ctx_.event(v, stationMessage(MessageId::StepFailed, {res.error}));
        return;
    }
    ctx_.event(
        v, stationMessage(MessageId::StepResult,
                          {fixedText(res.out.rise_time_s, 2), fixedText(res.out.overshoot_pct, 0),
                           fixedText(res.out.settling_time_s, 2), fixedText(res.out.rmse_m, 3)}));
}

void StepTestService::finish(std::string error) {
    // Taken out first: `done` may start the next test.
    const std::unique_ptr<Run> run = std::move(run_);
    if (!run) {
        return;
    }
    const StepTestResult res = score(*run, std::move(error));
    report(ctx_.vehicles[run->vehicle].get(), res);
    if (run->done) {
        run->done(res);
    }
}

CommandResult StepTestService::cancel() {
    if (!run_) {
        return CommandResult::fail(stationMessage(MessageId::StepNotRunning));
    }
    StationVehicle& v = *ctx_.vehicles[run_->vehicle];
    if ((v.pilot.mode == PilotMode::Moving || v.pilot.mode == PilotMode::Hovering) &&
        v.plan.start() == run_->plan_start_s) {
        const double t = ctx_.seconds();
        v.plan = Trajectory(t);
        v.plan.append(QuinticSegment::hold(run_->home, v.last_setpoint.yaw_rad));
        v.pilot = enterMode(v.pilot, PilotMode::Hovering, t);
    }
    finish("cancelled");
    return {};
}

}  // namespace ns::station
