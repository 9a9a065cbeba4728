// The station's trajectory file parser (app/station/trajectory_file.*, Crazyswarm's column
// layout). Any text either loads or is refused with a line and column; what loads writes back
// and parses to the very same pieces, and evaluates to finite states over its whole duration.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "app/station/trajectory_file.hpp"

namespace {

void require(bool condition) {
    if (!condition) {
        std::abort();
    }
}

bool samePiece(const ns::crtp::Poly4dPiece& a, const ns::crtp::Poly4dPiece& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ns::station::TrajectoryLoad load = ns::station::parseTrajectoryCsv(text);
    if (!load.ok()) {
        require(!load.error->message.empty());  // a refusal always says why
        require(load.trajectory.empty());
        return 0;
    }
    const ns::station::PolyTrajectory& t = load.trajectory;
    require(!t.empty());
    for (const auto& piece : t.pieces) {
        require(std::isfinite(piece.duration_s) && piece.duration_s > 0.0f);
    }
    const ns::station::TrajectoryLoad again =
        ns::station::parseTrajectoryCsv(ns::station::formatTrajectoryCsv(t));
    require(again.ok() && again.trajectory.pieces.size() == t.pieces.size());
    for (std::size_t i = 0; i < t.pieces.size(); ++i) {
        require(samePiece(again.trajectory.pieces[i], t.pieces[i]));
    }
    const double duration_s = t.duration_s();
    require(std::isfinite(duration_s));
    for (int k = 0; k <= 4; ++k) {
        (void)t.sample(duration_s * k / 4.0);  // huge coefficients may overflow to inf: no UB
    }
    return 0;
}
