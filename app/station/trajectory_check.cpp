#include "app/station/trajectory_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace ns::station {
namespace {

// A hostile file may last 10^30 s: past this many samples the step grows instead.
constexpr double kMaxSamples = 2.0e6;

// The sample grid over [0, end_s]: i·step, and end_s itself as the last sample.
struct SampleGrid {
    double step_s = kTrajectoryCheckStep_s;
    std::size_t count = 1;

    SampleGrid(double end_s, double dt_s) {
        const double end = std::isfinite(end_s) && end_s > 0.0 ? end_s : 0.0;
        step_s = std::max({std::isfinite(dt_s) ? dt_s : 0.0, 1e-4, end / kMaxSamples});
        // The tolerance keeps 3.0 / 0.01 = 300.00000000000006 from adding a sample.
        count = static_cast<std::size_t>(std::ceil(end / step_s - 1e-9)) + 1;
        end_s_ = end;
    }
    double time(std::size_t i) const {
        return i + 1 == count ? end_s_ : static_cast<double>(i) * step_s;
    }

private:
    double end_s_ = 0.0;
};

// Where a vehicle is (and how it moves) at `t_s` of the whole plan.
ns::trajectory::Poly4dState vehicleState(const PolyTrajectory& trajectory,
                                         const TrajectoryVehicle& v, double t_s) {
    const double local = t_s - v.delay_s;
    const bool flying = local >= 0.0 && local <= trajectory.duration_s();
    ns::trajectory::Poly4dState s = trajectory.sample(local);
    s.p += v.offset_m;
    if (!flying) {
        s.v.setZero();  // holding the first or the last point
        s.a.setZero();
        s.yaw_rate_rad_s = 0.0f;
    }
    return s;
}

double planEnd(const PolyTrajectory& trajectory, const std::vector<TrajectoryVehicle>& vehicles) {
    double latest = 0.0;
    for (const auto& v : vehicles) {
        latest = std::max(latest, v.delay_s);
    }
    return latest + trajectory.duration_s();
}

std::string format(const char* fmt, auto... args) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

// The first coordinate of `p` outside the volume: axis index and the bound it crossed.
std::optional<std::pair<int, bool>> outside(const ns::Vec3& p, const TrajectoryLimits& l) {
    for (int a = 0; a < 3; ++a) {
        if (!(p[a] >= l.volume_min_m[a])) {
            return std::pair{a, false};
        }
        if (!(p[a] <= l.volume_max_m[a])) {
            return std::pair{a, true};
        }
    }
    return std::nullopt;
}

TrajectoryIssue volumeIssue(const std::string& name, double t_s, const ns::Vec3& p, int axis,
                            bool above, const TrajectoryLimits& l) {
    static constexpr const char* kAxis[3] = {"x", "y", "z"};
    TrajectoryIssue issue;
    issue.kind = TrajectoryIssueKind::OutsideVolume;
    issue.vehicle = name;
    issue.time_s = t_s;
    issue.value = p[axis];
    issue.limit = above ? l.volume_max_m[axis] : l.volume_min_m[axis];
    issue.message = format("%s leaves the flight volume at t = %.2f s: %s = %.3f m, %s %.3f m",
                           name.c_str(), t_s, kAxis[axis], issue.value,
                           above ? "above the maximum" : "below the minimum", issue.limit);
    return issue;
}

// The worst sample of one vehicle for speed and acceleration, and the first outside the volume.
struct VehicleExtremes {
    std::optional<TrajectoryIssue> volume;
    double speed = 0.0, speed_at = 0.0, accel = 0.0, accel_at = 0.0;
};

VehicleExtremes scanVehicle(const PolyTrajectory& trajectory, const TrajectoryVehicle& v,
                            const TrajectoryLimits& limits, const SampleGrid& grid) {
    VehicleExtremes out;
    for (std::size_t i = 0; i < grid.count; ++i) {
        const double t = grid.time(i);
        const auto s = vehicleState(trajectory, v, t);
        if (!out.volume) {
            if (const auto o = outside(s.p, limits)) {
                out.volume = volumeIssue(v.name, t, s.p, o->first, o->second, limits);
            }
        }
        if (const double speed = s.v.norm(); speed > out.speed) {
            out.speed = speed;
            out.speed_at = t;
        }
        if (const double accel = s.a.norm(); accel > out.accel) {
            out.accel = accel;
            out.accel_at = t;
        }
    }
    return out;
}

TrajectoryIssue limitIssue(TrajectoryIssueKind kind, const std::string& name, double t_s,
                           double value, double limit) {
    TrajectoryIssue issue{kind, name, t_s, value, limit, {}};
    issue.message =
        kind == TrajectoryIssueKind::TooFast
            ? format("%s flies %.3f m/s at t = %.2f s, above the speed limit %.3f m/s",
                     name.c_str(), value, t_s, limit)
            : format("%s accelerates at %.3f m/s² at t = %.2f s, above the limit %.3f m/s²",
                     name.c_str(), value, t_s, limit);
    return issue;
}

}  // namespace

TrajectorySummary summarizeTrajectory(const PolyTrajectory& trajectory, double dt_s) {
    TrajectorySummary out;
    out.duration_s = trajectory.duration_s();
    if (trajectory.empty()) {
        return out;
    }
    const SampleGrid grid(out.duration_s, dt_s);
    out.samples = grid.count;
    out.min_m = out.max_m = trajectory.sample(0.0).p;
    for (std::size_t i = 0; i < grid.count; ++i) {
        const double t = grid.time(i);
        const auto s = trajectory.sample(t);
        out.min_m = out.min_m.cwiseMin(s.p);
        out.max_m = out.max_m.cwiseMax(s.p);
        if (s.v.norm() > out.peak_speed_m_s) {
            out.peak_speed_m_s = s.v.norm();
            out.peak_speed_at_s = t;
        }
        if (s.a.norm() > out.peak_accel_m_s2) {
            out.peak_accel_m_s2 = s.a.norm();
            out.peak_accel_at_s = t;
        }
    }
    return out;
}

std::vector<TrajectoryIssue> checkTrajectoryLimits(const PolyTrajectory& trajectory,
                                                   const std::vector<TrajectoryVehicle>& vehicles,
                                                   const TrajectoryLimits& limits, double dt_s) {
    std::vector<TrajectoryIssue> issues;
    if (trajectory.empty()) {
        return issues;
    }
    const std::vector<TrajectoryVehicle> flying =
        vehicles.empty() ? std::vector<TrajectoryVehicle>{{"trajectory", {}, 0.0}} : vehicles;
    const SampleGrid grid(planEnd(trajectory, flying), dt_s);
    for (const auto& v : flying) {
        const VehicleExtremes e = scanVehicle(trajectory, v, limits, grid);
        if (e.volume) {
            issues.push_back(*e.volume);
        }
        if (!(e.speed <= limits.max_speed_m_s)) {
            issues.push_back(limitIssue(TrajectoryIssueKind::TooFast, v.name, e.speed_at, e.speed,
                                        limits.max_speed_m_s));
        }
        if (!(e.accel <= limits.max_accel_m_s2)) {
            issues.push_back(limitIssue(TrajectoryIssueKind::TooHardAcceleration, v.name,
                                        e.accel_at, e.accel, limits.max_accel_m_s2));
        }
    }
    return issues;
}

std::vector<TrajectoryIssue> checkTrajectorySeparation(
    const PolyTrajectory& trajectory, const std::vector<TrajectoryVehicle>& vehicles,
    double minSeparation_m, double dt_s) {
    std::vector<TrajectoryIssue> issues;
    const std::size_t n = vehicles.size();
    if (trajectory.empty() || n < 2) {
        return issues;
    }
    const SampleGrid grid(planEnd(trajectory, vehicles), dt_s);
    // Closest approach of every pair (i < j), row-major.
    std::vector<double> closest(n * n, std::numeric_limits<double>::infinity());
    std::vector<double> closestAt(n * n, 0.0);
    std::vector<ns::Vec3> at(n);
    for (std::size_t s = 0; s < grid.count; ++s) {
        const double t = grid.time(s);
        for (std::size_t i = 0; i < n; ++i) {
            at[i] = vehicleState(trajectory, vehicles[i], t).p;
        }
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = i + 1; j < n; ++j) {
                const double d = (at[i] - at[j]).norm();
                if (d < closest[i * n + j]) {
                    closest[i * n + j] = d;
                    closestAt[i * n + j] = t;
                }
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const double d = closest[i * n + j];
            if (!(d >= minSeparation_m)) {
                const std::string pair = vehicles[i].name + " and " + vehicles[j].name;
                TrajectoryIssue issue{TrajectoryIssueKind::TooClose,
                                      pair,
                                      closestAt[i * n + j],
                                      d,
                                      minSeparation_m,
                                      {}};
                issue.message =
                    format("%s come within %.3f m of each other at t = %.2f s (separation %.3f m)",
                           pair.c_str(), d, issue.time_s, minSeparation_m);
                issues.push_back(std::move(issue));
            }
        }
    }
    return issues;
}

}  // namespace ns::station
