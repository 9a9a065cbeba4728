#pragma once
// Trajectories the station writes itself (docs/trajectories.md): a figure-8 and a circle, as
// poly4d pieces the vehicle's planner flies. Both start and end at rest at the origin (the start
// point, so a vehicle flies them from its hover with a relative start), stay at the start height,
// keep yaw 0, and are smooth: the pieces match position, velocity, acceleration and jerk at every
// joint.
//
// How: the path is a curve c(θ); θ(t) speeds up from rest with a smootherstep ramp
// (6u⁵ − 15u⁴ + 10u³ of the angular rate), runs at a constant rate, and slows down the same way,
// so the requested peak speed is reached on the constant part. Each piece is the degree-7
// polynomial with the curve's value and first three time derivatives at both of its ends.
#include <optional>
#include <string>

#include "app/station/trajectory_file.hpp"

namespace ns::station {

struct TrajectoryRamp {
    double ramp_s = 2.0;  // speeding up and slowing down each; shortened if the loop is shorter
    int pieces = 0;       // 0: about one every 0.5 s, at most the memory's 31
};

// x = (width/2)·sin θ, y = (height/2)·sin 2θ, θ from 0 to 2π: the lemniscate-like 8 of
// Crazyswarm's figure8.csv, crossing itself at the start. Peak speed at both crossings of the
// centre, ω·√(width²/4 + height²).
struct Figure8Spec {
    double width_m = 2.0;   // x extent
    double height_m = 1.0;  // y extent
    double peak_speed_m_s = 0.76;
    TrajectoryRamp ramp;
};

// Counter-clockwise around (0, radius), from the origin, `loops` times round.
struct CircleSpec {
    double radius_m = 0.5;
    double speed_m_s = 0.5;
    int loops = 1;
    TrajectoryRamp ramp;
};

struct GeneratedTrajectory {
    std::optional<PolyTrajectory> trajectory;
    std::string error;  // why nothing was generated (a size or speed not positive, …)
};

GeneratedTrajectory generateFigure8(const Figure8Spec& spec);
GeneratedTrajectory generateCircle(const CircleSpec& spec);

}  // namespace ns::station
