#pragma once
// The nanoswarm controller (firmware/vehicle.cpp, ctrl.type = nanoswarm) behind the controller
// plugin ABI (app/sim/include/nanoswarm/controller_plugin.h); nanoswarm_plugin.cpp exports
// it. It runs the same core/ units in the same order on the same inputs as the built-in
// pipeline, so a scenario flown through it gives the built-in controller's numbers; it is the
// reference a new plugin can start from.
//
//   100 Hz (position ticks): setpoint filter (eq. 18), lag-compensated measurement, position
//                            law with feed-forward lead and f̂_e compensation (eq. 19, 25),
//                            thrust → attitude (eq. 26–27), landing probe
//   500 Hz (even ticks):     quaternion prefilter (eq. 7–9), torque observer (eq. 11–12),
//                            attitude law (eq. 10) with motor-lag compensation, thrust
//                            projection, allocation (eq. 16 with saturation handling)
//
// Config ("key=value ..."): kp_xy, kp_z, kd_xy, kd_z, ki_xy, ki_z (position gains), or any
// firmware parameter name as `nanoswarm-sim params` lists it (posCtl.kpX=6, att.kpX=225, ...).
// The firmware parts around the laws (estimator, force observer, detectors, state machine) are
// the simulator's, configured with its own --set.
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/control/allocation.hpp"
#include "core/control/attitude_controller.hpp"
#include "core/control/position_controller.hpp"
#include "core/control/quaternion_prefilter.hpp"
#include "core/control/third_order_filter.hpp"
#include "core/control/thrust_to_attitude.hpp"
#include "core/control/torque_observer.hpp"
#include "core/math/quaternion.hpp"
#include "firmware/params.hpp"
#include "firmware/vehicle.hpp"
#include "nanoswarm/controller_plugin.h"

namespace ns_example {

using ns::Quat;
using ns::Vec3;
using ns::Vec4;

inline constexpr float kPositionDt_s =
    ns::fw::Vehicle::kTick_s * ns::fw::Vehicle::kTicksPerPosition;
inline constexpr float kAttitudeDt_s =
    ns::fw::Vehicle::kTick_s * ns::fw::Vehicle::kTicksPerAttitude;

inline float clampf(float v, float lo, float hi) {
    return v < lo ? lo : (v > hi ? hi : v);
}

// Jerk of a third-order filter axis (eq. 18, last row): the derivative of its acceleration.
inline float filterJerk(const ns::ThirdOrderFilter& f) {
    const float l = f.lambda_rad_s;
    return l * l * l * (f.last_input - f.p) - 3.0f * l * l * f.v - 3.0f * l * f.a;
}

// The ABI speaks double; every value the firmware hands over started as a float, so the
// conversion back is exact.
inline Vec3 vec3(const double (&v)[3]) {
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}
inline Quat quat(const double (&q)[4]) {
    return Quat(static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2]),
                static_cast<float>(q[3]));
}

struct Telemetry {
    const char* name;
    double value;
};

class NanoswarmPlugin {
public:
    explicit NanoswarmPlugin(const ns::fw::FlightParams& params) : p_(params) {
        sp_filter_.setLambda(p_.vehicle.setpoint_lambda_rad_s);
        pos_ctl_.gains = p_.position;
        prefilter_.config = p_.prefilter;
        torque_obs_.config = p_.torque_observer;
        prefilter_.reset(Quat::Identity());
    }

    void step(const ns_plugin_input& in, ns_plugin_output& out) {
        const Quat q_bi = quat(in.state.attitude_wxyz);
        if (in.flight.position_tick) {
            // The landing probe's spike detector: f_e through its own fast low-pass, every
            // position step whatever the state (so it has settled when a landing begins).
            const Vec3 f_raw = vec3(in.observers.external_force_raw_N);
            const float fast_gain =
                p_.vehicle.landing_fast_gain > 0.0f ? p_.vehicle.landing_fast_gain : 10.0f;
            land_fast_ += (1.0f - std::exp(-fast_gain * kPositionDt_s)) * (f_raw - land_fast_);
        }
        if (in.flight.loops_reset) {
            // Take-off: start every loop from where the vehicle is.
            sp_filter_.reset(vec3(in.state.position_m));
            pos_ctl_.reset();
            torque_obs_.reset();
            prefilter_.reset(q_bi);
            yaw_d_ = ns::quatToEuler(q_bi).z();
        }
        if (in.flight.position_tick) {
            positionStep(in, q_bi);
        }
        if (in.tick % ns::fw::Vehicle::kTicksPerAttitude == 0) {
            attitudeStep(in, q_bi);
        }
        out.mode = NS_OUTPUT_MOTOR_THRUSTS;
        for (int i = 0; i < 4; ++i) {
            out.motor_thrust_N[i] = static_cast<double>(motors_[i]);
        }
    }

    static constexpr std::size_t kTelemetry = 9;
    Telemetry telemetry(std::size_t i) const {
        switch (i) {
            case 0:
                return {"thrust_N", static_cast<double>(thrust_cmd_)};
            case 1:
                return {"f_x", static_cast<double>(f_cmd_.x())};
            case 2:
                return {"f_y", static_cast<double>(f_cmd_.y())};
            case 3:
                return {"f_z", static_cast<double>(f_cmd_.z())};
            case 4:
                return {"int_x", static_cast<double>(pos_ctl_.integral.x())};
            case 5:
                return {"int_y", static_cast<double>(pos_ctl_.integral.y())};
            case 6:
                return {"int_z", static_cast<double>(pos_ctl_.integral.z())};
            case 7:
                return {"fe_fast_z", static_cast<double>(land_fast_.z())};
            default:
                return {"probe", probe_s_ >= 0.0f ? 1.0 : 0.0};
        }
    }

private:
    void positionStep(const ns_plugin_input& in, const Quat& q_bi) {
        const ns::fw::VehicleConfig& v = p_.vehicle;
        if (in.flight.failsafe) {
            // Blind descent: the firmware commands thrust and attitude, the attitude loop flies.
            thrust_cmd_ = static_cast<float>(in.flight.failsafe_thrust_N);
            q_di_ = quat(in.flight.failsafe_attitude_wxyz);
            return;
        }
        const Vec3 position = vec3(in.state.position_m);
        if (!in.flight.motors_enabled) {
            sp_filter_.reset(position);
            q_di_ = ns::quatFromYaw(ns::quatToEuler(q_bi).z());
            thrust_cmd_ = 0.0f;
            return;
        }
        yaw_d_ = static_cast<float>(in.setpoint.yaw_rad);
        sp_filter_.step(kPositionDt_s, vec3(in.setpoint.position_m));  // eq. 18, Λ = 5

        const Vec3 p_d = sp_filter_.p();
        const Vec3 v_d = sp_filter_.v();
        Vec3 a_d = sp_filter_.a();
        Vec3 p_hat = position;
        Vec3 v_hat = vec3(in.state.velocity_m_s);
        if (v.measurement_lag_compensation) {
            // The position filter lags its input: u = p + 3v/Λ + 3a/Λ² + j/Λ³ (eq. 18 inverted).
            // Adding back the first two terms, and the pose latency, removes the lag while the
            // jerk term, the noisiest, stays filtered.
            const float l = v.measurement_lambda_rad_s;
            const Vec3 vel = v_hat, acc = vec3(in.state.accel_m_s2);
            p_hat += (3.0f / l + v.pose_latency_s) * vel + (3.0f / (l * l)) * acc;
            v_hat += (3.0f / l + v.pose_latency_s) * acc;
        }
        const bool integrate =
            in.flight.state == NS_FLIGHT_FLYING || in.flight.state == NS_FLIGHT_COLLISION_REACTION;
        if (v.accel_ff_lead_s > 0.0f) {
            for (int i = 0; i < 3; ++i) {
                a_d[i] += v.accel_ff_lead_s * filterJerk(sp_filter_.axis[i]);
            }
        }
        const float mass = static_cast<float>(in.observers.mass_kg);
        // eq. 19, 25 and the force limits; eq. 26–27.
        f_cmd_ = pos_ctl_.step(kPositionDt_s, mass, p_d, v_d, a_d, p_hat, v_hat,
                               vec3(in.observers.external_force_N), integrate);
        const ns::ThrustAttitude ta = ns::thrustToAttitude(f_cmd_, yaw_d_);
        q_di_ = ta.q_di;
        thrust_cmd_ = ta.thrust_N;
        landingProbe(in.flight.state, mass);
    }

    // While landing, a touch-down shows first as an upward spike in f_e: drop the thrust to a
    // fraction of hover for a moment, so that on the ground the support force shows at once
    // (firmware/vehicle.cpp explains it in full).
    void landingProbe(std::int32_t state, float mass) {
        const ns::fw::VehicleConfig& v = p_.vehicle;
        probe_cooldown_s_ = std::fmax(0.0f, probe_cooldown_s_ - kPositionDt_s);
        if (state != NS_FLIGHT_LANDING || v.landing_probe_thrust <= 0.0f) {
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
        probe_s_ += kPositionDt_s;
        if (probe_s_ > v.landing_probe_max_s) {
            probe_s_ = -1.0f;
            probe_cooldown_s_ = 2.0f * v.landing_probe_max_s;
            return;
        }
        const float probe = v.landing_probe_thrust * mass * ns::kGravity_m_s2;
        thrust_cmd_ = std::fmin(thrust_cmd_, probe);
        q_di_ = ns::quatFromYaw(yaw_d_);
    }

    void attitudeStep(const ns_plugin_input& in, const Quat& q_bi) {
        if (!in.flight.motors_enabled) {
            prefilter_.reset(q_bi);
            torque_obs_.reset();
            if (motors_[0] != 0.0f || motors_[1] != 0.0f || motors_[2] != 0.0f ||
                motors_[3] != 0.0f) {
                motors_ = {0.0f, 0.0f, 0.0f, 0.0f};
                thrust_cmd_ = 0.0f;
                tau_cmd_.setZero();
                tau_applied_.setZero();
            }
            return;
        }
        const ns::fw::VehicleConfig& v = p_.vehicle;
        const Vec3& J = v.inertia_kgm2;
        const Vec3 omega = vec3(in.state.body_rates_rad_s);

        float thrust = thrust_cmd_;
        prefilter_.step(kAttitudeDt_s, q_di_);                                       // eq. 7–9
        const Vec3 d_hat = torque_obs_.step(kAttitudeDt_s, J, omega, tau_applied_);  // eq. 11–12
        tau_cmd_ = ns::attitudeTorque_Nm(p_.attitude, J, prefilter_.q_df, prefilter_.omega_df, q_bi,
                                         omega, d_hat);  // eq. 10
        if (v.torque_lag_comp_s > 0.0f) {
            // Command τ + T_m·τ̇ (the inverse of the motor lag), τ̇ of the law evaluated with ω̇
            // from the torque the firmware's motor model says is acting (+ d̂).
            const double(&m)[4] = in.observers.motor_thrust_model_N;
            const Vec4 wrench = ns::allocationMatrix(p_.allocation) *
                                Vec4(static_cast<float>(m[0]), static_cast<float>(m[1]),
                                     static_cast<float>(m[2]), static_cast<float>(m[3]));
            const Vec3 tau_model = wrench.head<3>();
            const Vec3 alpha =
                (tau_model + torque_obs_.d_hat).cwiseQuotient(J) - prefilter_.omega_dot_df;
            const Vec3 rate_err = omega - prefilter_.omega_df;
            const Vec3 tau_dot = -J.cwiseProduct(p_.attitude.kd.cwiseProduct(alpha) +
                                                 p_.attitude.kp.cwiseProduct(rate_err));
            tau_cmd_ += v.torque_lag_comp_s * tau_dot;
        }
        if (v.thrust_projection) {
            // Thrust along the body axis only as far as it points where f wants.
            const Vec3 zb = q_bi * Vec3::UnitZ();
            const Vec3 zd = q_di_ * Vec3::UnitZ();
            thrust *= clampf(zb.dot(zd), 0.0f, 1.0f);
        }
        thrust = std::fmax(thrust, v.min_thrust_N);
        const ns::AllocationResult r = ns::allocate(p_.allocation, tau_cmd_, thrust);  // eq. 16
        motors_ = r.thrust_N;
        tau_applied_ = r.tau_achieved_Nm;
    }

    ns::fw::FlightParams p_;
    ns::ThirdOrderFilter3 sp_filter_;
    ns::PositionController pos_ctl_;
    ns::QuaternionPrefilter prefilter_;
    ns::TorqueObserver torque_obs_;
    Vec3 land_fast_ = Vec3::Zero();
    float probe_s_ = -1.0f;
    float probe_cooldown_s_ = 0.0f;
    float yaw_d_ = 0.0f;
    Quat q_di_ = Quat::Identity();
    float thrust_cmd_ = 0.0f;
    Vec3 f_cmd_ = Vec3::Zero();
    Vec3 tau_cmd_ = Vec3::Zero();
    Vec3 tau_applied_ = Vec3::Zero();
    std::array<float, 4> motors_{};
};

inline void setError(char* error, std::size_t size, const std::string& msg) {
    if (error && size > 0) {
        std::snprintf(error, size, "%s", msg.c_str());
    }
}

inline bool parseFloat(const std::string& text, float& out) {
    char* end = nullptr;
    const float v = std::strtof(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
        return false;
    }
    out = v;
    return true;
}

// One key=value: a shorthand for a pair of position gains, or a firmware parameter.
inline bool applyKey(ns::fw::FlightParams& p, const std::string& key, float value,
                     std::string& why) {
    struct Alias {
        const char* key;
        const char* params[2];
    };
    static const Alias aliases[] = {
        {"kp_xy", {"posCtl.kpX", "posCtl.kpY"}}, {"kp_z", {"posCtl.kpZ", nullptr}},
        {"kd_xy", {"posCtl.kdX", "posCtl.kdY"}}, {"kd_z", {"posCtl.kdZ", nullptr}},
        {"ki_xy", {"posCtl.kiX", "posCtl.kiY"}}, {"ki_z", {"posCtl.kiZ", nullptr}},
    };
    for (const Alias& a : aliases) {
        if (key == a.key) {
            for (const char* name : a.params) {
                if (name && ns::fw::setParam(p, name, value) != ns::fw::ParamStatus::Ok) {
                    why = "bad value for '" + key + "'";
                    return false;
                }
            }
            return true;
        }
    }
    const ns::fw::ParamStatus s = ns::fw::setParam(p, key.c_str(), value);
    if (s == ns::fw::ParamStatus::Ok) {
        return true;
    }
    why = s == ns::fw::ParamStatus::Unknown
              ? "unknown key '" + key + "' (kp_xy, kp_z, kd_xy, kd_z, ki_xy, ki_z or a " +
                    "firmware parameter name)"
              : "bad value for '" + key + "': " + ns::fw::paramStatusText(s);
    return false;
}

inline bool parseConfig(const char* config, ns::fw::FlightParams& p, std::string& why) {
    const std::string text = config ? config : "";
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) {
            ++i;
        }
        std::size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) {
            ++j;
        }
        if (j == i) {
            break;
        }
        const std::string item = text.substr(i, j - i);
        i = j;
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0) {
            why = "bad config item '" + item + "': expected key=value";
            return false;
        }
        float value = 0.0f;
        if (!parseFloat(item.substr(eq + 1), value)) {
            why = "bad value in '" + item + "': not a number";
            return false;
        }
        if (!applyKey(p, item.substr(0, eq), value, why)) {
            return false;
        }
    }
    return true;
}

// The nanoswarm preset on the vehicle the simulator says it has (those values started as the
// firmware's floats, so nothing changes for the default vehicle), then the config.
inline bool nanoswarmParams(const char* config, const ns_vehicle_constants* vehicle,
                            ns::fw::FlightParams& p, std::string& why) {
    p = ns::fw::defaultFlightParams();
    if (vehicle) {
        p.vehicle.mass_kg = static_cast<float>(vehicle->mass_kg);
        for (int i = 0; i < 3; ++i) {
            p.vehicle.inertia_kgm2[i] = static_cast<float>(vehicle->inertia_kgm2[i]);
        }
        p.allocation.arm_m = static_cast<float>(vehicle->arm_m);
        p.allocation.torque_ratio_m = static_cast<float>(vehicle->torque_ratio_m);
        p.allocation.motor_min_N = static_cast<float>(vehicle->motor_min_thrust_N);
        p.allocation.motor_max_N = static_cast<float>(vehicle->motor_max_thrust_N);
    }
    return parseConfig(config, p, why);
}

}  // namespace ns_example
