#include "app/station/step_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ns::station {

const char* toString(StepAxis a) {
    switch (a) {
        case StepAxis::X:
            return "x";
        case StepAxis::Y:
            return "y";
        case StepAxis::Z:
            return "z";
    }
    return "?";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// First time after tStep the normalised response reaches `level` (interpolated); NaN if never.
double firstCrossing(std::span<const StepSample> s, double tStep, double level,
                     double (*norm)(double, double, double), double from, double to) {
    double prevT = tStep;
    double prevY = 0.0;  // the response starts from the old setpoint
    bool havePrev = false;
    for (const StepSample& p : s) {
        const double y = norm(p.value_m, from, to);
        if (y >= level) {
            if (!havePrev || y == prevY) {
                return p.t_s;
            }
            return prevT + (level - prevY) / (y - prevY) * (p.t_s - prevT);
        }
        prevT = p.t_s;
        prevY = y;
        havePrev = true;
    }
    return kNaN;
}

double normalised(double v, double from, double to) {
    return (v - from) / (to - from);
}

}  // namespace

StepMetrics analyzeStep(std::span<const StepSample> all, double tStep_s, double tEnd_s,
                        double from_m, double to_m, std::optional<double> band_m) {
    StepMetrics m;
    m.from_m = from_m;
    m.to_m = to_m;
    const double step = to_m - from_m;
    m.settle_band_m = band_m ? *band_m : 0.02 * std::fabs(step);
    std::vector<StepSample> s;
    for (const StepSample& p : all) {
        if (p.t_s >= tStep_s && p.t_s <= tEnd_s && std::isfinite(p.value_m)) {
            s.push_back(p);
        }
    }
    std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
    m.samples = s.size();
    if (!(std::fabs(step) > 1e-6)) {
        m.error = "the step has no size";
        return m;
    }
    if (s.size() < 5) {
        m.error = "too few position samples (" + std::to_string(s.size()) + ")";
        return m;
    }
    const std::span<const StepSample> view(s);
    const double t10 = firstCrossing(view, tStep_s, 0.1, normalised, from_m, to_m);
    const double t90 = firstCrossing(view, tStep_s, 0.9, normalised, from_m, to_m);
    m.rise_time_s = std::isfinite(t10) && std::isfinite(t90) ? t90 - t10 : kNaN;

    double peak = -std::numeric_limits<double>::infinity();
    double sum2 = 0.0;
    for (const StepSample& p : s) {
        peak = std::max(peak, normalised(p.value_m, from_m, to_m));
        const double e = p.value_m - to_m;
        sum2 += e * e;
    }
    m.peak_m = from_m + peak * step;
    m.overshoot_pct = std::max(0.0, (peak - 1.0) * 100.0);
    m.rmse_m = std::sqrt(sum2 / static_cast<double>(s.size()));

    // Settled from the moment after the last sample outside the band (interpolated exit).
    const auto outside = [&](const StepSample& p) {
        return std::fabs(p.value_m - to_m) > m.settle_band_m;
    };
    if (outside(s.back())) {
        m.settling_time_s = kNaN;
    } else {
        std::size_t last = s.size();
        for (std::size_t i = s.size(); i-- > 0;) {
            if (outside(s[i])) {
                last = i;
                break;
            }
        }
        if (last == s.size()) {
            m.settling_time_s = s.front().t_s - tStep_s;
        } else {
            const StepSample& a = s[last];
            const StepSample& b = s[last + 1];
            const double ea = std::fabs(a.value_m - to_m), eb = std::fabs(b.value_m - to_m);
            const double f = ea == eb ? 1.0 : (ea - m.settle_band_m) / (ea - eb);
            m.settling_time_s = a.t_s + std::clamp(f, 0.0, 1.0) * (b.t_s - a.t_s) - tStep_s;
        }
    }

    const std::size_t tail = std::max<std::size_t>(1, s.size() / 10);
    double tailSum = 0.0;
    for (std::size_t i = s.size() - tail; i < s.size(); ++i) {
        tailSum += s[i].value_m;
    }
    m.final_error_m = tailSum / static_cast<double>(tail) - to_m;
    if (!(peak >= 0.5)) {
        m.error = "the vehicle did not follow the step (it reached " +
                  std::to_string(static_cast<int>(peak * 100.0)) + " % of it)";
        // Still scored, so the operator sees how far it got; marked not valid.
        return m;
    }
    m.valid = true;
    return m;
}

}  // namespace ns::station
