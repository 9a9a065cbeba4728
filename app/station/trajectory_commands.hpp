#pragma once
// What the engine's trajectory commands take and give back (station_engine.hpp has the commands,
// station_trajectory.cpp does the work, docs/trajectories.md "In the station"): the trajectory the
// station holds (a file or a generated figure-8 / circle), how it is to be flown (time scale,
// relative start, reversed — the fields of START_TRAJECTORY_2), the check of the vehicles that
// would fly it, and each vehicle's upload.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/station/trajectory_check.hpp"
#include "app/station/trajectory_file.hpp"
#include "core/math/types.hpp"

namespace ns::station {

enum class TrajectoryShape : uint8_t { Figure8, Circle };
const char* toString(TrajectoryShape s);

// A generated trajectory (trajectory_generator.hpp) lifted to `height_m`: the figure-8 `size_m`
// wide and half as deep, the circle `size_m` across; `peak_speed_m_s` is the figure-8's speed at
// the centre and the circle's speed round.
struct TrajectoryGenerateSpec {
    TrajectoryShape shape = TrajectoryShape::Figure8;
    double size_m = 2.0;
    double peak_speed_m_s = 0.5;
    double height_m = 1.0;
};

// START_TRAJECTORY_2's options. Relative: every vehicle flies the trajectory from where it
// hovers (its first point moved there), so a swarm keeps its spacing; absolute: from the
// trajectory's own coordinates, which only one vehicle can do at a time.
struct TrajectoryFlightOptions {
    double time_scale = 1.0;  // > 1 slower (the firmware's piece time = t / time_scale)
    bool relative = true;
    bool reversed = false;
};

// The trajectory the station holds. `generation` counts loads, so an upload of an older one is
// told apart from this one.
struct HeldTrajectory {
    std::string source;  // the file, or "figure-8 2.0 m at 0.50 m/s, 1.0 m high"
    PolyTrajectory trajectory;
    TrajectorySummary summary;
    uint64_t generation = 0;
};

struct TrajectoryVehicleCheck {
    std::string vehicle;
    ns::Vec3 offset_m = ns::Vec3::Zero();  // what is added to the trajectory's points
    bool ok = true;
    std::string reason;  // why not (every issue of this vehicle, "; "-joined)
};

struct TrajectoryCheckReport {
    bool ok = false;
    std::string summary;  // one line: duration, size, peak speed, and pass / how many failed
    std::vector<TrajectoryVehicleCheck> vehicles;
    std::vector<TrajectoryIssue> issues;
};

enum class TrajectoryUploadPhase : uint8_t { None, Uploading, Defined, Failed };
const char* toString(TrajectoryUploadPhase p);

struct TrajectoryVehicleUpload {
    std::string vehicle;
    TrajectoryUploadPhase phase = TrajectoryUploadPhase::None;
    double progress = 0.0;            // 0..1 of the memory write
    std::optional<uint64_t> defined;  // the generation the vehicle has defined, if any
    std::string error;                // Failed: why
};

// The held trajectory as the vehicle evaluates it with these options: durations times the time
// scale, and, reversed, from its end back to its start (hl_trajectory.cpp of the firmware).
PolyTrajectory asFlown(const PolyTrajectory& trajectory, const TrajectoryFlightOptions& how);
// Every position moved by `shift_m` (the generator's trajectories start at the origin).
PolyTrajectory shifted(const PolyTrajectory& trajectory, const ns::Vec3& shift_m);

}  // namespace ns::station
