#pragma once
// Smooth point-to-point trajectories the station streams as setpoints (position, velocity and
// acceleration feed-forward at 50 Hz, as in the paper's ground station), and the separation
// check every multi-vehicle plan passes before it is flown.
//
// A QuinticSegment is the minimum-jerk quintic from any start state (position, velocity,
// acceleration — so a new command can take over a vehicle that is still moving) to rest at the
// goal; yaw follows the same profile along the shorter way round. Its duration comes from the
// speed and acceleration limits: for a rest-to-rest move of length d, the quintic's peak speed is
// 1.875 d/T and its peak acceleration 5.774 d/T².
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/math/types.hpp"

namespace ns::station {

struct PlannedPoint {
    ns::Vec3 p = ns::Vec3::Zero();
    ns::Vec3 v = ns::Vec3::Zero();
    ns::Vec3 a = ns::Vec3::Zero();
    float yaw_rad = 0.0f;
    float yaw_rate_rad_s = 0.0f;
};

struct MotionLimits {
    double max_speed_m_s = 1.0;
    double max_accel_m_s2 = 1.0;
    double max_yaw_rate_rad_s = 1.5;
    double min_duration_s = 0.5;
};

// Shortest rest-to-rest quintic duration for a move of `distance` (and `yaw_change`).
double minimumJerkDuration(double distance_m, double yaw_change_rad, const MotionLimits& limits);

class QuinticSegment {
public:
    QuinticSegment();  // a hold at the origin
    // From `from` (position, velocity, acceleration, yaw) to rest at `to` / `yaw_to` in
    // `duration_s` (> 0; a zero-length hold if duration is 0).
    static QuinticSegment plan(const PlannedPoint& from, const ns::Vec3& to, float yaw_to,
                               double duration_s);
    static QuinticSegment hold(const ns::Vec3& at, float yaw_rad);
    // From `from` to `to`, matching position, velocity and acceleration at both ends (the quintic
    // Hermite): a sampled curve followed piece by piece, as an uploaded trajectory is followed
    // (station_trajectory.cpp). Yaw is taken as given, not the shorter way round.
    static QuinticSegment between(const PlannedPoint& from, const PlannedPoint& to,
                                  double duration_s);

    PlannedPoint sample(double t_s) const;  // clamped to [0, duration]
    double duration() const { return duration_; }
    ns::Vec3 start() const { return sample(0.0).p; }
    ns::Vec3 end() const { return sample(duration_).p; }

private:
    // p(t) = Σ c[k] t^k per axis (t in seconds), yaw the same; double so that long, slow moves
    // end exactly where they should.
    std::array<Eigen::Vector3d, 6> c_{};
    std::array<double, 6> yaw_{};
    double duration_ = 0.0;
};

// Segments one after the other from `start_s` (absolute station time); before the start it
// stays at the first point, after the end at the last.
class Trajectory {
public:
    Trajectory() = default;
    explicit Trajectory(double start_s) : start_(start_s) {}
    void append(const QuinticSegment& s) { segments_.push_back(s); }
    bool empty() const { return segments_.empty(); }
    double start() const { return start_; }
    double end() const;
    bool finished(double t_s) const { return t_s >= end(); }
    PlannedPoint sample(double t_s) const;
    const std::vector<QuinticSegment>& segments() const { return segments_; }

private:
    double start_ = 0.0;
    std::vector<QuinticSegment> segments_;
};

// One vehicle's part of a plan: its trajectory, or a fixed point for a vehicle that stays put
// (hovering, or sitting on the ground) and so is an obstacle to the others.
struct PlannedPath {
    std::string vehicle;
    Trajectory trajectory;
};

struct SeparationConflict {
    std::string a, b;
    double time_s = 0.0;  // absolute station time of the closest approach
    double distance_m = 0.0;
    std::string message() const;
};

// Closest approach of every pair over the plan's time span, exact for motion that is linear
// between samples `dt_s` apart. Returns the worst pair if any comes closer than `min_m`.
std::optional<SeparationConflict> checkSeparation(std::span<const PlannedPath> paths, double min_m,
                                                  double dt_s = 0.01);

// Smallest pairwise distance found (for reports); infinity with fewer than two paths.
double minimumSeparation(std::span<const PlannedPath> paths, double dt_s = 0.01);

}  // namespace ns::station
