#pragma once
// The pose input: the motion-capture poses the vehicle accepts. A pose is refused as implausible
// when it is not finite, its attitude is no rotation, it lies outside the flight volume by more
// than safety.poseMargin, or it jumped further from the last accepted pose than any vehicle can
// fly (safety.poseJump plus twice safety.maxSpeed over the time between them). After
// pose_timeout_s without an accepted pose the jump test is waived, so the estimator re-acquires
// a vehicle that was carried somewhere else.
#include <cstdint>

#include "core/flight/messages.hpp"
#include "core/math/types.hpp"
#include "firmware/params.hpp"

namespace ns::fw {

// Inside the flight volume grown by margin_m on every side (NaN is outside).
bool insideFlightVolume(const SafetyConfig& c, const Vec3& p, float margin_m);

class PoseInput {
public:
    // Accepts the pose (true) or counts it as rejected (false); `tick` is now.
    bool offer(const PoseMeasurement& pose, std::uint64_t tick, float tick_s,
               const FlightParams& params);
    // Forget the pose (kalman.resetEstimation): the next accepted one starts afresh.
    void forget() {
        have_ = false;
        attitude_pending_ = false;
    }

    bool have() const { return have_; }
    const Vec3& position_m() const { return position_m_; }
    const Quat& attitude_mv() const { return attitude_mv_; }
    float age_s(std::uint64_t tick, float tick_s) const {
        return static_cast<float>(tick - tick_) * tick_s;
    }
    // A new attitude arrived that the attitude estimate has not used yet; takeAttitude() uses it.
    bool attitudePending() const { return attitude_pending_; }
    void takeAttitude() { attitude_pending_ = false; }

    std::uint32_t rejected() const { return rejected_; }
    // Poses were refused within the last second: why the estimate is missing.
    bool refusing(std::uint64_t tick, float tick_s) const {
        return rejected_ > 0 && static_cast<float>(tick - reject_tick_) * tick_s <= 1.0f;
    }

private:
    bool plausible(const PoseMeasurement& pose, std::uint64_t tick, float tick_s,
                   const FlightParams& params) const;

    bool have_ = false;
    bool attitude_pending_ = false;
    Vec3 position_m_ = Vec3::Zero();
    Quat attitude_mv_ = Quat::Identity();
    std::uint64_t tick_ = 0;  // of the last accepted pose
    std::uint32_t rejected_ = 0;
    std::uint64_t reject_tick_ = 0;
};

}  // namespace ns::fw
