#pragma once
// What the station checks before it uploads a trajectory (docs/trajectories.md): the trajectory
// sampled as the vehicle evaluates it (every 10 ms by default), its duration, bounding box, peak
// speed and acceleration; the flight volume and the speed / acceleration limits for every vehicle
// that flies it; and the separation of every pair of those vehicles at every sample.
//
// A vehicle flies the trajectory shifted by its offset (with a relative start, the offset is
// its hover point minus the trajectory's first point) and, optionally, after a delay: before it
// starts it holds the first point, after the end the last one.
#include <string>
#include <vector>

#include "app/station/trajectory_file.hpp"
#include "core/math/types.hpp"

namespace ns::station {

inline constexpr double kTrajectoryCheckStep_s = 0.01;

struct TrajectorySummary {
    double duration_s = 0.0;
    ns::Vec3 min_m = ns::Vec3::Zero();  // bounding box of the positions
    ns::Vec3 max_m = ns::Vec3::Zero();
    double peak_speed_m_s = 0.0;
    double peak_speed_at_s = 0.0;
    double peak_accel_m_s2 = 0.0;
    double peak_accel_at_s = 0.0;
    std::size_t samples = 0;
};
TrajectorySummary summarizeTrajectory(const PolyTrajectory& trajectory,
                                      double dt_s = kTrajectoryCheckStep_s);

struct TrajectoryVehicle {
    std::string name;
    ns::Vec3 offset_m = ns::Vec3::Zero();
    double delay_s = 0.0;
};

struct TrajectoryLimits {
    ns::Vec3 volume_min_m = ns::Vec3(-2.0f, -2.0f, 0.0f);
    ns::Vec3 volume_max_m = ns::Vec3(2.0f, 2.0f, 2.0f);
    double max_speed_m_s = 1.0;
    double max_accel_m_s2 = 4.0;
};

enum class TrajectoryIssueKind { OutsideVolume, TooFast, TooHardAcceleration, TooClose };

struct TrajectoryIssue {
    TrajectoryIssueKind kind = TrajectoryIssueKind::OutsideVolume;
    std::string vehicle;  // the vehicle (both names for TooClose, "a and b")
    double time_s = 0.0;  // from the start of the first vehicle
    double value = 0.0;   // the offending position coordinate, speed, acceleration or distance
    double limit = 0.0;
    std::string message;  // a sentence naming the vehicle, the time and the limit
};

// One issue per vehicle and kind: the first sample outside the volume, the fastest and the
// hardest-accelerating sample. With no vehicles the trajectory itself is checked as "trajectory".
std::vector<TrajectoryIssue> checkTrajectoryLimits(const PolyTrajectory& trajectory,
                                                   const std::vector<TrajectoryVehicle>& vehicles,
                                                   const TrajectoryLimits& limits,
                                                   double dt_s = kTrajectoryCheckStep_s);

// Every pair that comes closer than `min_separation_m`, at its closest sample.
std::vector<TrajectoryIssue> checkTrajectorySeparation(
    const PolyTrajectory& trajectory, const std::vector<TrajectoryVehicle>& vehicles,
    double minSeparation_m, double dt_s = kTrajectoryCheckStep_s);

}  // namespace ns::station
