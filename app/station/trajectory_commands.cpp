#include "app/station/trajectory_commands.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ns::station {

const char* toString(TrajectoryShape s) {
    switch (s) {
        case TrajectoryShape::Figure8:
            return "figure-8";
        case TrajectoryShape::Circle:
            return "circle";
    }
    return "?";
}

const char* toString(TrajectoryUploadPhase p) {
    switch (p) {
        case TrajectoryUploadPhase::None:
            return "not uploaded";
        case TrajectoryUploadPhase::Uploading:
            return "uploading";
        case TrajectoryUploadPhase::Defined:
            return "defined";
        case TrajectoryUploadPhase::Failed:
            return "failed";
    }
    return "?";
}

PolyTrajectory asFlown(const PolyTrajectory& trajectory, const TrajectoryFlightOptions& how) {
    PolyTrajectory out = trajectory;
    out.playback.reversed = how.reversed;
    const double s = how.time_scale;
    if (s > 0.0 && std::isfinite(s)) {
        out.playback.time_scale = static_cast<float>(s);
    }
    return out;
}

PolyTrajectory shifted(const PolyTrajectory& trajectory, const ns::Vec3& shift_m) {
    PolyTrajectory out = trajectory;
    for (ns::crtp::Poly4dPiece& piece : out.pieces) {
        for (std::size_t axis = 0; axis < 3; ++axis) {
            piece.axes[axis][0] += shift_m[static_cast<int>(axis)];
        }
    }
    return out;
}

}  // namespace ns::station
