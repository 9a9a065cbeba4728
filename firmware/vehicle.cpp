#include "firmware/vehicle.hpp"

#include <cmath>

#include "core/control/allocation.hpp"
#include "core/math/quaternion.hpp"

namespace ns::fw {

Vehicle::Vehicle(Hal& hal, const FlightParams& params) : hal_(hal), params_(params) {
    applyParams();
    att_.resetFilters();
    reset();
}

// --- parameters -------------------------------------------------------------------------------

void Vehicle::setParams(const FlightParams& params) {
    params_ = params;
    params_dirty_ = true;
}

ParamStatus Vehicle::setParam(const char* full_name, float value) {
    const ParamStatus s = ns::fw::setParam(params_, full_name, value);
    if (s == ParamStatus::Ok) {
        params_dirty_ = true;
    }
    return s;
}

void Vehicle::setExternalController(ExternalController* controller) {
    ext_.controller = controller;
    ext_.failed = false;
    ext_.loops_reset = true;
}

void Vehicle::selectController(ControllerKind kind, bool load_preset) {
    if (load_preset) {
        applyControllerPreset(params_, kind);
    } else {
        params_.controller = static_cast<std::uint8_t>(kind);
    }
    params_dirty_ = true;
}

void Vehicle::applyParams() {
    params_dirty_ = false;
    const VehicleConfig& v = params_.vehicle;
    if (att_.configure(params_)) {
        thrust_model_.configureLowPass(v.tick_rate_hz, v.accel_lpf_hz);  // the same low-pass
    }
    meas_.configure(v.measurement_lambda_rad_s, v.measurement_linear_hold != 0);
    setpoint_.setLambda(v.setpoint_lambda_rad_s);

    fsm_.config = params_.fsm;
    force_obs_.config = params_.force_observer;
    detectors_.configure(params_.landing, params_.collision);
    laws_.configure(params_);
    ground_cal_.config() = params_.level_calibration;
    q_bm_ = eulerToQuat(v.qbm_roll_rad, v.qbm_pitch_rad, v.qbm_yaw_rad);
    mass_.onNominalMass(v.mass_kg);
}

// --- commands ---------------------------------------------------------------------------------

bool Vehicle::takeoffAllowed() {
    if (params_dirty_) {
        applyParams();
    }
    const FlightState s = fsm_.state();
    if ((s != FlightState::Idle && s != FlightState::Landed) || !att_.ready() ||
        failsafe_.active() || !estimateValid()) {
        return false;
    }
    if (activeController().traits.calibrates_on_ground && params_.vehicle.ground_calibration) {
        finishGroundCalibration();
    }
    return true;
}

bool Vehicle::takeoff() {
    return takeoffAllowed() && fsm_.command(FlightCommand::Takeoff);
}

bool Vehicle::takeoffTo(float z_m, float duration_s) {
    return takeoffAllowed() && fsm_.commandTakeoffTo(z_m, duration_s);
}

bool Vehicle::land() {
    return fsm_.command(FlightCommand::Land);
}

void Vehicle::emergencyStop() {
    fsm_.command(FlightCommand::EmergencyStop);
    failsafe_.cancel();
    stopMotors();
    drainFsmEvents();
}

void Vehicle::reset() {
    fsm_.reset();
    laws_.reset(att_.q_bi());
    force_obs_.reset();
    detectors_.reset();
    ground_cal_.reset();
    failsafe_.reset();
    setpoint_.forget();
    cmd_.thrust_N = 0.0f;
    cmd_.tau_applied_Nm.setZero();
    ext_.failed = false;
    ext_.loops_reset = true;
    stopMotors();
}

bool Vehicle::resetEstimator() {
    if (motors_on_ || airborne()) {
        return false;
    }
    pose_.forget();
    meas_.forget();
    return true;
}

bool Vehicle::setMotorTest(const std::array<float, 4>& thrust_N) {
    const FlightState s = fsm_.state();
    if (motors_on_ || ext_.flies() || (s != FlightState::Idle && s != FlightState::Landed)) {
        return false;
    }
    for (std::size_t i = 0; i < 4; ++i) {
        motor_test_.thrust_N[i] = clampf(thrust_N[i], 0.0f, params_.allocation.motor_max_N);
    }
    motor_test_.active = true;
    return true;
}

// --- motors -----------------------------------------------------------------------------------

void Vehicle::writeMotors(const std::array<float, 4>& thrust_N) {
    motors_ = thrust_N;
    hal_.setMotorThrusts(motors_);
    ++motor_writes_;
}

void Vehicle::stopMotors() {
    motor_test_.active = false;
    motors_on_ = false;
    cmd_.thrust_N = 0.0f;
    ext_.thrust_N = 0.0f;
    cmd_.tau_cmd_Nm.setZero();
    cmd_.tau_applied_Nm.setZero();
    writeMotors({0.0f, 0.0f, 0.0f, 0.0f});
}

// The motors are off: zeros reach them (the stop sequence once, then the zeros each step).
void Vehicle::idleMotors() {
    if (motors_[0] != 0.0f || motors_[1] != 0.0f || motors_[2] != 0.0f || motors_[3] != 0.0f) {
        stopMotors();
    } else {
        writeMotors(motors_);
    }
}

// --- inputs -----------------------------------------------------------------------------------

namespace {

bool finite3(const Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

bool Vehicle::insideVolume(const Vec3& p, float margin_m) const {
    return insideFlightVolume(params_.safety, p, margin_m);
}

bool Vehicle::estimateValid() const {
    return estimateProblem() == nullptr;
}

const char* Vehicle::estimateProblem() const {
    const bool refusing = pose_.refusing(ticks_, kTick_s);
    if (!pose_.have() || !meas_.ready()) {
        return refusing ? "poses implausible" : "no pose";
    }
    if (poseAge_s() > params_.vehicle.pose_timeout_s) {
        return refusing ? "poses implausible" : "pose stale";
    }
    const Vec3 p = meas_.p();
    if (!meas_.finite()) {
        return "estimate not finite";
    }
    if (!insideVolume(p, params_.safety.pose_margin_m)) {
        return "estimate outside the flight volume";
    }
    return nullptr;
}

bool Vehicle::onExternalPose(const PoseMeasurement& pose) {
    if (params_dirty_) {
        applyParams();  // the volume the pose is checked against
    }
    return pose_.offer(pose, ticks_, kTick_s, params_);
}

void Vehicle::onSetpoint(const Setpoint& setpoint, bool smooth) {
    setpoint_.receive(setpoint, smooth, ticks_);
    fsm_.setSetpoint(setpoint);
}

float Vehicle::poseAge_s() const {
    return pose_.age_s(ticks_, kTick_s);
}

bool Vehicle::airborne() const {
    return isAirborne(fsm_.state());
}

// --- the stabilizer loop (1 kHz) ----------------------------------------------------------------

void Vehicle::tick(const ImuSample& imu) {
    if (params_dirty_) {
        applyParams();
    }
    ++ticks_;
    att_.filterImu(imu);
    thrust_model_.step(kTick_s, motors_on_ ? motors_ : std::array<float, 4>{}, params_.vehicle,
                       params_.allocation);
    collectGroundCalibration();
    const bool attitude_tick = ticks_ % kTicksPerAttitude == 0;
    if (attitude_tick) {
        updateAttitudeEstimate();
    }
    if (ticks_ % kTicksPerPosition == 0) {
        positionStep(kTick_s * kTicksPerPosition);
    }
    if (ext_.flies()) {
        externalStep(imu);
    } else if (attitude_tick) {
        attitudeStep(kTick_s * kTicksPerAttitude);
    }
    writeTelemetry();
}

void Vehicle::updateAttitudeEstimate() {
    const float dt = kTick_s * kTicksPerAttitude;
    if (pose_.attitudePending()) {
        const Quat q_bv = (pose_.attitude_mv() * q_bm_).normalized();
        att_.update(dt, ticks_, kTick_s, &q_bv);
        pose_.takeAttitude();
    } else {
        att_.update(dt, ticks_, kTick_s, nullptr);
    }
}

// --- position loop (100 Hz) -------------------------------------------------------------------

void Vehicle::positionStep(float dt_s) {
    ++position_updates_;
    stepMeasurementFilter(dt_s);
    enterFailsafeOnPoseLoss();
    const Vec3 f_raw = stepForceObserver(dt_s);
    if (failsafe_.active()) {
        flyFailsafe(dt_s);
        return;
    }
    const FlightState before = fsm_.state();
    const DetectorResult detected = stepDetectors(dt_s, before, f_raw);
    FlightInputs in;
    in.position_m = meas_.p();
    in.yaw_rad = quatToEuler(att_.q_bi()).z();
    in.landing_detected = detected.landed;
    in.collision = detected.collision;
    const Setpoint& out = fsm_.step(dt_s, in);
    const FlightState now = fsm_.state();
    drainFsmEvents();
    if (now == FlightState::TakingOff && before != FlightState::TakingOff) {
        resetLoopsForTakeoff(in, detected.f_collision_N);
    }
    motors_on_ = fsm_.motorsEnabled();
    if (!motors_on_) {
        holdOnGround(in, out);
        return;
    }
    stepSetpointInput(dt_s, out, now);
    if (ext_.flies()) {
        return;  // the external controller has the laws
    }
    runPositionLaw(dt_s, now);
}

void Vehicle::stepMeasurementFilter(float dt_s) {
    if (pose_.have()) {
        meas_.step(dt_s, pose_.position_m());
    }
}

void Vehicle::enterFailsafeOnPoseLoss() {
    if (failsafe_.active() || !airborne() || estimateValid()) {
        return;  // only no pose, a stale one, or an estimate no one can fly on, in the air
    }
    failsafe_.enter(meas_.v().z(), quatToEuler(att_.q_bi()).z(), force_obs_.f_e_hat,
                    meas_.p().z() - fsm_.takeoffOrigin().z(), params_.vehicle);
    tel_.ev_pose_lost += 1.0f;
    hal_.onEvent(VehicleEvent::PoseLost);
}

// Mass model and force observer (eq. 22–24). The paper feeds the observer the commanded thrust;
// the nanoswarm controller the motor-lag model, so manoeuvres do not look like disturbances.
Vec3 Vehicle::stepForceObserver(float dt_s) {
    const ControllerTraits& traits = activeController().traits;
    const float thrust_cmd = ext_.controller ? ext_.thrust_N : cmd_.thrust_N;
    const float thrust_for_obs = traits.observer_thrust_from_model
                                     ? thrust_model_.thrust_N()
                                     : (motors_on_ ? thrust_cmd : 0.0f);
    MassEstimate::FlightCondition flight;
    flight.flying = fsm_.state() == FlightState::Flying;
    flight.taking_off = fsm_.state() == FlightState::TakingOff;
    flight.z_m = meas_.p().z();
    flight.takeoff_z_m = fsm_.takeoffOrigin().z();
    flight.failsafe = failsafe_.active();
    mass_.step(dt_s, traits.adapts_mass, flight, att_.accel_m_s2().z(), thrust_for_obs,
               params_.vehicle);
    force_obs_.step(dt_s, mass_.mass_kg(), att_.q_bi(), att_.accel_m_s2(), thrust_for_obs);
    const Vec3 f_raw = force_obs_.f_e_raw;
    ext_.f_raw_N = f_raw;
    detectors_.updateFastForce(dt_s, f_raw, params_.vehicle);
    return f_raw;
}

void Vehicle::flyFailsafe(float dt_s) {
    const FailsafeCommand c = failsafe_.step(dt_s, att_.q_bi(), att_.accel_m_s2(),
                                             detectors_.fastForce_N(), mass_.mass_kg(), params_);
    if (c.motors_off) {
        hal_.onEvent(VehicleEvent::FailsafeMotorsOff);
        fsm_.command(FlightCommand::EmergencyStop);
        failsafe_.cancel();
        drainFsmEvents();
        stopMotors();
        return;
    }
    cmd_.thrust_N = c.thrust_N;
    cmd_.q_di = quatFromYaw(c.yaw_rad);  // level, yaw held
    setpoint_.holdYaw(c.yaw_rad);
    laws_.euler_pid.euler_desired = Vec3(0.0f, 0.0f, c.yaw_rad);
    cmd_.f_cmd_N = Vec3(0.0f, 0.0f, cmd_.thrust_N);
    motors_on_ = true;
}

DetectorResult Vehicle::stepDetectors(float dt_s, FlightState before, const Vec3& f_raw) {
    const ControllerTraits& traits = activeController().traits;
    DetectorInput in;
    in.f_e_hat_N = force_obs_.f_e_hat;
    in.f_e_raw_N = f_raw;
    in.landing = before == FlightState::Landing;
    in.thrust_model_N = thrust_model_.thrust_N();
    in.q_bi = att_.q_bi();
    const DetectorOptions options{traits.fast_landing, traits.collision_thrust_rate_comp};
    return detectors_.step(dt_s, in, options, params_.vehicle);
}

// Take-off: start every loop from where the vehicle is.
void Vehicle::resetLoopsForTakeoff(const FlightInputs& in, const Vec3& f_collision_N) {
    setpoint_.restartAt(in.position_m, in.yaw_rad);
    laws_.reset(att_.q_bi());
    force_obs_.reset();  // f̂_e held the ground's support force
    detectors_.reset(f_collision_N);
    ext_.loops_reset = true;
}

void Vehicle::holdOnGround(const FlightInputs& in, const Setpoint& out) {
    setpoint_.holdAt(in.position_m);
    cmd_.q_di = quatFromYaw(in.yaw_rad);
    cmd_.thrust_N = 0.0f;
    ext_.setpoint = out;
}

void Vehicle::stepSetpointInput(float dt_s, const Setpoint& out, FlightState now) {
    SetpointInput::Timing timing;
    timing.tick = ticks_;
    timing.tick_s = kTick_s;
    timing.smooth_max_ticks = kTicksPerAttitude;
    timing.extrapolate_max_s = params_.vehicle.setpoint_extrapolate_s;
    const bool tracking = now == FlightState::Flying || now == FlightState::CollisionReaction;
    ext_.setpoint = setpoint_.step(dt_s, out, tracking, fsm_.takeoffProfileActive(), timing);
}

ControllerInput Vehicle::controllerInput(float dt_s) const {
    ControllerInput in;
    in.dt_s = dt_s;
    in.params = &params_;
    in.mass_kg = mass_.mass_kg();
    in.q_di = cmd_.q_di;
    in.q_bi = att_.q_bi();
    in.omega_body_rad_s = att_.omega_rad_s();
    in.thrust_N = cmd_.thrust_N;
    in.yaw_rate_d_rad_s = setpoint_.yawRate_rad_s();
    in.tau_model_Nm = thrust_model_.torque_Nm();
    in.tau_applied_Nm = cmd_.tau_applied_Nm;
    return in;
}

void Vehicle::runPositionLaw(float dt_s, FlightState now) {
    const ControllerEntry& controller = activeController();
    const VehicleConfig& v = params_.vehicle;
    ControllerInput in = controllerInput(dt_s);
    in.p_d_m = setpoint_.filter().p();
    in.v_d_m_s = setpoint_.filter().v();
    const bool lead = controller.traits.accel_feedforward_lead;
    in.a_d_m_s2 = setpoint_.accelerationWithLead(lead ? v.accel_ff_lead_s : 0.0f,
                                                 lead ? v.tracked_ff_lead_s : 0.0f);
    in.p_hat_m = meas_.position_m(controller.traits.compensates_measurement_lag, v);
    in.v_hat_m_s = meas_.velocity_m_s(controller.traits.compensates_measurement_lag, v);
    in.f_e_hat_N = force_obs_.f_e_hat;
    in.yaw_d_rad = setpoint_.yaw_rad();
    in.integrate = now == FlightState::Flying || now == FlightState::CollisionReaction;
    controller.position_law(laws_, in, cmd_);
    if (controller.traits.landing_probe) {
        applyLandingProbe(dt_s, now);
    }
}

void Vehicle::applyLandingProbe(float dt_s, FlightState now) {
    const std::optional<float> ceiling_N =
        probe_.step(dt_s, now == FlightState::Landing, detectors_.fastForce_N().z(),
                    mass_.mass_kg(), params_.vehicle);
    if (ceiling_N) {
        cmd_.thrust_N = std::fmin(cmd_.thrust_N, *ceiling_N);
        cmd_.q_di = quatFromYaw(setpoint_.yaw_rad());
    }
}

// --- attitude loop (500 Hz) -------------------------------------------------------------------

void Vehicle::attitudeStep(float dt_s) {
    ++attitude_updates_;
    // A take-off ends a motor test for good.
    motor_test_.active = motor_test_.active && !motors_on_;
    if (!motors_on_) {
        laws_.prefilter.reset(att_.q_bi());
        laws_.torque_observer.reset();
        const FlightState s = fsm_.state();
        if (motor_test_.active && (s == FlightState::Idle || s == FlightState::Landed)) {
            writeMotors(motor_test_.thrust_N);  // setMotorTest: the ground motor test
        } else {
            idleMotors();
        }
        return;
    }
    activeController().attitude_law(laws_, controllerInput(dt_s), cmd_);
    writeMotors(cmd_.motor_thrust_N);
}

// --- external controller (1 kHz) -------------------------------------------------------------

void Vehicle::externalStep(const ImuSample& imu) {
    const VehicleConfig& v = params_.vehicle;
    ExternalControllerInput in;
    in.tick = ticks_;
    in.time_s = time_s();
    in.position_tick = ticks_ % kTicksPerPosition == 0;
    in.state = fsm_.state();
    in.motors_enabled = motors_on_;
    in.loops_reset = ext_.loops_reset;
    ext_.loops_reset = false;
    in.setpoint = ext_.setpoint;
    in.failsafe = failsafe_.active();
    if (in.failsafe) {
        in.failsafe_thrust_N = cmd_.thrust_N;
        in.failsafe_attitude = cmd_.q_di;
    }
    in.position_m = meas_.p();
    in.velocity_m_s = meas_.v();
    in.accel_m_s2 = meas_.a();
    in.attitude = att_.q_bi();
    in.body_rate_rad_s = att_.omega_rad_s();
    in.pose_valid = pose_.have() && poseAge_s() <= v.pose_timeout_s;
    in.imu_raw = imu;
    in.mass_kg = mass_.mass_kg();
    in.external_force_N = force_obs_.f_e_hat;
    in.external_force_raw_N = ext_.f_raw_N;
    in.motor_thrust_model_N = thrust_model_.motorThrusts_N();

    ExternalControllerOutput out;
    bool ok = ext_.controller->step(in, out);
    if (ok && out.mode == ExternalOutputMode::MotorThrusts) {
        for (float t : out.motor_thrust_N) {
            ok = ok && std::isfinite(t);
        }
    } else if (ok) {
        ok = std::isfinite(out.thrust_N) && finite3(out.torque_Nm);
    }
    if (!ok) {
        // Nothing it says can be trusted any more: motors off, as an e-stop.
        ext_.failed = true;
        emergencyStop();
        return;
    }
    if (!motors_on_) {
        idleMotors();
        return;
    }
    std::array<float, 4> u{};
    if (out.mode == ExternalOutputMode::MotorThrusts) {
        for (int i = 0; i < 4; ++i) {
            u[i] = clampf(out.motor_thrust_N[i], params_.allocation.motor_min_N,
                          params_.allocation.motor_max_N);
        }
        const Vec4 omega = allocationMatrix(params_.allocation) * Vec4(u[0], u[1], u[2], u[3]);
        cmd_.tau_cmd_Nm = omega.head<3>();
        cmd_.tau_applied_Nm = cmd_.tau_cmd_Nm;
        ext_.thrust_N = omega[3];
    } else {
        const AllocationResult r = allocate(params_.allocation, out.torque_Nm, out.thrust_N);
        u = r.thrust_N;
        cmd_.tau_cmd_Nm = out.torque_Nm;
        cmd_.tau_applied_Nm = r.tau_achieved_Nm;
        ext_.thrust_N = r.thrust_achieved_N;
    }
    writeMotors(u);
}

// --- ground calibration -----------------------------------------------------------------------

void Vehicle::collectGroundCalibration() {
    const FlightState s = fsm_.state();
    const bool resting =
        !motors_on_ && !motor_test_.active && (s == FlightState::Idle || s == FlightState::Landed);
    if (!resting || !pose_.have() || !activeController().traits.calibrates_on_ground ||
        !params_.vehicle.ground_calibration) {
        return;
    }
    if (poseAge_s() > params_.vehicle.pose_timeout_s) {
        return;
    }
    ground_cal_.collect(att_.gyro_rad_s(), att_.accel_m_s2(), pose_.attitude_mv());
}

void Vehicle::finishGroundCalibration() {
    const std::optional<Vec3> rpy = ground_cal_.finish();
    if (!rpy) {
        return;  // not enough still samples: keep the configured q_bm
    }
    params_.vehicle.qbm_roll_rad = rpy->x();
    params_.vehicle.qbm_pitch_rad = rpy->y();
    q_bm_ = eulerToQuat(rpy->x(), rpy->y(), params_.vehicle.qbm_yaw_rad);
    // Restart the AHRS on the calibrated attitude so the change is not a step to chase.
    att_.restartAt((pose_.attitude_mv() * q_bm_).normalized());
    laws_.prefilter.reset(att_.q_bi());
    hal_.onEvent(VehicleEvent::CalibrationDone);
}

// --- events and telemetry ---------------------------------------------------------------------

void Vehicle::drainFsmEvents() {
    FlightEvent e;
    while (fsm_.popEvent(e)) {
        switch (e.type) {
            case FlightEventType::TakeoffStarted:
                hal_.onEvent(VehicleEvent::TakeoffStarted);
                break;
            case FlightEventType::LandingStarted:
                hal_.onEvent(VehicleEvent::LandingStarted);
                break;
            case FlightEventType::LandingDetected:
                tel_.ev_land += 1.0f;
                hal_.onEvent(VehicleEvent::LandingDetected);
                break;
            case FlightEventType::CollisionDetected:
                tel_.ev_coll += 1.0f;
                last_coll_dir_ = e.direction;
                hal_.onEvent(VehicleEvent::CollisionDetected);
                break;
            case FlightEventType::EmergencyStop:
                tel_.ev_estop += 1.0f;
                hal_.onEvent(VehicleEvent::EmergencyStop);
                break;
            default:
                break;
        }
    }
}

namespace {
// The telemetry frame keeps every trace as its own float (the log table points at each one).
void put3(float& x, float& y, float& z, const Vec3& v) {
    x = v.x();
    y = v.y();
    z = v.z();
}
}  // namespace

void Vehicle::writeTelemetry() {
    TelemetryFrame& t = tel_;
    t.time_s = time_s();
    // The estimate the position law uses (with the filter's lag added back when the controller
    // compensates it): what a client logs as stateEstimate is where the vehicle is, not where it
    // was ~0.1 s ago (the Λ = 30 filter plus the pose latency).
    const bool compensate = activeController().traits.compensates_measurement_lag;
    const Vec3 p = meas_.position_m(compensate, params_.vehicle);
    const Vec3 vel = meas_.velocity_m_s(compensate, params_.vehicle);
    put3(t.est_x, t.est_y, t.est_z, p);
    put3(t.est_vx, t.est_vy, t.est_vz, vel);
    const Vec3 rpy = quatToEuler(att_.q_bi());
    put3(t.att_roll, t.att_pitch, t.att_yaw, rpy);
    t.est_roll_deg = radToDeg(rpy.x());
    t.est_pitch_deg = -radToDeg(rpy.y());  // bitcraze's legacy sign: nose up is positive
    t.est_yaw_deg = radToDeg(rpy.z());
    t.est_qw = att_.q_bi().w();
    put3(t.est_qx, t.est_qy, t.est_qz, att_.q_bi().vec());
    put3(t.gyro_x, t.gyro_y, t.gyro_z,
         att_.gyro_rad_s() * radToDeg(1.0f));  // deg/s, as stock logs it
    put3(t.acc_x, t.acc_y, t.acc_z, att_.accel_m_s2());
    put3(t.pose_x, t.pose_y, t.pose_z, pose_.position_m());
    t.pose_age_s = poseAge_s();
    put3(t.sp_x, t.sp_y, t.sp_z, setpoint_.extrapolated_m());
    t.sp_yaw = setpoint_.yaw_rad();
    t.sp_yaw_rate = setpoint_.yawRate_rad_s();
    const ThirdOrderFilter3& ref = setpoint_.filter();
    const Vec3 pd = ref.p(), vd = ref.v(), ad = ref.a();
    put3(t.des_x, t.des_y, t.des_z, pd);
    put3(t.des_vx, t.des_vy, t.des_vz, vd);
    put3(t.des_ax, t.des_ay, t.des_az, ad);
    const Vec3 drpy = quatToEuler(cmd_.q_di);
    put3(t.attd_roll, t.attd_pitch, t.attd_yaw, drpy);
    t.attd_qw = cmd_.q_di.w();
    put3(t.attd_qx, t.attd_qy, t.attd_qz, cmd_.q_di.vec());
    t.attf_qw = laws_.prefilter.q_df.w();
    put3(t.attf_qx, t.attf_qy, t.attf_qz, laws_.prefilter.q_df.vec());
    put3(t.attf_wx, t.attf_wy, t.attf_wz, laws_.prefilter.omega_df);
    put3(t.tau_x, t.tau_y, t.tau_z, cmd_.tau_cmd_Nm);
    put3(t.taua_x, t.taua_y, t.taua_z, cmd_.tau_applied_Nm);
    put3(t.dhat_x, t.dhat_y, t.dhat_z, laws_.torque_observer.d_hat);
    t.thrust_N = ext_.controller ? ext_.thrust_N : cmd_.thrust_N;
    put3(t.fi_x, t.fi_y, t.fi_z, laws_.position.f_i);
    put3(t.f_x, t.f_y, t.f_z, cmd_.f_cmd_N);
    put3(t.int_x, t.int_y, t.int_z, laws_.position.integral);
    put3(t.fe_x, t.fe_y, t.fe_z, force_obs_.f_e_hat);
    put3(t.fer_x, t.fer_y, t.fer_z, force_obs_.f_e_raw);
    put3(t.clp_x, t.clp_y, t.clp_z, detectors_.collision().f_cL);
    put3(t.chp_x, t.chp_y, t.chp_z, detectors_.collision().f_cH);
    t.chp_norm = detectors_.collision().f_cH.norm();
    t.m1 = motors_[0];
    t.m2 = motors_[1];
    t.m3 = motors_[2];
    t.m4 = motors_[3];
    t.state = static_cast<float>(fsm_.state());
    t.controller = static_cast<float>(params_.controller);
    t.failsafe = failsafe_.active() ? 1.0f : 0.0f;
    put3(t.coll_dir_x, t.coll_dir_y, t.coll_dir_z, last_coll_dir_);
    t.calib_roll = ground_cal_.roll_rad();
    t.calib_pitch = ground_cal_.pitch_rad();
}

}  // namespace ns::fw
