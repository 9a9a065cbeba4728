#pragma once
// Scenario metrics: what nanoswarm-sim reports in its JSON line and what the closed-loop tests
// assert on. Positions are TRUE positions in the mocap frame I_V (what an external observer
// measures), compared with the vehicle's filtered desired position and with the raw reference the
// ground station commanded.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ns::sim {

struct ScenarioMetrics {
    std::string scenario;
    std::uint64_t seed = 0;
    std::string controller;
    double duration_s = 0.0;  // simulated time
    // Tracking over the scenario's metric window.
    double rmse_m = 0.0;      // ‖p − p_d‖ with p_d the filtered desired position (eq. 18)
    double rmse_raw_m = 0.0;  // against the raw commanded setpoint
    double max_err_m = 0.0;   // max ‖p − p_d‖
    double mean_xy_offset_m = 0.0;  // ‖mean(p − p_d) in x–y‖: the static offset the paper blames
    double overshoot_pct = 0.0;
    double max_tilt_deg = 0.0;  // true tilt against gravity over the window
    // Landing.
    bool landing_detected = false;
    std::optional<double> landing_delay_s;  // from first contact
    int false_landings = 0;
    // Collisions.
    int collisions_injected = 0;
    int collisions_detected = 0;       // within the 50 ms target
    int collisions_detected_late = 0;  // after 50 ms but before the bump's window closed
    double collision_delay_max_s = 0.0;
    int false_collisions = 0;
    int collision_direction_errors = 0;  // detected with a direction > 60° off the bump force
    // Upset.
    std::optional<bool> recovered;
    double upset_min_z_m = 0.0;
    std::optional<double> recovery_time_s;
    double final_z_m = 0.0;  // true height (gravity frame) at the end: where it landed
    // Safety events.
    int pose_lost_events = 0;
    int emergency_stops = 0;
    double realtime_factor = 0.0;
    // Non-empty: the controller failed (a plugin returned NaN, ...) and the run ended early.
    std::string failure;
    // A plugin's step times (app/sim/plugin_controller.hpp); in the JSON only for plugins.
    std::uint64_t plugin_steps = 0;
    std::uint64_t plugin_slow_steps = 0;  // over the step budget
    double plugin_worst_step_s = 0.0;
    double plugin_step_budget_s = 0.0;
};

// Running sums for RMSE / max of 3-D errors.
class ErrorStats {
public:
    void add(const Eigen::Vector3d& err_filtered, const Eigen::Vector3d& err_raw);
    std::size_t count() const { return n_; }
    double rmse() const;
    double rmseRaw() const;
    double maxErr() const { return max_; }
    double meanXyOffset() const;

private:
    std::size_t n_ = 0;
    double sum_sq_ = 0.0;
    double sum_sq_raw_ = 0.0;
    double max_ = 0.0;
    Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
};

// Overshoot of a step from `from` to `to`: the largest excursion past `to` along the step
// direction, in percent of the step length.
class StepOvershoot {
public:
    void begin(const Eigen::Vector3d& from, const Eigen::Vector3d& to);
    void add(const Eigen::Vector3d& p);
    double worstPct() const { return worst_pct_; }

private:
    Eigen::Vector3d from_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d dir_ = Eigen::Vector3d::Zero();
    double length_ = 0.0;
    double worst_pct_ = 0.0;
    bool active_ = false;
};

// Bumps against detector events: each bump matches the first event inside its window.
struct BumpWindow {
    double start_s;
    double end_s;  // detections after this no longer count for the bump
    Eigen::Vector3d force_dir;
};
struct CollisionEventRecord {
    double time_s;
    Eigen::Vector3d direction;
};
struct CollisionTally {
    int injected = 0;
    int detected_in_time = 0;
    int detected_late = 0;
    int direction_errors = 0;
    double max_delay_s = 0.0;
    int false_events = 0;
};
// in_time_s: the detection-delay target (50 ms). Events that match no bump and fall inside
// [count_from_s, count_to_s] are false detections.
CollisionTally tallyCollisions(const std::vector<BumpWindow>& bumps,
                               const std::vector<CollisionEventRecord>& events, double in_time_s,
                               double count_from_s, double count_to_s);

// One JSON object (single line). world_params_json is spliced in as "world" (left out if empty).
// s as a JSON string literal: quotes, backslashes and control characters escaped.
std::string jsonString(const std::string& s);

std::string metricsJson(const ScenarioMetrics& m, const std::string& world_params_json,
                        const std::string& overrides_json);

}  // namespace ns::sim
