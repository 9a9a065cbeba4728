#include "core/pilot/manual_pilot.hpp"

#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns {

namespace {

float clampUnit(float v) {
    return v > 1.0f ? 1.0f : (v < -1.0f ? -1.0f : v);
}

bool finite(const Sticks& s) {
    return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && std::isfinite(s.yaw);
}

}  // namespace

float ManualPilot::shape(float stick) const {
    const float s = clampUnit(stick);
    const float mag = std::fabs(s);
    const float db = config.deadband;
    if (mag <= db || db >= 1.0f) {
        return 0.0f;
    }
    // Rescale so the output starts at 0 at the deadband edge (no jump) and still reaches 1.
    const float u = (mag - db) / (1.0f - db);
    const float e = config.expo;
    const float out = (1.0f - e) * u + e * u * u * u;
    return s < 0.0f ? -out : out;
}

bool ManualPilot::centred(const Sticks& s) const {
    const float tol = config.centre_tolerance;
    return finite(s) && std::fabs(s.x) <= tol && std::fabs(s.y) <= tol && std::fabs(s.z) <= tol &&
           std::fabs(s.yaw) <= tol;
}

bool ManualPilot::engage(const Vec3& position_m, float yaw_rad, const Sticks& sticks) {
    sp_ = Setpoint{};
    sp_.position_m = position_m.cwiseMax(config.bounds_min_m).cwiseMin(config.bounds_max_m);
    sp_.yaw_rad = wrapAngle_rad(yaw_rad);
    // A stick held off-centre when the mode switches on would fly off at once.
    state_ = centred(sticks) ? State::Engaged : State::WaitingForCentre;
    return engaged();
}

void ManualPilot::disengage() {
    state_ = State::Disengaged;
    sp_.velocity_m_s.setZero();
    sp_.yaw_rate_rad_s = 0.0f;
}

const Setpoint& ManualPilot::step(float dt_s, const Sticks& sticks) {
    if (state_ == State::WaitingForCentre && centred(sticks)) {
        state_ = State::Engaged;
    }
    sp_.velocity_m_s.setZero();
    sp_.accel_m_s2.setZero();
    sp_.yaw_rate_rad_s = 0.0f;
    if (state_ != State::Engaged || !(dt_s > 0.0f) || !finite(sticks)) {
        return sp_;
    }

    Vec3 v(shape(sticks.x) * config.max_speed_m_s, shape(sticks.y) * config.max_speed_m_s,
           shape(sticks.z) * config.max_vertical_speed_m_s);
    if (config.heading_frame) {
        const float c = std::cos(sp_.yaw_rad), s = std::sin(sp_.yaw_rad);
        v = Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
    }
    const float speed = v.norm();
    if (speed > config.max_speed_m_s) {
        v *= config.max_speed_m_s / speed;  // full diagonal stick is no faster than straight
    }

    const Vec3 p = sp_.position_m + v * dt_s;
    const Vec3 bounded = p.cwiseMax(config.bounds_min_m).cwiseMin(config.bounds_max_m);
    for (int i = 0; i < 3; ++i) {
        if (bounded[i] != p[i]) {
            v[i] = 0.0f;  // at a wall the setpoint stops; its velocity must say so
        }
    }
    sp_.position_m = bounded;
    sp_.velocity_m_s = v;
    sp_.yaw_rate_rad_s = shape(sticks.yaw) * config.max_yaw_rate_rad_s;
    sp_.yaw_rad = wrapAngle_rad(sp_.yaw_rad + sp_.yaw_rate_rad_s * dt_s);
    return sp_;
}

}  // namespace ns
