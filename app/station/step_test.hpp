#pragma once
// The quick step test: a hovering vehicle's position setpoint jumps by `amplitude` on one axis
// (a real step of the streamed setpoint, not a smooth trajectory), holds, and jumps back; the
// motion capture's position along that axis is recorded at every station tick and each of the
// two steps is scored (analyzeStep): rise time 10–90 %, overshoot, settling time and RMSE.
//
// Settling band: 2 % of the step (1 cm for 0.5 m) unless the request gives an absolute band; the
// result says which band was used. RMSE is of (position − commanded setpoint) over the whole
// window of that step, transient included — the number that moves when a gain changes.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ns::station {

enum class StepAxis : uint8_t { X = 0, Y = 1, Z = 2 };
const char* toString(StepAxis a);

struct StepSample {
    double t_s = 0.0;      // station time
    double value_m = 0.0;  // position along the axis
};

struct StepMetrics {
    bool valid = false;
    std::string error;           // why not valid (too few samples, no motion, …)
    double from_m = 0.0;         // setpoint before the step
    double to_m = 0.0;           // setpoint after it
    double rise_time_s = 0;      // 10 % → 90 % of the step; NaN if 90 % was never reached
    double overshoot_pct = 0.0;  // beyond the target, in % of the step (0 if none)
    double settling_time_s = 0;  // from the step until it stays inside the band; NaN if never
    double settle_band_m = 0.0;  // the band (half-width) used
    double rmse_m = 0.0;         // of position − setpoint over [step, end]
    double peak_m = 0.0;         // the extreme position in the step's direction
    double final_error_m = 0.0;  // mean of the last 10 % of the window, minus the target
    std::size_t samples = 0;
};

// Scores one step of the setpoint from `from_m` to `to_m` at `tStep_s`, using the samples in
// [tStep_s, t_end_s]. Crossing times are interpolated linearly between samples. The band is
// `band_m` if given, else 2 % of |to − from|.
StepMetrics analyzeStep(std::span<const StepSample> samples, double tStep_s, double tEnd_s,
                        double from_m, double to_m, std::optional<double> band_m = std::nullopt);

struct StepTestRequest {
    std::string vehicle;
    StepAxis axis = StepAxis::X;
    double amplitude_m = 0.5;            // signed
    double hold_s = 3.0;                 // at the stepped point, then as long back at the start
    std::optional<double> settle_band_m;  // default: 2 % of the amplitude
};

struct StepTestResult {
    bool ok = false;
    std::string error;  // refused or aborted: why
    StepTestRequest request;
    double t_start_s = 0.0;  // when the stepped setpoint was first streamed
    double t_back_s = 0.0;   // when the setpoint returned
    double t_end_s = 0.0;
    StepMetrics out;   // the step away
    StepMetrics back;  // the step back
    // What was recorded, relative to t_start_s: position and setpoint along the axis.
    std::vector<StepSample> position;
    std::vector<StepSample> setpoint;
};

}  // namespace ns::station
