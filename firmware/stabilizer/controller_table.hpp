#pragma once
// The built-in controllers as entries of one table, as bitcraze's controller.c keeps them: each
// entry has a position law (100 Hz) and an attitude law with its allocation (500 Hz) behind one
// in/out struct pair, and the traits that say which of the shared parts around the laws it uses.
// The stabilizer loop (firmware/vehicle.cpp) calls the entry ctrl.type selects and never asks
// which controller it is. An external controller (firmware/external_controller.hpp) replaces
// the laws, not the table: the shared parts around them keep the selected entry's traits.
#include <array>

#include "core/control/euler_pid.hpp"
#include "core/control/position_controller.hpp"
#include "core/control/quaternion_prefilter.hpp"
#include "core/control/torque_observer.hpp"
#include "core/math/types.hpp"
#include "firmware/params.hpp"

namespace ns::fw {

// What of the shared loop a controller uses beyond the paper's section 3 (each also gated by its
// own veh.* parameter, so a parameter at 0 turns it off for any controller).
struct ControllerTraits {
    bool observer_thrust_from_model = false;   // f_e from the motor-lag model, else the command
    bool adapts_mass = false;                  // MassEstimate learns the thrust ratio
    bool calibrates_on_ground = false;         // GroundCalibration at take-off (veh.groundCal)
    bool compensates_measurement_lag = false;  // MeasurementFilter lag added back
    bool fast_landing = false;                 // FlightDetectors' fast f_e for landing
    bool collision_thrust_rate_comp = false;   // FlightDetectors' thrust-rate compensation
    bool accel_feedforward_lead = false;       // SetpointInput::accelerationWithLead
    bool landing_probe = false;                // LandingProbe while landing
};

// The state of every law. All live side by side so switching ctrl.type in flight keeps the gains
// and the telemetry of each stays readable; only the selected entry steps them.
struct ControllerLaws {
    PositionController position;
    EulerPid euler_pid;
    QuaternionPrefilter prefilter;
    TorqueObserver torque_observer;

    void configure(const FlightParams& params);
    void reset(const Quat& q_bi);
};

struct ControllerInput {
    float dt_s = 0.0f;
    const FlightParams* params = nullptr;  // gains, limits, inertia, allocation; never null

    // Position law.
    float mass_kg = 0.0f;
    Vec3 p_d_m = Vec3::Zero(), v_d_m_s = Vec3::Zero(), a_d_m_s2 = Vec3::Zero();  // reference
    Vec3 p_hat_m = Vec3::Zero(), v_hat_m_s = Vec3::Zero();                       // estimate
    Vec3 f_e_hat_N = Vec3::Zero();
    float yaw_d_rad = 0.0f;
    bool integrate = false;  // in the air: integrators may run

    // Attitude law.
    Quat q_di = Quat::Identity();
    Quat q_bi = Quat::Identity();
    Vec3 omega_body_rad_s = Vec3::Zero();
    float thrust_N = 0.0f;
    float yaw_rate_d_rad_s = 0.0f;
    Vec3 tau_model_Nm = Vec3::Zero();    // torque the motor-lag model says is acting
    Vec3 tau_applied_Nm = Vec3::Zero();  // achieved torque of the previous attitude step
};

struct ControllerOutput {
    // Position law.
    Quat q_di = Quat::Identity();
    float thrust_N = 0.0f;
    Vec3 f_cmd_N = Vec3::Zero();
    // Attitude law.
    Vec3 tau_cmd_Nm = Vec3::Zero();
    Vec3 tau_applied_Nm = Vec3::Zero();
    std::array<float, 4> motor_thrust_N{};
};

struct ControllerEntry {
    ControllerKind kind;
    ControllerTraits traits;
    void (*position_law)(ControllerLaws&, const ControllerInput&, ControllerOutput&);
    void (*attitude_law)(ControllerLaws&, const ControllerInput&, ControllerOutput&);
};

// The entry for ctrl.type; a value outside the table flies as the paper (as it always did).
const ControllerEntry& controllerEntry(ControllerKind kind);

}  // namespace ns::fw
