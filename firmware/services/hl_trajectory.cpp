#include "firmware/services/hl_trajectory.hpp"

#include <cmath>

#include "core/trajectory/poly4d.hpp"

namespace ns::fw {
namespace {

Vec3 rotateZ(const Vec3& v, float a) {
    const float c = std::cos(a), s = std::sin(a);
    return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}

}  // namespace

bool TrajectoryTable::define(std::uint8_t id, const TrajectoryDescription& d,
                             std::uint32_t memory_bytes) {
    if (id >= kMaxTrajectories || d.location != kLocationMem) {
        return false;
    }
    // Stock does not check the range (its planner would read past the buffer); poly4d pieces
    // must lie wholly inside the memory. The compressed format has no fixed piece size: only
    // its start must.
    const std::uint64_t bytes =
        d.type == kTypePoly4d ? static_cast<std::uint64_t>(d.n_pieces) * crtp::kPoly4dBytes : 1u;
    if (d.offset + bytes > memory_bytes) {
        return false;
    }
    table_[id] = d;
    return true;
}

std::optional<TrajectoryDescription> TrajectoryTable::find(std::uint8_t id) const {
    if (id >= kMaxTrajectories || table_[id].location != kLocationMem) {
        return std::nullopt;
    }
    return table_[id];
}

bool PiecewiseTrajectory::load(std::span<const crtp::Poly4dPiece> pieces,
                               const TrajectoryStart& start) {
    n_ = 0;
    if (pieces.empty() || pieces.size() > kMaxPieces || !std::isfinite(start.time_scale) ||
        !(start.time_scale > 0.0f)) {
        return false;
    }
    float total = 0.0f;
    for (const crtp::Poly4dPiece& p : pieces) {
        if (!std::isfinite(p.duration_s) || !(p.duration_s > 0.0f)) {
            return false;
        }
        total += p.duration_s;
    }
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        pieces_[i] = pieces[i];
    }
    n_ = pieces.size();
    raw_total_s_ = total;
    scale_ = start.time_scale;
    total_s_ = total * scale_;
    reversed_ = start.reversed;
    shift_.setZero();
    rot_ = 0.0f;
    if (start.relative_position) {
        const TrajectoryPoint first = eval(0.0f);
        if (start.relative_yaw) {
            rot_ = angleDiff(first.yaw, start.start_yaw);
        }
        // Rotate first, then shift so that the first point is exactly where the vehicle is
        // (stock shifts by the unrotated start, which moves a rotated trajectory off it).
        shift_ = start.start_p - rotateZ(first.p, rot_);
    }
    return true;
}

TrajectoryPoint PiecewiseTrajectory::eval(float t_s) const {
    if (n_ == 0) {
        return {};
    }
    const bool ended = !(t_s < total_s_);
    // The playback the station's checks evaluate too (core/trajectory/poly4d.hpp).
    const trajectory::Poly4dState s =
        trajectory::evalPoly4dPlayback(std::span<const crtp::Poly4dPiece>(pieces_.data(), n_),
                                       raw_total_s_, {scale_, reversed_}, t_s);
    TrajectoryPoint out;
    out.p = rotateZ(s.p, rot_) + shift_;
    out.yaw = s.yaw_rad + rot_;
    if (!ended) {  // past the end the vehicle holds the last point at rest
        out.v = rotateZ(s.v, rot_);
        out.a = rotateZ(s.a, rot_);
        out.yaw_rate = s.yaw_rate_rad_s;
    }
    return out;
}

}  // namespace ns::fw
