#include "firmware/cf2/flight_steps.hpp"

#include "core/control/thrust_to_attitude.hpp"

namespace ns::cf2 {

AttitudeStep::AttitudeStep(const AttitudeStepConfig& cfg) {
    setConfig(cfg);
    reset(Quat::Identity());
}

void AttitudeStep::setConfig(const AttitudeStepConfig& cfg) {
    config_ = cfg;
    prefilter_.config = cfg.prefilter;
    torque_obs_.config = cfg.torque_observer;
}

void AttitudeStep::reset(const Quat& q_bi) {
    prefilter_.reset(q_bi);
    torque_obs_.reset();
    tau_applied_ = Vec3::Zero();
}

AttitudeStepOutput AttitudeStep::step(const AttitudeStepInput& in) {
    const Vec3& J = config_.inertia_kgm2;

    prefilter_.step(in.dt_s, in.q_di);  // eq. 7–9
    const Vec3 d_hat =
        torque_obs_.step(in.dt_s, J, in.omega_body_rad_s, tau_applied_);  // eq. 11–12
    AttitudeStepOutput out;
    out.tau_cmd_Nm = attitudeTorque_Nm(config_.gains, J, prefilter_.q_df, prefilter_.omega_df,
                                       in.q_bi, in.omega_body_rad_s, d_hat);  // eq. 10
    if (config_.torque_lag_comp_s > 0.0f) {
        // ė ≈ ω − ω_df and ω̇ from the modelled acting torque (+ d̂): no gyro differentiation.
        const Vec3 alpha =
            (torque_obs_.tau_model + d_hat).cwiseQuotient(J) - prefilter_.omega_dot_df;
        const Vec3 rate_err = in.omega_body_rad_s - prefilter_.omega_df;
        const Vec3 tau_dot = -J.cwiseProduct(config_.gains.kd.cwiseProduct(alpha) +
                                             config_.gains.kp.cwiseProduct(rate_err));
        out.tau_cmd_Nm += config_.torque_lag_comp_s * tau_dot;
    }
    const float thrust = in.thrust_N > config_.min_thrust_N ? in.thrust_N : config_.min_thrust_N;
    const AllocationResult r = allocate(config_.allocation, out.tau_cmd_Nm, thrust);  // eq. 16
    tau_applied_ = r.tau_achieved_Nm;

    out.motor_thrust_N = r.thrust_N;
    out.tau_achieved_Nm = r.tau_achieved_Nm;
    out.d_hat_Nm = d_hat;
    out.q_df = prefilter_.q_df;
    out.omega_df_rad_s = prefilter_.omega_df;
    return out;
}

PositionStep::PositionStep(const PositionStepConfig& cfg) {
    setConfig(cfg);
    reset(Vec3::Zero());
}

void PositionStep::setConfig(const PositionStepConfig& cfg) {
    config_ = cfg;
    sp_filter_.setLambda(cfg.setpoint_lambda_rad_s);
    meas_filter_.setLambda(cfg.measurement_lambda_rad_s);
    force_obs_.config = cfg.force_observer;
    pos_ctl_.gains = cfg.gains;
}

void PositionStep::reset(const Vec3& position_m) {
    sp_filter_.reset(position_m);
    meas_filter_.reset(position_m);
    force_obs_.reset();
    pos_ctl_.reset();
}

PositionStepOutput PositionStep::step(const PositionStepInput& in) {
    PositionStepOutput out;
    sp_filter_.step(in.dt_s, in.setpoint_m);  // eq. 18
    out.p_d = sp_filter_.p();
    out.v_d = sp_filter_.v();
    out.a_d = sp_filter_.a();
    if (config_.filter_measurement) {
        meas_filter_.step(in.dt_s, in.position_m);
        out.p_hat = meas_filter_.p();
        out.v_hat = meas_filter_.v();
    } else {
        out.p_hat = in.position_m;
        out.v_hat = in.velocity_m_s;
    }
    out.f_e_hat_N = force_obs_.step(in.dt_s, config_.mass_kg, in.q_bi, in.accel_body_m_s2,
                                    in.thrust_N);  // eq. 22–24
    out.f_N = pos_ctl_.step(in.dt_s, config_.mass_kg, out.p_d, out.v_d, out.a_d, out.p_hat,
                            out.v_hat, out.f_e_hat_N, in.integrate);  // eq. 19, 25
    const ThrustAttitude ta = thrustToAttitude(out.f_N, in.yaw_rad);  // eq. 26–27
    out.thrust_N = ta.thrust_N;
    out.q_di = ta.q_di;
    return out;
}

AttitudeStepConfig attitudeStepConfig(const fw::FlightParams& params) {
    AttitudeStepConfig c;
    c.inertia_kgm2 = params.vehicle.inertia_kgm2;
    c.gains = params.attitude;
    c.prefilter = params.prefilter;
    c.torque_observer = params.torque_observer;
    c.allocation = params.allocation;
    c.torque_lag_comp_s = params.vehicle.torque_lag_comp_s;
    c.min_thrust_N = params.vehicle.min_thrust_N;
    return c;
}

PositionStepConfig positionStepConfig(const fw::FlightParams& params) {
    PositionStepConfig c;
    c.mass_kg = params.vehicle.mass_kg;
    c.setpoint_lambda_rad_s = params.vehicle.setpoint_lambda_rad_s;
    c.measurement_lambda_rad_s = params.vehicle.measurement_lambda_rad_s;
    c.gains = params.position;
    c.force_observer = params.force_observer;
    return c;
}

}  // namespace ns::cf2
