// The engine's step test: the hovering vehicle's streamed setpoint jumps on one axis and back;
// the mocap position is recorded at every tick and both steps are scored (step_test.hpp).
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "app/station/station_engine.hpp"
#include "app/station/station_internal.hpp"

namespace ns::station {

struct StepTestRun {
    StepTestRequest request;
    StationEngine::StepTestDone done;
    std::size_t vehicle = 0;  // index into the engine's vehicles
    double planStart_s = 0.0;
    ns::Vec3 home = ns::Vec3::Zero();
    ns::Vec3 stepped = ns::Vec3::Zero();
    double tStart_s = std::numeric_limits<double>::quiet_NaN();
    double tBack_s = std::numeric_limits<double>::quiet_NaN();
    double lastPose_s = -1.0;
    double lastSeen_s = 0.0;  // when a tracked pose was last recorded
    std::vector<StepSample> position;
    std::vector<StepSample> setpoint;
};

namespace {
constexpr double kMocapGap_s = 0.25;  // longer without a pose aborts the test
}

CommandResult StationEngine::stepTest(const StepTestRequest& request, StepTestDone done) {
    if (stepRun_) {
        return CommandResult::fail("a step test is running already (" + stepRun_->request.vehicle +
                                   ")");
    }
    Vehicle* v = find(request.vehicle);
    if (v == nullptr || !v->spec.enabled) {
        return CommandResult::fail(request.vehicle + ": no such (enabled) vehicle");
    }
    if (v->mode != PilotMode::Hovering) {
        return CommandResult::fail("step test refused: " + request.vehicle + ": " +
                                   toString(v->mode) + ", not hovering");
    }
    if (!(std::fabs(request.amplitude_m) >= 0.01 && std::fabs(request.amplitude_m) <= 2.0) ||
        !(request.hold_s >= 0.5 && request.hold_s <= 20.0)) {
        return CommandResult::fail(
            "step test refused: amplitude must be 0.01–2 m and the hold 0.5–20 s");
    }
    if (!mocapPosition(*v)) {
        return CommandResult::fail("step test refused: " + request.vehicle +
                                   ": not tracked by the motion capture");
    }
    const double t = seconds();
    const TrajectoryPoint from = currentSetpoint(*v, t);
    if (from.v.norm() > 0.05f) {
        return CommandResult::fail("step test refused: " + request.vehicle +
                                   " is still moving to its hover point");
    }
    const int axis = static_cast<int>(request.axis);
    ns::Vec3 to = from.p;
    to[axis] += static_cast<float>(request.amplitude_m);
    if ((to.array() < config_.boundsMin_m.array()).any() ||
        (to.array() > config_.boundsMax_m.array()).any() || to.z() < config_.minFlightHeight_m) {
        return CommandResult::fail("step test refused: the stepped point is outside the bounds");
    }

    // The separation check sees the jump as a quick move there and back.
    const double hold = request.hold_s;
    Trajectory sweep(t);
    sweep.append(Segment::plan(from, to, from.yaw_rad, 0.5));
    TrajectoryPoint at;
    at.p = to;
    at.yaw_rad = from.yaw_rad;
    sweep.append(Segment::plan(at, to, from.yaw_rad, hold - 0.5));
    sweep.append(Segment::plan(at, from.p, from.yaw_rad, 0.5));
    std::vector<PlannedPath> paths{{v->spec.name, sweep}};
    for (auto& o : vehicles_) {
        if (o.get() == v || !o->spec.enabled) {
            continue;
        }
        if (auto path = obstaclePath(*o, t)) {
            paths.push_back({o->spec.name, std::move(*path)});
        }
    }
    if (const auto c = checkSeparation(paths, config_.minSeparation_m)) {
        return CommandResult::fail("step test refused: " + c->message());
    }

    // The real plan: a constant at the stepped point, then a hold at home — two jumps.
    Trajectory plan(t);
    plan.append(Segment::plan(at, to, from.yaw_rad, hold));
    plan.append(Segment::hold(from.p, from.yaw_rad));
    startPlan(*v, plan, t);

    auto run = std::make_shared<StepTestRun>();
    run->request = request;
    run->done = std::move(done);
    run->vehicle = v->index;
    run->planStart_s = t;
    run->home = from.p;
    run->stepped = to;
    run->lastSeen_s = t;
    stepRun_ = run;
    char buf[96];
    std::snprintf(buf, sizeof buf, "step test: %+.2f m on %s, %.1f s each way", request.amplitude_m,
                  toString(request.axis), hold);
    event(v, buf);
    return {};
}

void StationEngine::advanceStepTest(double t) {
    if (!stepRun_) {
        return;
    }
    StepTestRun& r = *stepRun_;
    Vehicle& v = *vehicles_[r.vehicle];
    if ((v.mode != PilotMode::Moving && v.mode != PilotMode::Hovering) ||
        v.plan.start() != r.planStart_s) {
        finishStepTest(std::string("interrupted (") + toString(v.mode) + ")");
        return;
    }
    const int axis = static_cast<int>(r.request.axis);
    // advanceFlight() has streamed this tick's setpoint already: the jumps leave now.
    if (std::isnan(r.tStart_s)) {
        r.tStart_s = t;
    }
    if (std::isnan(r.tBack_s) && t >= r.planStart_s + r.request.hold_s) {
        r.tBack_s = t;
    }
    r.setpoint.push_back({t, static_cast<double>(v.lastSetpoint.p[axis])});
    if (const auto b = tracker_.body(v.spec.mocapId, now()); b && !b->lost) {
        const double seen = toSeconds(b->seen);
        if (seen > r.lastPose_s) {
            r.position.push_back({seen, static_cast<double>(b->pose.position_m[axis])});
            r.lastPose_s = seen;
        }
        r.lastSeen_s = t;
    } else if (t - r.lastSeen_s > kMocapGap_s) {
        finishStepTest("motion capture lost during the test");
        return;
    }
    if (!std::isnan(r.tBack_s) && t >= r.tBack_s + r.request.hold_s) {
        finishStepTest("");
    }
}

void StationEngine::finishStepTest(std::string error) {
    const std::shared_ptr<StepTestRun> run = std::move(stepRun_);
    stepRun_.reset();
    if (!run) {
        return;
    }
    const double t = seconds();
    StepTestResult res;
    res.request = run->request;
    res.error = std::move(error);
    res.tStart_s = std::isnan(run->tStart_s) ? t : run->tStart_s;
    res.tBack_s = std::isnan(run->tBack_s) ? t : run->tBack_s;
    res.tEnd_s = t;
    const int axis = static_cast<int>(run->request.axis);
    const double home = run->home[axis], stepped = run->stepped[axis];
    res.out = analyzeStep(run->position, res.tStart_s, res.tBack_s, home, stepped,
                          run->request.settleBand_m);
    if (!std::isnan(run->tBack_s)) {
        res.back = analyzeStep(run->position, res.tBack_s, res.tEnd_s, stepped, home,
                               run->request.settleBand_m);
    } else {
        res.back.error = "not reached";
    }
    for (const StepSample& s : run->position) {
        res.position.push_back({s.t_s - res.tStart_s, s.value_m});
    }
    for (const StepSample& s : run->setpoint) {
        res.setpoint.push_back({s.t_s - res.tStart_s, s.value_m});
    }
    res.ok = res.error.empty() && res.out.valid && res.back.valid;
    if (res.error.empty() && !res.ok) {
        res.error = !res.out.valid ? "step: " + res.out.error : "step back: " + res.back.error;
    }
    Vehicle* v = vehicles_[run->vehicle].get();
    if (res.ok) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "step test: rise %.2f s, overshoot %.0f %%, settling %.2f s, RMSE %.3f m",
                      res.out.riseTime_s, res.out.overshoot_pct, res.out.settlingTime_s,
                      res.out.rmse_m);
        event(v, buf);
    } else {
        event(v, "step test: " + res.error);
    }
    if (run->done) {
        run->done(res);
    }
}

CommandResult StationEngine::cancelStepTest() {
    if (!stepRun_) {
        return CommandResult::fail("no step test is running");
    }
    Vehicle& v = *vehicles_[stepRun_->vehicle];
    if ((v.mode == PilotMode::Moving || v.mode == PilotMode::Hovering) &&
        v.plan.start() == stepRun_->planStart_s) {
        const double t = seconds();
        v.plan = Trajectory(t);
        v.plan.append(Segment::hold(stepRun_->home, v.lastSetpoint.yaw_rad));
        v.mode = PilotMode::Hovering;
        v.modeSince_s = t;
    }
    finishStepTest("cancelled");
    return {};
}

}  // namespace ns::station
