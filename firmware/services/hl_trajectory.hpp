#pragma once
// Uploaded piecewise polynomial trajectories (poly4d) for the high-level commander, with the
// semantics of the stock firmware's DEFINE_TRAJECTORY / START_TRAJECTORY(_2)
// (docs/protocol.md, "Uploaded trajectories"):
//   - TrajectoryTable: id → (location, type, offset, piece count), kMaxTrajectories entries, fixed;
//   - PiecewiseTrajectory: the pieces copied out of the trajectory memory at the start (what was
//     checked against the flight volume is what flies), evaluated at t / time_scale, optionally
//     reversed, shifted to the start position and rotated by a start yaw.
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/crtp/memory.hpp"
#include "firmware/services/hl_planner.hpp"

namespace ns::fw {

struct TrajectoryDescription {
    std::uint8_t location = 0;  // 0 undefined, 1 trajectory memory
    std::uint8_t type = 0;      // 0 poly4d, 1 poly4d compressed (not flown here)
    std::uint32_t offset = 0;   // bytes into the trajectory memory
    std::uint8_t n_pieces = 0;
};

class TrajectoryTable {
public:
    static constexpr std::uint8_t kMaxTrajectories = 31;  // stock NUM_TRAJECTORY_DEFINITIONS
    static constexpr std::uint8_t kLocationMem = 1;
    static constexpr std::uint8_t kTypePoly4d = 0;
    static constexpr std::uint8_t kTypePoly4dCompressed = 1;

    // False refuses (id out of range, unknown location, pieces beyond `memory_bytes`); the
    // entry is then left as it was.
    bool define(std::uint8_t id, const TrajectoryDescription& d, std::uint32_t memory_bytes);
    std::optional<TrajectoryDescription> find(std::uint8_t id) const;

private:
    std::array<TrajectoryDescription, kMaxTrajectories> table_{};
};

struct TrajectoryStart {
    float time_scale = 1.0f;  // > 1 slower: piece time = t / time_scale
    bool reversed = false;
    bool relative_position = false;
    bool relative_yaw = false;    // only with relative_position, as stock
    Vec3 start_p = Vec3::Zero();  // where the vehicle is at the start (relative modes)
    float start_yaw = 0.0f;
};

class PiecewiseTrajectory {
public:
    static constexpr std::size_t kMaxPieces = crtp::kPoly4dMaxPieces;

    // False (and nothing loaded) for no pieces, too many, a non-positive or non-finite piece
    // duration or time scale.
    bool load(std::span<const crtp::Poly4dPiece> pieces, const TrajectoryStart& start);
    // t_s from the start; past the end the last point, at rest.
    TrajectoryPoint eval(float t_s) const;
    float duration_s() const { return total_s_; }
    bool finished(float t_s) const { return t_s >= total_s_; }

private:
    std::array<crtp::Poly4dPiece, kMaxPieces> pieces_{};
    std::size_t n_ = 0;
    float raw_total_s_ = 0.0f;  // sum of the piece durations
    float total_s_ = 0.0f;      // times the time scale
    float scale_ = 1.0f;
    bool reversed_ = false;
    Vec3 shift_ = Vec3::Zero();
    float rot_ = 0.0f;  // rotation about z (relative yaw)
};

}  // namespace ns::fw
