#include "app/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ns::sim {

void ErrorStats::add(const Eigen::Vector3d& err_filtered, const Eigen::Vector3d& err_raw) {
    ++n_;
    const double e2 = err_filtered.squaredNorm();
    sum_sq_ += e2;
    sum_sq_raw_ += err_raw.squaredNorm();
    max_ = std::max(max_, std::sqrt(e2));
    sum_ += err_filtered;
}

double ErrorStats::rmse() const {
    return n_ ? std::sqrt(sum_sq_ / double(n_)) : 0.0;
}

double ErrorStats::rmseRaw() const {
    return n_ ? std::sqrt(sum_sq_raw_ / double(n_)) : 0.0;
}

double ErrorStats::meanXyOffset() const {
    return n_ ? std::hypot(sum_.x(), sum_.y()) / double(n_) : 0.0;
}

void StepOvershoot::begin(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    from_ = from;
    const Eigen::Vector3d d = to - from;
    length_ = d.norm();
    active_ = length_ > 1e-6;
    dir_ = active_ ? Eigen::Vector3d(d / length_) : Eigen::Vector3d::Zero();
}

void StepOvershoot::add(const Eigen::Vector3d& p) {
    if (!active_) {
        return;
    }
    const double along = (p - from_).dot(dir_);
    const double pct = 100.0 * (along - length_) / length_;
    worst_pct_ = std::max(worst_pct_, pct);
}

CollisionTally tallyCollisions(const std::vector<BumpWindow>& bumps,
                               const std::vector<CollisionEventRecord>& events, double in_time_s,
                               double count_from_s, double count_to_s) {
    CollisionTally t;
    t.injected = static_cast<int>(bumps.size());
    std::vector<bool> used(events.size(), false);
    for (const BumpWindow& b : bumps) {
        for (std::size_t i = 0; i < events.size(); ++i) {
            const CollisionEventRecord& e = events[i];
            if (used[i] || e.time_s < b.start_s || e.time_s > b.end_s) {
                continue;
            }
            used[i] = true;
            const double delay = e.time_s - b.start_s;
            if (delay <= in_time_s + 1e-9) {
                ++t.detected_in_time;
            } else {
                ++t.detected_late;
            }
            t.max_delay_s = std::max(t.max_delay_s, delay);
            // cos 60° = 0.5: the reaction moves the vehicle along c_d, so a wrong direction
            // matters even when the detection is on time.
            if (e.direction.dot(b.force_dir) < 0.5) {
                ++t.direction_errors;
            }
            break;
        }
    }
    for (std::size_t i = 0; i < events.size(); ++i) {
        if (used[i]) {
            continue;
        }
        // Events inside any bump window (a second event for the same bump) are not false.
        bool in_window = false;
        for (const BumpWindow& b : bumps) {
            in_window = in_window || (events[i].time_s >= b.start_s && events[i].time_s <= b.end_s);
        }
        if (!in_window && events[i].time_s >= count_from_s && events[i].time_s <= count_to_s) {
            ++t.false_events;
        }
    }
    return t;
}

namespace {

std::string num(double v) {
    if (!std::isfinite(v)) {
        return "null";
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char esc[8];  // a control character (a newline in a plugin's message) as \u00XX
            std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(c));
            out += esc;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string metricsJson(const ScenarioMetrics& m, const std::string& world_params_json,
                        const std::string& overrides_json) {
    std::ostringstream o;
    auto opt = [](const std::optional<double>& v) { return v ? num(*v) : std::string("null"); };
    o << "{\"scenario\":" << jsonString(m.scenario) << ",\"seed\":" << m.seed
      << ",\"controller\":" << jsonString(m.controller) << ",\"duration_s\":" << num(m.duration_s)
      << ",\"rmse_m\":" << num(m.rmse_m) << ",\"rmse_raw_m\":" << num(m.rmse_raw_m)
      << ",\"max_err_m\":" << num(m.max_err_m)
      << ",\"mean_xy_offset_m\":" << num(m.mean_xy_offset_m)
      << ",\"overshoot_pct\":" << num(m.overshoot_pct)
      << ",\"max_tilt_deg\":" << num(m.max_tilt_deg)
      << ",\"landing_detected\":" << (m.landing_detected ? "true" : "false")
      << ",\"landing_delay_s\":" << opt(m.landing_delay_s)
      << ",\"false_landings\":" << m.false_landings
      << ",\"collisions_injected\":" << m.collisions_injected
      << ",\"collisions_detected\":" << m.collisions_detected
      << ",\"collisions_detected_late\":" << m.collisions_detected_late
      << ",\"collision_delay_max_s\":" << num(m.collision_delay_max_s)
      << ",\"false_collisions\":" << m.false_collisions
      << ",\"collision_direction_errors\":" << m.collision_direction_errors
      << ",\"recovered\":" << (m.recovered ? (*m.recovered ? "true" : "false") : "null")
      << ",\"upset_min_z_m\":" << num(m.upset_min_z_m)
      << ",\"recovery_time_s\":" << opt(m.recovery_time_s) << ",\"final_z_m\":" << num(m.final_z_m)
      << ",\"pose_lost_events\":" << m.pose_lost_events
      << ",\"emergency_stops\":" << m.emergency_stops
      << ",\"realtime_factor\":" << num(m.realtime_factor)
      << ",\"failure\":" << (m.failure.empty() ? std::string("null") : jsonString(m.failure))
      << (m.controller.rfind("plugin:", 0) == 0
              ? ",\"plugin_steps\":" + std::to_string(m.plugin_steps) +
                    ",\"plugin_slow_steps\":" + std::to_string(m.plugin_slow_steps) +
                    ",\"plugin_worst_step_ms\":" + num(m.plugin_worst_step_s * 1e3) +
                    ",\"plugin_step_budget_ms\":" + num(m.plugin_step_budget_s * 1e3)
              : std::string())
      << ",\"overrides\":" << overrides_json
      << (world_params_json.empty() ? "" : ",\"world\":" + world_params_json) << "}";
    return o.str();
}

}  // namespace ns::sim
