#include "app/sim/plugin_controller.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace ns::sim {
namespace {

void put3(double (&dst)[3], const Vec3& v) {
    for (int i = 0; i < 3; ++i) {
        dst[i] = static_cast<double>(v[i]);
    }
}

void putQuat(double (&dst)[4], const Quat& q) {
    dst[0] = static_cast<double>(q.w());
    dst[1] = static_cast<double>(q.x());
    dst[2] = static_cast<double>(q.y());
    dst[3] = static_cast<double>(q.z());
}

std::int32_t flightState(FlightState s) {
    switch (s) {
        case FlightState::Idle:
            return NS_FLIGHT_IDLE;
        case FlightState::TakingOff:
            return NS_FLIGHT_TAKING_OFF;
        case FlightState::Flying:
            return NS_FLIGHT_FLYING;
        case FlightState::CollisionReaction:
            return NS_FLIGHT_COLLISION_REACTION;
        case FlightState::Landing:
            return NS_FLIGHT_LANDING;
        case FlightState::Landed:
            return NS_FLIGHT_LANDED;
        case FlightState::Emergency:
            return NS_FLIGHT_EMERGENCY;
    }
    return NS_FLIGHT_EMERGENCY;
}

ns_plugin_input toAbi(const fw::ExternalControllerInput& in) {
    ns_plugin_input a{};
    a.tick = in.tick;
    a.time_s = static_cast<double>(in.tick) * 0.001;
    a.flight.state = flightState(in.state);
    a.flight.motors_enabled = in.motors_enabled ? 1 : 0;
    a.flight.loops_reset = in.loops_reset ? 1 : 0;
    a.flight.position_tick = in.position_tick ? 1 : 0;
    a.flight.failsafe = in.failsafe ? 1 : 0;
    a.flight.failsafe_thrust_N = static_cast<double>(in.failsafe_thrust_N);
    putQuat(a.flight.failsafe_attitude_wxyz, in.failsafe_attitude);
    put3(a.setpoint.position_m, in.setpoint.position_m);
    put3(a.setpoint.velocity_m_s, in.setpoint.velocity_m_s);
    put3(a.setpoint.accel_m_s2, in.setpoint.accel_m_s2);
    a.setpoint.yaw_rad = static_cast<double>(in.setpoint.yaw_rad);
    a.setpoint.yaw_rate_rad_s = static_cast<double>(in.setpoint.yaw_rate_rad_s);
    put3(a.state.position_m, in.position_m);
    put3(a.state.velocity_m_s, in.velocity_m_s);
    put3(a.state.accel_m_s2, in.accel_m_s2);
    putQuat(a.state.attitude_wxyz, in.attitude);
    put3(a.state.body_rates_rad_s, in.body_rate_rad_s);
    a.state.pose_valid = in.pose_valid ? 1 : 0;
    put3(a.imu.gyro_rad_s, in.imu_raw.gyro_rad_s);
    put3(a.imu.accel_m_s2, in.imu_raw.accel_m_s2);
    a.observers.mass_kg = static_cast<double>(in.mass_kg);
    put3(a.observers.external_force_N, in.external_force_N);
    put3(a.observers.external_force_raw_N, in.external_force_raw_N);
    for (int i = 0; i < 4; ++i) {
        a.observers.motor_thrust_model_N[i] = static_cast<double>(in.motor_thrust_model_N[i]);
    }
    return a;
}

// A finite double may still overflow float: that is as useless to the motors as inf.
bool finiteFloat(double v) {
    return std::isfinite(v) && std::isfinite(static_cast<float>(v));
}

std::string badValue(const char* field, int index, double v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "returned %s in %s[%d]",
                  std::isnan(v) ? "NaN" : (std::isinf(v) ? "inf" : "an out-of-range value"), field,
                  index);
    return buf;
}

}  // namespace

ns_vehicle_constants vehicleConstants(const fw::FlightParams& p) {
    ns_vehicle_constants c{};
    c.mass_kg = static_cast<double>(p.vehicle.mass_kg);
    for (int i = 0; i < 3; ++i) {
        c.inertia_kgm2[i] = static_cast<double>(p.vehicle.inertia_kgm2[i]);
    }
    c.arm_m = static_cast<double>(p.allocation.arm_m);
    c.torque_ratio_m = static_cast<double>(p.allocation.torque_ratio_m);
    c.motor_min_thrust_N = static_cast<double>(p.allocation.motor_min_N);
    c.motor_max_thrust_N = static_cast<double>(p.allocation.motor_max_N);
    c.gravity_m_s2 = static_cast<double>(kGravity_m_s2);
    c.tick_s = 1.0 / static_cast<double>(p.vehicle.tick_rate_hz);
    return c;
}

PluginController::PluginController(std::shared_ptr<const PluginLibrary> library,
                                   const std::string& config, const fw::FlightParams& nominal)
    : lib_(std::move(library)) {
    const ns_vehicle_constants c = vehicleConstants(nominal);
    char error[512] = {0};
    try {
        const PluginCall call(*lib_, "ns_plugin_create");
        instance_ = lib_->create(config.c_str(), &c, error, sizeof error);
    } catch (...) {
        throw PluginError(lib_->describe() + ": create threw an exception");
    }
    if (!instance_) {
        error[sizeof error - 1] = '\0';
        std::string msg = error[0] ? error : "no reason given";
        for (char& ch : msg) {
            if (ch == '\n' || ch == '\r') {
                ch = ' ';
            }
        }
        throw PluginError(lib_->describe() + ": create failed: " + msg);
    }
    readTelemetryNames();
}

// The names become CSV columns (plugin.NAME) and log channels: refuse what would make an
// unreadable or ambiguous table, and a count that would allocate without bound.
void PluginController::readTelemetryNames() {
    if (!lib_->telemetry_count) {
        return;
    }
    const auto refuse = [this](const std::string& why) {
        {
            const PluginCall call(*lib_, "ns_plugin_destroy");
            lib_->destroy(instance_);
        }
        instance_ = nullptr;
        throw PluginError(lib_->describe() + ": telemetry: " + why);
    };
    std::size_t n = 0;
    {
        const PluginCall call(*lib_, "ns_plugin_telemetry_count");
        n = lib_->telemetry_count(instance_);
    }
    if (n > kMaxTelemetryCount) {
        refuse("ns_plugin_telemetry_count returned " + std::to_string(n) + ", more than the " +
               std::to_string(kMaxTelemetryCount) + " values allowed");
    }
    for (std::size_t i = 0; i < n; ++i) {
        const char* name = nullptr;
        {
            const PluginCall call(*lib_, "ns_plugin_telemetry_name");
            name = lib_->telemetry_name(instance_, i);
        }
        const std::string at = "name " + std::to_string(i);
        if (!name || !*name) {
            refuse(at + " is " + (name ? "empty" : "NULL"));
        }
        const std::size_t len = strnlen(name, kMaxTelemetryNameLength + 1);
        if (len > kMaxTelemetryNameLength) {
            refuse(at + " is longer than " + std::to_string(kMaxTelemetryNameLength) +
                   " characters");
        }
        std::string s(name, len);
        for (char ch : s) {
            if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '.') {
                char code[8];
                std::snprintf(code, sizeof code, "0x%02x", static_cast<unsigned char>(ch));
                refuse(at + " '" + (std::isprint(static_cast<unsigned char>(ch)) ? s : "?") +
                       "' has the character " + code + " (allowed: A-Z a-z 0-9 _ .)");
            }
        }
        for (std::size_t j = 0; j < names_.size(); ++j) {
            if (names_[j] == s) {
                refuse(at + " '" + s + "' repeats name " + std::to_string(j));
            }
        }
        names_.push_back(std::move(s));
    }
}

PluginController::~PluginController() {
    if (instance_) {
        const PluginCall call(*lib_, "ns_plugin_destroy");
        lib_->destroy(instance_);
    }
}

bool PluginController::fail(const fw::ExternalControllerInput& in, const std::string& what) {
    if (failure_.empty()) {
        char at[64];
        std::snprintf(at, sizeof at, " at t = %.3f s (tick %llu)",
                      static_cast<double>(in.tick) * 0.001,
                      static_cast<unsigned long long>(in.tick));
        failure_ = lib_->describe() + " " + what + at;
    }
    return false;
}

bool PluginController::step(const fw::ExternalControllerInput& in,
                            fw::ExternalControllerOutput& out) {
    if (!failure_.empty()) {
        return false;
    }
    const ns_plugin_input a = toAbi(in);
    ns_plugin_output o{};
    o.mode = NS_OUTPUT_THRUST_TORQUE;
    int rc = 0;
    double step_s = 0.0;
    try {
        const PluginCall call(*lib_, "ns_plugin_step", in.tick);
        rc = lib_->step(instance_, &a, &o);
        step_s = call.elapsed_s();
    } catch (...) {
        return fail(in, "threw an exception from ns_plugin_step");
    }
    if (!timeStep(in, step_s)) {
        return false;
    }
    if (rc != 0) {
        std::string why;
        if (lib_->last_error) {
            const PluginCall call(*lib_, "ns_plugin_last_error", in.tick);
            const char* text = lib_->last_error(instance_);
            why = text && *text ? ": " + std::string(text, strnlen(text, 400)) : "";
        }
        return fail(in, std::string("step failed (returned ") + std::to_string(rc) + ")" + why);
    }
    return checkOutput(in, o, out);
}

bool PluginController::timeStep(const fw::ExternalControllerInput& in, double step_s) {
    const PluginLimits& limits = pluginLimits();
    ++stats_.steps;
    if (step_s > stats_.worst_step_s) {
        stats_.worst_step_s = step_s;
        stats_.worst_tick = in.tick;
    }
    if (step_s > limits.step_budget_s) {
        ++stats_.slow_steps;
    }
    char why[160];
    if (step_s > limits.step_limit_s) {
        std::snprintf(why, sizeof why,
                      "took %.3f s for one step, over the limit of %.3f s "
                      "(NANOSWARM_PLUGIN_STEP_LIMIT_MS)",
                      step_s, limits.step_limit_s);
        return fail(in, why);
    }
    const auto allowed = static_cast<double>(stats_.steps) * limits.slow_share_limit;
    if (stats_.steps >= limits.slow_share_min_steps &&
        static_cast<double>(stats_.slow_steps) > allowed) {
        std::snprintf(
            why, sizeof why,
            "was slower than the %.3f ms budget in %llu of %llu steps, more than "
            "%.0f %% (NANOSWARM_PLUGIN_SLOW_SHARE)",
            limits.step_budget_s * 1e3, static_cast<unsigned long long>(stats_.slow_steps),
            static_cast<unsigned long long>(stats_.steps), limits.slow_share_limit * 100.0);
        return fail(in, why);
    }
    return true;
}

bool PluginController::checkOutput(const fw::ExternalControllerInput& in, const ns_plugin_output& o,
                                   fw::ExternalControllerOutput& out) {
    if (o.mode == NS_OUTPUT_MOTOR_THRUSTS) {
        out.mode = fw::ExternalOutputMode::MotorThrusts;
        for (int i = 0; i < 4; ++i) {
            if (!finiteFloat(o.motor_thrust_N[i])) {
                return fail(in, badValue("motor_thrust_N", i, o.motor_thrust_N[i]));
            }
            out.motor_thrust_N[i] = static_cast<float>(o.motor_thrust_N[i]);
        }
    } else if (o.mode == NS_OUTPUT_THRUST_TORQUE) {
        out.mode = fw::ExternalOutputMode::ThrustTorque;
        if (!finiteFloat(o.collective_thrust_N)) {
            return fail(in, badValue("collective_thrust_N", 0, o.collective_thrust_N));
        }
        for (int i = 0; i < 3; ++i) {
            if (!finiteFloat(o.torque_Nm[i])) {
                return fail(in, badValue("torque_Nm", i, o.torque_Nm[i]));
            }
            out.torque_Nm[i] = static_cast<float>(o.torque_Nm[i]);
        }
        out.thrust_N = static_cast<float>(o.collective_thrust_N);
    } else {
        return fail(in, "returned unknown output mode " + std::to_string(o.mode));
    }
    return true;
}

void PluginController::telemetryValues(std::vector<double>& values) const {
    values.assign(names_.size(), 0.0);
    if (!names_.empty()) {
        const PluginCall call(*lib_, "ns_plugin_telemetry_values");
        lib_->telemetry_values(instance_, values.data());
    }
}

}  // namespace ns::sim
