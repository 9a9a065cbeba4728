#include "firmware/stabilizer/controller_table.hpp"

#include "core/control/allocation.hpp"
#include "core/control/attitude_controller.hpp"
#include "core/control/thrust_to_attitude.hpp"

namespace ns::fw {
namespace {

// --- position laws ------------------------------------------------------------------------------

// The original Crazyflie 2.0 cascade: position and velocity PIDs to a roll/pitch/thrust.
void eulerPidPosition(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    const ThrustAttitude ta =
        laws.euler_pid.positionStep(in.dt_s, in.mass_kg, in.p_d_m, in.v_d_m_s, in.p_hat_m,
                                    in.v_hat_m_s, in.yaw_d_rad, in.integrate);
    out.q_di = ta.q_di;
    out.thrust_N = ta.thrust_N;
    out.f_cmd_N = ta.q_di * Vec3(0.0f, 0.0f, ta.thrust_N);
}

// eq. 19, 25 and the force limits; eq. 26–27. The paper's law has no integrator.
void forceLawPosition(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out,
                      bool integrate) {
    out.f_cmd_N = laws.position.step(in.dt_s, in.mass_kg, in.p_d_m, in.v_d_m_s, in.a_d_m_s2,
                                     in.p_hat_m, in.v_hat_m_s, in.f_e_hat_N, integrate);
    const ThrustAttitude ta = thrustToAttitude(out.f_cmd_N, in.yaw_d_rad);
    out.q_di = ta.q_di;
    out.thrust_N = ta.thrust_N;
}

void paperPosition(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    forceLawPosition(laws, in, out, false);
}

void nanoswarmPosition(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    forceLawPosition(laws, in, out, in.integrate);
}

// --- attitude laws ------------------------------------------------------------------------------

// eq. 16 as printed, then each motor clipped to what it can do.
void clippedAllocation(const AllocationConfig& cfg, float thrust_N, ControllerOutput& out) {
    std::array<float, 4> u = allocateUnconstrained(cfg, out.tau_cmd_Nm, thrust_N);
    for (float& t : u) {
        t = clampf(t, cfg.motor_min_N, cfg.motor_max_N);
    }
    const Vec4 omega = allocationMatrix(cfg) * Vec4(u[0], u[1], u[2], u[3]);
    out.tau_applied_Nm = omega.head<3>();
    out.motor_thrust_N = u;
}

void eulerPidAttitude(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    out.tau_cmd_Nm =
        laws.euler_pid.attitudeStep(in.dt_s, laws.euler_pid.euler_desired, in.yaw_rate_d_rad_s,
                                    in.q_bi, in.omega_body_rad_s, in.params->vehicle.inertia_kgm2);
    clippedAllocation(in.params->allocation, in.thrust_N, out);
}

// eq. 7–12: prefilter, torque observer and the quaternion PD law.
void quaternionTorque(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    const Vec3& J = in.params->vehicle.inertia_kgm2;
    laws.prefilter.step(in.dt_s, in.q_di);  // 7–9
    const Vec3 d_hat =
        laws.torque_observer.step(in.dt_s, J, in.omega_body_rad_s, in.tau_applied_Nm);  // 11–12
    out.tau_cmd_Nm =
        attitudeTorque_Nm(in.params->attitude, J, laws.prefilter.q_df, laws.prefilter.omega_df,
                          in.q_bi, in.omega_body_rad_s, d_hat);  // eq. 10
}

void paperAttitude(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    quaternionTorque(laws, in, out);
    clippedAllocation(in.params->allocation, in.thrust_N, out);
}

// The motors deliver the torque ~55 ms late; with the paper's PD that leaves the attitude loop at
// ζ ≈ 0.1. Command τ + T_m·τ̇ instead (the inverse of the motor lag), with τ̇ of the law evaluated
// analytically: ė ≈ ω − ω_df, and ω̇ from the torque the motor model says is acting (+ d̂), so no
// gyro is differentiated.
void addTorqueLead(const ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    const VehicleConfig& v = in.params->vehicle;
    const Vec3& J = v.inertia_kgm2;
    const Vec3 alpha = (in.tau_model_Nm + laws.torque_observer.d_hat).cwiseQuotient(J) -
                       laws.prefilter.omega_dot_df;
    const Vec3 rate_err = in.omega_body_rad_s - laws.prefilter.omega_df;
    const Vec3 tau_dot = -J.cwiseProduct(in.params->attitude.kd.cwiseProduct(alpha) +
                                         in.params->attitude.kp.cwiseProduct(rate_err));
    out.tau_cmd_Nm += v.torque_lag_comp_s * tau_dot;
}

void nanoswarmAttitude(ControllerLaws& laws, const ControllerInput& in, ControllerOutput& out) {
    const VehicleConfig& v = in.params->vehicle;
    quaternionTorque(laws, in, out);
    if (v.torque_lag_comp_s > 0.0f) {
        addTorqueLead(laws, in, out);
    }
    float thrust = in.thrust_N;
    if (v.thrust_projection) {
        // Thrust along the body axis only as far as it points where f wants: an upside-down
        // vehicle must not push itself into the floor while it turns over.
        const Vec3 zb = in.q_bi * Vec3::UnitZ();
        const Vec3 zd = in.q_di * Vec3::UnitZ();
        thrust *= clampf(zb.dot(zd), 0.0f, 1.0f);
    }
    thrust = std::fmax(thrust, v.min_thrust_N);
    // Saturation-aware allocation: roll and pitch first, the yaw and the collective as far as
    // the motors allow.
    const AllocationResult r = allocate(in.params->allocation, out.tau_cmd_Nm, thrust);
    out.motor_thrust_N = r.thrust_N;
    out.tau_applied_Nm = r.tau_achieved_Nm;
}

constexpr ControllerTraits kNanoswarmTraits{true, true, true, true, true, true, true, true};
constexpr ControllerTraits kPaperTraits{};  // section 3 as printed: none of the additions

constexpr ControllerEntry kControllers[] = {
    {ControllerKind::Nanoswarm, kNanoswarmTraits, nanoswarmPosition, nanoswarmAttitude},
    {ControllerKind::Paper, kPaperTraits, paperPosition, paperAttitude},
    {ControllerKind::EulerPid, kPaperTraits, eulerPidPosition, eulerPidAttitude},
};

}  // namespace

void ControllerLaws::configure(const FlightParams& params) {
    position.gains = params.position;
    euler_pid.config = params.euler_pid;
    prefilter.config = params.prefilter;
    torque_observer.config = params.torque_observer;
}

void ControllerLaws::reset(const Quat& q_bi) {
    position.reset();
    euler_pid.reset();
    torque_observer.reset();
    prefilter.reset(q_bi);
}

const ControllerEntry& controllerEntry(ControllerKind kind) {
    for (const ControllerEntry& e : kControllers) {
        if (e.kind == kind) {
            return e;
        }
    }
    return kControllers[1];  // the paper
}

}  // namespace ns::fw
