#include "app/sim/scenario.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "app/sim/scenario_harness.hpp"
#include "core/pilot/manual_pilot.hpp"
#include "firmware/services/hl_trajectory.hpp"

namespace ns::sim {
namespace {

using Vec3d = Eigen::Vector3d;
constexpr double kPiD = 3.141592653589793;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Thrown out of the scenario script when the external controller has failed: the run ends.
struct ControllerFailed {};

// --- parameter assignments --------------------------------------------------------------------

double parseNumber(const std::string& key, const std::string& text) {
    if (text == "true" || text == "on" || text == "yes") {
        return 1.0;
    }
    if (text == "false" || text == "off" || text == "no") {
        return 0.0;
    }
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
        throw std::invalid_argument("bad value '" + text + "' for " + key + ": not a number");
    }
    return v;
}

// --- one scenario run -------------------------------------------------------------------------

// The harness plus the metric bookkeeping every scenario shares.
struct Run {
    Harness h;
    ErrorStats err;
    StepOvershoot overshoot;
    double max_tilt_deg = 0.0;
    bool sampling = false;
    bool track_errors = true;  // false: only the tilt is sampled (upset)
    Vec3d raw_ref = Vec3d::Zero();
    double false_coll_from_s = kInf;  // false-collision counting window
    double false_coll_to_s = -kInf;
    std::vector<BumpWindow> bumps;
    std::uint64_t ticks = 0;

    Run(const WorldParams& w, const fw::FlightParams& f, std::uint64_t seed) : h(w, f, seed) {}

    fw::Vehicle& v() { return h.vehicle(); }
    FlightState state() { return h.vehicle().state(); }
    double t() const { return h.time_s(); }

    std::function<void(const Harness&)> observer;

    void tick() {
        h.step();
        if (observer) {
            observer(h);
        }
        if (h.vehicle().externalControllerFailed()) {
            throw ControllerFailed{};
        }
        ++ticks;
        if (sampling && ticks % 10 == 0) {
            sample();
        }
    }
    void sample() {
        const TruthState s = h.world().truth();
        const fw::TelemetryFrame& tel = h.tel();
        const Vec3d p = s.position_v_m;
        const Vec3d des(tel.des_x, tel.des_y, tel.des_z);
        if (track_errors) {
            err.add(p - des, p - raw_ref);
            overshoot.add(p);
        }
        max_tilt_deg = std::max(max_tilt_deg, tiltDeg(s.q_bg));
    }
    void run(double duration_s) {
        const auto n = static_cast<long>(std::llround(duration_s / Harness::kTick_s));
        for (long i = 0; i < n; ++i) {
            tick();
        }
    }
    // Steps until pred() holds; false on timeout.
    bool runUntil(const std::function<bool()>& pred, double timeout_s) {
        const double end = t() + timeout_s;
        while (!pred()) {
            if (t() >= end) {
                return false;
            }
            tick();
        }
        return true;
    }
    Vec3d truePos() const { return const_cast<Harness&>(h).world().truth().position_v_m; }

    // Take off (retrying until the vehicle has a pose and accepts) and wait for the climb to
    // end. Marks the world's contact clock once airborne, so landings are timed from the next
    // touch-down. Returns the hover point in I_V.
    Vec3d takeoff(double height_m) {
        const Vec3d origin = truePos();
        if (!runUntil([&] { return v().takeoff(); }, 5.0)) {
            throw std::runtime_error("vehicle refused to take off");
        }
        if (!runUntil([&] { return state() == FlightState::Flying; }, 20.0)) {
            throw std::runtime_error("take-off did not complete");
        }
        h.world().markContactReference();
        false_coll_from_s = t();
        return origin + Vec3d(0.0, 0.0, height_m);
    }
    void land(double timeout_s) {
        false_coll_to_s = t();
        v().land();
        runUntil([&] { return !fsmAirborne(); }, timeout_s);
        run(0.5);
    }
    bool fsmAirborne() {
        const FlightState s = state();
        return s == FlightState::TakingOff || s == FlightState::Flying ||
               s == FlightState::CollisionReaction || s == FlightState::Landing;
    }
    void streamPosition(const Vec3d& p, double yaw = 0.0) {
        Setpoint sp;
        sp.position_m = p.cast<float>();
        sp.yaw_rad = static_cast<float>(yaw);
        h.stream(sp);
        raw_ref = p;
    }
};

void beginWindow(Run& r) {
    r.sampling = true;
}
void endWindow(Run& r) {
    r.sampling = false;
}

// --- the scenarios ----------------------------------------------------------------------------

void hover(Run& r, const fw::FlightParams& fp, std::uint64_t, ScenarioMetrics&) {
    r.run(2.0);  // on the ground: estimator and ground calibration settle
    const Vec3d hover_point = r.takeoff(fp.fsm.takeoff_height_m);
    r.streamPosition(hover_point);
    r.run(2.0);
    beginWindow(r);
    r.run(30.0);
    endWindow(r);
    r.land(15.0);
}

// --- figure8: an uploaded poly4d trajectory, flown by the onboard trajectory planner ---------

// The figure-8 x = a·sin θ, y = (b/2)·sin 2θ around the hover point, θ = ω·φ(t): φ′ ramps
// 0 → 1 in kFig8Ramp_s (smoothstep), stays 1, ramps back to 0, so the 8 starts and ends at rest.
// Peak speed ω·√(a² + b²) = 0.76 m/s at θ = π (Crazyswarm's figure-8 speed).
constexpr double kFig8A_m = 1.0;
constexpr double kFig8B_m = 0.5;
constexpr double kFig8PeakSpeed_m_s = 0.76;
constexpr double kFig8Ramp_s = 2.0;
constexpr int kFig8Pieces = 24;

struct Fig8Clock {
    double omega = kFig8PeakSpeed_m_s / std::sqrt(kFig8A_m * kFig8A_m + kFig8B_m * kFig8B_m);
    double mid_s = (2.0 * kPiD - omega * kFig8Ramp_s) / omega;  // one full loop of θ in all
    double total_s() const { return 2.0 * kFig8Ramp_s + mid_s; }
    // θ and its first three time derivatives.
    std::array<double, 4> theta(double t) const {
        const double T = kFig8Ramp_s;
        double phi, r, dr, ddr;
        if (t < T) {
            const double u = t / T;
            phi = T * (u * u * u - 0.5 * u * u * u * u);
            r = 3 * u * u - 2 * u * u * u;
            dr = (6 * u - 6 * u * u) / T;
            ddr = (6 - 12 * u) / (T * T);
        } else if (t < T + mid_s) {
            phi = 0.5 * T + (t - T);
            r = 1.0, dr = 0.0, ddr = 0.0;
        } else {
            const double u = std::min(1.0, (t - T - mid_s) / T);
            phi = 0.5 * T + mid_s + T * (u - u * u * u + 0.5 * u * u * u * u);
            r = 1.0 - (3 * u * u - 2 * u * u * u);
            dr = -(6 * u - 6 * u * u) / T;
            ddr = -(6 - 12 * u) / (T * T);
        }
        return {omega * phi, omega * r, omega * dr, omega * ddr};
    }
};

// c·sin(kθ(t)) and its first three time derivatives.
std::array<double, 4> sinChain(double c, double k, const std::array<double, 4>& th) {
    const double s = std::sin(k * th[0]), co = std::cos(k * th[0]);
    const double d1 = k * th[1], d2 = k * th[2], d3 = k * th[3];
    return {c * s, c * co * d1, c * (-s * d1 * d1 + co * d2),
            c * (-co * d1 * d1 * d1 - 3.0 * s * d1 * d2 + co * d3)};
}

// The 7th-order polynomial with value and three derivatives q0 at τ = 0 and q1 at τ = T
// (coefficients of τ^k), as a client's trajectory generator would upload it.
std::array<float, 8> hermite7(const std::array<double, 4>& q0, const std::array<double, 4>& q1,
                              double T) {
    // Inverse of the end-condition matrix for d4..d7 (normalised d_k = c_k T^k), as in
    // firmware/services/hl_planner.cpp.
    static constexpr double kInv[4][4] = {{35, -15, 2.5, -1.0 / 6.0},
                                          {-84, 39, -7, 0.5},
                                          {70, -34, 6.5, -0.5},
                                          {-20, 10, -2, 1.0 / 6.0}};
    double d[8] = {q0[0], q0[1] * T, q0[2] * T * T / 2.0, q0[3] * T * T * T / 6.0};
    const double res[4] = {q1[0] - (d[0] + d[1] + d[2] + d[3]),
                           q1[1] * T - (d[1] + 2 * d[2] + 3 * d[3]),
                           q1[2] * T * T - (2 * d[2] + 6 * d[3]), q1[3] * T * T * T - 6 * d[3]};
    for (int i = 0; i < 4; ++i) {
        d[4 + i] = 0.0;
        for (int j = 0; j < 4; ++j) {
            d[4 + i] += kInv[i][j] * res[j];
        }
    }
    std::array<float, 8> c{};
    for (int k = 0; k < 8; ++k) {
        c[static_cast<std::size_t>(k)] = static_cast<float>(d[k] / std::pow(T, k));
    }
    return c;
}

std::vector<crtp::Poly4dPiece> figure8Pieces(const Fig8Clock& clock) {
    std::vector<crtp::Poly4dPiece> pieces(kFig8Pieces);
    const double T = clock.total_s() / kFig8Pieces;
    for (int i = 0; i < kFig8Pieces; ++i) {
        const auto th0 = clock.theta(i * T), th1 = clock.theta((i + 1) * T);
        crtp::Poly4dPiece& p = pieces[static_cast<std::size_t>(i)];
        p.duration_s = static_cast<float>(T);
        p.axes[0] = hermite7(sinChain(kFig8A_m, 1.0, th0), sinChain(kFig8A_m, 1.0, th1), T);
        p.axes[1] =
            hermite7(sinChain(kFig8B_m / 2.0, 2.0, th0), sinChain(kFig8B_m / 2.0, 2.0, th1), T);
    }
    return pieces;
}

// The vehicle flies the uploaded figure-8 (relative to its hover point) as the high-level
// commander does: the onboard planner evaluates the pieces every tick and feeds them as smooth
// setpoints (firmware/services/commander.cpp, HlState::Trajectory). The upload itself is
// acknowledged and retried on the real link, so it goes straight to the planner here.
// rmse_m is against the trajectory, rmse_raw_m too (the reference is the trajectory).
void figure8(Run& r, const fw::FlightParams& fp, std::uint64_t, ScenarioMetrics&) {
    r.run(2.0);
    const Vec3d c0 = r.takeoff(fp.fsm.takeoff_height_m);
    r.streamPosition(c0);
    r.run(3.0);
    const Fig8Clock clock;
    const std::vector<crtp::Poly4dPiece> pieces = figure8Pieces(clock);
    fw::TrajectoryStart how;
    how.relative_position = true;
    how.start_p = c0.cast<float>();
    fw::PiecewiseTrajectory traj;
    if (!traj.load(pieces, how)) {
        throw std::runtime_error("figure8: the generated trajectory was refused");
    }
    r.h.stream(std::nullopt);  // the planner has the vehicle now
    beginWindow(r);
    const double t0 = r.t();
    while (r.t() - t0 < traj.duration_s() + 1.0) {
        const fw::TrajectoryPoint p = traj.eval(static_cast<float>(r.t() - t0));
        Setpoint sp;
        sp.position_m = p.p;
        sp.velocity_m_s = p.v;
        sp.accel_m_s2 = p.a;
        sp.yaw_rad = p.yaw;
        sp.yaw_rate_rad_s = p.yaw_rate;
        r.v().onSetpoint(sp, true);
        r.raw_ref = p.p.cast<double>();
        r.tick();
    }
    endWindow(r);
    r.streamPosition(r.raw_ref);
    r.land(15.0);
}

void step(Run& r, const fw::FlightParams& fp, std::uint64_t, ScenarioMetrics& m) {
    r.run(2.0);
    const Vec3d c0 = r.takeoff(fp.fsm.takeoff_height_m);
    r.streamPosition(c0);
    r.run(3.0);
    const Vec3d corners[4] = {c0 + Vec3d(1, 0, 0), c0 + Vec3d(1, 1, 0), c0 + Vec3d(0, 1, 0), c0};
    Vec3d from = c0;
    double worst = 0.0;
    beginWindow(r);
    for (const Vec3d& to : corners) {
        r.overshoot = StepOvershoot();
        r.overshoot.begin(from, to);
        r.streamPosition(to);
        r.run(5.0);
        worst = std::max(worst, r.overshoot.worstPct());
        from = to;
    }
    endWindow(r);
    m.overshoot_pct = worst;
    r.overshoot = StepOvershoot();
    r.land(15.0);
}

// Seeded stick script: segments of 0.5–2.5 s towards random deflections (a third of them at
// full stick), smoothed like a thumb moves, and pulled back when the setpoint nears the edge
// of a 3 m × 3 m area.
class StickScript {
public:
    explicit StickScript(std::uint64_t seed) : rng_(seed) {}
    Sticks step(double dt, const Vec3d& rel_pos) {
        left_ -= dt;
        if (left_ <= 0.0) {
            left_ = rng_.uniform(0.5, 2.5);
            const bool full = rng_.uniform01() < 0.35;
            const double a = rng_.uniform(0.0, 2.0 * kPiD);
            const double mag = full ? 1.0 : rng_.uniform(0.2, 0.8);
            target_ = Vec3d(mag * std::cos(a), mag * std::sin(a), rng_.uniform(-0.4, 0.4));
            if (rng_.uniform01() < 0.15) {
                target_.setZero();  // let go of the sticks
            }
        }
        for (int i = 0; i < 3; ++i) {
            const double lim = i < 2 ? 1.2 : 0.3;
            if (rel_pos[i] > lim && target_[i] > 0.0) {
                target_[i] = -std::abs(target_[i]) - 0.3;
            }
            if (rel_pos[i] < -lim && target_[i] < 0.0) {
                target_[i] = std::abs(target_[i]) + 0.3;
            }
            target_[i] = std::clamp(target_[i], -1.0, 1.0);
        }
        const double a = 1.0 - std::exp(-dt / 0.12);
        stick_ += a * (target_ - stick_);
        Sticks s;
        s.x = static_cast<float>(stick_.x());
        s.y = static_cast<float>(stick_.y());
        s.z = static_cast<float>(stick_.z());
        return s;
    }

private:
    SimRandom rng_;
    double left_ = 0.0;
    Vec3d target_ = Vec3d::Zero();
    Vec3d stick_ = Vec3d::Zero();
};

void manual(Run& r, const fw::FlightParams& fp, std::uint64_t seed, ScenarioMetrics&) {
    r.run(2.0);
    const Vec3d start = r.takeoff(fp.fsm.takeoff_height_m);
    r.streamPosition(start);
    r.run(2.0);
    ManualPilot pilot;
    pilot.config.bounds_min_m = (start + Vec3d(-1.6, -1.6, -0.4)).cast<float>();
    pilot.config.bounds_max_m = (start + Vec3d(1.6, 1.6, 0.4)).cast<float>();
    pilot.engage(start.cast<float>(), 0.0f, Sticks{});
    StickScript sticks(r.h.world().streamSeed(200 + seed % 1000));
    beginWindow(r);
    const double end = r.t() + 30.0;
    while (r.t() < end) {
        // The gamepad is read and the setpoint streamed at 100 Hz, as the ground station does.
        if (r.ticks % 10 == 0) {
            const Vec3d rel = pilot.setpoint().position_m.cast<double>() - start;
            const Setpoint& sp = pilot.step(0.01f, sticks.step(0.01, rel));
            r.h.stream(sp);
            r.raw_ref = sp.position_m.cast<double>();
        }
        r.tick();
    }
    endWindow(r);
    r.streamPosition(r.raw_ref);
    r.run(2.0);
    r.land(15.0);
}

void landing(Run& r, const fw::FlightParams& fp, std::uint64_t seed, ScenarioMetrics&) {
    const WorldParams& w = r.h.world().params();
    r.run(2.0);
    const Vec3d hover_point = r.takeoff(fp.fsm.takeoff_height_m);
    SimRandom jitter(r.h.world().streamSeed(300 + seed % 1000));
    const double margin = 0.25 * std::min(w.world.box_size_x_m, w.world.box_size_y_m);
    const Vec3d over_box(w.world.box_x_m + jitter.uniform(-margin, margin),
                         w.world.box_y_m + jitter.uniform(-margin, margin), hover_point.z());
    r.streamPosition(hover_point);
    r.run(1.0);
    beginWindow(r);
    r.streamPosition(over_box);
    r.run(5.0);
    endWindow(r);
    r.h.world().markContactReference();  // the landing is timed from the next touch
    r.land(15.0);
    r.run(1.0);
}

void collision(Run& r, const fw::FlightParams& fp, std::uint64_t seed, ScenarioMetrics&) {
    r.run(2.0);
    const Vec3d hover_point = r.takeoff(fp.fsm.takeoff_height_m);
    r.streamPosition(hover_point);
    r.run(3.0);
    // 12 bumps: 8 horizontal around the compass (jittered), 2 from below, 2 from above, in a
    // seeded order; peak 0.05–0.3 N over 20–100 ms, half-sine like a hand's push. 5 s apart:
    // the 3 s reaction and the way back fit in between.
    SimRandom rng(r.h.world().streamSeed(400 + seed % 1000));
    std::vector<Vec3d> dirs;
    for (int k = 0; k < 8; ++k) {
        const double az = k * kPiD / 4.0 + rng.uniform(-0.3, 0.3);
        const double el = rng.uniform(-0.2, 0.2);
        dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
    for (int k = 0; k < 4; ++k) {
        const double az = rng.uniform(0.0, 2.0 * kPiD);
        const double el = (k < 2 ? 1.0 : -1.0) * rng.uniform(1.1, 1.5);
        dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
    for (std::size_t i = dirs.size() - 1; i > 0; --i) {
        const auto j = static_cast<std::size_t>(rng.uniform(0.0, double(i + 1) - 1e-9));
        std::swap(dirs[i], dirs[j]);
    }
    // Strengths evenly over 0.05–0.3 N and durations over 20–100 ms, paired at random except
    // that the weakest push is also the shortest (the hardest case is always in).
    const std::size_t n = dirs.size();
    std::vector<double> durations(n);
    for (std::size_t k = 0; k < n; ++k) {
        durations[k] = 0.02 + 0.08 * double(k) / double(n - 1);
    }
    for (std::size_t i = n - 1; i > 1; --i) {
        const auto j = 1 + static_cast<std::size_t>(rng.uniform(0.0, double(i) - 1e-9));
        std::swap(durations[i], durations[j]);
    }
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) {
        order[k] = k;
    }
    for (std::size_t i = n - 1; i > 0; --i) {
        const auto j = static_cast<std::size_t>(rng.uniform(0.0, double(i + 1) - 1e-9));
        std::swap(order[i], order[j]);
    }
    beginWindow(r);
    double start = r.t() + 0.5;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = order[k];
        const double peak = 0.05 + 0.25 * double(i) / double(n - 1);
        r.h.world().addBump(start, durations[i], peak * dirs[k]);
        r.bumps.push_back({start, start + durations[i] + 0.25, dirs[k]});
        start += 5.0;
    }
    r.run(start - r.t() + 1.0);
    endWindow(r);
    r.land(15.0);
}

void upset(Run& r, const fw::FlightParams&, std::uint64_t seed, ScenarioMetrics& m) {
    SimRandom rng(r.h.world().streamSeed(500 + seed % 1000));
    const double roll = 150.0 * kPiD / 180.0;
    const Quatd q = Quatd(Eigen::AngleAxisd(rng.uniform(-0.5, 0.5), Vec3d::UnitZ())) *
                    Quatd(Eigen::AngleAxisd(roll, Vec3d::UnitX()));
    const Vec3d spin(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(2.0, 5.0));
    const double release_s = r.t();
    r.h.world().resetState(Vec3d(0.0, 0.0, 2.0), q, Vec3d::Zero(), spin);
    // The vehicle boots in the thrower's hand: it starts flying as soon as it has a pose.
    double min_z = 2.0;
    std::optional<double> upright_s;
    bool fell = false;
    const double end = release_s + 6.0;
    r.track_errors = false;
    beginWindow(r);
    while (r.t() < end) {
        if (r.state() == FlightState::Idle) {
            r.v().takeoff();
        }
        r.tick();
        const TruthState s = r.h.world().truth();
        min_z = std::min(min_z, s.position_m.z());
        if (s.position_m.z() < 0.5) {
            fell = true;
        }
        if (!fell && !upright_s && tiltDeg(s.q_bg) < 10.0 && std::abs(s.velocity_m_s.z()) < 0.3) {
            upright_s = r.t() - release_s;
        }
    }
    endWindow(r);
    const TruthState s = r.h.world().truth();
    const bool holding =
        tiltDeg(s.q_bg) < 10.0 && std::abs(s.velocity_m_s.z()) < 0.2 && s.position_m.z() > 0.5;
    m.recovered = !fell && upright_s.has_value() && holding;
    m.upset_min_z_m = min_z;
    m.recovery_time_s = upright_s;
    r.land(15.0);
}

void noDefaults(WorldParams&, fw::FlightParams&) {}
void landingDefaults(WorldParams& w, fw::FlightParams& f) {
    w.world.box_enabled = true;
    f.fsm.takeoff_height_m = 1.0f;
}
void collisionDefaults(WorldParams&, fw::FlightParams& f) {
    f.fsm.takeoff_height_m = 1.0f;
}
void upsetDefaults(WorldParams&, fw::FlightParams& f) {
    f.fsm.takeoff_height_m = 0.05f;
}

// Every scenario: one entry. `defaults` are applied before the user's --set, so those win.
// figure8 is not compared: it feeds the onboard planner's setpoints past the harness's
// ground-station stream, which controller plugins are compared on; it runs on its own
// (`scenario figure8`).
struct ScenarioEntry {
    const char* name;
    void (*defaults)(WorldParams&, fw::FlightParams&);
    void (*fly)(Run&, const fw::FlightParams&, std::uint64_t seed, ScenarioMetrics&);
    bool compared;  // in scenarioNames(): compare and suite run it
};
constexpr std::array kScenarios{
    ScenarioEntry{"hover", noDefaults, hover, true},
    ScenarioEntry{"step", noDefaults, step, true},
    ScenarioEntry{"manual", noDefaults, manual, true},
    ScenarioEntry{"landing", landingDefaults, landing, true},
    ScenarioEntry{"collision", collisionDefaults, collision, true},
    ScenarioEntry{"upset", upsetDefaults, upset, true},
    ScenarioEntry{"figure8", noDefaults, figure8, false},
};

const ScenarioEntry* findScenario(const std::string& name) {
    for (const ScenarioEntry& e : kScenarios) {
        if (name == e.name) {
            return &e;
        }
    }
    return nullptr;
}

std::string overridesJson(const std::vector<std::string>& assignments) {
    std::string out = "{";
    for (std::size_t i = 0; i < assignments.size(); ++i) {
        const auto eq = assignments[i].find('=');
        out += (i ? ",\"" : "\"") + assignments[i].substr(0, eq) + "\":\"" +
               assignments[i].substr(eq + 1) + "\"";
    }
    return out + "}";
}

}  // namespace

const std::vector<std::string>& scenarioNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const ScenarioEntry& e : kScenarios) {
            if (e.compared) {
                n.emplace_back(e.name);
            }
        }
        return n;
    }();
    return names;
}

bool isScenarioName(const std::string& name) {
    return findScenario(name) != nullptr;
}

void applyAssignment(WorldParams& world, fw::FlightParams& flight, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
        throw std::invalid_argument("bad --set '" + assignment + "': expected key=value");
    }
    const std::string key = assignment.substr(0, eq);
    const std::string value = assignment.substr(eq + 1);
    if (trySetWorldParam(world, key, value)) {
        return;
    }
    const fw::ParamDescriptor* d = fw::findParam(key.c_str());
    if (!d) {
        throw std::invalid_argument("unknown parameter '" + key + "' (see nanoswarm-sim params)");
    }
    const double v = parseNumber(key, value);
    const fw::ParamStatus st = fw::setParam(flight, *d, static_cast<float>(v));
    if (st != fw::ParamStatus::Ok) {
        throw std::invalid_argument("bad value '" + value + "' for " + key + ": " +
                                    fw::paramStatusText(st) + " [" + std::to_string(d->min) + ", " +
                                    std::to_string(d->max) + "]");
    }
}

namespace {

// What the run measured, beside what the scenario itself filled in.
void collectRunMetrics(Run& r, ScenarioMetrics& m) {
    m.duration_s = r.t();
    m.final_z_m = r.h.world().truth().position_m.z();
    m.rmse_m = r.err.rmse();
    m.rmse_raw_m = r.err.rmseRaw();
    m.max_err_m = r.err.maxErr();
    m.mean_xy_offset_m = r.err.meanXyOffset();
    m.max_tilt_deg = r.max_tilt_deg;
    m.pose_lost_events = r.h.poseLostEvents();
    m.emergency_stops = r.h.emergencyStops();
}

// The first landing detected after ground contact sets the delay; every other one is false.
void collectLandingMetrics(const Run& r, ScenarioMetrics& m) {
    for (const LandingRecord& l : r.h.landings()) {
        if (l.after_contact && l.first_contact_s) {
            if (!m.landing_detected) {
                m.landing_detected = true;
                m.landing_delay_s = l.time_s - *l.first_contact_s;
            }
        } else {
            ++m.false_landings;
        }
    }
}

void collectCollisionMetrics(const Run& r, ScenarioMetrics& m) {
    const CollisionTally c =
        tallyCollisions(r.bumps, r.h.collisions(), 0.05, r.false_coll_from_s, r.false_coll_to_s);
    m.collisions_injected = c.injected;
    m.collisions_detected = c.detected_in_time;
    m.collisions_detected_late = c.detected_late;
    m.collision_delay_max_s = c.max_delay_s;
    m.false_collisions = c.false_events;
    m.collision_direction_errors = c.direction_errors;
}

void collectPluginMetrics(Run& r, ScenarioMetrics& m) {
    if (const PluginController* p = r.h.plugin()) {
        m.plugin_steps = p->stepStats().steps;
        m.plugin_slow_steps = p->stepStats().slow_steps;
        m.plugin_worst_step_s = p->stepStats().worst_step_s;
        m.plugin_step_budget_s = pluginLimits().step_budget_s;
    }
}

// Flies the scenario; a failed external controller ends it with the plugin's reason.
void flyScenario(const ScenarioEntry& e, Run& r, const fw::FlightParams& flight, std::uint64_t seed,
                 ScenarioMetrics& m) {
    try {
        e.fly(r, flight, seed, m);
    } catch (const ControllerFailed&) {
        m.failure = r.h.plugin() && !r.h.plugin()->failure().empty()
                        ? r.h.plugin()->failure()
                        : "the external controller failed";
    }
}

}  // namespace

ScenarioResult runScenario(const ScenarioOptions& o) {
    const ScenarioEntry* entry = findScenario(o.name);
    if (!entry) {
        throw std::invalid_argument("unknown scenario '" + o.name + "'");
    }
    std::shared_ptr<const PluginLibrary> plugin;
    if (!o.plugin_path.empty()) {
        plugin = PluginLibrary::open(o.plugin_path);
    }
    WorldParams world;
    fw::FlightParams flight = fw::defaultFlightParams();
    fw::applyControllerPreset(flight, o.controller);
    entry->defaults(world, flight);
    for (const std::string& a : o.assignments) {
        applyAssignment(world, flight, a);
    }
    validateWorldParams(world);

    const auto wall0 = std::chrono::steady_clock::now();
    Run r(world, flight, o.seed);
    if (plugin) {
        r.h.attachPlugin(std::make_unique<PluginController>(plugin, o.plugin_config, flight));
    }
    if (!o.csv_path.empty()) {
        r.h.openCsv(o.csv_path, o.csv_every_ticks);
    }
    r.observer = o.observer;
    ScenarioMetrics m;
    m.scenario = o.name;
    m.seed = o.seed;
    m.controller = plugin ? "plugin:" + o.plugin_path : fw::controllerName(o.controller);

    flyScenario(*entry, r, flight, o.seed, m);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    collectRunMetrics(r, m);
    collectLandingMetrics(r, m);
    collectCollisionMetrics(r, m);
    m.realtime_factor = wall_s > 0.0 ? m.duration_s / wall_s : 0.0;
    collectPluginMetrics(r, m);

    ScenarioResult res;
    res.metrics = m;
    res.world = world;
    res.flight = flight;
    res.json = metricsJson(m, worldParamsJson(world), overridesJson(o.assignments));
    return res;
}

std::string paramsListing() {
    std::string out = "# world (simulator) parameters: key, default, unit, description\n";
    out += worldParamsHelp();
    out +=
        "\n# firmware parameters (defaults of the nanoswarm controller; --controller loads "
        "the paper or euler-pid preset first): name, default, unit, [min, max]\n";
    char buf[160];
    for (std::size_t i = 0; i < fw::paramCount(); ++i) {
        const fw::ParamDescriptor& d = fw::paramAt(i);
        const std::string name = std::string(d.group) + "." + d.name;
        std::snprintf(buf, sizeof buf, "%-28s%-14.6g[%s] [%g, %g]%s\n", name.c_str(),
                      static_cast<double>(fw::defaultParam(d)), d.unit, static_cast<double>(d.min),
                      static_cast<double>(d.max), d.read_only ? " read-only" : "");
        out += buf;
    }
    return out;
}

}  // namespace ns::sim
