#pragma once
// Every physical and sensor parameter of the simulated Crazyflie world, with a key=value
// registry so nanoswarm-sim can offer `--set key=value` and `params`. Defaults follow
// docs/results.md (world defaults): a true mass of 0.034 kg, a mocap frame tilted 0.5°
// against gravity, markers misaligned 2° from the body (what the calibrations must find).
//
// Host only: double precision, std::string and exceptions are fine here.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ns::sim {

struct WorldParams {
    // The true vehicle the firmware flies. Its figures start from the firmware's nominal model
    // (core/model/crazyflie_constants.hpp) but are the world's own, in double precision: the
    // truth may differ from the model (the mass does), and a float constant widened to double
    // would not be these values.
    struct Airframe {
        double mass_kg = 0.034;  // true mass; the firmware's nominal is 0.033 kg
        double inertia_x_kgm2 = 16.571710e-6;
        double inertia_y_kgm2 = 16.655602e-6;
        double inertia_z_kgm2 = 29.261652e-6;
        double arm_m = 0.046;  // centre to motor axis, motors at 45° (per-axis arm / √2)
        double torque_ratio_m = 0.006;
    } vehicle;

    struct Motor {
        double tau_up_s = 0.05;
        double tau_down_s = 0.06;
        double max_thrust_N = 0.14;
        double min_thrust_N = 0.0;
        double thrust_scale = 1.0;  // true thrust = scale × commanded (thrust-map error)
        double kf = 1.28192e-8;     // N/(rad/s)², only used to get rotor speed for drag
    } motor;

    struct Drag {
        double kd_xy = 9.1785e-7;  // N/(m/s)/(rad/s), times Σω (Förster rotor drag)
        double kd_z = 1.0311e-6;
        double linear_N_s_m = 0.0;  // extra airframe drag, isotropic
    } drag;

    struct Imu {
        double rate_hz = 1000.0;          // sampleImu() call rate; sets the discrete noise σ
        double gyro_noise = 2.4e-4;       // rad/s/√Hz
        double gyro_bias_rad_s = 0.0175;  // per-axis bias drawn uniform in ±this, per seed
        double accel_noise = 1.7e-3;      // m/s²/√Hz
        double accel_bias = 0.05;         // m/s², per-axis uniform in ±this, per seed
        double vibration_m_s2 = 0.2;      // rms per axis at hover thrust, scales with thrust
        double vibration_hz = 200.0;      // centre of the band-limited vibration
    } imu;

    struct Mocap {
        double rate_hz = 100.0;
        double noise_m = 0.0005;
        double att_noise_deg = 0.1;
        double latency_s = 0.01;            // capture to ground station; link.latency_s adds on
        double frame_tilt_deg = 0.5;        // I_V rotated against gravity about a horizontal axis
        double frame_tilt_axis_deg = 30.0;  // azimuth of that axis in the gravity frame
        bool attitude = true;               // false: packed positions only (has_attitude false)
    } mocap;

    struct Marker {
        double misalign_deg = 2.0;         // marker frame M rotated from B about a body axis
        double misalign_axis_deg = 120.0;  // azimuth of that axis in the body x-y plane
        double misalign_yaw_deg = 0.0;     // then turned about the marker's z by this much
    } marker;

    struct Link {
        double latency_s = 0.01;
        double loss = 0.02;  // i.i.d. loss of pose and setpoint packets
    } link;

    struct Env {
        double gravity_m_s2 = 9.81;
        bool box_enabled = false;
        double box_x_m = 1.5;
        double box_y_m = 0.0;
        double box_size_x_m = 0.4;
        double box_size_y_m = 0.4;
        double box_height_m = 0.5;
    } world;

    struct Ground {
        // Per contact point. Stiff enough that a 6 m/s crash sinks only a few mm, soft enough
        // for the 0.5 ms step (damping ratio about 0.8, stable up to sim.dt_s = 1 ms).
        double stiffness_N_m = 3000.0;
        double damping_N_s_m = 8.0;
        double friction = 0.5;  // Coulomb coefficient, floor and box
    } ground;

    struct Sim {
        double dt_s = 0.0005;  // physics substep
    } sim;
};

enum class WorldParamType { Double, Bool };

// One registry entry. The accessors are captureless lambdas, so the table is a static constant.
struct WorldParamSpec {
    const char* key;
    const char* unit;
    const char* description;
    std::variant<double& (*)(WorldParams&), bool& (*)(WorldParams&)> field;
    double min;  // inclusive limits for doubles (ignored for bools)
    double max;
    WorldParamType type() const {
        return field.index() == 0 ? WorldParamType::Double : WorldParamType::Bool;
    }
};

const std::vector<WorldParamSpec>& worldParamSpecs();
const WorldParamSpec* findWorldParam(std::string_view key);  // nullptr if unknown

// Sets one parameter from text. Throws std::invalid_argument (one-line message) on an unknown
// key, an unparsable value or a value outside the limits.
void setWorldParam(WorldParams& params, std::string_view key, std::string_view value);
// Like setWorldParam but returns false for an unknown key instead of throwing, so the program
// can try the controller's table next. Bad values still throw.
bool trySetWorldParam(WorldParams& params, std::string_view key, std::string_view value);
// "key=value"; throws std::invalid_argument if there is no '=' or the assignment is bad.
void applyWorldAssignment(WorldParams& params, std::string_view assignment);

std::string getWorldParam(const WorldParams& params, std::string_view key);  // throws if unknown

// Cross-field checks (min ≤ max thrust, ...). Throws std::invalid_argument.
void validateWorldParams(const WorldParams& params);

// Every key with its current value as a flat JSON object {"vehicle.mass_kg": 0.034, ...}.
std::string worldParamsJson(const WorldParams& params);
// Human-readable table for `nanoswarm-sim params`: key, default, unit, description per line.
std::string worldParamsHelp();

}  // namespace ns::sim
