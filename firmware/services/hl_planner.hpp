#pragma once
// Onboard trajectory segments for the high-level commander: a 7th-order polynomial per axis (x, y,
// z, yaw) from the current state (position, velocity, acceleration; jerk 0) to a resting goal
// (velocity, acceleration and jerk 0) in a given time, or a straight line at constant speed
// (GO_TO_2 "linear"). Evaluated in the firmware's time, so the setpoint the vehicle gets carries
// consistent position, velocity and acceleration feed-forward.
#include <array>

#include "core/math/types.hpp"

namespace ns::fw {

struct TrajectoryPoint {
    Vec3 p = Vec3::Zero();
    Vec3 v = Vec3::Zero();
    Vec3 a = Vec3::Zero();
    float yaw = 0.0f;
    float yaw_rate = 0.0f;
};

class Segment {
public:
    // From `from` to (p1, yaw1) in duration_s (at least kMinDuration_s). Yaw takes the short way.
    void plan(const TrajectoryPoint& from, const Vec3& p1, float yaw1, float duration_s,
              bool linear);
    // Holding still at `at`.
    void hold(const TrajectoryPoint& at);
    TrajectoryPoint eval(float t_s) const;
    float duration_s() const { return duration_s_; }
    bool finished(float t_s) const { return t_s >= duration_s_; }
    const Vec3& goal() const { return p1_; }
    float goalYaw() const { return yaw1_; }

    static constexpr float kMinDuration_s = 0.1f;

private:
    // Normalised coefficients d_k = c_k T^k for k = 0..7, per axis (x, y, z, yaw).
    std::array<std::array<float, 8>, 4> d_{};
    float duration_s_ = 0.0f;
    bool linear_ = false;
    Vec3 p0_ = Vec3::Zero();
    Vec3 p1_ = Vec3::Zero();
    float yaw0_ = 0.0f;
    float yaw1_ = 0.0f;
};

// The shortest signed angle from a to b, in (−π, π].
float angleDiff(float a, float b);

}  // namespace ns::fw
