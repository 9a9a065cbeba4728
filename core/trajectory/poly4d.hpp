#pragma once
// Evaluation of poly4d trajectories (the pieces of the trajectory memory, core/crtp/memory.hpp):
// the one piece of math the vehicle's planner (firmware/services/hl_trajectory.cpp) and the
// ground station's checks and previews (app/station/trajectory_check.cpp) must agree on, so both
// evaluate through here, in the vehicle's single precision.
#include <cstddef>
#include <span>

#include "core/crtp/memory.hpp"
#include "core/math/types.hpp"

namespace ns::trajectory {

struct Poly4dState {
    Vec3 p = Vec3::Zero();
    Vec3 v = Vec3::Zero();
    Vec3 a = Vec3::Zero();
    float yaw_rad = 0.0f;
    float yaw_rate_rad_s = 0.0f;
};

// Piece polynomials at tau_s from the piece's start (not clamped: the caller decides the range).
Poly4dState evalPoly4dPiece(const crtp::Poly4dPiece& piece, float tau_s);

// The pieces one after the other at t_s from the first piece's start, clamped to the pieces'
// span: before the start the first point, past the end the last piece at its end (with the
// velocity and acceleration it has there). A state at rest at the origin for no pieces.
Poly4dState evalPoly4d(std::span<const crtp::Poly4dPiece> pieces, float t_s);

// Sum of the piece durations (whatever they are: callers check them).
float poly4dDuration(std::span<const crtp::Poly4dPiece> pieces);

}  // namespace ns::trajectory
