#pragma once
// The one parameter table of the flight stack. Every tunable of every core unit and of the
// vehicle lives once in FlightParams (the core units' own Config structs, embedded); the
// descriptor table names each field "group.name" with its type, unit, limits and read-only flag.
// Those come from the one description, core/catalog/params.tsv (docs/parameters.md); params.cpp
// only binds each entry to its field. The defaults are whatever defaultFlightParams() holds; the
// description repeats them for the ground station, and tests/firmware/catalog_agreement_test.cpp
// keeps the two equal. The CRTP param TOC is built from this table, the ground station's tuning
// panel from the same description; group + name stay ≤ 24 characters, and bitcraze names are
// used where the quantity is the same.
#include <cstddef>
#include <cstdint>

#include "core/calib/level_calibration.hpp"
#include "core/control/allocation.hpp"
#include "core/control/attitude_controller.hpp"
#include "core/control/euler_pid.hpp"
#include "core/control/force_observer.hpp"
#include "core/control/position_controller.hpp"
#include "core/control/quaternion_prefilter.hpp"
#include "core/control/torque_observer.hpp"
#include "core/detect/collision_detector.hpp"
#include "core/detect/landing_detector.hpp"
#include "core/estimate/mahony_ahrs.hpp"
#include "core/flight/state_machine.hpp"
#include "core/model/crazyflie_constants.hpp"

namespace ns::fw {

// ctrl.type. The numeric values are part of the parameter interface.
enum class ControllerKind : std::uint8_t {
    Nanoswarm = 0,  // the paper's structure plus what closes the gap (default)
    Paper = 1,      // section 3 exactly as printed (errata fixed), section-4 gains
    EulerPid = 2,   // the original Crazyflie 2.0 cascade
};
const char* controllerName(ControllerKind kind);
// "nanoswarm" | "paper" | "euler-pid"; false if unknown.
bool parseControllerName(const char* name, ControllerKind& out);

// Vehicle-level settings that belong to no single core unit.
struct VehicleConfig {
    // Loop rates: fixed by the scheduler, exposed read-only so a client knows them.
    float tick_rate_hz = 1000.0f;
    float attitude_rate_hz = 500.0f;
    float position_rate_hz = 100.0f;

    float mass_kg = 0.033f;  // nominal mass m (paper section 4)
    Vec3 inertia_kgm2 = crazyflie::inertia_kgm2();  // Förster (core/model/crazyflie_constants.hpp)
    float gyro_lpf_hz = 80.0f;
    float accel_lpf_hz = 30.0f;

    // Third-order filters (eq. 18): setpoint feed-forward and measured position.
    float setpoint_lambda_rad_s = 5.0f;
    float measurement_lambda_rad_s = 30.0f;
    std::uint8_t measurement_linear_hold = 0;  // ramp between pose samples instead of holding
    // Nanoswarm: add back the measurement filter's lag (3v/Λ + 3a/Λ²) and the pose latency.
    std::uint8_t measurement_lag_compensation = 0;
    float pose_latency_s = 0.0f;  // mocap capture to arrival at the vehicle, as measured

    // Setpoint path: a received setpoint is extrapolated with its velocity and acceleration
    // until the next one arrives, for at most this long (then it is held).
    float setpoint_extrapolate_s = 0.1f;

    // Pose watchdog: no pose for this long in flight → level out and descend blind.
    float pose_timeout_s = 0.2f;
    float failsafe_descent_m_s = 0.4f;
    float failsafe_vz_gain = 4.0f;  // 1/s, vertical-speed loop of the blind descent
    float failsafe_max_s = 6.0f;    // motors off after this long at the latest
    float failsafe_min_s = 0.5f;    // landing detection is trusted only after this long

    // q_bm as roll/pitch/yaw (rad): q_bv = q_mv · q_bm (Eigen order; paper: q_bm ⊗ q_mv).
    float qbm_roll_rad = 0.0f;
    float qbm_pitch_rad = 0.0f;
    float qbm_yaw_rad = 0.0f;
    // Ground calibration of q_bm's roll/pitch before take-off (core/calib/level_calibration).
    std::uint8_t ground_calibration = 1;

    // Force observer thrust model: first-order motor lag of the commanded thrust, and the same
    // 2nd-order low-pass as the accelerometer, so f_e compares signals with the same delay.
    // 0 = the paper's raw commanded thrust.
    float motor_tau_up_s = 0.05f;
    float motor_tau_down_s = 0.06f;
    std::uint8_t thrust_model_lpf = 1;
    // Collision detector input: the body-z part of f_e is weighted down by |Ṫ| / this (N/s), up
    // to fully, because the thrust model's error scales with the thrust rate. 0 = the paper.
    float collision_thrust_rate_N_s = 0.0f;
    // Mass adaptation: time constant (s) of the learnt ratio of measured to modelled specific
    // force; the loops and f_e use nominal mass / ratio. 0 = the paper (fixed nominal mass).
    float thrust_ratio_time_s = 0.0f;
    // Attitude loop: command τ + T·τ̇ to undo the motor lag (s). 0 = the paper.
    float torque_lag_comp_s = 0.0f;

    // Acceleration feed-forward lead (s): a_ff = a_d + lead·ȧ_d, covering the attitude and motor
    // lag between a force command and the force. 0 = the paper.
    float accel_ff_lead_s = 0.0f;
    // The same lead for a reference tracked as it is (an uploaded trajectory, the high-level
    // planner, the take-off climb), whose jerk is the reference's own rather than the filter's
    // estimate of it, so it can cover the whole motor lag (posObs.tauUp, tauDown). 0 = the paper.
    float tracked_ff_lead_s = 0.0f;
    // Thrust projection: T = f·z_b (body z) instead of ‖f‖ while the tilt error is large.
    std::uint8_t thrust_projection = 0;
    float min_thrust_N = 0.0f;  // collective floor in flight (keeps torque authority)

    // Landing detection input: while landing, a separate low-pass of the raw f_e with this gain
    // (1/s) instead of f̂_e. 0 = the paper (f̂_e).
    float landing_fast_gain = 0.0f;
    // Landing probe (nanoswarm): on an upward f_e spike while landing, thrust drops to this
    // fraction of the hover thrust for up to probe_max_s so the support force shows. 0 = off.
    float landing_probe_thrust = 0.0f;
    float landing_probe_trigger_N = 0.05f;
    float landing_probe_max_s = 0.12f;
    // Landing detection only in the Landing state (the paper's detector runs in every state).
    std::uint8_t landing_only_when_landing = 0;
};

// The flight volume and the limits of what the vehicle believes and obeys (docs/protocol.md,
// "Flight volume"). Poses, setpoints, go-to goals and take-off heights are checked against it;
// what lies outside is refused, never clamped.
struct SafetyConfig {
    float x_min_m = -10.0f, x_max_m = 10.0f;
    float y_min_m = -10.0f, y_max_m = 10.0f;
    float z_min_m = -0.5f, z_max_m = 3.0f;
    // Commanded speeds above this are refused (setpoint velocities, the peak speed of a
    // high-level segment); poses that would need more than twice it are implausible.
    float max_speed_m_s = 3.0f;
    float max_accel_m_s2 = 20.0f;  // feed-forward acceleration of a full-state setpoint
    // A pose further than this (plus 2 × max speed × the time since the last accepted one) from
    // the last accepted pose is a glitch (marker swap, corrupted packet) and is refused.
    float pose_jump_m = 0.25f;
    // Poses are still believed this far outside the volume (a vehicle overshooting its edge);
    // beyond it they are refused and, in flight, the pose failsafe takes over.
    float pose_margin_m = 0.5f;
};

struct FlightParams {
    std::uint8_t controller = static_cast<std::uint8_t>(ControllerKind::Nanoswarm);
    VehicleConfig vehicle;
    AttitudeGains attitude;
    QuaternionPrefilter::Config prefilter;
    TorqueObserver::Config torque_observer;
    AllocationConfig allocation;
    PositionGains position;
    ForceObserver::Config force_observer;
    LandingDetector::Config landing;
    CollisionDetector::Config collision;
    FlightStateMachine::Config fsm;
    MahonyAhrs::Config ahrs;
    LevelCalibration::Config level_calibration;
    EulerPidConfig euler_pid;
    SafetyConfig safety;
};

// The defaults: the nanoswarm preset on top of the core units' defaults (the paper's values).
FlightParams defaultFlightParams();
// Loads a controller's gains and feature switches, and sets `controller`.
void applyControllerPreset(FlightParams& params, ControllerKind kind);

enum class ParamType : std::uint8_t { Float, Uint8, Bool, Int32 };  // Bool: 0/1 on the wire

struct ParamDescriptor {
    const char* group;
    const char* name;
    ParamType type;
    const char* unit;
    float min;
    float max;
    bool read_only;
    void* (*field)(FlightParams&);
};

enum class ParamStatus : std::uint8_t {
    Ok,
    Unknown,
    ReadOnly,
    OutOfRange,
    NotInteger,
    GroundOnly,   // checkFlightWrite: may only change on the ground
    OutsideBand,  // checkFlightWrite: beyond the band allowed in flight
};

std::size_t paramCount();
const ParamDescriptor& paramAt(std::size_t index);
const ParamDescriptor* findParam(const char* full_name);  // "group.name"; nullptr if unknown
float getParam(const FlightParams& params, const ParamDescriptor& d);
float defaultParam(const ParamDescriptor& d);  // value in defaultFlightParams()
// Range-checked. A Uint8 value must be an integer. Read-only parameters refuse.
ParamStatus setParam(FlightParams& params, const ParamDescriptor& d, float value);
ParamStatus setParam(FlightParams& params, const char* full_name, float value);
const char* paramStatusText(ParamStatus status);

// What a link may change while the vehicle flies (docs/protocol.md, "Parameters in flight").
// Banded: within [lo, hi] × the running controller's preset value. GroundOnly: not at all.
// Free: anything the table's limits allow. Writing the value a parameter already has is
// always fine.
enum class FlightWrite : std::uint8_t { Free, Banded, GroundOnly };
struct FlightWriteRule {
    FlightWrite kind = FlightWrite::GroundOnly;
    float lo = 1.0f;  // Banded: factors of the preset value
    float hi = 1.0f;
};
FlightWriteRule flightWriteRule(const ParamDescriptor& d);
// Ok, GroundOnly or OutsideBand for a write of `value` while airborne; band_lo/hi (if given)
// get the allowed range of a Banded parameter.
ParamStatus checkFlightWrite(const FlightParams& current, const ParamDescriptor& d, float value,
                             float* band_lo = nullptr, float* band_hi = nullptr);

}  // namespace ns::fw
