#pragma once
// A flight controller from outside the stack (a plugin in the simulator, a student's design),
// plugged into the Vehicle in place of its own position and attitude laws. The Vehicle keeps
// everything around the laws: IMU filters, AHRS, the position filter, the force observer and its
// thrust model, the landing and collision detectors, the flight state machine, the pose-loss
// failsafe's descent command and the motor output. Those shared parts behave as ctrl.type says
// (the nanoswarm preset by default); only the laws are replaced.
//
// Called at every 1 kHz tick, after the estimator (and, on position ticks, after the detectors
// and the state machine), whatever the flight state, so the controller can keep its own filters
// running; its output is used only while the motors are enabled. Float, no heap, like firmware/.
#include <array>
#include <cstdint>

#include "core/flight/messages.hpp"
#include "core/flight/state_machine.hpp"
#include "core/math/types.hpp"

namespace ns::fw {

struct ExternalControllerInput {
    std::uint64_t tick = 0;  // the Vehicle's tick count: 1 at the first tick after boot
    float time_s = 0.0f;     // tick · 1 ms
    // Position work ran this tick (tick % 10 == 0): the state machine, detectors and force
    // observer advanced and the setpoint below is new.
    bool position_tick = false;

    // Flight state machine.
    FlightState state = FlightState::Idle;
    bool motors_enabled = false;
    // Start the loops from where the vehicle is (integrators, filters): set on the tick take-off
    // begins and on the first tick after Vehicle::reset().
    bool loops_reset = false;

    // The setpoint after the state machine (take-off/landing ramps, collision offset), with a
    // ground-station setpoint extrapolated along its own velocity/acceleration since it arrived.
    Setpoint setpoint{};

    // Pose-loss failsafe: the Vehicle flies blind and asks for this collective thrust and this
    // attitude (level, yaw held); the setpoint is meaningless then.
    bool failsafe = false;
    float failsafe_thrust_N = 0.0f;
    Quat failsafe_attitude = Quat::Identity();

    // Estimate. Position, velocity and acceleration are the position filter's (eq. 18, Λ of
    // posFilt.lamMeas) outputs, lag not compensated; attitude and body rate the AHRS's.
    Vec3 position_m = Vec3::Zero();
    Vec3 velocity_m_s = Vec3::Zero();
    Vec3 accel_m_s2 = Vec3::Zero();
    Quat attitude = Quat::Identity();  // q_bi, body → world
    Vec3 body_rate_rad_s = Vec3::Zero();
    bool pose_valid = false;  // a pose has arrived within the pose timeout

    ImuSample imu_raw{};  // this tick's sample, unfiltered

    // Observers of the firmware.
    float mass_kg = 0.0f;  // the mass the loops fly with (adaptation, veh.massAdapt)
    Vec3 external_force_N = Vec3::Zero();         // f̂_e (eq. 24), world
    Vec3 external_force_raw_N = Vec3::Zero();     // f_e (eq. 23) at the last position tick
    std::array<float, 4> motor_thrust_model_N{};  // motor-lag model of the delivered thrusts
};

enum class ExternalOutputMode : std::uint8_t {
    MotorThrusts,  // motor_thrust_N is used, each clamped to the motor limits
    ThrustTorque,  // thrust_N and torque_Nm go through the allocation (eq. 16, saturation)
};

struct ExternalControllerOutput {
    ExternalOutputMode mode = ExternalOutputMode::ThrustTorque;
    std::array<float, 4> motor_thrust_N{};
    float thrust_N = 0.0f;
    Vec3 torque_Nm = Vec3::Zero();
};

class ExternalController {
public:
    virtual ~ExternalController() = default;
    // false: the controller failed. The Vehicle then stops the motors (emergency stop) and
    // calls it no more until Vehicle::reset(). A non-finite output counts as a failure too.
    virtual bool step(const ExternalControllerInput& in, ExternalControllerOutput& out) = 0;
};

}  // namespace ns::fw
