#include "firmware/params.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <iterator>
#include <type_traits>
#include <utility>

#include "core/catalog/catalog.hpp"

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
    v.tracked_ff_lead_s = c.tracked_ff_lead_s;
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
    v.tracked_ff_lead_s = 0.06f;  // the slower of the motors' time constants (posObs.tauDown)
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

// --- the table ---------------------------------------------------------------------------------

namespace {

// Where each described parameter lives. Everything else about it (type, unit, limits, default,
// what may change in flight) is in the one description, core/catalog/params.tsv; the checks
// below make sure this list names the same entries in the same order with the same types.
struct ParamBinding {
    const char* full_name;  // "group.name"
    ParamType storage;      // what the field's C++ type is
    void* (*field)(FlightParams&);
};

template <class Field>
constexpr ParamType storageTypeOf() {
    using T = std::remove_cvref_t<Field>;
    if constexpr (std::is_same_v<T, float>) {
        return ParamType::Float;
    } else if constexpr (std::is_same_v<T, bool>) {
        return ParamType::Bool;
    } else if constexpr (std::is_enum_v<T>) {
        static_assert(std::is_same_v<std::underlying_type_t<T>, std::uint8_t>,
                      "an enum parameter is stored as uint8");
        return ParamType::Uint8;
    } else if constexpr (std::is_same_v<T, std::uint8_t>) {
        return ParamType::Uint8;
    } else {
        static_assert(std::is_integral_v<T> && std::is_signed_v<T> && sizeof(T) == 4,
                      "parameters are float, bool, uint8 or a 32-bit signed integer");
        return ParamType::Int32;
    }
}

#define NS_BIND(full_name, member)                                                  \
    ParamBinding {                                                                  \
        full_name, storageTypeOf<decltype(std::declval<FlightParams&>().member)>(), \
            [](FlightParams& p) -> void* { return static_cast<void*>(&p.member); }  \
    }
#define NS_BIND_V3(full_name, member)                                     \
    NS_BIND(full_name "X", member[0]), NS_BIND(full_name "Y", member[1]), \
        NS_BIND(full_name "Z", member[2])

constexpr ParamBinding kBindings[] = {
    // Controller selection: 0 nanoswarm, 1 paper, 2 euler-pid.
    NS_BIND("ctrl.type", controller),
    // Loop rates (fixed by the scheduler).
    NS_BIND("sys.tickHz", vehicle.tick_rate_hz),
    NS_BIND("sys.attHz", vehicle.attitude_rate_hz),
    NS_BIND("sys.posHz", vehicle.position_rate_hz),
    // Vehicle model.
    NS_BIND("veh.mass", vehicle.mass_kg),
    NS_BIND("veh.massAdapt", vehicle.thrust_ratio_time_s),
    NS_BIND("veh.Jx", vehicle.inertia_kgm2[0]),
    NS_BIND("veh.Jy", vehicle.inertia_kgm2[1]),
    NS_BIND("veh.Jz", vehicle.inertia_kgm2[2]),
    NS_BIND("imuFilt.gyroHz", vehicle.gyro_lpf_hz),
    NS_BIND("imuFilt.accHz", vehicle.accel_lpf_hz),
    // Third-order filters (eq. 18) and the measurement path.
    NS_BIND("posFilt.lamSp", vehicle.setpoint_lambda_rad_s),
    NS_BIND("posFilt.lamMeas", vehicle.measurement_lambda_rad_s),
    NS_BIND("posFilt.linHold", vehicle.measurement_linear_hold),
    NS_BIND("posFilt.lagComp", vehicle.measurement_lag_compensation),
    NS_BIND("posFilt.latency", vehicle.pose_latency_s),
    NS_BIND("posFilt.spExtrap", vehicle.setpoint_extrapolate_s),
    // Pose watchdog and blind descent.
    NS_BIND("failsafe.poseTmo", vehicle.pose_timeout_s),
    NS_BIND("failsafe.vDown", vehicle.failsafe_descent_m_s),
    NS_BIND("failsafe.kVz", vehicle.failsafe_vz_gain),
    NS_BIND("failsafe.maxTime", vehicle.failsafe_max_s),
    NS_BIND("failsafe.minTime", vehicle.failsafe_min_s),
    // Flight volume and plausibility limits (SafetyConfig; ground-only).
    NS_BIND("safety.xMin", safety.x_min_m),
    NS_BIND("safety.xMax", safety.x_max_m),
    NS_BIND("safety.yMin", safety.y_min_m),
    NS_BIND("safety.yMax", safety.y_max_m),
    NS_BIND("safety.zMin", safety.z_min_m),
    NS_BIND("safety.zMax", safety.z_max_m),
    NS_BIND("safety.maxSpeed", safety.max_speed_m_s),
    NS_BIND("safety.maxAccel", safety.max_accel_m_s2),
    NS_BIND("safety.poseJump", safety.pose_jump_m),
    NS_BIND("safety.poseMargin", safety.pose_margin_m),
    // Marker calibration q_bm and its ground calibration.
    NS_BIND("calib.qbmRoll", vehicle.qbm_roll_rad),
    NS_BIND("calib.qbmPitch", vehicle.qbm_pitch_rad),
    NS_BIND("calib.qbmYaw", vehicle.qbm_yaw_rad),
    NS_BIND("calib.onGround", vehicle.ground_calibration),
    NS_BIND("calib.samples", level_calibration.samples_required),
    NS_BIND("calib.accTol", level_calibration.accel_tolerance_m_s2),
    NS_BIND("calib.gyroMax", level_calibration.gyro_max_rad_s),
    NS_BIND("calib.maxResid", level_calibration.max_residual_rad),
    // Attitude law (eq. 6, 10).
    NS_BIND_V3("attCtl.kp", attitude.kp),
    NS_BIND_V3("attCtl.kd", attitude.kd),
    NS_BIND("attCtl.fullRange", attitude.full_range_error),
    NS_BIND("attCtl.thrProj", vehicle.thrust_projection),
    NS_BIND("attCtl.lagComp", vehicle.torque_lag_comp_s),
    NS_BIND("attCtl.minThrust", vehicle.min_thrust_N),
    // Quaternion prefilter (eq. 7–9).
    NS_BIND("attFilt.stiffness", prefilter.stiffness),
    NS_BIND("attFilt.damping", prefilter.damping),
    NS_BIND("attFilt.fullRange", prefilter.full_range_error),
    // Torque observer (eq. 11–12).
    NS_BIND_V3("attObs.k", torque_observer.gain),
    NS_BIND("attObs.enable", torque_observer.enabled),
    NS_BIND("attObs.actTau", torque_observer.actuator_time_constant_s),
    // Allocation (eq. 13–16).
    NS_BIND("alloc.arm", allocation.arm_m),
    NS_BIND("alloc.k", allocation.torque_ratio_m),
    NS_BIND("alloc.thrMin", allocation.motor_min_N),
    NS_BIND("alloc.thrMax", allocation.motor_max_N),
    NS_BIND("alloc.shiftMax", allocation.thrust_shift_max_N),
    // Position law (eq. 17, 19, 25) and limits.
    NS_BIND_V3("posCtl.kp", position.kp),
    NS_BIND_V3("posCtl.kd", position.kd),
    NS_BIND_V3("posCtl.ki", position.ki),
    NS_BIND("posCtl.fxyMax", position.f_xy_max_N),
    NS_BIND("posCtl.fzMin", position.f_z_min_N),
    NS_BIND("posCtl.fzMax", position.f_z_max_N),
    NS_BIND("posCtl.iMax", position.integral_max_m_s2),
    NS_BIND("posCtl.ffLead", vehicle.accel_ff_lead_s),
    NS_BIND("posCtl.ffLeadTrk", vehicle.tracked_ff_lead_s),
    // Force observer (eq. 22–24) and its thrust model.
    NS_BIND_V3("posObs.k", force_observer.gain),
    NS_BIND("posObs.enable", force_observer.enabled),
    NS_BIND("posObs.tauUp", vehicle.motor_tau_up_s),
    NS_BIND("posObs.tauDown", vehicle.motor_tau_down_s),
    NS_BIND("posObs.lpfMatch", vehicle.thrust_model_lpf),
    // Landing detector.
    NS_BIND("land.thresh", landing.threshold_N),
    NS_BIND("land.hold", landing.hold_s),
    NS_BIND("land.inputK", landing.input_gain),
    NS_BIND("land.fastK", vehicle.landing_fast_gain),
    NS_BIND("land.probeThr", vehicle.landing_probe_thrust),
    NS_BIND("land.probeTrig", vehicle.landing_probe_trigger_N),
    NS_BIND("land.probeTime", vehicle.landing_probe_max_s),
    NS_BIND("land.onlyLanding", vehicle.landing_only_when_landing),
    // Collision detector (eq. 28–31).
    NS_BIND("coll.lpK", collision.lp_gain),
    NS_BIND("coll.hpT", collision.hp_time_s),
    NS_BIND("coll.thresh", collision.threshold_N),
    NS_BIND("coll.thrRate", vehicle.collision_thrust_rate_N_s),
    NS_BIND("coll.refract", collision.refractory_s),
    // Flight state machine.
    NS_BIND("fsm.tkoffH", fsm.takeoff_height_m),
    NS_BIND("fsm.tkoffV", fsm.takeoff_speed_m_s),
    NS_BIND("fsm.landV", fsm.land_speed_m_s),
    NS_BIND("fsm.floorZ", fsm.land_floor_z_m),
    NS_BIND("fsm.landTmo", fsm.land_timeout_s),
    NS_BIND("fsm.collOff", fsm.collision_offset_m),
    NS_BIND("fsm.collHold", fsm.collision_hold_s),
    NS_BIND("fsm.collMinH", fsm.collision_min_height_m),
    NS_BIND("fsm.collGrace", fsm.collision_grace_s),
    NS_BIND("fsm.landGrace", fsm.landing_grace_s),
    NS_BIND("fsm.landInAir", fsm.landing_in_flight),
    NS_BIND("fsm.landHoldAir", fsm.landing_hold_in_flight_s),
    NS_BIND("fsm.landMargin", fsm.landing_support_margin_m),
    NS_BIND("fsm.spTimeout", fsm.setpoint_timeout_s),
    NS_BIND("fsm.spTmoAction", fsm.setpoint_timeout_action),
    // Mahony AHRS.
    NS_BIND("ahrs.accKp", ahrs.accel_kp),
    NS_BIND("ahrs.accKi", ahrs.accel_ki),
    NS_BIND("ahrs.accGate", ahrs.accel_gate_m_s2),
    NS_BIND("ahrs.accKpMocap", ahrs.accel_kp_with_mocap),
    NS_BIND("ahrs.accKiMocap", ahrs.accel_ki_with_mocap),
    NS_BIND("ahrs.mocapKp", ahrs.mocap_kp),
    NS_BIND("ahrs.mocapKi", ahrs.mocap_ki),
    NS_BIND("ahrs.biasMaxErr", ahrs.mocap_bias_max_error_rad),
    NS_BIND("ahrs.mocapTmo", ahrs.mocap_timeout_s),
    NS_BIND("ahrs.mocapLat", ahrs.mocap_latency_s),
    NS_BIND("ahrs.snapFirst", ahrs.snap_to_first_mocap),
    NS_BIND("ahrs.biasMax", ahrs.gyro_bias_max_rad_s),
    // Euler PID baseline. Bitcraze names where the quantity and unit are the same.
    NS_BIND("posCtlPid.xKp", euler_pid.pos_kp[0]),
    NS_BIND("posCtlPid.yKp", euler_pid.pos_kp[1]),
    NS_BIND("posCtlPid.zKp", euler_pid.pos_kp[2]),
    NS_BIND("posCtlPid.xKi", euler_pid.pos_ki[0]),
    NS_BIND("posCtlPid.yKi", euler_pid.pos_ki[1]),
    NS_BIND("posCtlPid.zKi", euler_pid.pos_ki[2]),
    NS_BIND("posCtlPid.iLimit", euler_pid.pos_integral_limit_m_s),
    NS_BIND("posCtlPid.xyVelMax", euler_pid.vel_max_xy_m_s),
    NS_BIND("posCtlPid.zVelMax", euler_pid.vel_max_z_m_s),
    NS_BIND("posCtlPid.rpLimit", euler_pid.angle_limit_rad),
    NS_BIND("posCtlPid.thrustMin", euler_pid.thrust_min_N),
    NS_BIND("posCtlPid.thrustMax", euler_pid.thrust_max_N),
    NS_BIND("posCtlPid.tiltComp", euler_pid.tilt_compensation),
    NS_BIND("velCtlPid.vxKp", euler_pid.vel_kp[0]),
    NS_BIND("velCtlPid.vyKp", euler_pid.vel_kp[1]),
    NS_BIND("velCtlPid.vzKp", euler_pid.vel_kp[2]),
    NS_BIND("velCtlPid.vxKi", euler_pid.vel_ki[0]),
    NS_BIND("velCtlPid.vyKi", euler_pid.vel_ki[1]),
    NS_BIND("velCtlPid.vzKi", euler_pid.vel_ki[2]),
    NS_BIND("velCtlPid.iLimit", euler_pid.vel_integral_limit_m),
    NS_BIND("pid_attitude.roll_kp", euler_pid.att_kp[0]),
    NS_BIND("pid_attitude.pitch_kp", euler_pid.att_kp[1]),
    NS_BIND("pid_attitude.yaw_kp", euler_pid.att_kp[2]),
    NS_BIND("pid_attitude.roll_ki", euler_pid.att_ki[0]),
    NS_BIND("pid_attitude.pitch_ki", euler_pid.att_ki[1]),
    NS_BIND("pid_attitude.yaw_ki", euler_pid.att_ki[2]),
    NS_BIND("pid_attitude.iLimit", euler_pid.att_integral_limit_rad_s),
    NS_BIND("pidRate.rollKp", euler_pid.rate_kp[0]),
    NS_BIND("pidRate.pitchKp", euler_pid.rate_kp[1]),
    NS_BIND("pidRate.yawKp", euler_pid.rate_kp[2]),
    NS_BIND("pidRate.rollMax", euler_pid.rate_max_rad_s[0]),
    NS_BIND("pidRate.pitchMax", euler_pid.rate_max_rad_s[1]),
    NS_BIND("pidRate.yawMax", euler_pid.rate_max_rad_s[2]),
    // stock names for bitcraze's clients (docs/stock-surface.md): cfclient's Tuning tab names
    // the rate loop's P gains pid_rate.*_kp; here they are a second name of pidRate.*Kp (the
    // Euler-PID rate loop, ctrl.type 2). Its I and D terms do not exist (service_params.cpp).
    NS_BIND("pid_rate.roll_kp", euler_pid.rate_kp[0]),
    NS_BIND("pid_rate.pitch_kp", euler_pid.rate_kp[1]),
    NS_BIND("pid_rate.yaw_kp", euler_pid.rate_kp[2]),
};

#undef NS_BIND_V3
#undef NS_BIND

constexpr std::size_t kCount = catalog::kParamSpecCount;
static_assert(std::size(kBindings) == kCount,
              "one storage binding per parameter of core/catalog/params.tsv");

constexpr ParamType paramTypeOf(catalog::ValueType type) {
    switch (type) {
        case catalog::ValueType::Float:
            return ParamType::Float;
        case catalog::ValueType::Uint8:
            return ParamType::Uint8;
        case catalog::ValueType::Bool:
            return ParamType::Bool;
        case catalog::ValueType::Int32:
            return ParamType::Int32;
    }
    return ParamType::Float;
}

// The index of the first binding that names another parameter than the description at its
// position or stores another type; kCount if there is none.
consteval std::size_t firstMismatchedBinding() {
    for (std::size_t i = 0; i < kCount; ++i) {
        const catalog::ParamSpec& s = catalog::kParamSpecs[i];
        if (!catalog::isFullName(s.group, s.name, kBindings[i].full_name) ||
            kBindings[i].storage != paramTypeOf(s.type)) {
            return i;
        }
    }
    return kCount;
}
static_assert(firstMismatchedBinding() == kCount,
              "kBindings and core/catalog/params.tsv disagree (name, order or type) at the index "
              "the compiler shows");

constexpr ParamDescriptor describe(const catalog::ParamSpec& s, const ParamBinding& b) {
    return {s.group, s.name, paramTypeOf(s.type), s.unit, s.min, s.max, s.read_only, b.field};
}

template <std::size_t... I>
constexpr std::array<ParamDescriptor, kCount> describeAll(std::index_sequence<I...>) {
    return {{describe(catalog::kParamSpecs[I], kBindings[I])...}};
}

constexpr std::array<ParamDescriptor, kCount> kParams =
    describeAll(std::make_index_sequence<kCount>{});

}  // namespace

std::size_t paramCount() {
    return kCount;
}

const ParamDescriptor& paramAt(std::size_t index) {
    return kParams[index];
}

const ParamDescriptor* findParam(const char* full_name) {
    for (const ParamDescriptor& d : kParams) {
        if (catalog::isFullName(d.group, d.name, full_name)) {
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

constexpr FlightWriteRule flightWriteRuleOf(const catalog::ParamSpec& s) {
    switch (s.in_flight) {
        case catalog::InFlight::Free:
            return {FlightWrite::Free, 1.0f, 1.0f};
        case catalog::InFlight::Banded:
            return {FlightWrite::Banded, s.band_lo, s.band_hi};
        case catalog::InFlight::GroundOnly:
            break;
    }
    return {};
}

template <std::size_t... I>
constexpr std::array<FlightWriteRule, kCount> flightWriteRules(std::index_sequence<I...>) {
    return {{flightWriteRuleOf(catalog::kParamSpecs[I])...}};
}

// Taken out of the description at compile time, so the flight image carries the rules and not
// the description's text.
constexpr std::array<FlightWriteRule, kCount> kFlightWriteRules =
    flightWriteRules(std::make_index_sequence<kCount>{});

}  // namespace

FlightWriteRule flightWriteRule(const ParamDescriptor& d) {
    // The description says it (in_flight in core/catalog/params.tsv, bands in docs/protocol.md);
    // a stock alias of a field is described with the rule of the field's own name. A descriptor
    // that is no entry of the table (a copy) is found by its name.
    for (std::size_t i = 0; i < kCount; ++i) {
        const ParamDescriptor& own = kParams[i];
        if (&own == &d ||
            (std::strcmp(own.group, d.group) == 0 && std::strcmp(own.name, d.name) == 0)) {
            return kFlightWriteRules[i];
        }
    }
    // Not described: ground only, as everything that would change the loops under the vehicle.
    return {};
}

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
