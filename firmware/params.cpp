#include "firmware/params.hpp"

#include <cmath>
#include <cstring>

namespace ns::fw {

const char* controllerName(ControllerKind kind) {
    switch (kind) {
        case ControllerKind::Nanoswarm:
            return "nanoswarm";
        case ControllerKind::Paper:
            return "paper";
        case ControllerKind::EulerPid:
            return "euler-pid";
    }
    return "?";
}

bool parseControllerName(const char* name, ControllerKind& out) {
    const ControllerKind all[] = {ControllerKind::Nanoswarm, ControllerKind::Paper,
                                  ControllerKind::EulerPid};
    for (ControllerKind k : all) {
        if (std::strcmp(name, controllerName(k)) == 0) {
            out = k;
            return true;
        }
    }
    return false;
}

// --- presets ----------------------------------------------------------------------------------

namespace {

// Everything that differs between the pipelines goes back to the core defaults (the paper's
// section-4 values) first, so presets do not depend on what was loaded before.
void resetControllerSections(FlightParams& p) {
    const FlightParams core{};
    p.attitude = core.attitude;
    p.prefilter = core.prefilter;
    p.torque_observer = core.torque_observer;
    p.position = core.position;
    p.force_observer = core.force_observer;
    p.euler_pid = core.euler_pid;
    p.ahrs.mocap_latency_s = core.ahrs.mocap_latency_s;
    VehicleConfig& v = p.vehicle;
    const VehicleConfig& c = core.vehicle;
    v.measurement_linear_hold = c.measurement_linear_hold;
    v.measurement_lag_compensation = c.measurement_lag_compensation;
    v.pose_latency_s = c.pose_latency_s;
    v.ground_calibration = 0;
    v.accel_ff_lead_s = c.accel_ff_lead_s;
    v.torque_lag_comp_s = c.torque_lag_comp_s;
    v.thrust_ratio_time_s = c.thrust_ratio_time_s;
    v.collision_thrust_rate_N_s = c.collision_thrust_rate_N_s;
    v.thrust_projection = c.thrust_projection;
    v.min_thrust_N = c.min_thrust_N;
    v.landing_fast_gain = c.landing_fast_gain;
    v.landing_only_when_landing = c.landing_only_when_landing;
    v.landing_probe_thrust = c.landing_probe_thrust;
    p.landing = core.landing;
    v.qbm_roll_rad = v.qbm_pitch_rad = v.qbm_yaw_rad = 0.0f;
}

void nanoswarmPreset(FlightParams& p) {
    // Why each change is here is in docs/results.md ("Why the paper's controller misses").
    VehicleConfig& v = p.vehicle;
    v.ground_calibration = 1;            // q_bm roll/pitch from the accelerometer on the ground
    v.measurement_lag_compensation = 1;  // the Λ = 30 filter and the mocap latency lag ~0.12 s
    v.pose_latency_s = 0.02f;
    v.accel_ff_lead_s = 0.02f;
    v.torque_lag_comp_s = 0.05f;
    v.thrust_ratio_time_s = 2.0f;
    v.collision_thrust_rate_N_s = 2.0f;
    v.thrust_projection = 1;
    v.min_thrust_N = 0.02f;
    v.landing_fast_gain = 15.0f;
    v.landing_probe_thrust = 0.5f;
    p.landing.hold_s = 0.05f;        // the touch-down spike alone is not a landing
    p.ahrs.mocap_latency_s = 0.02f;  // mocap 10 ms + radio 10 ms
    // The paper's α = 36 for both prefilter gains has a ~1 rad/s pole; ω_n = 30, ζ = 1 instead.
    p.prefilter.stiffness = 900.0f;
    p.prefilter.damping = 60.0f;
    p.prefilter.full_range_error = true;
    p.attitude.full_range_error = true;
    // The paper's K_p = 64, K_d = 5 (ω_n = 8 rad/s, ζ = 0.3) is stable only because the slow
    // prefilter keeps the position loop out of its resonance. ω_n = 15, ζ = 1 instead.
    p.attitude.kp = Vec3(225.0f, 225.0f, 64.0f);
    p.attitude.kd = Vec3(30.0f, 30.0f, 10.0f);
    p.torque_observer.actuator_time_constant_s = 0.055f;
    // Stiffer than the paper's K_p = (3, 3, 3.5), K_d = (4.5, 4.5, 6): the faster attitude loop
    // allows it, and the integral path removes what the force observer cannot see.
    p.position.kp = Vec3(6.0f, 6.0f, 9.0f);
    p.position.kd = Vec3(5.0f, 5.0f, 7.0f);
    p.position.ki = Vec3(3.0f, 3.0f, 3.0f);
    p.position.integral_max_m_s2 = 1.5f;
}

}  // namespace

void applyControllerPreset(FlightParams& params, ControllerKind kind) {
    resetControllerSections(params);
    params.controller = static_cast<std::uint8_t>(kind);
    if (kind == ControllerKind::Nanoswarm) {
        nanoswarmPreset(params);
    }
}

FlightParams defaultFlightParams() {
    FlightParams p{};
    applyControllerPreset(p, ControllerKind::Nanoswarm);
    return p;
}

// --- the table --------------------------------------------------------------------------------

namespace {

#define NS_P(group, name, type, unit, lo, hi, ro, expr)                          \
    {                                                                            \
        group, name, ParamType::type, unit, lo, hi, ro,                          \
            [](FlightParams& p) -> void* { return static_cast<void*>(&(expr)); } \
    }
#define NS_F(group, name, unit, lo, hi, expr) NS_P(group, name, Float, unit, lo, hi, false, expr)
#define NS_U(group, name, lo, hi, expr) NS_P(group, name, Uint8, "enum", lo, hi, false, expr)
#define NS_B(group, name, expr) NS_P(group, name, Bool, "bool", 0.0f, 1.0f, false, expr)
#define NS_V3(group, base, unit, lo, hi, expr)          \
    NS_F(group, base "X", unit, lo, hi, (expr)[0]),     \
        NS_F(group, base "Y", unit, lo, hi, (expr)[1]), \
        NS_F(group, base "Z", unit, lo, hi, (expr)[2])

const ParamDescriptor kParams[] = {
    // Controller selection: 0 nanoswarm, 1 paper, 2 euler-pid.
    NS_U("ctrl", "type", 0.0f, 2.0f, p.controller),
    // Loop rates (fixed by the scheduler).
    NS_P("sys", "tickHz", Float, "Hz", 1000.0f, 1000.0f, true, p.vehicle.tick_rate_hz),
    NS_P("sys", "attHz", Float, "Hz", 500.0f, 500.0f, true, p.vehicle.attitude_rate_hz),
    NS_P("sys", "posHz", Float, "Hz", 100.0f, 100.0f, true, p.vehicle.position_rate_hz),
    // Vehicle model.
    NS_F("veh", "mass", "kg", 0.01f, 0.1f, p.vehicle.mass_kg),
    NS_F("veh", "massAdapt", "s", 0.0f, 60.0f, p.vehicle.thrust_ratio_time_s),
    NS_F("veh", "Jx", "kgm2", 1e-6f, 1e-4f, p.vehicle.inertia_kgm2[0]),
    NS_F("veh", "Jy", "kgm2", 1e-6f, 1e-4f, p.vehicle.inertia_kgm2[1]),
    NS_F("veh", "Jz", "kgm2", 1e-6f, 1e-4f, p.vehicle.inertia_kgm2[2]),
    NS_F("imuFilt", "gyroHz", "Hz", 0.0f, 499.0f, p.vehicle.gyro_lpf_hz),
    NS_F("imuFilt", "accHz", "Hz", 0.0f, 499.0f, p.vehicle.accel_lpf_hz),
    // Third-order filters (eq. 18) and the measurement path.
    NS_F("posFilt", "lamSp", "rad/s", 0.5f, 50.0f, p.vehicle.setpoint_lambda_rad_s),
    NS_F("posFilt", "lamMeas", "rad/s", 1.0f, 200.0f, p.vehicle.measurement_lambda_rad_s),
    NS_U("posFilt", "linHold", 0.0f, 1.0f, p.vehicle.measurement_linear_hold),
    NS_U("posFilt", "lagComp", 0.0f, 1.0f, p.vehicle.measurement_lag_compensation),
    NS_F("posFilt", "latency", "s", 0.0f, 0.2f, p.vehicle.pose_latency_s),
    NS_F("posFilt", "spExtrap", "s", 0.0f, 1.0f, p.vehicle.setpoint_extrapolate_s),
    // Pose watchdog and blind descent.
    NS_F("failsafe", "poseTmo", "s", 0.05f, 5.0f, p.vehicle.pose_timeout_s),
    NS_F("failsafe", "vDown", "m/s", 0.05f, 2.0f, p.vehicle.failsafe_descent_m_s),
    NS_F("failsafe", "kVz", "1/s", 0.0f, 50.0f, p.vehicle.failsafe_vz_gain),
    NS_F("failsafe", "maxTime", "s", 0.1f, 60.0f, p.vehicle.failsafe_max_s),
    NS_F("failsafe", "minTime", "s", 0.0f, 10.0f, p.vehicle.failsafe_min_s),
    // Flight volume and plausibility limits (SafetyConfig; ground-only).
    NS_F("safety", "xMin", "m", -100.0f, 100.0f, p.safety.x_min_m),
    NS_F("safety", "xMax", "m", -100.0f, 100.0f, p.safety.x_max_m),
    NS_F("safety", "yMin", "m", -100.0f, 100.0f, p.safety.y_min_m),
    NS_F("safety", "yMax", "m", -100.0f, 100.0f, p.safety.y_max_m),
    NS_F("safety", "zMin", "m", -10.0f, 100.0f, p.safety.z_min_m),
    NS_F("safety", "zMax", "m", -10.0f, 100.0f, p.safety.z_max_m),
    NS_F("safety", "maxSpeed", "m/s", 0.1f, 10.0f, p.safety.max_speed_m_s),
    NS_F("safety", "maxAccel", "m/s2", 1.0f, 50.0f, p.safety.max_accel_m_s2),
    NS_F("safety", "poseJump", "m", 0.01f, 5.0f, p.safety.pose_jump_m),
    NS_F("safety", "poseMargin", "m", 0.0f, 5.0f, p.safety.pose_margin_m),
    // Marker calibration q_bm and its ground calibration.
    NS_F("calib", "qbmRoll", "rad", -0.5f, 0.5f, p.vehicle.qbm_roll_rad),
    NS_F("calib", "qbmPitch", "rad", -0.5f, 0.5f, p.vehicle.qbm_pitch_rad),
    NS_F("calib", "qbmYaw", "rad", -3.1416f, 3.1416f, p.vehicle.qbm_yaw_rad),
    NS_U("calib", "onGround", 0.0f, 1.0f, p.vehicle.ground_calibration),
    NS_P("calib", "samples", Int32, "1", 10.0f, 100000.0f, false,
         p.level_calibration.samples_required),
    NS_F("calib", "accTol", "m/s2", 0.0f, 5.0f, p.level_calibration.accel_tolerance_m_s2),
    NS_F("calib", "gyroMax", "rad/s", 0.0f, 1.0f, p.level_calibration.gyro_max_rad_s),
    NS_F("calib", "maxResid", "rad", 0.0f, 0.5f, p.level_calibration.max_residual_rad),
    // Attitude law (eq. 6, 10).
    NS_V3("attCtl", "kp", "1/s2", 10.0f, 2000.0f, p.attitude.kp),
    NS_V3("attCtl", "kd", "1/s", 1.0f, 200.0f, p.attitude.kd),
    NS_B("attCtl", "fullRange", p.attitude.full_range_error),
    NS_U("attCtl", "thrProj", 0.0f, 1.0f, p.vehicle.thrust_projection),
    NS_F("attCtl", "lagComp", "s", 0.0f, 0.2f, p.vehicle.torque_lag_comp_s),
    NS_F("attCtl", "minThrust", "N", 0.0f, 0.3f, p.vehicle.min_thrust_N),
    // Quaternion prefilter (eq. 7–9).
    NS_F("attFilt", "stiffness", "1/s2", 1.0f, 10000.0f, p.prefilter.stiffness),
    NS_F("attFilt", "damping", "1/s", 1.0f, 1000.0f, p.prefilter.damping),
    NS_B("attFilt", "fullRange", p.prefilter.full_range_error),
    // Torque observer (eq. 11–12).
    NS_V3("attObs", "k", "1/s", 0.0f, 100.0f, p.torque_observer.gain),
    NS_B("attObs", "enable", p.torque_observer.enabled),
    NS_F("attObs", "actTau", "s", 0.0f, 0.5f, p.torque_observer.actuator_time_constant_s),
    // Allocation (eq. 13–16).
    NS_F("alloc", "arm", "m", 0.01f, 0.2f, p.allocation.arm_m),
    NS_F("alloc", "k", "m", 0.001f, 0.05f, p.allocation.torque_ratio_m),
    NS_F("alloc", "thrMin", "N", 0.0f, 0.1f, p.allocation.motor_min_N),
    NS_F("alloc", "thrMax", "N", 0.01f, 0.5f, p.allocation.motor_max_N),
    NS_F("alloc", "shiftMax", "N", 0.0f, 0.6f, p.allocation.thrust_shift_max_N),
    // Position law (eq. 17, 19, 25) and limits.
    NS_V3("posCtl", "kp", "1/s2", 0.5f, 100.0f, p.position.kp),
    NS_V3("posCtl", "kd", "1/s", 0.5f, 50.0f, p.position.kd),
    NS_V3("posCtl", "ki", "1/s3", 0.0f, 50.0f, p.position.ki),
    NS_F("posCtl", "fxyMax", "N", 0.0f, 1.0f, p.position.f_xy_max_N),
    NS_F("posCtl", "fzMin", "N", 0.0f, 1.0f, p.position.f_z_min_N),
    NS_F("posCtl", "fzMax", "N", 0.4f, 1.0f, p.position.f_z_max_N),
    NS_F("posCtl", "iMax", "m/s2", 0.0f, 10.0f, p.position.integral_max_m_s2),
    NS_F("posCtl", "ffLead", "s", 0.0f, 0.3f, p.vehicle.accel_ff_lead_s),
    // Force observer (eq. 22–24) and its thrust model.
    NS_V3("posObs", "k", "1/s", 0.0f, 100.0f, p.force_observer.gain),
    NS_B("posObs", "enable", p.force_observer.enabled),
    NS_F("posObs", "tauUp", "s", 0.0f, 0.5f, p.vehicle.motor_tau_up_s),
    NS_F("posObs", "tauDown", "s", 0.0f, 0.5f, p.vehicle.motor_tau_down_s),
    NS_U("posObs", "lpfMatch", 0.0f, 1.0f, p.vehicle.thrust_model_lpf),
    // Landing detector.
    NS_F("land", "thresh", "N", 0.0f, 1.0f, p.landing.threshold_N),
    NS_F("land", "hold", "s", 0.0f, 5.0f, p.landing.hold_s),
    NS_F("land", "inputK", "1/s", 0.0f, 100.0f, p.landing.input_gain),
    NS_F("land", "fastK", "1/s", 0.0f, 100.0f, p.vehicle.landing_fast_gain),
    NS_F("land", "probeThr", "1", 0.0f, 1.0f, p.vehicle.landing_probe_thrust),
    NS_F("land", "probeTrig", "N", 0.0f, 1.0f, p.vehicle.landing_probe_trigger_N),
    NS_F("land", "probeTime", "s", 0.0f, 2.0f, p.vehicle.landing_probe_max_s),
    NS_U("land", "onlyLanding", 0.0f, 1.0f, p.vehicle.landing_only_when_landing),
    // Collision detector (eq. 28–31).
    NS_F("coll", "lpK", "1/s", 0.1f, 1000.0f, p.collision.lp_gain),
    NS_F("coll", "hpT", "s", 0.001f, 10.0f, p.collision.hp_time_s),
    NS_F("coll", "thresh", "N", 0.0f, 1.0f, p.collision.threshold_N),
    NS_F("coll", "thrRate", "N/s", 0.0f, 100.0f, p.vehicle.collision_thrust_rate_N_s),
    NS_F("coll", "refract", "s", 0.0f, 10.0f, p.collision.refractory_s),
    // Flight state machine.
    NS_F("fsm", "tkoffH", "m", 0.05f, 3.0f, p.fsm.takeoff_height_m),
    NS_F("fsm", "tkoffV", "m/s", 0.05f, 3.0f, p.fsm.takeoff_speed_m_s),
    NS_F("fsm", "landV", "m/s", 0.05f, 3.0f, p.fsm.land_speed_m_s),
    NS_F("fsm", "floorZ", "m", -5.0f, 5.0f, p.fsm.land_floor_z_m),
    NS_F("fsm", "landTmo", "s", 0.0f, 60.0f, p.fsm.land_timeout_s),
    NS_F("fsm", "collOff", "m", 0.0f, 2.0f, p.fsm.collision_offset_m),
    NS_F("fsm", "collHold", "s", 0.0f, 30.0f, p.fsm.collision_hold_s),
    NS_F("fsm", "collMinH", "m", 0.0f, 2.0f, p.fsm.collision_min_height_m),
    NS_F("fsm", "collGrace", "s", 0.0f, 10.0f, p.fsm.collision_grace_s),
    NS_F("fsm", "landGrace", "s", 0.0f, 10.0f, p.fsm.landing_grace_s),
    NS_B("fsm", "landInAir", p.fsm.landing_in_flight),
    NS_F("fsm", "landHoldAir", "s", 0.0f, 5.0f, p.fsm.landing_hold_in_flight_s),
    NS_F("fsm", "landMargin", "m", 0.0f, 1.0f, p.fsm.landing_support_margin_m),
    NS_F("fsm", "spTimeout", "s", 0.0f, 10.0f, p.fsm.setpoint_timeout_s),
    NS_U("fsm", "spTmoAction", 0.0f, 2.0f, p.fsm.setpoint_timeout_action),
    // Mahony AHRS.
    NS_F("ahrs", "accKp", "rad/s", 0.0f, 100.0f, p.ahrs.accel_kp),
    NS_F("ahrs", "accKi", "rad/s2", 0.0f, 10.0f, p.ahrs.accel_ki),
    NS_F("ahrs", "accGate", "m/s2", 0.0f, 20.0f, p.ahrs.accel_gate_m_s2),
    NS_F("ahrs", "accKpMocap", "rad/s", 0.0f, 100.0f, p.ahrs.accel_kp_with_mocap),
    NS_F("ahrs", "accKiMocap", "rad/s2", 0.0f, 10.0f, p.ahrs.accel_ki_with_mocap),
    NS_F("ahrs", "mocapKp", "1/s", 0.0f, 100.0f, p.ahrs.mocap_kp),
    NS_F("ahrs", "mocapKi", "1/s2", 0.0f, 100.0f, p.ahrs.mocap_ki),
    NS_F("ahrs", "biasMaxErr", "rad", 0.0f, 3.2f, p.ahrs.mocap_bias_max_error_rad),
    NS_F("ahrs", "mocapTmo", "s", 0.0f, 10.0f, p.ahrs.mocap_timeout_s),
    NS_F("ahrs", "mocapLat", "s", 0.0f, 0.06f, p.ahrs.mocap_latency_s),
    NS_B("ahrs", "snapFirst", p.ahrs.snap_to_first_mocap),
    NS_F("ahrs", "biasMax", "rad/s", 0.0f, 1.0f, p.ahrs.gyro_bias_max_rad_s),
    // Euler PID baseline. Bitcraze names where the quantity and unit are the same.
    NS_F("posCtlPid", "xKp", "1/s", 0.2f, 50.0f, p.euler_pid.pos_kp[0]),
    NS_F("posCtlPid", "yKp", "1/s", 0.2f, 50.0f, p.euler_pid.pos_kp[1]),
    NS_F("posCtlPid", "zKp", "1/s", 0.2f, 50.0f, p.euler_pid.pos_kp[2]),
    NS_F("posCtlPid", "xKi", "1/s2", 0.0f, 50.0f, p.euler_pid.pos_ki[0]),
    NS_F("posCtlPid", "yKi", "1/s2", 0.0f, 50.0f, p.euler_pid.pos_ki[1]),
    NS_F("posCtlPid", "zKi", "1/s2", 0.0f, 50.0f, p.euler_pid.pos_ki[2]),
    NS_F("posCtlPid", "iLimit", "m s", 0.0f, 10.0f, p.euler_pid.pos_integral_limit_m_s),
    NS_F("posCtlPid", "xyVelMax", "m/s", 0.0f, 5.0f, p.euler_pid.vel_max_xy_m_s),
    NS_F("posCtlPid", "zVelMax", "m/s", 0.0f, 5.0f, p.euler_pid.vel_max_z_m_s),
    NS_F("posCtlPid", "rpLimit", "rad", 0.0f, 1.2f, p.euler_pid.angle_limit_rad),
    NS_F("posCtlPid", "thrustMin", "N", 0.0f, 1.0f, p.euler_pid.thrust_min_N),
    NS_F("posCtlPid", "thrustMax", "N", 0.4f, 1.0f, p.euler_pid.thrust_max_N),
    NS_B("posCtlPid", "tiltComp", p.euler_pid.tilt_compensation),
    NS_F("velCtlPid", "vxKp", "rad s/m", 0.02f, 10.0f, p.euler_pid.vel_kp[0]),
    NS_F("velCtlPid", "vyKp", "rad s/m", 0.02f, 10.0f, p.euler_pid.vel_kp[1]),
    NS_F("velCtlPid", "vzKp", "1/s", 0.5f, 100.0f, p.euler_pid.vel_kp[2]),
    NS_F("velCtlPid", "vxKi", "rad/m", 0.0f, 10.0f, p.euler_pid.vel_ki[0]),
    NS_F("velCtlPid", "vyKi", "rad/m", 0.0f, 10.0f, p.euler_pid.vel_ki[1]),
    NS_F("velCtlPid", "vzKi", "1/s2", 0.0f, 100.0f, p.euler_pid.vel_ki[2]),
    NS_F("velCtlPid", "iLimit", "m", 0.0f, 10.0f, p.euler_pid.vel_integral_limit_m),
    NS_F("pid_attitude", "roll_kp", "1/s", 0.5f, 50.0f, p.euler_pid.att_kp[0]),
    NS_F("pid_attitude", "pitch_kp", "1/s", 0.5f, 50.0f, p.euler_pid.att_kp[1]),
    NS_F("pid_attitude", "yaw_kp", "1/s", 0.5f, 50.0f, p.euler_pid.att_kp[2]),
    NS_F("pid_attitude", "roll_ki", "1/s2", 0.0f, 50.0f, p.euler_pid.att_ki[0]),
    NS_F("pid_attitude", "pitch_ki", "1/s2", 0.0f, 50.0f, p.euler_pid.att_ki[1]),
    NS_F("pid_attitude", "yaw_ki", "1/s2", 0.0f, 50.0f, p.euler_pid.att_ki[2]),
    NS_F("pid_attitude", "iLimit", "rad s", 0.0f, 5.0f, p.euler_pid.att_integral_limit_rad_s),
    NS_F("pidRate", "rollKp", "1/s", 2.0f, 1000.0f, p.euler_pid.rate_kp[0]),
    NS_F("pidRate", "pitchKp", "1/s", 2.0f, 1000.0f, p.euler_pid.rate_kp[1]),
    NS_F("pidRate", "yawKp", "1/s", 2.0f, 1000.0f, p.euler_pid.rate_kp[2]),
    NS_F("pidRate", "rollMax", "rad/s", 0.2f, 20.0f, p.euler_pid.rate_max_rad_s[0]),
    NS_F("pidRate", "pitchMax", "rad/s", 0.2f, 20.0f, p.euler_pid.rate_max_rad_s[1]),
    NS_F("pidRate", "yawMax", "rad/s", 0.2f, 20.0f, p.euler_pid.rate_max_rad_s[2]),
    // stock names for bitcraze's clients (docs/stock-surface.md): cfclient's Tuning tab names
    // the rate loop's P gains pid_rate.*_kp; here they are a second name of pidRate.*Kp (the
    // Euler-PID rate loop, ctrl.type 2). Its I and D terms do not exist (service_params.cpp).
    NS_F("pid_rate", "roll_kp", "1/s", 2.0f, 1000.0f, p.euler_pid.rate_kp[0]),
    NS_F("pid_rate", "pitch_kp", "1/s", 2.0f, 1000.0f, p.euler_pid.rate_kp[1]),
    NS_F("pid_rate", "yaw_kp", "1/s", 2.0f, 1000.0f, p.euler_pid.rate_kp[2]),
};

#undef NS_V3
#undef NS_B
#undef NS_U
#undef NS_F
#undef NS_P

constexpr std::size_t kCount = sizeof(kParams) / sizeof(kParams[0]);

}  // namespace

std::size_t paramCount() {
    return kCount;
}

const ParamDescriptor& paramAt(std::size_t index) {
    return kParams[index];
}

const ParamDescriptor* findParam(const char* full_name) {
    for (const ParamDescriptor& d : kParams) {
        const std::size_t gl = std::strlen(d.group);
        if (std::strncmp(full_name, d.group, gl) == 0 && full_name[gl] == '.' &&
            std::strcmp(full_name + gl + 1, d.name) == 0) {
            return &d;
        }
    }
    return nullptr;
}

float getParam(const FlightParams& params, const ParamDescriptor& d) {
    // The accessor only takes an address; nothing is written through it here.
    void* field = d.field(const_cast<FlightParams&>(params));
    switch (d.type) {
        case ParamType::Float:
            return *static_cast<const float*>(field);
        case ParamType::Uint8:
            return static_cast<float>(*static_cast<const std::uint8_t*>(field));
        case ParamType::Bool:
            return *static_cast<const bool*>(field) ? 1.0f : 0.0f;
        case ParamType::Int32:
            return static_cast<float>(*static_cast<const std::int32_t*>(field));
    }
    return 0.0f;
}

float defaultParam(const ParamDescriptor& d) {
    static const FlightParams kDefaults = defaultFlightParams();
    return getParam(kDefaults, d);
}

ParamStatus setParam(FlightParams& params, const ParamDescriptor& d, float value) {
    if (d.read_only) {
        return ParamStatus::ReadOnly;
    }
    if (!(value >= d.min && value <= d.max)) {  // also rejects NaN
        return ParamStatus::OutOfRange;
    }
    void* field = d.field(params);
    switch (d.type) {
        case ParamType::Float:
            *static_cast<float*>(field) = value;
            break;
        case ParamType::Uint8:
        case ParamType::Bool:
        case ParamType::Int32:
            if (value != std::floor(value)) {
                return ParamStatus::NotInteger;
            }
            if (d.type == ParamType::Bool) {
                *static_cast<bool*>(field) = value != 0.0f;
            } else if (d.type == ParamType::Int32) {
                *static_cast<std::int32_t*>(field) = static_cast<std::int32_t>(value);
            } else {
                *static_cast<std::uint8_t*>(field) = static_cast<std::uint8_t>(value);
            }
            break;
    }
    return ParamStatus::Ok;
}

ParamStatus setParam(FlightParams& params, const char* full_name, float value) {
    const ParamDescriptor* d = findParam(full_name);
    return d ? setParam(params, *d, value) : ParamStatus::Unknown;
}

const char* paramStatusText(ParamStatus status) {
    switch (status) {
        case ParamStatus::Ok:
            return "ok";
        case ParamStatus::Unknown:
            return "unknown parameter";
        case ParamStatus::ReadOnly:
            return "read-only parameter";
        case ParamStatus::OutOfRange:
            return "value out of range";
        case ParamStatus::NotInteger:
            return "value must be an integer";
        case ParamStatus::GroundOnly:
            return "may only change on the ground";
        case ParamStatus::OutsideBand:
            return "outside the band allowed in flight";
    }
    return "?";
}

// --- writes in flight -------------------------------------------------------------------------

namespace {

bool nameIs(const ParamDescriptor& d, const char* group, const char* name_prefix) {
    return std::strcmp(d.group, group) == 0 &&
           std::strncmp(d.name, name_prefix, std::strlen(name_prefix)) == 0;
}

}  // namespace

namespace {

FlightWriteRule namedFlightWriteRule(const ParamDescriptor& d);

}  // namespace

FlightWriteRule flightWriteRule(const ParamDescriptor& d) {
    // A parameter under a second name (a stock alias of the same field) has the rule of the
    // name the table below knows: the field decides, not the spelling.
    static FlightParams probe{};
    const void* field = d.field(probe);
    FlightWriteRule rule = namedFlightWriteRule(d);
    for (const ParamDescriptor& other : kParams) {
        if (rule.kind != FlightWrite::GroundOnly) {
            break;
        }
        if (&other != &d && other.field(probe) == field) {
            rule = namedFlightWriteRule(other);
        }
    }
    return rule;
}

namespace {

FlightWriteRule namedFlightWriteRule(const ParamDescriptor& d) {
    // Gains a tuning session adjusts in the air: between half and twice the preset keeps the
    // loops stable (the attitude loop's damping ratio stays above ~0.5 and its stiffness is
    // never zero; docs/protocol.md lists the bands).
    constexpr FlightWriteRule kBand{FlightWrite::Banded, 0.5f, 2.0f};
    const char* const banded[][2] = {
        {"attCtl", "kp"},           {"attCtl", "kd"},
        {"attFilt", "stiffness"},   {"attFilt", "damping"},
        {"posCtl", "kp"},           {"posCtl", "kd"},
        {"posCtl", "ki"},           {"attObs", "k"},
        {"posCtlPid", "xK"},        {"posCtlPid", "yK"},
        {"posCtlPid", "zK"},        {"velCtlPid", "vxK"},
        {"velCtlPid", "vyK"},       {"velCtlPid", "vzK"},
        {"pid_attitude", "roll_k"}, {"pid_attitude", "pitch_k"},
        {"pid_attitude", "yaw_k"},  {"pidRate", "rollKp"},
        {"pidRate", "pitchKp"},     {"pidRate", "yawKp"},
    };
    for (const auto& b : banded) {
        if (nameIs(d, b[0], b[1]) && d.type == ParamType::Float) {
            return kBand;
        }
    }
    // Shaping of the reference only: any value in the table's limits flies.
    const char* const free[][2] = {
        {"posFilt", "lamSp"}, {"posFilt", "spExtrap"}, {"fsm", "tkoffH"},
        {"fsm", "tkoffV"},    {"fsm", "landV"},
    };
    for (const auto& f : free) {
        if (nameIs(d, f[0], f[1])) {
            return {FlightWrite::Free, 1.0f, 1.0f};
        }
    }
    // Everything else (vehicle model, filters, allocation, detectors, the failsafe, the flight
    // volume, feature switches) would change the loops under the vehicle: ground only.
    return {};
}

}  // namespace

ParamStatus checkFlightWrite(const FlightParams& current, const ParamDescriptor& d, float value,
                             float* band_lo, float* band_hi) {
    if (value == getParam(current, d)) {
        return ParamStatus::Ok;
    }
    const FlightWriteRule rule = flightWriteRule(d);
    switch (rule.kind) {
        case FlightWrite::Free:
            return ParamStatus::Ok;
        case FlightWrite::GroundOnly:
            return ParamStatus::GroundOnly;
        case FlightWrite::Banded:
            break;
    }
    FlightParams preset = current;
    applyControllerPreset(preset, static_cast<ControllerKind>(current.controller));
    const float ref = getParam(preset, d);
    const float lo = rule.lo * ref, hi = rule.hi * ref;
    if (band_lo != nullptr) {
        *band_lo = lo;
    }
    if (band_hi != nullptr) {
        *band_hi = hi;
    }
    return value >= lo && value <= hi ? ParamStatus::Ok : ParamStatus::OutsideBand;
}

}  // namespace ns::fw
