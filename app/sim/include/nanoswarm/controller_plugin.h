/*
 * nanoswarm controller plugin ABI: load a flight controller from a shared library into
 * nanoswarm-sim, so that it flies the same scenarios, with the same noise and seeds, and gets
 * the same metrics as the built-in controllers.
 *
 *   nanoswarm-sim scenario hover --controller plugin:./libmyctl.so --controller-config "kp=6"
 *   nanoswarm-sim compare --controllers nanoswarm,plugin:./libmyctl.so --seeds 3
 *
 * Plain C (C99), no dependencies. docs/plugins.md has a walk-through; examples/plugins/ has a
 * plugin that wraps nanoswarm's own controller through this ABI.
 *
 * ---------------------------------------------------------------------------------------------
 * Symbols a plugin exports (extern "C" when written in C++; see NS_PLUGIN_EXPORT):
 *
 *   uint32_t ns_plugin_abi_version(void);
 *       Must return NS_PLUGIN_ABI_VERSION as the plugin saw it when it was built. A different
 *       value is refused before anything else is called.
 *
 *   void* ns_plugin_create(const char* config, const ns_vehicle_constants* vehicle,
 *                          char* error, size_t error_size);
 *       Once per scenario run, before the first tick. config is the --controller-config text:
 *       "key=value" pairs separated by white space; never NULL, may be empty. vehicle holds the
 *       NOMINAL constants the firmware is configured with (not the simulator's true values: the
 *       true mass is 0.034 kg against the nominal 0.033 kg, for instance). Returns an instance
 *       handle, or NULL after writing a one-line, NUL-terminated reason (at most error_size
 *       bytes including the NUL) into error, e.g. "unknown key 'kpp'". Unknown keys should be
 *       an error, so that a typo does not silently fly the defaults.
 *
 *   int ns_plugin_step(void* instance, const ns_plugin_input* in, ns_plugin_output* out);
 *       At every 1 kHz tick of the simulated flight controller, in every flight state (also on
 *       the ground with the motors off, so the plugin's filters see every sample). Returns 0 on
 *       success. Non-zero reports a failure: the vehicle's motors stop (an emergency stop), the
 *       scenario ends and reports the failure, and the plugin is not stepped again. A NaN or
 *       infinite value in the output fields the mode uses counts as a failure too. *out is
 *       zeroed (mode NS_OUTPUT_THRUST_TORQUE) before every call.
 *
 *   void ns_plugin_destroy(void* instance);
 *       Once, at the end of the run (also after a failure).
 *
 * Optional symbols:
 *
 *   const char* ns_plugin_last_error(void* instance);
 *       Why the last ns_plugin_step failed (one line), shown in the failure message.
 *
 *   size_t      ns_plugin_telemetry_count(void* instance);
 *   const char* ns_plugin_telemetry_name(void* instance, size_t index);
 *   void        ns_plugin_telemetry_values(void* instance, double* values);
 *       Named variables logged like the firmware's own traces: with --csv they become columns
 *       "plugin.<name>". Count and names are read once after create and must not change; names
 *       use [A-Za-z0-9_.] only. values receives count doubles; it is called after a step, at the
 *       CSV's row rate.
 *
 * An instance is used from one thread at a time. Several instances of one plugin may exist at
 * once (nanoswarm-sim compare creates one per run), so keep state in the instance, not in
 * globals.
 *
 * ---------------------------------------------------------------------------------------------
 * Timing. Ticks are 1 ms (vehicle->tick_s). in->tick is the firmware's tick counter, 1 at the
 * first call. The firmware runs its 100 Hz work (position filter, force observer, detectors,
 * flight state machine, new setpoint) on ticks with tick % 10 == 0 before calling the plugin;
 * in->flight.position_tick says so. Its own attitude loop runs at 500 Hz (tick % 2 == 0); a
 * plugin may run at any sub-rate of 1 kHz and hold its output in between. The output of every
 * call goes to the motors (zero-order hold until the next tick).
 *
 * What the plugin replaces. The firmware keeps everything around the control laws: IMU low-pass
 * filters, AHRS, the position filter, the external force observer with its motor-lag thrust
 * model (fed with the thrust this plugin commands), mass adaptation, landing and collision
 * detection, the flight state machine with its take-off and landing ramps and collision
 * reaction, the pose-loss failsafe's descent command, and the output to the motors. These run
 * with the nanoswarm preset (the simulator's --set may change them). The plugin replaces the
 * position and attitude laws and the allocation (or uses the firmware's allocation, see
 * NS_OUTPUT_THRUST_TORQUE). The scenario's tracking metrics use the firmware's own filtered
 * setpoint (eq. 18, Lambda = 5) as the reference, whatever the plugin does with the setpoint.
 *
 * Units are SI (m, s, kg, N, N m, rad, rad/s). Frames as in nanoswarm's docs/design.md:
 *   world: the motion-capture frame I_V, z up, gravity (0, 0, -9.81) m/s^2;
 *   body:  x forward, y left, z up;
 *   quaternions: [w x y z], q_bi rotates body vectors into the world (v_world = q v_body q*);
 *   motors (eq. 14): M1 front-right (+x,-y), M2 rear-right (-x,-y), M3 rear-left (-x,+y),
 *       M4 front-left (+x,+y), each arm_m from the centre at 45 degrees. With a = arm_m/sqrt(2)
 *       and k = torque_ratio_m:
 *           tau_x = a (-T1 - T2 + T3 + T4)
 *           tau_y = a (-T1 + T2 + T3 - T4)
 *           tau_z = k (-T1 + T2 - T3 + T4)
 *           T     = T1 + T2 + T3 + T4
 * ---------------------------------------------------------------------------------------------
 */
#ifndef NANOSWARM_CONTROLLER_PLUGIN_H
#define NANOSWARM_CONTROLLER_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
#define NS_PLUGIN_EXTERN_C extern "C"
extern "C" {
#else
#define NS_PLUGIN_EXTERN_C
#endif

/* Incremented on any change of the structs or symbols below. */
#define NS_PLUGIN_ABI_VERSION 1u

/* Put in front of each exported function's definition. */
#define NS_PLUGIN_EXPORT NS_PLUGIN_EXTERN_C __attribute__((visibility("default")))

/* Nominal vehicle constants: what the firmware is configured with. */
typedef struct ns_vehicle_constants {
    double mass_kg;            /* nominal mass */
    double inertia_kgm2[3];    /* diagonal of the inertia tensor: Jxx, Jyy, Jzz */
    double arm_m;              /* centre to each motor */
    double torque_ratio_m;     /* k = kQ / kF: yaw reaction torque per newton of motor thrust */
    double motor_min_thrust_N; /* per motor */
    double motor_max_thrust_N; /* per motor */
    double gravity_m_s2;       /* 9.81 */
    double tick_s;             /* period of ns_plugin_step calls: 0.001 */
} ns_vehicle_constants;

/* Flight state machine states (core/flight/state_machine.hpp). */
enum ns_flight_state {
    NS_FLIGHT_IDLE = 0,
    NS_FLIGHT_TAKING_OFF = 1,       /* setpoint z ramps up from the take-off point */
    NS_FLIGHT_FLYING = 2,           /* follows the ground station's setpoint */
    NS_FLIGHT_COLLISION_REACTION = 3, /* setpoint offset away from a detected bump */
    NS_FLIGHT_LANDING = 4,          /* setpoint z ramps down until the landing is detected */
    NS_FLIGHT_LANDED = 5,
    NS_FLIGHT_EMERGENCY = 6
};

typedef struct ns_flight_info {
    int32_t state;          /* enum ns_flight_state */
    int32_t motors_enabled; /* 0: the output is ignored and the motors are off */
    int32_t loops_reset;    /* 1 on the tick take-off begins: start integrators and filters
                               from the current state (also on the very first tick) */
    int32_t position_tick;  /* 1 when the 100 Hz work ran this tick (tick % 10 == 0) */
    /* Pose-loss failsafe: no pose for longer than the pose timeout in flight. The firmware then
     * descends blind and asks for this collective thrust and this attitude (level, yaw held);
     * the setpoint and the position estimate are meaningless meanwhile. */
    int32_t failsafe;
    int32_t reserved;
    double failsafe_thrust_N;
    double failsafe_attitude_wxyz[4];
} ns_flight_info;

/* The setpoint after the flight state machine (take-off/landing ramps, collision offset), as
 * the ground station streams it (about 100 Hz over a lossy link), extrapolated along its own
 * velocity and acceleration since it arrived. Unfiltered: the plugin shapes it as it likes. */
typedef struct ns_setpoint {
    double position_m[3];
    double velocity_m_s[3];
    double accel_m_s2[3];
    double yaw_rad;
    double yaw_rate_rad_s;
} ns_setpoint;

/* The firmware's estimate. Position, velocity and acceleration are the outputs of its
 * third-order position filter (eq. 18, posFilt.lamMeas = 30 rad/s) over the motion-capture
 * positions, which arrive ~20 ms late: they lag; a plugin may compensate (the example plugin
 * does). Attitude and body rates are the AHRS's (gyro bias removed). */
typedef struct ns_state_estimate {
    double position_m[3];
    double velocity_m_s[3];
    double accel_m_s2[3];
    double attitude_wxyz[4]; /* q_bi */
    double body_rates_rad_s[3];
    int32_t pose_valid;      /* a pose arrived within the pose timeout */
    int32_t reserved;
} ns_state_estimate;

/* This tick's raw IMU sample (unfiltered), body frame. */
typedef struct ns_imu_sample {
    double gyro_rad_s[3];
    double accel_m_s2[3]; /* specific force: about (0, 0, +9.81) when resting level */
} ns_imu_sample;

/* What the firmware's observers see. */
typedef struct ns_observers {
    double mass_kg;                 /* mass the firmware flies with (learnt from the specific
                                       force along body z; the nominal mass before lift-off) */
    double external_force_N[3];     /* f_e_hat (eq. 24): filtered external force, world */
    double external_force_raw_N[3]; /* f_e (eq. 23) at the last 100 Hz step, world */
    double motor_thrust_model_N[4]; /* motor-lag model of the thrust each motor delivers now */
} ns_observers;

typedef struct ns_plugin_input {
    uint64_t tick;  /* 1 at the first call */
    double time_s;  /* tick * tick_s */
    ns_flight_info flight;
    ns_setpoint setpoint;
    ns_state_estimate state;
    ns_imu_sample imu;
    ns_observers observers;
} ns_plugin_input;

enum ns_output_mode {
    /* collective_thrust_N + torque_Nm; the firmware's allocation (eq. 16 with saturation
     * handling: roll/pitch before thrust before yaw) turns them into motor thrusts */
    NS_OUTPUT_THRUST_TORQUE = 0,
    /* motor_thrust_N[4], each clamped to [motor_min_thrust_N, motor_max_thrust_N] */
    NS_OUTPUT_MOTOR_THRUSTS = 1
};

typedef struct ns_plugin_output {
    int32_t mode; /* enum ns_output_mode */
    int32_t reserved;
    double motor_thrust_N[4];
    double collective_thrust_N;
    double torque_Nm[3]; /* body frame */
} ns_plugin_output;

typedef uint32_t (*ns_plugin_abi_version_fn)(void);
typedef void* (*ns_plugin_create_fn)(const char* config, const ns_vehicle_constants* vehicle,
                                     char* error, size_t error_size);
typedef int (*ns_plugin_step_fn)(void* instance, const ns_plugin_input* in, ns_plugin_output* out);
typedef void (*ns_plugin_destroy_fn)(void* instance);
typedef const char* (*ns_plugin_last_error_fn)(void* instance);
typedef size_t (*ns_plugin_telemetry_count_fn)(void* instance);
typedef const char* (*ns_plugin_telemetry_name_fn)(void* instance, size_t index);
typedef void (*ns_plugin_telemetry_values_fn)(void* instance, double* values);

#ifdef __cplusplus
}
#endif

#endif /* NANOSWARM_CONTROLLER_PLUGIN_H */
