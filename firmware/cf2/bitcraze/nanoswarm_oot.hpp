#pragma once
// The nanoswarm controller behind bitcraze's out-of-tree controller hooks, in plain C++ with
// SI units so it builds and is tested without the bitcraze tree. controller_nanoswarm.cpp (the
// only file that includes bitcraze headers, compiled inside their build) converts their structs
// into OotInput and OotOutput back into control_t.
//
// Division of labour inside the stock firmware: its estimator (Kalman, fed by the mocap's
// external pose) provides position, velocity and attitude; its commander provides the setpoint
// (position mode: the high-level commander or streamed position setpoints); its supervisor arms
// and stops. This controller runs the paper's two loops on that (firmware/cf2/flight_steps.hpp):
// 100 Hz position step (eq. 18 setpoint filter, force observer, eq. 19/25, eq. 26–27) and 500 Hz
// attitude step (eq. 7–9, 11–12, 10, allocation eq. 13–16) and returns per-motor thrusts, which
// the glue hands to the stock power distribution as normalised forces (controlModeForce).
#include <array>
#include <cstdint>

#include "core/math/types.hpp"
#include "firmware/cf2/flight_steps.hpp"

namespace ns::cf2 {

struct OotInput {
    std::uint32_t tick = 0;  // stabilizer step, 1 kHz
    // Setpoint. Only absolute position mode on x, y and z is flown; anything else (thrust-only
    // manual setpoints, stop) turns the motors off and re-arms the filters.
    bool position_mode = false;
    Vec3 setpoint_m = Vec3::Zero();
    float setpoint_yaw_rad = 0.0f;
    // State estimate (world frame z up, body x forward / y left / z up — the Crazyflie's own).
    Vec3 position_m = Vec3::Zero();
    Vec3 velocity_m_s = Vec3::Zero();
    Quat q_bi = Quat::Identity();
    // Sensors, SI.
    Vec3 gyro_rad_s = Vec3::Zero();
    Vec3 accel_m_s2 = Vec3::Zero();  // specific force: +9.81 on z at rest
};

struct OotOutput {
    std::array<float, 4> motor_thrust_N{};  // M1..M4 as the Crazyflie numbers them (= eq. 14)
    bool motors_on = false;
};

// The airframe constants bitcraze's platform_defaults.h gives (CF_MASS, ARM_LENGTH, THRUST_MAX,
// THRUST2TORQUE); they replace the flight table's vehicle mass and allocation model.
struct OotPlatform {
    float mass_kg = 0.033f;
    float arm_m = 0.046f;
    float motor_max_N = 0.12f;  // per motor
    float torque_ratio_m = 0.006f;
};

class OotController {
public:
    static constexpr std::uint32_t kTicksPerAttitude = 2;   // 500 Hz
    static constexpr std::uint32_t kTicksPerPosition = 10;  // 100 Hz

    // Motors off until init(). The stock firmware runs no static constructors, so the glue
    // constructs this object itself (placement new into static storage).
    OotController() = default;
    // Motors off; the next update() loads the nanoswarm defaults (fw::defaultFlightParams())
    // with the platform's constants. Deferred because bitcraze calls init from its system task,
    // whose 1200-byte stack is too small for building the parameter table (~800 bytes deep);
    // update() runs in the stabilizer task (1800 bytes).
    void init(const OotPlatform& platform);
    // Called at 1 kHz with every stabilizer step; the output holds between attitude steps.
    const OotOutput& update(const OotInput& in);
    bool active() const { return active_; }
    const fw::FlightParams& params() const { return params_; }
    const PositionStepOutput& lastPosition() const { return pos_out_; }
    const AttitudeStepOutput& lastAttitude() const { return att_out_; }

private:
    void setup();

    fw::FlightParams params_{};
    OotPlatform platform_;
    bool initialised_ = false;
    bool setup_pending_ = false;
    PositionStep position_;
    AttitudeStep attitude_;
    PositionStepOutput pos_out_;
    AttitudeStepOutput att_out_;
    OotOutput out_;
    bool active_ = false;
    bool have_position_step_ = false;
    float thrust_acting_N_ = 0.0f;
};

}  // namespace ns::cf2
