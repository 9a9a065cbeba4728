#pragma once
// The paper's manual mode (section 4.2): a gamepad moves the desired position rather than
// commanding attitude, so the vehicle's own position loop keeps it stable. Stick axes in [−1, 1]
// pass a deadband and an expo curve, scale to a velocity (≤ max_speed_m_s) and a yaw rate, and are
// integrated into a Setpoint each step. The GUI and the simulator's `manual` scenario share it.
#include "core/flight/messages.hpp"

namespace ns {

// Stick deflections, each in [−1, 1]. x: forward (+x), y: left (+y), z: up, yaw: counter-clockwise.
struct Sticks {
    float x = 0.0f;
    float y = 0.0f;
    float z = 0.0f;
    float yaw = 0.0f;
};

class ManualPilot {
public:
    struct Config {
        float max_speed_m_s = 1.5f;           // limit on the 3-D setpoint speed (paper: 1.5 m/s)
        float max_vertical_speed_m_s = 1.0f;  // full z stick
        float max_yaw_rate_rad_s = degToRad(90.0f);
        float deadband = 0.05f;         // |stick| below this reads as 0; the rest is rescaled
        float expo = 0.3f;              // 0: linear; 1: cubic. out = (1−e)·u + e·u³
        float centre_tolerance = 0.1f;  // engage() needs every |stick| at or below this
        bool heading_frame = false;     // x/y sticks along the setpoint's heading, not world axes
        Vec3 bounds_min_m{-100.0f, -100.0f, 0.0f};  // the setpoint stays inside this box
        Vec3 bounds_max_m{100.0f, 100.0f, 100.0f};
    } config;

    ManualPilot() = default;
    explicit ManualPilot(const Config& c) : config(c) {}

    // Starts manual mode at the vehicle's position and yaw. Returns false if the sticks are not
    // centred: the pilot then holds that point and engages by itself once they are.
    bool engage(const Vec3& position_m, float yaw_rad, const Sticks& sticks);
    void disengage();
    bool engaged() const { return state_ == State::Engaged; }
    bool waitingForCentre() const { return state_ == State::WaitingForCentre; }

    // One step: returns the setpoint (position, velocity, yaw, yaw rate; no acceleration).
    // Disengaged or waiting for centred sticks, it holds the last point with zero rates.
    const Setpoint& step(float dt_s, const Sticks& sticks);
    const Setpoint& setpoint() const { return sp_; }

    // The stick shaping on its own: deadband, rescale, expo; odd, in [−1, 1].
    float shape(float stick) const;
    bool centred(const Sticks& sticks) const;

private:
    enum class State { Disengaged, WaitingForCentre, Engaged };
    State state_ = State::Disengaged;
    Setpoint sp_{};
};

}  // namespace ns
