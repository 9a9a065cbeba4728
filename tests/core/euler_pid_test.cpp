#include "core/control/euler_pid.hpp"

#include <gtest/gtest.h>

#include "core/control/allocation.hpp"
#include "core/math/quaternion.hpp"

namespace ns {
namespace {

const Vec3 kJ(16.57e-6f, 16.66e-6f, 29.26e-6f);
constexpr float kMass = 0.033f;

// Rigid body with first-order motor lag (50 ms) on the commanded motor thrusts, integrated at
// 2 kHz; torques pass through the real allocation.
struct Vehicle {
    Vec3 p = Vec3::Zero(), v = Vec3::Zero();
    Quat q = Quat::Identity();
    Vec3 w = Vec3::Zero();
    float motor[4] = {0, 0, 0, 0};
    AllocationConfig alloc;
    float tau_motor_s = 0.05f;
    void advance(float dt, const Vec3& tau_cmd, float thrust_cmd) {
        const AllocationResult r = allocate(alloc, tau_cmd, thrust_cmd);
        const int sub = 4;
        const float h = dt / sub;
        const Mat4 b = allocationMatrix(alloc);
        for (int s = 0; s < sub; ++s) {
            for (int i = 0; i < 4; ++i) {
                motor[i] += h / tau_motor_s * (r.thrust_N[i] - motor[i]);
            }
            const Vec4 om = b * Vec4(motor[0], motor[1], motor[2], motor[3]);
            const Vec3 tau = om.head<3>();
            w += h * (kJ.cwiseProduct(w).cross(w) + tau).cwiseQuotient(kJ);
            q = integrateBodyRate(q, w, h);
            const Vec3 acc = q * Vec3(0, 0, om[3] / kMass) - kGravity_m_s2 * Vec3::UnitZ();
            v += h * acc;
            p += h * v;
        }
    }
};

TEST(EulerPid, RateLoopDrivesBodyRateToSetpoint) {
    EulerPid pid;
    Vehicle veh;
    const float hover = kMass * kGravity_m_s2;
    for (int i = 0; i < 4; ++i)
        veh.motor[i] = hover / 4;
    const Vec3 rate_sp(0.5f, -0.3f, 0.4f);
    float err = 0.0f;
    for (int k = 0; k < 500; ++k) {  // 1 s at 500 Hz
        const Vec3 tau = pid.rateStep(rate_sp, veh.w, kJ);
        veh.advance(0.002f, tau, hover);
        err = (veh.w - rate_sp).norm();
    }
    // A P rate loop on a pure inertia reaches the setpoint (type-1 plant): no steady error.
    EXPECT_LT(err, 0.02f);
}

TEST(EulerPid, AngleLoopDrivesAttitudeToSetpoint) {
    EulerPid pid;
    Vehicle veh;
    const float hover = kMass * kGravity_m_s2;
    for (int i = 0; i < 4; ++i)
        veh.motor[i] = hover / 4;
    const Vec3 euler_sp(0.2f, -0.15f, 0.5f);
    float max_rate = 0.0f;
    for (int k = 0; k < 1500; ++k) {  // 3 s
        const Vec3 tau = pid.attitudeStep(0.002f, euler_sp, 0.0f, veh.q, veh.w, kJ);
        veh.advance(0.002f, tau, hover);
        max_rate = std::max(max_rate, veh.w.norm());
    }
    const Vec3 e = quatToEuler(veh.q);
    EXPECT_NEAR(e.x(), euler_sp.x(), 0.01f);
    EXPECT_NEAR(e.y(), euler_sp.y(), 0.01f);
    EXPECT_NEAR(e.z(), euler_sp.z(), 0.02f);
    EXPECT_LT(veh.w.norm(), 0.02f);
    EXPECT_LT(max_rate, 4.0f);
}

TEST(EulerPid, CascadeHoversAndMovesToPositionSetpoint) {
    EulerPid pid;
    Vehicle veh;
    veh.p = Vec3(0, 0, 0.6f);
    const float hover = kMass * kGravity_m_s2;
    for (int i = 0; i < 4; ++i)
        veh.motor[i] = hover / 4;
    const Vec3 p_d(0.5f, -0.3f, 0.8f);
    const float yaw = 0.8f;  // a non-zero heading exercises the yaw rotation of the tilt
    ThrustAttitude cmd{hover, Quat::Identity()};
    float max_tilt = 0.0f;
    for (int k = 0; k < 5000; ++k) {  // 10 s, attitude at 500 Hz, position at 100 Hz
        if (k % 5 == 0) {
            cmd = pid.positionStep(0.01f, kMass, p_d, Vec3::Zero(), veh.p, veh.v, yaw);
        }
        const Vec3 tau = pid.attitudeStep(0.002f, pid.euler_desired, 0.0f, veh.q, veh.w, kJ);
        veh.advance(0.002f, tau, cmd.thrust_N);
        max_tilt = std::max(max_tilt, tiltAngle_rad(veh.q));
    }
    EXPECT_LT((veh.p - p_d).norm(), 0.02f);
    EXPECT_LT(veh.v.norm(), 0.02f);
    EXPECT_NEAR(quatToEuler(veh.q).z(), yaw, 0.02f);
    EXPECT_LT(max_tilt, pid.config.angle_limit_rad + 0.1f);
}

TEST(EulerPid, TiltDirectionFollowsWorldErrorUnderYaw) {
    // Heading 90°: a world +x error must tilt the thrust towards world +x, which in the yawed
    // frame is to the body's right, i.e. a positive roll.
    EulerPid pid;
    const ThrustAttitude ta = pid.positionStep(0.01f, kMass, Vec3(1, 0, 0), Vec3::Zero(),
                                               Vec3::Zero(), Vec3::Zero(), kPi / 2, false);
    const Vec3 thrust_dir = ta.q_di * Vec3::UnitZ();
    EXPECT_GT(thrust_dir.x(), 0.1f);
    EXPECT_NEAR(thrust_dir.y(), 0.0f, 1e-4f);
    EXPECT_GT(pid.euler_desired.x(), 0.0f);
}

}  // namespace
}  // namespace ns
