#include "firmware/vehicle.hpp"

#include <cmath>

#include "core/control/allocation.hpp"
#include "core/control/attitude_controller.hpp"
#include "core/control/thrust_to_attitude.hpp"
#include "core/math/quaternion.hpp"

namespace ns::fw {
namespace {

// Jerk of a third-order filter axis (eq. 18, last row): the derivative of its acceleration.
float filterJerk(const ThirdOrderFilter& f) {
    const float l = f.lambda_rad_s;
    return l * l * l * (f.last_input - f.p) - 3.0f * l * l * f.v - 3.0f * l * f.a;
}

}  // namespace

Vehicle::Vehicle(Hal& hal, const FlightParams& params) : hal_(hal), params_(params) {
    applyParams();
    gyro_lpf_.reset();
    acc_lpf_.reset(Vec3(0.0f, 0.0f, kGravity_m_s2));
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
    ext_ = controller;
    ext_failed_ = false;
    ext_loops_reset_ = true;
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
    // Re-initialising a low-pass resets its state, so only do it when the cutoff changes.
    if (gyro_lpf_.axis[0].config.cutoff_hz != v.gyro_lpf_hz ||
        gyro_lpf_.axis[0].config.sample_rate_hz != v.tick_rate_hz) {
        gyro_lpf_.init(v.tick_rate_hz, v.gyro_lpf_hz);
        gyro_lpf_.reset(gyro_);
    }
    if (acc_lpf_.axis[0].config.cutoff_hz != v.accel_lpf_hz ||
        acc_lpf_.axis[0].config.sample_rate_hz != v.tick_rate_hz) {
        acc_lpf_.init(v.tick_rate_hz, v.accel_lpf_hz);
        acc_lpf_.reset(acc_);
        thrust_lpf_.init(v.tick_rate_hz, v.accel_lpf_hz);
        thrust_lpf_.reset(thrust_model_);
    }
    meas_filter_.setLambda(v.measurement_lambda_rad_s);
    meas_filter_.setLinearHold(v.measurement_linear_hold != 0);
    sp_filter_.setLambda(v.setpoint_lambda_rad_s);

    fsm_.config = params_.fsm;
    pos_ctl_.gains = params_.position;
    force_obs_.config = params_.force_observer;
    land_det_.config = params_.landing;
    coll_det_.config = params_.collision;
    pid_.config = params_.euler_pid;
    prefilter_.config = params_.prefilter;
    torque_obs_.config = params_.torque_observer;
    ahrs_.config = params_.ahrs;
    level_cal_.config = params_.level_calibration;
    q_bm_ = eulerToQuat(v.qbm_roll_rad, v.qbm_pitch_rad, v.qbm_yaw_rad);
    mass_ = v.mass_kg / thrust_ratio_;
}

// --- commands ---------------------------------------------------------------------------------

bool Vehicle::takeoffAllowed() {
    if (params_dirty_) {
        applyParams();
    }
    const FlightState s = fsm_.state();
    if ((s != FlightState::Idle && s != FlightState::Landed) || !ahrs_ready_ || failsafe_ ||
        !estimateValid()) {
        return false;
    }
    if (controller() == ControllerKind::Nanoswarm && params_.vehicle.ground_calibration) {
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
    failsafe_ = false;
    stopMotors();
    drainFsmEvents();
}

void Vehicle::reset() {
    fsm_.reset();
    pos_ctl_.reset();
    pid_.reset();
    force_obs_.reset();
    land_det_.reset();
    coll_det_.reset(Vec3::Zero());
    torque_obs_.reset();
    prefilter_.reset(q_bi_);
    level_cal_.reset();
    failsafe_ = false;
    failsafe_s_ = 0.0f;
    sp_ready_ = false;
    have_gs_ = false;
    thrust_cmd_ = 0.0f;
    tau_applied_.setZero();
    ext_failed_ = false;
    ext_loops_reset_ = true;
    stopMotors();
}

bool Vehicle::resetEstimator() {
    if (motors_on_ || airborne()) {
        return false;
    }
    have_pose_ = false;
    meas_ready_ = false;
    pose_attitude_pending_ = false;
    return true;
}

bool Vehicle::setMotorTest(const std::array<float, 4>& thrust_N) {
    const FlightState s = fsm_.state();
    if (motors_on_ || (ext_ && !ext_failed_) ||
        (s != FlightState::Idle && s != FlightState::Landed)) {
        return false;
    }
    for (std::size_t i = 0; i < 4; ++i) {
        motor_test_N_[i] = clampf(thrust_N[i], 0.0f, params_.allocation.motor_max_N);
    }
    motor_test_ = true;
    return true;
}

void Vehicle::stopMotors() {
    motor_test_ = false;
    motors_ = {0.0f, 0.0f, 0.0f, 0.0f};
    motors_on_ = false;
    thrust_cmd_ = 0.0f;
    ext_thrust_N_ = 0.0f;
    tau_cmd_.setZero();
    tau_applied_.setZero();
    hal_.setMotorThrusts(motors_);
    ++motor_writes_;
}

// --- inputs -----------------------------------------------------------------------------------

namespace {

bool finite3(const Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

bool Vehicle::insideVolume(const Vec3& p, float margin_m) const {
    const SafetyConfig& c = params_.safety;
    // Written so that NaN is outside.
    return p.x() >= c.x_min_m - margin_m && p.x() <= c.x_max_m + margin_m &&
           p.y() >= c.y_min_m - margin_m && p.y() <= c.y_max_m + margin_m &&
           p.z() >= c.z_min_m - margin_m && p.z() <= c.z_max_m + margin_m;
}

bool Vehicle::plausiblePose(const PoseMeasurement& pose) const {
    const SafetyConfig& c = params_.safety;
    if (!insideVolume(pose.position_m, c.pose_margin_m)) {
        return false;  // also every non-finite position
    }
    if (pose.has_attitude) {
        const Quat& q = pose.attitude_mv;
        const float n = q.norm();
        if (!(std::isfinite(n) && std::fabs(n - 1.0f) < 0.01f)) {
            return false;
        }
    }
    if (!have_pose_) {
        return true;
    }
    const float since_s = static_cast<float>(ticks_ - pose_tick_) * kTick_s;
    if (since_s > params_.vehicle.pose_timeout_s) {
        return true;  // re-acquire: the estimate is stale anyway
    }
    const float reach_m = c.pose_jump_m + 2.0f * c.max_speed_m_s * since_s;
    return (pose.position_m - pose_p_).norm() <= reach_m;
}

bool Vehicle::estimateValid() const {
    return estimateProblem() == nullptr;
}

const char* Vehicle::estimateProblem() const {
    const bool refusing =
        rejected_poses_ > 0 && static_cast<float>(ticks_ - reject_tick_) * kTick_s <= 1.0f;
    if (!have_pose_ || !meas_ready_) {
        return refusing ? "poses implausible" : "no pose";
    }
    const float pose_age = static_cast<float>(ticks_ - pose_tick_) * kTick_s;
    if (pose_age > params_.vehicle.pose_timeout_s) {
        return refusing ? "poses implausible" : "pose stale";
    }
    const Vec3 p = meas_filter_.p();
    if (!finite3(p) || !finite3(meas_filter_.v()) || !finite3(meas_filter_.a())) {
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
    if (!plausiblePose(pose)) {
        ++rejected_poses_;
        reject_tick_ = ticks_;
        return false;
    }
    pose_p_ = pose.position_m;
    pose_tick_ = ticks_;
    have_pose_ = true;
    if (pose.has_attitude) {
        pose_q_mv_ = pose.attitude_mv.normalized();
        pose_attitude_pending_ = true;
    }
    return true;
}

void Vehicle::onSetpoint(const Setpoint& setpoint, bool smooth) {
    gs_smooth_ = smooth;
    gs_ = setpoint;
    gs_tick_ = ticks_;
    have_gs_ = true;
    fsm_.setSetpoint(setpoint);
}

void Vehicle::tick(const ImuSample& imu) {
    if (params_dirty_) {
        applyParams();
    }
    ++ticks_;
    gyro_ = gyro_lpf_.step(imu.gyro_rad_s);
    acc_ = acc_lpf_.step(imu.accel_m_s2);
    updateThrustModel(kTick_s);
    if (!motors_on_ && !motor_test_ &&
        (fsm_.state() == FlightState::Idle || fsm_.state() == FlightState::Landed)) {
        collectGroundCalibration();
    }

    const bool attitude_tick = ticks_ % kTicksPerAttitude == 0;
    if (attitude_tick) {
        const float dt = kTick_s * kTicksPerAttitude;
        ImuSample filtered;
        filtered.gyro_rad_s = gyro_;
        filtered.accel_m_s2 = acc_;
        ahrs_.update(dt, filtered);
        if (pose_attitude_pending_) {
            // The first correction snaps the AHRS onto the mocap attitude (no start-up transient).
            const float since =
                ahrs_ready_ ? static_cast<float>(ticks_ - last_correction_tick_) * kTick_s : 0.01f;
            ahrs_.correctWithMocap(since, (pose_q_mv_ * q_bm_).normalized());
            last_correction_tick_ = ticks_;
            pose_attitude_pending_ = false;
            ahrs_ready_ = true;
        }
        q_bi_ = ahrs_.q;
        omega_ = ahrs_.omega_body;
    }
    if (ticks_ % kTicksPerPosition == 0) {
        positionStep(kTick_s * kTicksPerPosition);
    }
    if (ext_ && !ext_failed_) {
        externalStep(imu);
    } else if (attitude_tick) {
        attitudeStep(kTick_s * kTicksPerAttitude);
    }
    writeTelemetry();
}

// --- thrust model -----------------------------------------------------------------------------

void Vehicle::updateThrustModel(float dt_s) {
    const VehicleConfig& v = params_.vehicle;
    float sum = 0.0f;
    for (int i = 0; i < 4; ++i) {
        const float target = motors_on_ ? motors_[i] : 0.0f;
        const float tau = target > motor_model_[i] ? v.motor_tau_up_s : v.motor_tau_down_s;
        const float a = tau > 0.0f ? 1.0f - std::exp(-dt_s / tau) : 1.0f;
        motor_model_[i] += a * (target - motor_model_[i]);
        sum += motor_model_[i];
    }
    const Vec4 omega = allocationMatrix(params_.allocation) *
                       Vec4(motor_model_[0], motor_model_[1], motor_model_[2], motor_model_[3]);
    tau_model_ = omega.head<3>();
    const float filtered = thrust_lpf_.step(sum);
    thrust_model_ = v.thrust_model_lpf ? filtered : sum;
}

// --- measured state ---------------------------------------------------------------------------

Vec3 Vehicle::measuredPosition() const {
    const VehicleConfig& v = params_.vehicle;
    Vec3 p = meas_filter_.p();
    if (controller() == ControllerKind::Nanoswarm && v.measurement_lag_compensation) {
        // The filter output lags its input: u = p + 3v/Λ + 3a/Λ² + j/Λ³ (eq. 18 inverted).
        // Adding back the first two terms, and the pose latency, removes the lag while the
        // jerk term, the noisiest, stays filtered.
        const float l = v.measurement_lambda_rad_s;
        const Vec3 vel = meas_filter_.v(), acc = meas_filter_.a();
        p += (3.0f / l + v.pose_latency_s) * vel + (3.0f / (l * l)) * acc;
    }
    return p;
}

Vec3 Vehicle::measuredVelocity() const {
    const VehicleConfig& v = params_.vehicle;
    Vec3 vel = meas_filter_.v();
    if (controller() == ControllerKind::Nanoswarm && v.measurement_lag_compensation) {
        const float l = v.measurement_lambda_rad_s;
        vel += (3.0f / l + v.pose_latency_s) * meas_filter_.a();
    }
    return vel;
}

bool Vehicle::airborne() const {
    return isAirborne(fsm_.state());
}

// --- position loop (100 Hz) -------------------------------------------------------------------

void Vehicle::positionStep(float dt_s) {
    ++position_updates_;
    const VehicleConfig& v = params_.vehicle;
    const ControllerKind kind = controller();
    const bool paper_like = kind != ControllerKind::Nanoswarm;

    if (have_pose_) {
        const bool broken =
            !finite3(meas_filter_.p()) || !finite3(meas_filter_.v()) || !finite3(meas_filter_.a());
        if (!meas_ready_ || broken) {
            // First pose, or a filter state that is no number any more: start from the pose.
            meas_filter_.reset(pose_p_);
            meas_ready_ = true;
        } else {
            meas_filter_.step(dt_s, pose_p_);  // held between poses: robust to loss and jitter
        }
    }
    if (!failsafe_ && airborne() && !estimateValid()) {
        enterFailsafe();  // no pose, a stale one, or an estimate no one can fly on
    }

    // Force observer (eq. 22–24). The paper feeds it the commanded thrust; the nanoswarm
    // controller the motor-lag model, so manoeuvres do not look like disturbances.
    const float thrust_cmd = ext_ ? ext_thrust_N_ : thrust_cmd_;
    const float thrust_for_obs = paper_like ? (motors_on_ ? thrust_cmd : 0.0f) : thrust_model_;
    updateMassEstimate(dt_s, thrust_for_obs);
    force_obs_.step(dt_s, mass_, q_bi_, acc_, thrust_for_obs);
    const Vec3& f_raw = force_obs_.f_e_raw;
    ext_f_raw_ = f_raw;
    const float fast_gain = v.landing_fast_gain > 0.0f ? v.landing_fast_gain : 10.0f;
    land_fast_ += (1.0f - std::exp(-fast_gain * dt_s)) * (f_raw - land_fast_);

    if (failsafe_) {
        runFailsafe(dt_s);
        return;
    }

    const FlightState before = fsm_.state();
    Vec3 land_in = force_obs_.f_e_hat;
    if (!paper_like && v.landing_fast_gain > 0.0f && before == FlightState::Landing) {
        land_in = land_fast_;
    }
    bool landed = land_det_.step(dt_s, land_in);
    if (!paper_like && v.landing_only_when_landing && before != FlightState::Landing) {
        landed = false;
    }
    // While the thrust changes fast, the thrust model's error (a motor a little faster or
    // slower than modelled) lies along body z and scales with the thrust rate: the nanoswarm
    // controller trusts that component of f_e less, in proportion, so a manoeuvre is not a bump.
    Vec3 f_coll = f_raw;
    const float thrust_rate = (thrust_model_ - thrust_model_prev_) / dt_s;
    thrust_model_prev_ = thrust_model_;
    if (!paper_like && v.collision_thrust_rate_N_s > 0.0f) {
        const float w = clampf(std::fabs(thrust_rate) / v.collision_thrust_rate_N_s, 0.0f, 1.0f);
        const Vec3 zb = q_bi_ * Vec3::UnitZ();
        f_coll -= (w * zb.dot(f_raw)) * zb;
    }
    const CollisionEvent coll = coll_det_.step(dt_s, f_coll);

    FlightInputs in;
    in.position_m = meas_filter_.p();
    in.yaw_rad = quatToEuler(q_bi_).z();
    in.landing_detected = landed;
    in.collision = coll;
    const Setpoint& out = fsm_.step(dt_s, in);
    const FlightState now = fsm_.state();
    drainFsmEvents();

    if (now == FlightState::TakingOff && before != FlightState::TakingOff) {
        // Take-off: start every loop from where the vehicle is.
        sp_filter_.reset(in.position_m);
        pos_ctl_.reset();
        pid_.reset();
        force_obs_.reset();  // f̂_e held the ground's support force
        land_det_.reset();
        coll_det_.reset(f_coll);
        torque_obs_.reset();
        prefilter_.reset(q_bi_);
        yaw_d_ = in.yaw_rad;
        ext_loops_reset_ = true;
    }

    motors_on_ = fsm_.motorsEnabled();
    if (!motors_on_) {
        sp_filter_.reset(in.position_m);
        q_di_ = quatFromYaw(in.yaw_rad);
        thrust_cmd_ = 0.0f;
        ext_sp_ = out;
        return;
    }

    // Setpoint input: the state machine's output, with a ground-station setpoint extrapolated
    // along its own velocity/acceleration since it arrived (a lost packet then costs nothing).
    Vec3 p_in = out.position_m;
    float yaw_in = out.yaw_rad;
    if ((now == FlightState::Flying || now == FlightState::CollisionReaction) && have_gs_) {
        const float age =
            clampf(static_cast<float>(ticks_ - gs_tick_) * kTick_s, 0.0f, v.setpoint_extrapolate_s);
        p_in += age * out.velocity_m_s + (0.5f * age * age) * out.accel_m_s2;
        yaw_in += age * out.yaw_rate_rad_s;
    }
    sp_in_ = p_in;
    yaw_d_ = yaw_in;
    yaw_rate_d_ = out.yaw_rate_rad_s;
    // A smooth planner setpoint is tracked as it is while it keeps coming every tick.
    const bool smooth_gs = gs_smooth_ && have_gs_ && ticks_ - gs_tick_ <= kTicksPerAttitude &&
                           (now == FlightState::Flying || now == FlightState::CollisionReaction);
    if (fsm_.takeoffProfileActive() || smooth_gs) {
        // The high-level take-off's climb is already rest-to-rest smooth: tracked as it is, so
        // the vehicle reaches the height in the duration asked for (the Λ = 5 filter would add
        // its 3/Λ = 0.6 s of lag); the filter continues from the profile's state afterwards.
        sp_filter_.reset(smooth_gs ? p_in : out.position_m, out.velocity_m_s, out.accel_m_s2);
    } else {
        sp_filter_.step(dt_s, p_in);  // eq. 18, Λ = 5 (also the reference of the tracking metrics)
    }
    ext_sp_ = out;
    ext_sp_.position_m = p_in;
    ext_sp_.yaw_rad = yaw_in;
    if (ext_ && !ext_failed_) {
        return;  // the external controller has the laws
    }

    const Vec3 p_d = sp_filter_.p();
    const Vec3 v_d = sp_filter_.v();
    Vec3 a_d = sp_filter_.a();
    const Vec3 p_hat = measuredPosition();
    const Vec3 v_hat = measuredVelocity();
    const bool integrate = now == FlightState::Flying || now == FlightState::CollisionReaction;

    if (kind == ControllerKind::EulerPid) {
        const ThrustAttitude ta =
            pid_.positionStep(dt_s, mass_, p_d, v_d, p_hat, v_hat, yaw_d_, integrate);
        q_di_ = ta.q_di;
        thrust_cmd_ = ta.thrust_N;
        f_cmd_ = ta.q_di * Vec3(0.0f, 0.0f, ta.thrust_N);
        return;
    }
    if (!paper_like && v.accel_ff_lead_s > 0.0f) {
        for (int i = 0; i < 3; ++i) {
            a_d[i] += v.accel_ff_lead_s * filterJerk(sp_filter_.axis[i]);
        }
    }
    // eq. 19, 25 and the force limits; eq. 26–27.
    f_cmd_ = pos_ctl_.step(dt_s, mass_, p_d, v_d, a_d, p_hat, v_hat, force_obs_.f_e_hat,
                           integrate && !paper_like);
    const ThrustAttitude ta = thrustToAttitude(f_cmd_, yaw_d_);
    q_di_ = ta.q_di;
    thrust_cmd_ = ta.thrust_N;
    if (!paper_like) {
        landingProbe(dt_s, now);
    }
}

void Vehicle::landingProbe(float dt_s, FlightState now) {
    // While landing, a touch-down shows first as an upward spike in the raw f_e, but the support
    // force that proves a landing only builds up as the position loop slowly gives up thrust.
    // So on a spike, probe: drop the thrust to a fraction of the hover thrust for a moment. On
    // the ground the support force then jumps to the rest of the weight and the landing detector
    // confirms within its hold time; in the air (a bump from below) nothing supports the
    // vehicle, f_e stays small, and after probe_max_s it flies on, a few centimetres lower.
    const VehicleConfig& v = params_.vehicle;
    probe_cooldown_s_ = std::fmax(0.0f, probe_cooldown_s_ - dt_s);
    if (now != FlightState::Landing || v.landing_probe_thrust <= 0.0f) {
        probe_s_ = -1.0f;
        return;
    }
    if (probe_s_ < 0.0f && probe_cooldown_s_ <= 0.0f &&
        land_fast_.z() > v.landing_probe_trigger_N) {
        probe_s_ = 0.0f;
    }
    if (probe_s_ < 0.0f) {
        return;
    }
    probe_s_ += dt_s;
    if (probe_s_ > v.landing_probe_max_s) {
        probe_s_ = -1.0f;
        probe_cooldown_s_ = 2.0f * v.landing_probe_max_s;
        return;
    }
    const float probe = v.landing_probe_thrust * mass_ * kGravity_m_s2;
    thrust_cmd_ = std::fmin(thrust_cmd_, probe);
    q_di_ = quatFromYaw(yaw_d_);
}

void Vehicle::updateMassEstimate(float dt_s, float thrust_N) {
    // A mass or thrust-map error leaves a residual along the body z axis of f_e (eq. 23). The
    // force observer takes it out of the position loop, but when the vehicle tilts in a manoeuvre
    // the residual swings into x–y, and the collision band-pass sees a push (and the
    // feed-forward, scaled by the wrong mass, under- or overshoots). The nanoswarm controller
    // learns the ratio of measured to modelled specific force along body z slowly in free flight
    // and flies with m/ratio; f̂_e then only holds what really is external.
    const VehicleConfig& v = params_.vehicle;
    if (controller() != ControllerKind::Nanoswarm || v.thrust_ratio_time_s <= 0.0f) {
        thrust_ratio_ = 1.0f;
        mass_ = v.mass_kg;
        return;
    }
    const float hover_N = v.mass_kg * kGravity_m_s2;
    // The specific force along body z is thrust / true mass whatever the vehicle accelerates, so
    // the ratio can be learnt from lift-off on; only contact (the floor's support, a bump) and
    // drag disturb it, hence free flight only and a slow filter.
    const FlightState s = fsm_.state();
    const bool off_ground =
        s == FlightState::Flying ||
        (s == FlightState::TakingOff && meas_filter_.p().z() > fsm_.takeoffOrigin().z() + 0.1f);
    if (off_ground && !failsafe_ && thrust_N > 0.5f * hover_N) {
        const float ratio = clampf(v.mass_kg * acc_.z() / thrust_N, 0.7f, 1.3f);
        thrust_ratio_ += (1.0f - std::exp(-dt_s / v.thrust_ratio_time_s)) * (ratio - thrust_ratio_);
    }
    mass_ = v.mass_kg / thrust_ratio_;
}

// --- pose-loss failsafe -----------------------------------------------------------------------

void Vehicle::enterFailsafe() {
    failsafe_ = true;
    failsafe_s_ = 0.0f;
    failsafe_stopped_s_ = 0.0f;
    // The estimate may be what failed: nothing non-finite goes into the blind descent.
    const float vz = meas_filter_.v().z();
    failsafe_vz_ = std::isfinite(vz) ? vz : 0.0f;
    failsafe_yaw_ = quatToEuler(q_bi_).z();
    failsafe_fe_ = finite3(force_obs_.f_e_hat) ? force_obs_.f_e_hat : Vec3::Zero();
    // The last height known above the take-off point bounds how long the descent can take. The
    // dead-reckoned speed drifts with the accelerometer bias, so "stopped" may never show on
    // the floor; past this time the descent is treated as down there (see runFailsafe).
    const float z = meas_filter_.p().z() - fsm_.takeoffOrigin().z();
    const float height_m = std::isfinite(z) ? std::fmin(std::fmax(0.0f, z), 5.0f) : 2.0f;
    failsafe_ground_s_ = params_.vehicle.failsafe_min_s +
                         height_m / std::fmax(0.05f, params_.vehicle.failsafe_descent_m_s) + 0.5f;
    tel_.ev_pose_lost += 1.0f;
    hal_.onEvent(VehicleEvent::PoseLost);
}

void Vehicle::runFailsafe(float dt_s) {
    // Blind: no position. Level out (yaw held) and descend at a set speed, the vertical speed
    // dead-reckoned from the accelerometer. Touch-down shows as the support force in the raw f_e.
    const VehicleConfig& v = params_.vehicle;
    failsafe_s_ += dt_s;
    const Vec3 a_world = q_bi_ * acc_ - Vec3(0.0f, 0.0f, kGravity_m_s2);
    failsafe_vz_ += a_world.z() * dt_s;

    const bool down = failsafe_s_ > v.failsafe_min_s &&
                      land_fast_.norm() > params_.landing.threshold_N && land_fast_.z() > 0.0f;
    if (down || failsafe_s_ > v.failsafe_max_s) {
        hal_.onEvent(VehicleEvent::FailsafeMotorsOff);
        fsm_.command(FlightCommand::EmergencyStop);
        failsafe_ = false;  // done: once, not again at every step
        drainFsmEvents();
        stopMotors();
        return;
    }
    const float az = v.failsafe_vz_gain * (-v.failsafe_descent_m_s - failsafe_vz_);
    const float cos_tilt = std::fmax(std::cos(tiltAngle_rad(q_bi_)), 0.7f);
    float thrust = (mass_ * (kGravity_m_s2 + az) - failsafe_fe_.z()) / cos_tilt;
    // Stopped although told to descend: probably on the ground, where the speed loop alone
    // would hover on the floor with too little support force to see. Halve the thrust; in the
    // air it then falls faster, is no longer "stopped" and the speed loop takes over again.
    // Also past the time the descent from the last known height takes: on the floor the
    // speed loop would otherwise hold most of the weight (too little support force to see)
    // and skid on any tilt.
    const bool stopped = failsafe_vz_ > -0.25f * v.failsafe_descent_m_s;
    failsafe_stopped_s_ = stopped ? failsafe_stopped_s_ + dt_s : 0.0f;
    if (failsafe_s_ > v.failsafe_min_s &&
        (failsafe_stopped_s_ > 0.1f || failsafe_s_ > failsafe_ground_s_)) {
        thrust = std::fmin(thrust, 0.5f * mass_ * kGravity_m_s2);
    }
    thrust_cmd_ = clampf(thrust, 0.0f, params_.position.f_z_max_N);
    q_di_ = quatFromYaw(failsafe_yaw_);
    yaw_d_ = failsafe_yaw_;
    yaw_rate_d_ = 0.0f;
    pid_.euler_desired = Vec3(0.0f, 0.0f, failsafe_yaw_);
    f_cmd_ = Vec3(0.0f, 0.0f, thrust_cmd_);
    motors_on_ = true;
}

// --- attitude loop (500 Hz) -------------------------------------------------------------------

void Vehicle::attitudeStep(float dt_s) {
    ++attitude_updates_;
    motor_test_ = motor_test_ && !motors_on_;  // a take-off ends a motor test for good
    if (!motors_on_) {
        prefilter_.reset(q_bi_);
        torque_obs_.reset();
        const FlightState s = fsm_.state();
        if (motor_test_ && (s == FlightState::Idle || s == FlightState::Landed)) {
            motors_ = motor_test_N_;  // setMotorTest: the ground motor test
            hal_.setMotorThrusts(motors_);
            ++motor_writes_;
            return;
        }
        if (motors_[0] != 0.0f || motors_[1] != 0.0f || motors_[2] != 0.0f || motors_[3] != 0.0f) {
            stopMotors();
        } else {
            hal_.setMotorThrusts(motors_);
            ++motor_writes_;
        }
        return;
    }
    const VehicleConfig& v = params_.vehicle;
    const ControllerKind kind = controller();
    const Vec3& J = v.inertia_kgm2;

    float thrust = thrust_cmd_;
    if (kind == ControllerKind::EulerPid) {
        tau_cmd_ = pid_.attitudeStep(dt_s, pid_.euler_desired, yaw_rate_d_, q_bi_, omega_, J);
    } else {
        prefilter_.step(dt_s, q_di_);                                        // eq. 7–9
        const Vec3 d_hat = torque_obs_.step(dt_s, J, omega_, tau_applied_);  // eq. 11–12
        tau_cmd_ = attitudeTorque_Nm(params_.attitude, J, prefilter_.q_df, prefilter_.omega_df,
                                     q_bi_, omega_, d_hat);  // eq. 10
        if (kind == ControllerKind::Nanoswarm && v.torque_lag_comp_s > 0.0f) {
            // The motors deliver the torque ~55 ms late; with the paper's PD that leaves the
            // attitude loop at ζ ≈ 0.1. Command τ + T_m·τ̇ instead (the inverse of the motor lag),
            // with τ̇ of the law evaluated analytically: ė ≈ ω − ω_df, and ω̇ from the torque the
            // motor model says is acting (+ d̂), so no gyro is differentiated.
            const Vec3 alpha =
                (tau_model_ + torque_obs_.d_hat).cwiseQuotient(J) - prefilter_.omega_dot_df;
            const Vec3 rate_err = omega_ - prefilter_.omega_df;
            const Vec3 tau_dot = -J.cwiseProduct(params_.attitude.kd.cwiseProduct(alpha) +
                                                 params_.attitude.kp.cwiseProduct(rate_err));
            tau_cmd_ += v.torque_lag_comp_s * tau_dot;
        }
        if (kind == ControllerKind::Nanoswarm) {
            if (v.thrust_projection) {
                // Thrust along the body axis only as far as it points where f wants: an upside-down
                // vehicle must not push itself into the floor while it turns over.
                const Vec3 zb = q_bi_ * Vec3::UnitZ();
                const Vec3 zd = q_di_ * Vec3::UnitZ();
                thrust *= clampf(zb.dot(zd), 0.0f, 1.0f);
            }
            thrust = std::fmax(thrust, v.min_thrust_N);
        }
    }

    std::array<float, 4> u{};
    if (kind == ControllerKind::Nanoswarm) {
        const AllocationResult r = allocate(params_.allocation, tau_cmd_, thrust);
        u = r.thrust_N;
        tau_applied_ = r.tau_achieved_Nm;
    } else {
        // eq. 16 as printed, then each motor clipped to what it can do.
        u = allocateUnconstrained(params_.allocation, tau_cmd_, thrust);
        for (float& t : u) {
            t = clampf(t, params_.allocation.motor_min_N, params_.allocation.motor_max_N);
        }
        const Vec4 omega = allocationMatrix(params_.allocation) * Vec4(u[0], u[1], u[2], u[3]);
        tau_applied_ = omega.head<3>();
    }
    motors_ = u;
    hal_.setMotorThrusts(motors_);
    ++motor_writes_;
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
    in.loops_reset = ext_loops_reset_;
    ext_loops_reset_ = false;
    in.setpoint = ext_sp_;
    in.failsafe = failsafe_;
    if (failsafe_) {
        in.failsafe_thrust_N = thrust_cmd_;
        in.failsafe_attitude = q_di_;
    }
    in.position_m = meas_filter_.p();
    in.velocity_m_s = meas_filter_.v();
    in.accel_m_s2 = meas_filter_.a();
    in.attitude = q_bi_;
    in.body_rate_rad_s = omega_;
    const float pose_age = static_cast<float>(ticks_ - pose_tick_) * kTick_s;
    in.pose_valid = have_pose_ && pose_age <= v.pose_timeout_s;
    in.imu_raw = imu;
    in.mass_kg = mass_;
    in.external_force_N = force_obs_.f_e_hat;
    in.external_force_raw_N = ext_f_raw_;
    in.motor_thrust_model_N = motor_model_;

    ExternalControllerOutput out;
    bool ok = ext_->step(in, out);
    if (ok && out.mode == ExternalOutputMode::MotorThrusts) {
        for (float t : out.motor_thrust_N) {
            ok = ok && std::isfinite(t);
        }
    } else if (ok) {
        ok = std::isfinite(out.thrust_N) && finite3(out.torque_Nm);
    }
    if (!ok) {
        // Nothing it says can be trusted any more: motors off, as an e-stop.
        ext_failed_ = true;
        emergencyStop();
        return;
    }
    if (!motors_on_) {
        if (motors_[0] != 0.0f || motors_[1] != 0.0f || motors_[2] != 0.0f || motors_[3] != 0.0f) {
            stopMotors();
        } else {
            hal_.setMotorThrusts(motors_);
            ++motor_writes_;
        }
        return;
    }
    std::array<float, 4> u{};
    if (out.mode == ExternalOutputMode::MotorThrusts) {
        for (int i = 0; i < 4; ++i) {
            u[i] = clampf(out.motor_thrust_N[i], params_.allocation.motor_min_N,
                          params_.allocation.motor_max_N);
        }
        const Vec4 omega = allocationMatrix(params_.allocation) * Vec4(u[0], u[1], u[2], u[3]);
        tau_cmd_ = omega.head<3>();
        tau_applied_ = tau_cmd_;
        ext_thrust_N_ = omega[3];
    } else {
        const AllocationResult r = allocate(params_.allocation, out.torque_Nm, out.thrust_N);
        u = r.thrust_N;
        tau_cmd_ = out.torque_Nm;
        tau_applied_ = r.tau_achieved_Nm;
        ext_thrust_N_ = r.thrust_achieved_N;
    }
    motors_ = u;
    hal_.setMotorThrusts(motors_);
    ++motor_writes_;
}

// --- ground calibration -----------------------------------------------------------------------

void Vehicle::collectGroundCalibration() {
    if (!have_pose_ || controller() != ControllerKind::Nanoswarm ||
        !params_.vehicle.ground_calibration) {
        return;
    }
    const float pose_age = static_cast<float>(ticks_ - pose_tick_) * kTick_s;
    if (pose_age > params_.vehicle.pose_timeout_s) {
        return;
    }
    ImuSample sample;
    sample.gyro_rad_s = gyro_;
    sample.accel_m_s2 = acc_;
    level_cal_.addSample(sample, pose_q_mv_);
}

void Vehicle::finishGroundCalibration() {
    if (!level_cal_.valid()) {
        level_cal_.reset();
        return;  // not enough still samples: keep the configured q_bm
    }
    const Vec3 rpy = quatToEuler(level_cal_.q_bm());
    calib_roll_ = rpy.x();
    calib_pitch_ = rpy.y();
    params_.vehicle.qbm_roll_rad = rpy.x();
    params_.vehicle.qbm_pitch_rad = rpy.y();
    q_bm_ = eulerToQuat(rpy.x(), rpy.y(), params_.vehicle.qbm_yaw_rad);
    // Restart the AHRS on the calibrated attitude so the change is not a step to chase.
    ahrs_.reset((pose_q_mv_ * q_bm_).normalized(), ahrs_.gyro_bias);
    q_bi_ = ahrs_.q;
    prefilter_.reset(q_bi_);
    level_cal_.reset();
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
    const Vec3 p = meas_filter_.p(), vel = meas_filter_.v();
    put3(t.est_x, t.est_y, t.est_z, p);
    put3(t.est_vx, t.est_vy, t.est_vz, vel);
    const Vec3 rpy = quatToEuler(q_bi_);
    put3(t.att_roll, t.att_pitch, t.att_yaw, rpy);
    t.est_roll_deg = radToDeg(rpy.x());
    t.est_pitch_deg = -radToDeg(rpy.y());  // bitcraze's legacy sign: nose up is positive
    t.est_yaw_deg = radToDeg(rpy.z());
    t.est_qw = q_bi_.w();
    put3(t.est_qx, t.est_qy, t.est_qz, q_bi_.vec());
    put3(t.gyro_x, t.gyro_y, t.gyro_z, gyro_ * radToDeg(1.0f));  // deg/s, as stock logs it
    put3(t.acc_x, t.acc_y, t.acc_z, acc_);
    put3(t.pose_x, t.pose_y, t.pose_z, pose_p_);
    t.pose_age_s = static_cast<float>(ticks_ - pose_tick_) * kTick_s;
    put3(t.sp_x, t.sp_y, t.sp_z, sp_in_);
    t.sp_yaw = yaw_d_;
    t.sp_yaw_rate = yaw_rate_d_;
    const Vec3 pd = sp_filter_.p(), vd = sp_filter_.v(), ad = sp_filter_.a();
    put3(t.des_x, t.des_y, t.des_z, pd);
    put3(t.des_vx, t.des_vy, t.des_vz, vd);
    put3(t.des_ax, t.des_ay, t.des_az, ad);
    const Vec3 drpy = quatToEuler(q_di_);
    put3(t.attd_roll, t.attd_pitch, t.attd_yaw, drpy);
    t.attd_qw = q_di_.w();
    put3(t.attd_qx, t.attd_qy, t.attd_qz, q_di_.vec());
    t.attf_qw = prefilter_.q_df.w();
    put3(t.attf_qx, t.attf_qy, t.attf_qz, prefilter_.q_df.vec());
    put3(t.attf_wx, t.attf_wy, t.attf_wz, prefilter_.omega_df);
    put3(t.tau_x, t.tau_y, t.tau_z, tau_cmd_);
    put3(t.taua_x, t.taua_y, t.taua_z, tau_applied_);
    put3(t.dhat_x, t.dhat_y, t.dhat_z, torque_obs_.d_hat);
    t.thrust_N = ext_ ? ext_thrust_N_ : thrust_cmd_;
    put3(t.fi_x, t.fi_y, t.fi_z, pos_ctl_.f_i);
    put3(t.f_x, t.f_y, t.f_z, f_cmd_);
    put3(t.int_x, t.int_y, t.int_z, pos_ctl_.integral);
    put3(t.fe_x, t.fe_y, t.fe_z, force_obs_.f_e_hat);
    put3(t.fer_x, t.fer_y, t.fer_z, force_obs_.f_e_raw);
    put3(t.clp_x, t.clp_y, t.clp_z, coll_det_.f_cL);
    put3(t.chp_x, t.chp_y, t.chp_z, coll_det_.f_cH);
    t.chp_norm = coll_det_.f_cH.norm();
    t.m1 = motors_[0];
    t.m2 = motors_[1];
    t.m3 = motors_[2];
    t.m4 = motors_[3];
    t.state = static_cast<float>(fsm_.state());
    t.controller = static_cast<float>(params_.controller);
    t.failsafe = failsafe_ ? 1.0f : 0.0f;
    put3(t.coll_dir_x, t.coll_dir_y, t.coll_dir_z, last_coll_dir_);
    t.calib_roll = calib_roll_;
    t.calib_pitch = calib_pitch_;
}

}  // namespace ns::fw
