#pragma once
// The onboard flight stack: one object per vehicle, driven by the 1 kHz IMU tick.
//
//   tick (1 kHz):  IMU low-pass (gyro 80 Hz, accel 30 Hz), thrust model
//   every 2nd:     Mahony AHRS (+ mocap attitude), attitude controller, allocation → HAL
//   every 10th:    (before the attitude step) measurement and setpoint filters, force observer,
//                  landing/collision detectors, state machine, position controller
//
// No clock: time is the tick count. No heap. The controller (ctrl.type) picks one of three
// pipelines that share the estimator, filters, detectors and state machine. An external
// controller (firmware/external_controller.hpp), when set, replaces the pipeline's position and
// attitude laws and is called at every tick instead of the attitude step.
#include <array>
#include <cstdint>

#include "core/calib/level_calibration.hpp"
#include "core/control/euler_pid.hpp"
#include "core/control/force_observer.hpp"
#include "core/control/position_controller.hpp"
#include "core/control/quaternion_prefilter.hpp"
#include "core/control/third_order_filter.hpp"
#include "core/control/torque_observer.hpp"
#include "core/detect/collision_detector.hpp"
#include "core/detect/landing_detector.hpp"
#include "core/estimate/mahony_ahrs.hpp"
#include "core/filter/lowpass2.hpp"
#include "core/flight/messages.hpp"
#include "core/flight/state_machine.hpp"
#include "firmware/external_controller.hpp"
#include "firmware/hal.hpp"
#include "firmware/params.hpp"
#include "firmware/telemetry.hpp"

namespace ns::fw {

class Vehicle {
public:
    static constexpr int kTicksPerAttitude = 2;   // 1 kHz / 500 Hz
    static constexpr int kTicksPerPosition = 10;  // 1 kHz / 100 Hz
    static constexpr float kTick_s = 0.001f;

    explicit Vehicle(Hal& hal, const FlightParams& params = defaultFlightParams());

    // --- inputs ------------------------------------------------------------------------------
    void tick(const ImuSample& imu);
    // False if the pose is refused as implausible (rejectedPoses() counts them): not finite, an
    // attitude that is no rotation, outside the flight volume by more than safety.poseMargin,
    // or a jump from the last accepted pose no vehicle can fly (safety.poseJump plus twice
    // safety.maxSpeed over the time between them). After pose_timeout_s without an accepted
    // pose the jump test is waived, so the estimator re-acquires a vehicle that was moved.
    bool onExternalPose(const PoseMeasurement& pose);
    // `smooth`: the setpoint is one point of a smooth trajectory with consistent velocity and
    // acceleration (the high-level planner's), tracked as it is rather than through the
    // posFilt.lamSp filter, whose lag would leave the vehicle behind the trajectory.
    void onSetpoint(const Setpoint& setpoint, bool smooth = false);
    bool takeoff();  // false if refused (no pose yet, or not on the ground)
    // The high-level take-off: a smooth climb to z_m in duration_s (FlightStateMachine).
    bool takeoffTo(float z_m, float duration_s);
    bool land();
    void emergencyStop();  // motors off at once, from any state
    void reset();          // back to Idle (after an e-stop or a landing); keeps the parameters
    // kalman.resetEstimation (firmware/services/stock_compat.hpp): forget the pose and the
    // position filter, so the estimate restarts from the next accepted pose. False, and nothing
    // changes, unless the vehicle is on the ground with its motors off.
    bool resetEstimator();
    // health.startPropTest: these thrusts reach the motors at the attitude rate while the
    // vehicle is Idle or Landed with its motors off and no external controller flies. False if
    // it is not; any take-off, e-stop, reset or clearMotorTest() ends the test.
    bool setMotorTest(const std::array<float, 4>& thrust_N);
    void clearMotorTest() { motor_test_ = false; }

    // --- parameters --------------------------------------------------------------------------
    const FlightParams& params() const { return params_; }
    // Whole-table update (takes effect at the next tick). Changing ctrl.type in flight switches
    // the pipeline but keeps the gains; selectController() also loads the preset.
    void setParams(const FlightParams& params);
    ParamStatus setParam(const char* full_name, float value);
    void selectController(ControllerKind kind, bool load_preset = true);
    ControllerKind controller() const { return static_cast<ControllerKind>(params_.controller); }
    // nullptr: the built-in laws fly. Not owned; must outlive the Vehicle or be unset first.
    void setExternalController(ExternalController* controller);
    ExternalController* externalController() const { return ext_; }
    // The external controller failed (or gave a non-finite output): motors stopped by an
    // emergency stop. Cleared by reset().
    bool externalControllerFailed() const { return ext_failed_; }

    // --- outputs -----------------------------------------------------------------------------
    const TelemetryFrame& telemetry() const { return tel_; }
    FlightState state() const { return fsm_.state(); }
    bool failsafeActive() const { return failsafe_; }
    float time_s() const { return static_cast<float>(ticks_) * kTick_s; }
    std::uint64_t ticks() const { return ticks_; }
    std::uint64_t attitudeUpdates() const { return attitude_updates_; }
    std::uint64_t positionUpdates() const { return position_updates_; }
    std::uint64_t motorWrites() const { return motor_writes_; }
    const Quat& attitudeEstimate() const { return q_bi_; }
    Vec3 positionEstimate() const { return meas_filter_.p(); }
    // A usable estimate: fed by accepted poses, fresh (pose_timeout_s), finite, and inside the
    // flight volume (with safety.poseMargin). What can-fly and the pose failsafe go by.
    bool estimateValid() const;
    // Why the estimate is not usable (nullptr when it is), for console lines.
    const char* estimateProblem() const;
    std::uint32_t rejectedPoses() const { return rejected_poses_; }
    // Inside the flight volume grown by margin_m on every side.
    bool insideVolume(const Vec3& p, float margin_m = 0.0f) const;
    const Quat& markerCalibration() const { return q_bm_; }
    float massEstimate_kg() const { return mass_; }
    const std::array<float, 4>& motorCommands() const { return motors_; }
    // Last collision the state machine accepted (valid once telemetry().ev_coll > 0).
    const Vec3& lastCollisionDirection() const { return last_coll_dir_; }

private:
    void applyParams();
    void positionStep(float dt_s);
    void attitudeStep(float dt_s);
    void externalStep(const ImuSample& imu);
    void updateThrustModel(float dt_s);
    void runFailsafe(float dt_s);
    void updateMassEstimate(float dt_s, float thrust_N);
    void landingProbe(float dt_s, FlightState now);
    void enterFailsafe();
    bool plausiblePose(const PoseMeasurement& pose) const;
    bool takeoffAllowed();
    void stopMotors();
    void collectGroundCalibration();
    void finishGroundCalibration();
    void drainFsmEvents();
    void writeTelemetry();
    Vec3 measuredPosition() const;
    Vec3 measuredVelocity() const;
    bool airborne() const;

    Hal& hal_;
    FlightParams params_;
    bool params_dirty_ = true;

    std::uint64_t ticks_ = 0;
    std::uint64_t attitude_updates_ = 0;
    std::uint64_t position_updates_ = 0;
    std::uint64_t motor_writes_ = 0;

    // Sensors.
    LowPass2Vec3 gyro_lpf_;
    LowPass2Vec3 acc_lpf_;
    Vec3 gyro_ = Vec3::Zero();
    Vec3 acc_ = Vec3::Zero();
    MahonyAhrs ahrs_;
    bool ahrs_ready_ = false;
    Quat q_bi_ = Quat::Identity();
    Vec3 omega_ = Vec3::Zero();  // bias-corrected body rate from the AHRS
    std::uint64_t last_correction_tick_ = 0;

    // External pose.
    Quat q_bm_ = Quat::Identity();
    bool have_pose_ = false;
    bool pose_attitude_pending_ = false;
    Vec3 pose_p_ = Vec3::Zero();
    Quat pose_q_mv_ = Quat::Identity();
    std::uint64_t pose_tick_ = 0;
    std::uint32_t rejected_poses_ = 0;
    std::uint64_t reject_tick_ = 0;
    bool meas_ready_ = false;
    ThirdOrderFilter3 meas_filter_;

    // Setpoint path.
    Setpoint gs_{};
    std::uint64_t gs_tick_ = 0;
    bool have_gs_ = false;
    bool gs_smooth_ = false;
    ThirdOrderFilter3 sp_filter_;
    bool sp_ready_ = false;
    Vec3 sp_in_ = Vec3::Zero();
    float yaw_d_ = 0.0f;
    float yaw_rate_d_ = 0.0f;

    // Position loop.
    FlightStateMachine fsm_;
    PositionController pos_ctl_;
    ForceObserver force_obs_;
    LandingDetector land_det_;
    CollisionDetector coll_det_;
    EulerPid pid_;
    Vec3 land_fast_ = Vec3::Zero();
    float thrust_ratio_ = 1.0f;  // measured / modelled specific force along body z
    float mass_ = 0.033f;        // the mass the loops fly with (nominal / thrust_ratio_)
    float probe_s_ = -1.0f;      // < 0: no landing probe running
    float probe_cooldown_s_ = 0.0f;
    Quat q_di_ = Quat::Identity();
    float thrust_cmd_ = 0.0f;
    Vec3 f_cmd_ = Vec3::Zero();

    // Attitude loop.
    QuaternionPrefilter prefilter_;
    TorqueObserver torque_obs_;
    Vec3 tau_cmd_ = Vec3::Zero();
    Vec3 tau_applied_ = Vec3::Zero();
    std::array<float, 4> motors_{};
    bool motors_on_ = false;
    bool motor_test_ = false;  // setMotorTest: motor_test_N_ drives the motors on the ground
    std::array<float, 4> motor_test_N_{};

    // Thrust model for the force observer (motor lag + accelerometer-matched low-pass).
    std::array<float, 4> motor_model_{};
    LowPass2 thrust_lpf_;
    float thrust_model_ = 0.0f;
    float thrust_model_prev_ = 0.0f;  // at the previous position step
    Vec3 tau_model_ = Vec3::Zero();   // torque of the modelled motor thrusts

    // Ground calibration.
    LevelCalibration level_cal_;
    float calib_roll_ = 0.0f, calib_pitch_ = 0.0f;

    // Pose-loss failsafe.
    bool failsafe_ = false;
    float failsafe_s_ = 0.0f;
    float failsafe_vz_ = 0.0f;
    float failsafe_stopped_s_ = 0.0f;
    float failsafe_yaw_ = 0.0f;
    Vec3 failsafe_fe_ = Vec3::Zero();
    float failsafe_ground_s_ = 0.0f;  // when the descent should have reached the floor

    // External controller.
    ExternalController* ext_ = nullptr;
    bool ext_failed_ = false;
    bool ext_loops_reset_ = true;
    Setpoint ext_sp_{};
    Vec3 ext_f_raw_ = Vec3::Zero();  // f_e at the last position step, before any reset
    float ext_thrust_N_ = 0.0f;      // the collective it commands

    Vec3 last_coll_dir_ = Vec3::Zero();
    TelemetryFrame tel_{};
};

}  // namespace ns::fw
