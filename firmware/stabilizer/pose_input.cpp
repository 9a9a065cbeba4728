#include "firmware/stabilizer/pose_input.hpp"

#include <cmath>

namespace ns::fw {

bool insideFlightVolume(const SafetyConfig& c, const Vec3& p, float margin_m) {
    // Written so that NaN is outside.
    return p.x() >= c.x_min_m - margin_m && p.x() <= c.x_max_m + margin_m &&
           p.y() >= c.y_min_m - margin_m && p.y() <= c.y_max_m + margin_m &&
           p.z() >= c.z_min_m - margin_m && p.z() <= c.z_max_m + margin_m;
}

bool PoseInput::plausible(const PoseMeasurement& pose, std::uint64_t tick, float tick_s,
                          const FlightParams& params) const {
    const SafetyConfig& c = params.safety;
    if (!insideFlightVolume(c, pose.position_m, c.pose_margin_m)) {
        return false;  // also every non-finite position
    }
    if (pose.has_attitude) {
        const Quat& q = pose.attitude_mv;
        const float n = q.norm();
        if (!(std::isfinite(n) && std::fabs(n - 1.0f) < 0.01f)) {
            return false;
        }
    }
    if (!have_) {
        return true;
    }
    const float since_s = age_s(tick, tick_s);
    if (since_s > params.vehicle.pose_timeout_s) {
        return true;  // re-acquire: the estimate is stale anyway
    }
    const float reach_m = c.pose_jump_m + 2.0f * c.max_speed_m_s * since_s;
    return (pose.position_m - position_m_).norm() <= reach_m;
}

bool PoseInput::offer(const PoseMeasurement& pose, std::uint64_t tick, float tick_s,
                      const FlightParams& params) {
    if (!plausible(pose, tick, tick_s, params)) {
        ++rejected_;
        reject_tick_ = tick;
        return false;
    }
    position_m_ = pose.position_m;
    tick_ = tick;
    have_ = true;
    if (pose.has_attitude) {
        attitude_mv_ = pose.attitude_mv.normalized();
        attitude_pending_ = true;
    }
    return true;
}

}  // namespace ns::fw
