// Step-test scoring on synthetic responses with known answers, and the step test flown on a
// simulated vehicle: plausible numbers, and a softer position gain measurably slows the rise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/station/step_test.hpp"
#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::StepSample;

namespace {

constexpr double kPi = 3.14159265358979;

template <class F>
std::vector<StepSample> sampled(F y, double t0, double t1, double dt) {
    std::vector<StepSample> s;
    for (double t = t0; t <= t1 + 1e-12; t += dt) {
        s.push_back({t, y(t)});
    }
    return s;
}

// Root of f on [a, b] (f(a) < 0 < f(b)).
template <class F>
double bisect(F f, double a, double b) {
    for (int i = 0; i < 100; ++i) {
        const double m = 0.5 * (a + b);
        (f(m) < 0.0 ? a : b) = m;
    }
    return 0.5 * (a + b);
}

}  // namespace

TEST(StepMetrics, FirstOrderResponseMatchesTheAnalyticValues) {
    const double tau = 0.3, t0 = 2.0, from = 1.0, to = 1.5, T = 4.0;
    const auto y = [&](double t) { return to + (from - to) * std::exp(-(t - t0) / tau); };
    const auto s = sampled(y, t0, t0 + T, 0.001);
    const auto m = ns::station::analyzeStep(s, t0, t0 + T, from, to);
    ASSERT_TRUE(m.valid) << m.error;
    EXPECT_NEAR(m.rise_time_s, tau * std::log(9.0), 1e-3);
    EXPECT_NEAR(m.overshoot_pct, 0.0, 1e-9);
    EXPECT_NEAR(m.settle_band_m, 0.01, 1e-12);  // 2 % of 0.5 m
    EXPECT_NEAR(m.settling_time_s, tau * std::log(50.0), 2e-3);
    const double step = to - from;
    const double rmse =
        std::fabs(step) * std::sqrt(tau / (2.0 * T) * (1.0 - std::exp(-2.0 * T / tau)));
    EXPECT_NEAR(m.rmse_m, rmse, 2e-3);
    EXPECT_NEAR(m.final_error_m, 0.0, 1e-4);

    // Coarse 50 Hz samples (the station's tick): interpolation keeps the rise within a tick.
    const auto coarse =
        ns::station::analyzeStep(sampled(y, t0, t0 + T, 0.02), t0, t0 + T, from, to);
    EXPECT_NEAR(coarse.rise_time_s, tau * std::log(9.0), 0.02);
    EXPECT_NEAR(coarse.settling_time_s, tau * std::log(50.0), 0.02);

    // The same step downwards, and a 5 cm band instead of 2 %.
    const auto yd = [&](double t) { return from + (to - from) * std::exp(-(t - t0) / tau); };
    const auto md =
        ns::station::analyzeStep(sampled(yd, t0, t0 + T, 0.001), t0, t0 + T, to, from, 0.05);
    ASSERT_TRUE(md.valid) << md.error;
    EXPECT_NEAR(md.rise_time_s, tau * std::log(9.0), 1e-3);
    EXPECT_NEAR(md.settling_time_s, tau * std::log(10.0), 2e-3);  // 0.05 m = 10 % of the step
}

TEST(StepMetrics, UnderdampedSecondOrderOvershootAndRiseMatchTheAnalyticResponse) {
    for (const double zeta : {0.2, 0.4, 0.6}) {
        const double wn = 6.0, t0 = 0.5, T = 6.0;
        const double wd = wn * std::sqrt(1.0 - zeta * zeta);
        const double phi = std::acos(zeta);
        // Unit step response from 0 to 1.
        const auto unit = [&](double t) {
            return 1.0 -
                   std::exp(-zeta * wn * t) / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t + phi);
        };
        const auto y = [&](double t) { return 0.2 + 0.5 * unit(t - t0); };
        const auto m =
            ns::station::analyzeStep(sampled(y, t0, t0 + T, 0.001), t0, t0 + T, 0.2, 0.7);
        ASSERT_TRUE(m.valid) << m.error;
        const double os = 100.0 * std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
        EXPECT_NEAR(m.overshoot_pct, os, 0.05) << "zeta " << zeta;
        const double tp = kPi / wd;  // the first peak: the rise ends before it
        const double t10 = bisect([&](double t) { return unit(t) - 0.1; }, 0.0, tp);
        const double t90 = bisect([&](double t) { return unit(t) - 0.9; }, 0.0, tp);
        EXPECT_NEAR(m.rise_time_s, t90 - t10, 1e-3) << "zeta " << zeta;
        EXPECT_NEAR(m.peak_m, 0.7 + 0.5 * os / 100.0, 1e-4);
        // Settling (2 %): inside the envelope bound, and after the last extreme that is outside.
        const double envelope = -std::log(0.02 * std::sqrt(1.0 - zeta * zeta)) / (zeta * wn);
        EXPECT_LE(m.settling_time_s, envelope + 1e-3) << "zeta " << zeta;
        EXPECT_GE(m.settling_time_s, envelope - kPi / wd) << "zeta " << zeta;
    }
}

TEST(StepMetrics, NoResponseOrNoSamplesIsNotValidAndSaysWhy) {
    const auto flat = sampled([](double) { return 0.0; }, 0.0, 3.0, 0.02);
    const auto m = ns::station::analyzeStep(flat, 0.0, 3.0, 0.0, 0.5);
    EXPECT_FALSE(m.valid);
    EXPECT_FALSE(m.error.empty());
    EXPECT_TRUE(std::isnan(m.rise_time_s));
    EXPECT_TRUE(std::isnan(m.settling_time_s));
    const auto few =
        ns::station::analyzeStep(std::vector<StepSample>{{0.1, 0.4}}, 0.0, 3.0, 0.0, 0.5);
    EXPECT_FALSE(few.valid);
    EXPECT_NE(few.error.find("samples"), std::string::npos);
    EXPECT_FALSE(ns::station::analyzeStep(flat, 0.0, 3.0, 0.5, 0.5).valid);
}

namespace {

// Takes off, optionally changes gains, flies one x step test; the result.
ns::station::StepTestResult flyStep(const std::vector<std::pair<std::string, double>>& gains) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    std::string why;
    EXPECT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    for (const auto& [name, value] : gains) {
        std::optional<ns::radio::ParamResult> reply;
        EXPECT_TRUE(
            r.station->writeParam("cf1", name, value, [&](const auto& p) { reply = p; }).ok);
        EXPECT_TRUE(r.runUntil([&] { return reply.has_value(); }, 5s));
        EXPECT_TRUE(reply && reply->ok());
    }
    r.run(1500ms);
    std::optional<ns::station::StepTestResult> res;
    ns::station::StepTestRequest q;
    q.vehicle = "cf1";
    q.axis = ns::station::StepAxis::X;
    q.amplitude_m = 0.5;
    q.hold_s = 5.0;
    const auto c = r.station->stepTest(q, [&](const ns::station::StepTestResult& x) { res = x; });
    EXPECT_TRUE(c.ok) << c.message;
    EXPECT_FALSE(r.station->stepTest(q, {}).ok);  // one at a time
    EXPECT_TRUE(r.runUntil([&] { return res.has_value(); }, 15s)) << r.describe();
    return res.value_or(ns::station::StepTestResult{});
}

}  // namespace

TEST(StepTest, OnASimulatedVehicleGivesPlausibleNumbersAndFollowsTheFilterGain) {
    const auto base = flyStep({});
    ASSERT_TRUE(base.ok) << base.error;
    EXPECT_GT(base.out.rise_time_s, 0.05);
    EXPECT_LT(base.out.rise_time_s, 3.0);
    EXPECT_LT(base.out.overshoot_pct, 60.0);
    EXPECT_TRUE(std::isfinite(base.out.settling_time_s));
    EXPECT_GT(base.out.rmse_m, 0.02);  // the transient is in it
    EXPECT_LT(base.out.rmse_m, 0.4);
    EXPECT_NEAR(base.out.to_m - base.out.from_m, 0.5, 1e-4);
    EXPECT_TRUE(base.back.valid) << base.back.error;
    EXPECT_NEAR(base.back.to_m - base.back.from_m, -0.5, 1e-4);
    EXPECT_NEAR(base.t_back_s - base.t_start_s, 5.0, 0.03);
    // The setpoint really jumps: consecutive streamed setpoints differ by the whole step.
    double biggest = 0.0;
    for (std::size_t i = 1; i < base.setpoint.size(); ++i) {
        biggest =
            std::max(biggest, std::fabs(base.setpoint[i].value_m - base.setpoint[i - 1].value_m));
    }
    EXPECT_NEAR(biggest, 0.5, 1e-4);
    EXPECT_GT(base.position.size(), 200u);

    // The setpoint filter's Λ (eq. 18) halved, 5 → 2.5 rad/s: the filtered reference and its
    // feed-forward are what the vehicle tracks, so the rise takes about twice as long. (K_p
    // alone barely moves it: 6 → 3 measured 0.752 → 0.751 s, the feed-forward does the work.)
    const auto soft = flyStep({{"posFilt.lamSp", 2.5}});
    ASSERT_TRUE(soft.out.samples > 0) << soft.error;
    ASSERT_TRUE(std::isfinite(soft.out.rise_time_s)) << soft.error;
    for (const auto* r : {&base, &soft}) {
        std::printf(
            "step x 0.5 m (%s): rise %.3f s, overshoot %.1f %%, settling %.3f s (band %.3f m), "
            "RMSE %.4f m; back: rise %.3f s, overshoot %.1f %%\n",
            r == &base ? "default gains" : "posFilt.lamSp 2.5", r->out.rise_time_s,
            r->out.overshoot_pct, r->out.settling_time_s, r->out.settle_band_m, r->out.rmse_m,
            r->back.rise_time_s, r->back.overshoot_pct);
    }
    EXPECT_GT(soft.out.rise_time_s, base.out.rise_time_s * 1.6)
        << "base " << base.out.rise_time_s << " s, soft " << soft.out.rise_time_s << " s";
}

TEST(StepTest, RefusedUnlessHoveringAndInsideTheBounds) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    ns::station::StepTestRequest q;
    q.vehicle = "cf1";
    EXPECT_FALSE(r.station->stepTest(q, {}).ok);  // on the ground
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(1.0f, &why)) << why;
    r.run(1s);
    q.axis = ns::station::StepAxis::Z;
    q.amplitude_m = -0.9;  // below the minimum flight height
    const auto low = r.station->stepTest(q, {});
    EXPECT_FALSE(low.ok);
    EXPECT_NE(low.message.find("bounds"), std::string::npos) << low.message;
    q.vehicle = "cf7";
    EXPECT_FALSE(r.station->stepTest(q, {}).ok);
    // Cancel mid-test: the vehicle is back at its hover point, the result says cancelled.
    q.vehicle = "cf1";
    q.amplitude_m = 0.3;
    std::optional<ns::station::StepTestResult> res;
    ASSERT_TRUE(r.station->stepTest(q, [&](const auto& x) { res = x; }).ok);
    r.run(500ms);
    EXPECT_TRUE(r.station->stepTestRunning());
    ASSERT_TRUE(r.station->cancelStepTest().ok);
    ASSERT_TRUE(res.has_value());
    EXPECT_FALSE(res->ok);
    EXPECT_EQ(res->error, "cancelled");
    EXPECT_FALSE(r.station->stepTestRunning());
    r.run(3s);
    const auto s = r.station->status("cf1");
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->mode, ns::station::PilotMode::Hovering);
    EXPECT_NEAR(s->position_m.z(), 1.0, 0.05);
}
