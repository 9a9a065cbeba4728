#include "app/sim/world_params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace ns::sim {

namespace {

// Shortest text that reads back to the same double, so JSON and `params` round-trip exactly.
std::string formatDouble(double v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

std::string formatValue(const WorldParamSpec& spec, const WorldParams& params) {
    auto& p = const_cast<WorldParams&>(params);  // accessors are non-const; we only read
    if (spec.type() == WorldParamType::Bool) {
        return std::get<1>(spec.field)(p) ? "true" : "false";
    }
    return formatDouble(std::get<0>(spec.field)(p));
}

[[noreturn]] void fail(std::string_view key, std::string_view value, const std::string& why) {
    throw std::invalid_argument("bad value '" + std::string(value) + "' for " + std::string(key) +
                                ": " + why);
}

double parseDouble(std::string_view key, std::string_view text) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto res = std::from_chars(text.data(), end, v);
    if (text.empty() || res.ec != std::errc() || res.ptr != end) {
        fail(key, text, "not a number");
    }
    if (!std::isfinite(v)) {
        fail(key, text, "not finite");
    }
    return v;
}

bool parseBool(std::string_view key, std::string_view text) {
    if (text == "true" || text == "1" || text == "on" || text == "yes") {
        return true;
    }
    if (text == "false" || text == "0" || text == "off" || text == "no") {
        return false;
    }
    fail(key, text, "expected true or false");
}

#define NS_D(expr) [](WorldParams& p) -> double& { return p.expr; }
#define NS_B(expr) [](WorldParams& p) -> bool& { return p.expr; }

const std::vector<WorldParamSpec> kSpecs = {
    {"vehicle.mass_kg", "kg", "true vehicle mass", NS_D(vehicle.mass_kg), 0.005, 1.0},
    {"vehicle.inertia_x_kgm2", "kg m^2", "principal inertia about body x",
     NS_D(vehicle.inertia_x_kgm2), 1e-7, 1e-2},
    {"vehicle.inertia_y_kgm2", "kg m^2", "principal inertia about body y",
     NS_D(vehicle.inertia_y_kgm2), 1e-7, 1e-2},
    {"vehicle.inertia_z_kgm2", "kg m^2", "principal inertia about body z",
     NS_D(vehicle.inertia_z_kgm2), 1e-7, 1e-2},
    {"vehicle.arm_m", "m", "centre to motor axis (motors at 45 deg)", NS_D(vehicle.arm_m), 0.005,
     1.0},
    {"vehicle.torque_ratio_m", "m", "rotor yaw torque per thrust k", NS_D(vehicle.torque_ratio_m),
     0.0, 0.1},
    {"motor.tau_up_s", "s", "first-order motor lag while thrust rises", NS_D(motor.tau_up_s), 0.0,
     1.0},
    {"motor.tau_down_s", "s", "first-order motor lag while thrust falls", NS_D(motor.tau_down_s),
     0.0, 1.0},
    {"motor.max_thrust_N", "N", "maximum thrust per motor", NS_D(motor.max_thrust_N), 0.0, 10.0},
    {"motor.min_thrust_N", "N", "minimum thrust per motor", NS_D(motor.min_thrust_N), 0.0, 10.0},
    {"motor.thrust_scale", "1", "true thrust / commanded thrust", NS_D(motor.thrust_scale), 0.1,
     2.0},
    {"motor.kf", "N s^2/rad^2", "thrust coefficient (rotor speed for drag)", NS_D(motor.kf), 1e-12,
     1e-4},
    {"drag.kd_xy", "N s/m per rad/s", "rotor drag in body x-y, times sum of rotor speeds",
     NS_D(drag.kd_xy), 0.0, 1e-3},
    {"drag.kd_z", "N s/m per rad/s", "rotor drag along body z, times sum of rotor speeds",
     NS_D(drag.kd_z), 0.0, 1e-3},
    {"drag.linear_N_s_m", "N s/m", "extra isotropic linear airframe drag", NS_D(drag.linear_N_s_m),
     0.0, 10.0},
    {"imu.rate_hz", "Hz", "IMU sample rate (sets discrete noise)", NS_D(imu.rate_hz), 1.0, 1e5},
    {"imu.gyro_noise", "rad/s/sqrt(Hz)", "gyro white-noise density", NS_D(imu.gyro_noise), 0.0,
     1.0},
    {"imu.gyro_bias_rad_s", "rad/s", "gyro bias bound: per axis uniform, constant per seed",
     NS_D(imu.gyro_bias_rad_s), 0.0, 1.0},
    {"imu.accel_noise", "m/s^2/sqrt(Hz)", "accelerometer white-noise density",
     NS_D(imu.accel_noise), 0.0, 10.0},
    {"imu.accel_bias", "m/s^2", "accel bias bound: per axis uniform, constant per seed",
     NS_D(imu.accel_bias), 0.0, 10.0},
    {"imu.vibration_m_s2", "m/s^2", "motor vibration rms per axis at hover thrust",
     NS_D(imu.vibration_m_s2), 0.0, 50.0},
    {"imu.vibration_hz", "Hz", "centre frequency of the vibration band", NS_D(imu.vibration_hz),
     1.0, 1e4},
    {"mocap.rate_hz", "Hz", "motion-capture frame rate", NS_D(mocap.rate_hz), 1.0, 1000.0},
    {"mocap.noise_m", "m", "position noise std per axis", NS_D(mocap.noise_m), 0.0, 1.0},
    {"mocap.att_noise_deg", "deg", "attitude noise std per axis", NS_D(mocap.att_noise_deg), 0.0,
     90.0},
    {"mocap.latency_s", "s", "capture to ground station latency", NS_D(mocap.latency_s), 0.0, 1.0},
    {"mocap.frame_tilt_deg", "deg", "tilt of mocap frame I_V against gravity",
     NS_D(mocap.frame_tilt_deg), -45.0, 45.0},
    {"mocap.frame_tilt_axis_deg", "deg", "azimuth of the horizontal tilt axis",
     NS_D(mocap.frame_tilt_axis_deg), -360.0, 360.0},
    {"mocap.attitude", "bool", "send attitude with the position", NS_B(mocap.attitude), 0.0, 0.0},
    {"marker.misalign_deg", "deg", "marker frame M rotated from body B", NS_D(marker.misalign_deg),
     -45.0, 45.0},
    {"marker.misalign_axis_deg", "deg", "azimuth of the misalignment axis in body x-y",
     NS_D(marker.misalign_axis_deg), -360.0, 360.0},
    {"marker.misalign_yaw_deg", "deg", "further marker rotation about z (calibration tests)",
     NS_D(marker.misalign_yaw_deg), -180.0, 180.0},
    {"link.latency_s", "s", "radio latency (poses and setpoints)", NS_D(link.latency_s), 0.0, 1.0},
    {"link.loss", "1", "i.i.d. packet loss probability", NS_D(link.loss), 0.0, 0.99},
    {"world.gravity_m_s2", "m/s^2", "gravity magnitude", NS_D(world.gravity_m_s2), 0.0, 100.0},
    {"world.box_enabled", "bool", "place the box obstacle", NS_B(world.box_enabled), 0.0, 0.0},
    {"world.box_x_m", "m", "box centre x (gravity frame)", NS_D(world.box_x_m), -1e3, 1e3},
    {"world.box_y_m", "m", "box centre y (gravity frame)", NS_D(world.box_y_m), -1e3, 1e3},
    {"world.box_size_x_m", "m", "box extent along x", NS_D(world.box_size_x_m), 0.01, 100.0},
    {"world.box_size_y_m", "m", "box extent along y", NS_D(world.box_size_y_m), 0.01, 100.0},
    {"world.box_height_m", "m", "box height (top surface z)", NS_D(world.box_height_m), 0.01,
     100.0},
    {"ground.stiffness_N_m", "N/m", "contact spring per contact point", NS_D(ground.stiffness_N_m),
     1.0, 1e5},
    {"ground.damping_N_s_m", "N s/m", "contact damper per contact point",
     NS_D(ground.damping_N_s_m), 0.0, 1e3},
    {"ground.friction", "1", "Coulomb friction coefficient", NS_D(ground.friction), 0.0, 5.0},
    {"sim.dt_s", "s", "physics substep (at least 1 kHz)", NS_D(sim.dt_s), 1e-6, 0.001},
};

#undef NS_D
#undef NS_B

}  // namespace

const std::vector<WorldParamSpec>& worldParamSpecs() {
    return kSpecs;
}

const WorldParamSpec* findWorldParam(std::string_view key) {
    for (const auto& s : kSpecs) {
        if (key == s.key) {
            return &s;
        }
    }
    return nullptr;
}

bool trySetWorldParam(WorldParams& params, std::string_view key, std::string_view value) {
    const WorldParamSpec* spec = findWorldParam(key);
    if (spec == nullptr) {
        return false;
    }
    if (spec->type() == WorldParamType::Bool) {
        std::get<1>(spec->field)(params) = parseBool(key, value);
        return true;
    }
    const double v = parseDouble(key, value);
    if (v < spec->min || v > spec->max) {
        fail(key, value,
             "outside [" + formatDouble(spec->min) + ", " + formatDouble(spec->max) + "]");
    }
    std::get<0>(spec->field)(params) = v;
    return true;
}

void setWorldParam(WorldParams& params, std::string_view key, std::string_view value) {
    if (!trySetWorldParam(params, key, value)) {
        throw std::invalid_argument("unknown world parameter '" + std::string(key) + "'");
    }
}

void applyWorldAssignment(WorldParams& params, std::string_view assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos) {
        throw std::invalid_argument("expected key=value, got '" + std::string(assignment) + "'");
    }
    setWorldParam(params, assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::string getWorldParam(const WorldParams& params, std::string_view key) {
    const WorldParamSpec* spec = findWorldParam(key);
    if (spec == nullptr) {
        throw std::invalid_argument("unknown world parameter '" + std::string(key) + "'");
    }
    return formatValue(*spec, params);
}

void validateWorldParams(const WorldParams& p) {
    for (const auto& s : kSpecs) {
        if (s.type() == WorldParamType::Double) {
            const double v = std::get<0>(s.field)(const_cast<WorldParams&>(p));
            if (!std::isfinite(v) || v < s.min || v > s.max) {
                throw std::invalid_argument(std::string(s.key) + " = " + formatDouble(v) +
                                            " is outside [" + formatDouble(s.min) + ", " +
                                            formatDouble(s.max) + "]");
            }
        }
    }
    if (p.motor.min_thrust_N > p.motor.max_thrust_N) {
        throw std::invalid_argument("motor.min_thrust_N exceeds motor.max_thrust_N");
    }
    if (p.mocap.rate_hz * p.sim.dt_s > 1.0) {
        throw std::invalid_argument("mocap.rate_hz is faster than the physics step sim.dt_s");
    }
}

std::string worldParamsJson(const WorldParams& params) {
    std::string out = "{";
    bool first = true;
    for (const auto& s : kSpecs) {
        if (!first) {
            out += ", ";
        }
        first = false;
        out += '"';
        out += s.key;
        out += "\": ";
        out += formatValue(s, params);
    }
    out += '}';
    return out;
}

std::string worldParamsHelp() {
    const WorldParams defaults;
    std::string out;
    for (const auto& s : kSpecs) {
        std::string line = s.key;
        line.resize(std::max<std::size_t>(line.size() + 1, 28), ' ');
        std::string value = formatValue(s, defaults);
        value.resize(std::max<std::size_t>(value.size() + 1, 14), ' ');
        std::string unit = std::string("[") + s.unit + "]";
        unit.resize(std::max<std::size_t>(unit.size() + 1, 18), ' ');
        out += line + value + unit + s.description + '\n';
    }
    return out;
}

}  // namespace ns::sim
