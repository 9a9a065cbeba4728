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

// How a START_TRAJECTORY plays the pieces back: its time scale (> 1 slower: piece time
// t / time_scale) and reversed (from the end back to the start).
struct Poly4dPlayback {
    float time_scale = 1.0f;
    bool reversed = false;
};

// The pieces played back at t_s from the start, t_s clamped to [0, raw_duration_s × time_scale]:
// d/dt of p(t / s) is p'/s, the second derivative p''/s², and reversed flips the first.
// raw_duration_s is poly4dDuration(pieces), which the caller keeps (the planner evaluates every
// tick). What the vehicle does past the end (at rest) is the caller's business.
Poly4dState evalPoly4dPlayback(std::span<const crtp::Poly4dPiece> pieces, float raw_duration_s,
                               const Poly4dPlayback& how, float t_s);

}  // namespace ns::trajectory
