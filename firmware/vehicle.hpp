#pragma once
// The onboard flight stack: one object per vehicle, driven by the 1 kHz IMU tick.
//
//   tick (1 kHz):  IMU low-pass (gyro 80 Hz, accel 30 Hz), thrust model
//   every 2nd:     Mahony AHRS (+ mocap attitude), attitude controller, allocation → HAL
//   every 10th:    (before the attitude step) measurement and setpoint filters, force observer,
//                  landing/collision detectors, state machine, position controller
//
// No clock: time is the tick count. No heap. The loop is a list of steps over named parts with
// their own state and tests (firmware/stabilizer/): measurement filter, pose-loss failsafe, mass
// and thrust model, detectors, setpoint input, landing probe, ground calibration. The controller
// (ctrl.type) is one entry of the table in firmware/stabilizer/controller_table.hpp: its laws and
// the traits that say which of the shared parts it uses; the loop never asks which it is. An
// external controller (firmware/external_controller.hpp), when set, replaces the entry's position
// and attitude laws and is called at every tick instead of the attitude step.
#include <array>
#include <cstdint>
#include <optional>

#include "core/control/force_observer.hpp"
#include "core/filter/lowpass2.hpp"
#include "core/flight/messages.hpp"
#include "core/flight/state_machine.hpp"
#include "firmware/external_controller.hpp"
#include "firmware/hal.hpp"
#include "firmware/params.hpp"
#include "firmware/stabilizer/attitude_estimate.hpp"
#include "firmware/stabilizer/controller_table.hpp"
#include "firmware/stabilizer/flight_detectors.hpp"
#include "firmware/stabilizer/ground_calibration.hpp"
#include "firmware/stabilizer/landing_probe.hpp"
#include "firmware/stabilizer/mass_model.hpp"
#include "firmware/stabilizer/measurement_filter.hpp"
#include "firmware/stabilizer/pose_input.hpp"
#include "firmware/stabilizer/pose_loss_failsafe.hpp"
#include "firmware/stabilizer/setpoint_input.hpp"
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
    void clearMotorTest() { motor_test_.active = false; }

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
    ExternalController* externalController() const { return ext_.controller; }
    // The external controller failed (or gave a non-finite output): motors stopped by an
    // emergency stop. Cleared by reset().
    bool externalControllerFailed() const { return ext_.failed; }

    // --- outputs -----------------------------------------------------------------------------
    const TelemetryFrame& telemetry() const { return tel_; }
    FlightState state() const { return fsm_.state(); }
    bool failsafeActive() const { return failsafe_.active(); }
    float time_s() const { return static_cast<float>(ticks_) * kTick_s; }
    std::uint64_t ticks() const { return ticks_; }
    std::uint64_t attitudeUpdates() const { return attitude_updates_; }
    std::uint64_t positionUpdates() const { return position_updates_; }
    std::uint64_t motorWrites() const { return motor_writes_; }
    const Quat& attitudeEstimate() const { return att_.q_bi(); }
    Vec3 positionEstimate() const { return meas_.p(); }
    // A usable estimate: fed by accepted poses, fresh (pose_timeout_s), finite, and inside the
    // flight volume (with safety.poseMargin). What can-fly and the pose failsafe go by.
    bool estimateValid() const;
    // Why the estimate is not usable (nullptr when it is), for console lines.
    const char* estimateProblem() const;
    std::uint32_t rejectedPoses() const { return pose_.rejected(); }
    // Inside the flight volume grown by margin_m on every side.
    bool insideVolume(const Vec3& p, float margin_m = 0.0f) const;
    const Quat& markerCalibration() const { return q_bm_; }
    float massEstimate_kg() const { return mass_.mass_kg(); }
    const std::array<float, 4>& motorCommands() const { return motors_; }
    // Last collision the state machine accepted (valid once telemetry().ev_coll > 0).
    const Vec3& lastCollisionDirection() const { return last_coll_dir_; }

private:
    // The selected controller's table entry (firmware/stabilizer/controller_table.hpp).
    const ControllerEntry& activeController() const { return controllerEntry(controller()); }
    void applyParams();

    // The stabilizer loop's steps, in the order tick() runs them.
    void updateAttitudeEstimate();
    void positionStep(float dt_s);
    void attitudeStep(float dt_s);
    void externalStep(const ImuSample& imu);

    // Parts of the position step.
    void stepMeasurementFilter(float dt_s);
    void enterFailsafeOnPoseLoss();
    Vec3 stepForceObserver(float dt_s);
    void flyFailsafe(float dt_s);
    DetectorResult stepDetectors(float dt_s, FlightState before, const Vec3& f_raw);
    void resetLoopsForTakeoff(const FlightInputs& in, const Vec3& f_collision_N);
    void holdOnGround(const FlightInputs& in, const Setpoint& out);
    void stepSetpointInput(float dt_s, const Setpoint& out, FlightState now);
    void runPositionLaw(float dt_s, FlightState now);
    void applyLandingProbe(float dt_s, FlightState now);
    ControllerInput controllerInput(float dt_s) const;

    // Motors.
    void idleMotors();
    void writeMotors(const std::array<float, 4>& thrust_N);
    void stopMotors();

    float poseAge_s() const;  // since the last accepted pose
    bool takeoffAllowed();
    void collectGroundCalibration();
    void finishGroundCalibration();
    void drainFsmEvents();
    void writeTelemetry();
    bool airborne() const;

    Hal& hal_;
    FlightParams params_;
    bool params_dirty_ = true;

    std::uint64_t ticks_ = 0;
    std::uint64_t attitude_updates_ = 0;
    std::uint64_t position_updates_ = 0;
    std::uint64_t motor_writes_ = 0;

    AttitudeEstimate att_;          // IMU low-passes and AHRS
    Quat q_bm_ = Quat::Identity();  // marker calibration (veh.qbm*, the ground calibration)

    // The parts of the stabilizer loop (firmware/stabilizer/).
    PoseInput pose_;
    MeasurementFilter meas_;
    SetpointInput setpoint_;
    FlightStateMachine fsm_;
    ForceObserver force_obs_;
    ThrustModel thrust_model_;
    MassEstimate mass_;
    FlightDetectors detectors_;
    LandingProbe probe_;
    GroundCalibration ground_cal_;
    PoseLossFailsafe failsafe_;
    ControllerLaws laws_;
    ControllerOutput cmd_;  // what the laws (or the failsafe) command: q_di, thrust, τ, motors

    std::array<float, 4> motors_{};
    bool motors_on_ = false;
    struct MotorTest {  // setMotorTest: these thrusts drive the motors on the ground
        bool active = false;
        std::array<float, 4> thrust_N{};
    } motor_test_;

    // The external controller (setExternalController) and what the loop keeps for it.
    struct ExternalLink {
        ExternalController* controller = nullptr;
        bool failed = false;
        bool loops_reset = true;
        Setpoint setpoint{};
        Vec3 f_raw_N = Vec3::Zero();  // f_e at the last position step, before any reset
        float thrust_N = 0.0f;        // the collective it commands
        bool flies() const { return controller != nullptr && !failed; }  // its laws are in charge
    } ext_;

    Vec3 last_coll_dir_ = Vec3::Zero();
    TelemetryFrame tel_{};
};

}  // namespace ns::fw
