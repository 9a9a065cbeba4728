#include "firmware/stabilizer/setpoint_input.hpp"

namespace ns::fw {
namespace {

// Jerk of a third-order filter axis (eq. 18, last row): the derivative of its acceleration.
float filterJerk(const ThirdOrderFilter& f) {
    const float l = f.lambda_rad_s;
    return l * l * l * (f.last_input - f.p) - 3.0f * l * l * f.v - 3.0f * l * f.a;
}

}  // namespace

void SetpointInput::receive(const Setpoint& setpoint, bool smooth, std::uint64_t tick) {
    smooth_ = smooth;
    received_ = setpoint;
    received_tick_ = tick;
    have_ = true;
}

void SetpointInput::restartAt(const Vec3& position_m, float yaw_rad) {
    filter_.reset(position_m);
    tracked_as_is_ = false;
    yaw_rad_ = yaw_rad;
}

Setpoint SetpointInput::step(float dt_s, const Setpoint& out, bool tracking, bool profile_active,
                             const Timing& timing) {
    Vec3 p_in = out.position_m;
    float yaw_in = out.yaw_rad;
    if (tracking && have_) {
        const float age = clampf(static_cast<float>(timing.tick - received_tick_) * timing.tick_s,
                                 0.0f, timing.extrapolate_max_s);
        p_in += age * out.velocity_m_s + (0.5f * age * age) * out.accel_m_s2;
        yaw_in += age * out.yaw_rate_rad_s;
    }
    p_in_m_ = p_in;
    yaw_rad_ = yaw_in;
    yaw_rate_rad_s_ = out.yaw_rate_rad_s;
    // A smooth planner setpoint is tracked as it is while it keeps coming every tick.
    const bool smooth =
        smooth_ && have_ &&
        timing.tick - received_tick_ <= static_cast<std::uint64_t>(timing.smooth_max_ticks) &&
        tracking;
    if (profile_active || smooth) {
        // The high-level take-off's climb is already rest-to-rest smooth: tracked as it is, so
        // the vehicle reaches the height in the duration asked for (the Λ = 5 filter would add
        // its 3/Λ = 0.6 s of lag); the filter continues from the profile's state afterwards.
        trackAsIs(dt_s, smooth ? p_in : out.position_m, out);
    } else {
        tracked_as_is_ = false;
        filter_.step(dt_s, p_in);  // eq. 18, Λ = 5 (also the reference of the tracking metrics)
    }
    Setpoint extrapolated = out;
    extrapolated.position_m = p_in;
    extrapolated.yaw_rad = yaw_in;
    return extrapolated;
}

// The filter's state is set from outside here, so its own jerk (its state against its last
// input) means nothing: it would read as −3Λ²v − 3Λa, a brake against the reference's motion.
// The lead uses the setpoint's own jerk instead, the change of its acceleration over the step.
void SetpointInput::trackAsIs(float dt_s, const Vec3& position_m, const Setpoint& out) {
    tracked_jerk_m_s3_ =
        tracked_as_is_ && dt_s > 0.0f ? Vec3((out.accel_m_s2 - filter_.a()) / dt_s) : Vec3::Zero();
    filter_.reset(position_m, out.velocity_m_s, out.accel_m_s2);
    tracked_as_is_ = true;
}

Vec3 SetpointInput::accelerationWithLead(float filtered_lead_s, float tracked_lead_s) const {
    Vec3 a_d = filter_.a();
    const float lead_s = tracked_as_is_ ? tracked_lead_s : filtered_lead_s;
    if (lead_s > 0.0f) {
        for (int i = 0; i < 3; ++i) {
            a_d[i] +=
                lead_s * (tracked_as_is_ ? tracked_jerk_m_s3_[i] : filterJerk(filter_.axis[i]));
        }
    }
    return a_d;
}

}  // namespace ns::fw
