#include "firmware/cf2/bitcraze/nanoswarm_oot.hpp"

#include <new>

namespace ns::cf2 {

void OotController::init(const OotPlatform& platform) {
    platform_ = platform;
    setup_pending_ = true;
    active_ = false;
    have_position_step_ = false;
    out_ = OotOutput{};
    initialised_ = true;
}

void OotController::setup() {
    // Guaranteed copy elision: defaultFlightParams() constructs straight into params_, no
    // 600-byte temporary on this stack.
    ::new (&params_) fw::FlightParams(fw::defaultFlightParams());
    params_.vehicle.mass_kg = platform_.mass_kg;
    params_.allocation.arm_m = platform_.arm_m;
    params_.allocation.motor_max_N = platform_.motor_max_N;
    params_.allocation.torque_ratio_m = platform_.torque_ratio_m;
    attitude_.setConfig(attitudeStepConfig(params_));
    PositionStepConfig p = positionStepConfig(params_);
    p.filter_measurement = false;  // the stock estimator already gives p̂ and v̂
    position_.setConfig(p);
    setup_pending_ = false;
}

const OotOutput& OotController::update(const OotInput& in) {
    if (setup_pending_) {
        setup();
    }
    if (!initialised_ || !in.position_mode) {
        active_ = false;
        have_position_step_ = false;
        out_ = OotOutput{};
        return out_;
    }
    if (!active_) {
        // Engage from where the vehicle is: the setpoint filter starts at the current position,
        // so a take-off setpoint is approached along eq. 18 instead of as a step.
        position_.reset(in.position_m);
        attitude_.reset(in.q_bi);
        thrust_acting_N_ = 0.0f;
        active_ = true;
    }
    if (in.tick % kTicksPerPosition == 0 || !have_position_step_) {
        PositionStepInput p;
        p.dt_s = static_cast<float>(kTicksPerPosition) * 0.001f;
        p.setpoint_m = in.setpoint_m;
        p.yaw_rad = in.setpoint_yaw_rad;
        p.position_m = in.position_m;
        p.velocity_m_s = in.velocity_m_s;
        p.q_bi = in.q_bi;
        p.accel_body_m_s2 = in.accel_m_s2;
        p.thrust_N = thrust_acting_N_;
        p.integrate = true;
        pos_out_ = position_.step(p);
        have_position_step_ = true;
    }
    if (in.tick % kTicksPerAttitude == 0) {
        AttitudeStepInput a;
        a.dt_s = static_cast<float>(kTicksPerAttitude) * 0.001f;
        a.q_di = pos_out_.q_di;
        a.q_bi = in.q_bi;
        a.omega_body_rad_s = in.gyro_rad_s;
        a.thrust_N = pos_out_.thrust_N;
        att_out_ = attitude_.step(a);
        out_.motor_thrust_N = att_out_.motor_thrust_N;
        out_.motors_on = true;
        thrust_acting_N_ = 0.0f;
        for (float t : att_out_.motor_thrust_N) {
            thrust_acting_N_ += t;
        }
    }
    return out_;
}

}  // namespace ns::cf2
