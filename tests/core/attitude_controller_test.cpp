#include "core/control/attitude_controller.hpp"

#include <gtest/gtest.h>

#include "core/math/quaternion.hpp"

namespace ns {
namespace {

const Vec3 kJ(16.57e-6f, 16.66e-6f, 29.26e-6f);

TEST(AttitudeController, ZeroTorqueWhenAlignedAndAtRest) {
    const Quat q = eulerToQuat(0.2f, -0.1f, 1.0f);
    const Vec3 tau = attitudeTorque_Nm(AttitudeGains{}, kJ, q, Vec3::Zero(), q, Vec3::Zero());
    EXPECT_LT(tau.norm(), 1e-12f);
}

TEST(AttitudeController, SmallRotationGivesRestoringTorque) {
    const AttitudeGains g;
    const float angle = 0.05f;
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 rv = Vec3::Zero();
        rv[axis] = angle;
        // Body rotated by +angle about its own axis relative to the desired frame.
        const Quat q_d = eulerToQuat(0.1f, 0.2f, -0.7f);
        const Quat q_b = integrateBodyRate(q_d, rv, 1.0f);
        const Vec3 tau = attitudeTorque_Nm(g, kJ, q_d, Vec3::Zero(), q_b, Vec3::Zero());
        // Restoring: opposite sign, magnitude J·K_p·sin(angle) (2η̃ε̃ = axis·sin θ).
        EXPECT_LT(tau[axis], 0.0f);
        EXPECT_NEAR(tau[axis], -kJ[axis] * g.kp[axis] * std::sin(angle), 1e-3f * kJ[axis]);
        for (int other = 0; other < 3; ++other) {
            if (other != axis) {
                EXPECT_NEAR(tau[other], 0.0f, 1e-5f * std::abs(tau[axis]));
            }
        }
    }
}

TEST(AttitudeController, DampingOpposesRateErrorAndFeedForwardCancelsIt) {
    const AttitudeGains g;
    const Quat q = Quat::Identity();
    const Vec3 w(0.5f, -0.3f, 0.2f);
    const Vec3 tau = attitudeTorque_Nm(g, kJ, q, Vec3::Zero(), q, w);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(tau[i], -kJ[i] * g.kd[i] * w[i], 1e-6f * std::abs(tau[i]));
    }
    EXPECT_LT(attitudeTorque_Nm(g, kJ, q, w, q, w).norm(), 1e-12f);
}

TEST(AttitudeController, DisturbanceEstimateIsSubtracted) {
    const Quat q = Quat::Identity();
    const Vec3 d(1e-5f, -2e-5f, 3e-6f);
    const Vec3 tau = attitudeTorque_Nm(AttitudeGains{}, kJ, q, Vec3::Zero(), q, Vec3::Zero(), d);
    EXPECT_LT((tau + d).norm(), 1e-12f);
}

TEST(AttitudeController, FullRangeErrorKeepsPullingNear180Degrees) {
    AttitudeGains paper, full;
    full.full_range_error = true;
    const Quat q_b = integrateBodyRate(Quat::Identity(), Vec3(2.9f, 0, 0), 1.0f);  // 166°
    const float t_paper =
        attitudeTorque_Nm(paper, kJ, Quat::Identity(), Vec3::Zero(), q_b, Vec3::Zero()).x();
    const float t_full =
        attitudeTorque_Nm(full, kJ, Quat::Identity(), Vec3::Zero(), q_b, Vec3::Zero()).x();
    EXPECT_LT(t_paper, 0.0f);
    EXPECT_LT(t_full, 0.0f);
    EXPECT_GT(std::abs(t_full), 4.0f * std::abs(t_paper));
    // and both agree for a small error
    const Quat q_s = integrateBodyRate(Quat::Identity(), Vec3(0.01f, 0, 0), 1.0f);
    EXPECT_NEAR(attitudeTorque_Nm(paper, kJ, Quat::Identity(), Vec3::Zero(), q_s, Vec3::Zero()).x(),
                attitudeTorque_Nm(full, kJ, Quat::Identity(), Vec3::Zero(), q_s, Vec3::Zero()).x(),
                1e-4f * kJ.x() * paper.kp.x() * 0.01f);
}

TEST(AttitudeController, ClosedLoopRigidBodyConverges) {
    // J ω̇ = τ + (Jω)×ω with the paper gains: a 30° error about a skew axis is removed.
    const AttitudeGains g;
    const Quat q_d = eulerToQuat(0.0f, 0.0f, 0.3f);
    Quat q = q_d * Quat(Eigen::AngleAxisf(0.52f, Vec3(1, 1, 0.5f).normalized()));
    Vec3 w = Vec3::Zero();
    const float dt = 0.002f;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 tau = attitudeTorque_Nm(g, kJ, q_d, Vec3::Zero(), q, w);
        w += dt * (tau.cwiseQuotient(kJ) + kJ.cwiseProduct(w).cross(w).cwiseQuotient(kJ));
        q = integrateBodyRate(q, w, dt);
    }
    EXPECT_LT(q.angularDistance(q_d), 1e-3f);
}

}  // namespace
}  // namespace ns
