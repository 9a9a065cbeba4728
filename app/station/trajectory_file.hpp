#pragma once
// Uploadable trajectories on the ground: the poly4d pieces the vehicle's planner flies
// (core/crtp/memory.hpp, docs/protocol.md "Uploaded trajectories"), and the file format
// Crazyswarm users already have (docs/trajectories.md): one piece a row,
//   duration, x^0..x^7, y^0..y^7, z^0..z^7, yaw^0..yaw^7
// (33 comma-separated numbers, coefficient k multiplies t^k with t from the piece's start, yaw
// in radians), an optional header row whose first field is "duration", a trailing comma allowed
// (Crazyswarm writes one), blank lines and lines starting with '#' ignored.
//
// Parsing never throws and never trusts the text: every problem comes back as an error naming
// the line and the column.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/crtp/memory.hpp"
#include "core/trajectory/poly4d.hpp"

namespace ns::station {

// Pieces in flight order, positions relative to wherever the file puts its origin.
struct PolyTrajectory {
    std::vector<ns::crtp::Poly4dPiece> pieces;
    // As a start would play it (time scale, reversed; station::asFlown sets it). A file's, or a
    // generated, trajectory plays as it is.
    ns::trajectory::Poly4dPlayback playback;

    double duration_s() const;  // of the playback: the pieces' sum times the time scale
    // As the vehicle evaluates it (core/trajectory/poly4d.hpp), t_s clamped to [0, duration].
    ns::trajectory::Poly4dState sample(double t_s) const;
    bool empty() const { return pieces.empty(); }
};

inline constexpr std::size_t kTrajectoryColumns = 1 + 4 * ns::crtp::kPolyCoefficients;  // 33
// Longer files are refused before they are read: 31 pieces take about 12 KiB of text.
inline constexpr std::uintmax_t kTrajectoryFileMaxBytes = 1u << 20;

struct TrajectoryFileError {
    std::size_t line = 0;    // 1-based; 0 when the problem is not on one line (I/O, no pieces)
    std::size_t column = 0;  // 1-based; 0 for the whole line
    std::string message;
    // "line 4, column 7 (x^5): ..." — what the console shows.
    std::string describe() const;
};

struct TrajectoryLoad {
    PolyTrajectory trajectory;                 // empty on error
    std::optional<TrajectoryFileError> error;  // nullopt: loaded
    bool ok() const { return !error.has_value(); }
};

// "duration", "x^0" … "yaw^7" for columns 1..33; "" beyond.
std::string trajectoryColumnName(std::size_t column);

TrajectoryLoad parseTrajectoryCsv(std::string_view text);
TrajectoryLoad loadTrajectoryFile(const std::filesystem::path& path);

// The same layout with a header row; floats in their shortest exact form, so parsing the text
// gives back the very same pieces.
std::string formatTrajectoryCsv(const PolyTrajectory& trajectory);
// nullopt when written, else why not (the file is replaced via a temporary, never half-written).
std::optional<std::string> saveTrajectoryFile(const std::filesystem::path& path,
                                              const PolyTrajectory& trajectory);

}  // namespace ns::station
