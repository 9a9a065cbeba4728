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

namespace {

using Coefficients = std::array<float, ns::crtp::kPolyCoefficients>;

// q(τ) = p(d − τ): q_j = (−1)^j Σ_{k≥j} C(k, j) d^(k−j) c_k.
Coefficients reversedPolynomial(const Coefficients& c, double d) {
    Coefficients out{};
    for (std::size_t j = 0; j < c.size(); ++j) {
        double sum = 0.0, binom = 1.0;  // C(k, j), from k = j up
        for (std::size_t k = j; k < c.size(); ++k) {
            sum += binom * std::pow(d, static_cast<double>(k - j)) * static_cast<double>(c[k]);
            binom = binom * static_cast<double>(k + 1) / static_cast<double>(k + 1 - j);
        }
        out[j] = static_cast<float>((j % 2 == 0 ? 1.0 : -1.0) * sum);
    }
    return out;
}

}  // namespace

PolyTrajectory asFlown(const PolyTrajectory& trajectory, const TrajectoryFlightOptions& how) {
    PolyTrajectory out = trajectory;
    if (how.reversed) {
        std::reverse(out.pieces.begin(), out.pieces.end());
        for (ns::crtp::Poly4dPiece& piece : out.pieces) {
            for (Coefficients& axis : piece.axes) {
                axis = reversedPolynomial(axis, piece.duration_s);
            }
        }
    }
    // p(t / s): coefficient k divided by s^k, every piece s times as long.
    const double s = how.time_scale;
    if (s > 0.0 && std::isfinite(s) && s != 1.0) {
        for (ns::crtp::Poly4dPiece& piece : out.pieces) {
            for (Coefficients& axis : piece.axes) {
                for (std::size_t k = 1; k < axis.size(); ++k) {
                    axis[k] = static_cast<float>(static_cast<double>(axis[k]) /
                                                 std::pow(s, static_cast<double>(k)));
                }
            }
            piece.duration_s = static_cast<float>(piece.duration_s * s);
        }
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
