#pragma once
// The two control steps of the flight stack as self-contained units with their own state, so
// the same code runs on the host (tests/cf2 records its inputs and outputs), in the QEMU test
// image (which replays them and counts instructions) and in the bitcraze out-of-tree controller.
//
//   attitude step, 500 Hz: quaternion prefilter (eq. 7–9) → torque observer (eq. 11–12) →
//                          attitude law (eq. 10) → control allocation (eq. 13–16)
//   position step, 100 Hz: third-order setpoint filter (eq. 18) and measurement filter →
//                          force observer (eq. 22–24) → position law (eq. 19, 25) →
//                          thrust and desired attitude (eq. 26–27)
//
// They follow fw::Vehicle's nanoswarm pipeline without its scheduler, state machine, detectors
// and estimator, which the caller owns (the vehicle, or the stock Crazyflie firmware).
#include <array>

#include "core/control/allocation.hpp"
#include "core/control/attitude_controller.hpp"
#include "core/control/force_observer.hpp"
#include "core/control/position_controller.hpp"
#include "core/control/quaternion_prefilter.hpp"
#include "core/control/third_order_filter.hpp"
#include "core/control/torque_observer.hpp"
#include "core/math/types.hpp"
#include "core/model/crazyflie_constants.hpp"
#include "firmware/params.hpp"

namespace ns::cf2 {

struct AttitudeStepConfig {
    Vec3 inertia_kgm2 = crazyflie::inertia_kgm2();
    AttitudeGains gains;
    QuaternionPrefilter::Config prefilter;
    TorqueObserver::Config torque_observer;
    AllocationConfig allocation;
    // Motor-lag lead as fw::Vehicle's nanoswarm controller applies it (s; 0 = the paper):
    // τ + T_m·τ̇, with τ̇ of eq. 10 evaluated from the torque the observer's actuator model says
    // is acting. Needs torque_observer.actuator_time_constant_s > 0 to mean anything.
    float torque_lag_comp_s = 0.0f;
    float min_thrust_N = 0.0f;  // collective floor while flying (keeps torque authority)
};

struct AttitudeStepInput {
    float dt_s = 0.002f;
    Quat q_di = Quat::Identity();  // desired attitude from the position step
    Quat q_bi = Quat::Identity();  // estimated attitude
    Vec3 omega_body_rad_s = Vec3::Zero();
    float thrust_N = 0.0f;  // collective from the position step
};

struct AttitudeStepOutput {
    std::array<float, 4> motor_thrust_N{};  // M1..M4 (eq. 14 numbering)
    Vec3 tau_cmd_Nm = Vec3::Zero();
    Vec3 tau_achieved_Nm = Vec3::Zero();
    Vec3 d_hat_Nm = Vec3::Zero();
    Quat q_df = Quat::Identity();
    Vec3 omega_df_rad_s = Vec3::Zero();
};

class AttitudeStep {
public:
    explicit AttitudeStep(const AttitudeStepConfig& cfg = {});
    // Takes effect at the next step; the state is kept.
    void setConfig(const AttitudeStepConfig& cfg);
    const AttitudeStepConfig& config() const { return config_; }
    void reset(const Quat& q_bi);
    AttitudeStepOutput step(const AttitudeStepInput& in);

private:
    AttitudeStepConfig config_;
    QuaternionPrefilter prefilter_;
    TorqueObserver torque_obs_;
    Vec3 tau_applied_ = Vec3::Zero();  // achieved torque of the previous step (observer input)
};

struct PositionStepConfig {
    float mass_kg = crazyflie::kMass_kg;
    float setpoint_lambda_rad_s = 5.0f;      // eq. 18 feed-forward filter
    float measurement_lambda_rad_s = 30.0f;  // position measurement → p̂, v̂
    // false: the caller's estimator supplies p̂ and v̂ (the stock firmware's Kalman filter).
    bool filter_measurement = true;
    PositionGains gains;
    ForceObserver::Config force_observer;
};

struct PositionStepInput {
    float dt_s = 0.01f;
    Vec3 setpoint_m = Vec3::Zero();  // raw p_d,0
    float yaw_rad = 0.0f;
    Vec3 position_m = Vec3::Zero();    // measured (or estimated) position
    Vec3 velocity_m_s = Vec3::Zero();  // used only when !filter_measurement
    Quat q_bi = Quat::Identity();
    Vec3 accel_body_m_s2 = Vec3::Zero();  // specific force, body frame
    float thrust_N = 0.0f;                // collective acting on the body (force observer input)
    bool integrate = true;
};

struct PositionStepOutput {
    Vec3 p_d = Vec3::Zero(), v_d = Vec3::Zero(), a_d = Vec3::Zero();
    Vec3 p_hat = Vec3::Zero(), v_hat = Vec3::Zero();
    Vec3 f_e_hat_N = Vec3::Zero();
    Vec3 f_N = Vec3::Zero();
    float thrust_N = 0.0f;
    Quat q_di = Quat::Identity();
};

class PositionStep {
public:
    explicit PositionStep(const PositionStepConfig& cfg = {});
    // Takes effect at the next step; the state is kept.
    void setConfig(const PositionStepConfig& cfg);
    const PositionStepConfig& config() const { return config_; }
    // Filters start at rest at `position_m`; observer and integral at zero.
    void reset(const Vec3& position_m);
    PositionStepOutput step(const PositionStepInput& in);

private:
    PositionStepConfig config_;
    ThirdOrderFilter3 sp_filter_;
    ThirdOrderFilter3 meas_filter_;
    ForceObserver force_obs_;
    PositionController pos_ctl_;
};

// The gains and models of a flight-parameter table (the nanoswarm preset by default).
AttitudeStepConfig attitudeStepConfig(const fw::FlightParams& params);
PositionStepConfig positionStepConfig(const fw::FlightParams& params);

}  // namespace ns::cf2
