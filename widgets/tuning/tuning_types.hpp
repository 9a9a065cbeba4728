#pragma once
// Plain data the tuning views show: one parameter as the station's catalogue describes it, and
// the scores of a step test. The app converts its own types to these; the views never see a
// radio or the station.
#include <QString>

#include <optional>
#include <vector>

namespace ns::widgets {

struct TuningParam {
    QString group;
    QString name;
    QString type;  // "float", "uint8", …
    QString unit;  // "" if unknown
    bool read_only = false;
    bool integer = false;
    double min = 0.0;
    double max = 0.0;
    std::optional<double> value;         // what the vehicle reported last
    std::optional<double> default_value;  // the firmware table's
    // What the roster sets at connect (Crazyswarm2's firmware_params) and at which level
    // ("all", "robot_types.cf21", "robots.cf1"); none: the roster leaves it alone.
    std::optional<double> roster_value;
    QString roster_origin;
    QString fullName() const { return group + QLatin1Char('.') + name; }
};

struct ParamValue {
    QString name;  // "group.name"
    double value = 0.0;
};

// Where the tuning panel's Apply goes.
enum class ApplyTarget { Vehicle, Selection, All };

struct StepScores {
    bool valid = false;
    QString error;
    double rise_time_s = 0.0;  // NaN: not reached
    double overshoot_pct = 0.0;
    double settling_time_s = 0.0;  // NaN: never settled
    double settle_band_m = 0.0;
    double rmse_m = 0.0;
};

struct StepTestView {
    QString vehicle;
    QString axis;  // "x", "y", "z"
    double amplitude_m = 0.0;
    QString error;  // empty: ran to the end
    StepScores out;
    StepScores back;
    std::vector<std::pair<double, double>> position;  // (t s from the step, m)
    std::vector<std::pair<double, double>> setpoint;
};

}  // namespace ns::widgets
