#pragma once
// The setpoint input: the ground station's setpoint as the position law sees it. The state
// machine's output (take-off and landing ramps, the collision offset) is extrapolated along the
// ground-station setpoint's own velocity and acceleration since it arrived, so a lost packet costs
// nothing, and then goes through the eq. 18 feed-forward filter (Λ = posFilt.lamSp), whose state
// (p_d, v_d, a_d) is the reference the position law tracks and the tracking metrics use.
#include <cstdint>

#include "core/control/third_order_filter.hpp"
#include "core/flight/messages.hpp"
#include "core/math/types.hpp"

namespace ns::fw {

class SetpointInput {
public:
    struct Timing {
        std::uint64_t tick = 0;          // now, in ticks
        float tick_s = 0.001f;           // one tick
        int smooth_max_ticks = 2;        // a smooth setpoint older than this is no longer smooth
        float extrapolate_max_s = 0.0f;  // veh.spExtrap: how far an old setpoint is extrapolated
    };

    void setLambda(float lambda_rad_s) { filter_.setLambda(lambda_rad_s); }
    // A ground-station setpoint arrived at `tick`; smooth: one point of a smooth trajectory.
    void receive(const Setpoint& setpoint, bool smooth, std::uint64_t tick);
    void forget() { have_ = false; }  // no ground-station setpoint any more (Vehicle::reset)

    // Motors off: the reference rests where the vehicle is.
    void holdAt(const Vec3& position_m) {
        filter_.reset(position_m);
        tracked_as_is_ = false;
    }
    // Take-off: the reference starts where the vehicle is, at its yaw.
    void restartAt(const Vec3& position_m, float yaw_rad);

    // One position step with the state machine's output. tracking: Flying or CollisionReaction
    // (the ground-station setpoint is followed); profile_active: the high-level take-off climb
    // runs. Returns the setpoint after extrapolation (what an external controller is given).
    Setpoint step(float dt_s, const Setpoint& out, bool tracking, bool profile_active,
                  const Timing& timing);

    // a_d with a lead along the reference's jerk (0: none): the motors' lag eats the
    // feed-forward's first milliseconds. The jerk is the filter's, with filtered_lead_s, or while
    // a smooth setpoint or the take-off profile is tracked as it is, the setpoint's own, with
    // tracked_lead_s.
    Vec3 accelerationWithLead(float filtered_lead_s, float tracked_lead_s) const;

    const ThirdOrderFilter3& filter() const { return filter_; }
    const Vec3& extrapolated_m() const { return p_in_m_; }
    float yaw_rad() const { return yaw_rad_; }
    float yawRate_rad_s() const { return yaw_rate_rad_s_; }
    // The failsafe's level attitude: yaw held, no yaw rate.
    void holdYaw(float yaw_rad) {
        yaw_rad_ = yaw_rad;
        yaw_rate_rad_s_ = 0.0f;
    }

private:
    void trackAsIs(float dt_s, const Vec3& position_m, const Setpoint& out);

    Setpoint received_{};
    std::uint64_t received_tick_ = 0;
    bool have_ = false;
    bool smooth_ = false;
    ThirdOrderFilter3 filter_;
    bool tracked_as_is_ = false;  // the last step set the filter to the setpoint (no filtering)
    Vec3 tracked_jerk_m_s3_ = Vec3::Zero();
    Vec3 p_in_m_ = Vec3::Zero();  // the extrapolated position fed to the filter
    float yaw_rad_ = 0.0f;
    float yaw_rate_rad_s_ = 0.0f;
};

}  // namespace ns::fw
