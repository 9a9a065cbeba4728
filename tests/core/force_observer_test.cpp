#include "core/control/force_observer.hpp"

#include <gtest/gtest.h>

#include "core/math/quaternion.hpp"

namespace ns {
namespace {

constexpr float kMass = 0.033f;

// Accelerometer reading (specific force, body) of a body of true mass m under thrust T and an
// external world force f_ext: a_b = R^T (p̈ + g e3), m p̈ = −m g e3 + R T e3 + f_ext.
Vec3 accelerometer(float m, const Quat& q, float thrust, const Vec3& f_ext) {
    const Vec3 pdd = (-m * kGravity_m_s2 * Vec3::UnitZ() + q * Vec3(0, 0, thrust) + f_ext) / m;
    return q.conjugate() * (pdd + kGravity_m_s2 * Vec3::UnitZ());
}

TEST(ForceObserver, ReadsZeroInExactHover) {
    ForceObserver obs;
    const Quat q = quatFromYaw(0.7f);
    const float thrust = kMass * kGravity_m_s2;
    for (int i = 0; i < 500; ++i) {
        obs.step(0.01f, kMass, q, accelerometer(kMass, q, thrust, Vec3::Zero()), thrust);
    }
    EXPECT_LT(obs.f_e_raw.norm(), 1e-6f);
    EXPECT_LT(obs.f_e_hat.norm(), 1e-6f);
}

TEST(ForceObserver, ConvergesToConstantExternalForceWhileTilted) {
    ForceObserver obs;
    const Vec3 f_ext(0.02f, -0.05f, 0.03f);
    const Quat q = eulerToQuat(0.3f, -0.2f, 1.0f);
    const float thrust = 0.3f;
    for (int i = 0; i < 300; ++i) {  // 3 s: ≥ 7 time constants on every axis
        obs.step(0.01f, kMass, q, accelerometer(kMass, q, thrust, f_ext), thrust);
    }
    EXPECT_LT((obs.f_e_raw - f_ext).norm(), 1e-6f);
    EXPECT_LT((obs.f_e_hat - f_ext).norm(), 1e-3f * f_ext.norm() + 1e-6f);
}

TEST(ForceObserver, FilterHasTimeConstantOneOverK) {
    ForceObserver obs;
    const Vec3 f_ext(0.01f, 0.01f, 0.01f);
    const Quat q = Quat::Identity();
    for (int i = 0; i < 40; ++i) {  // 0.4 s = 1/K_z... and 1/K_xy = 0.4 s
        obs.step(0.01f, kMass, q, accelerometer(kMass, q, 0.3f, f_ext), 0.3f);
    }
    EXPECT_NEAR(obs.f_e_hat.x() / f_ext.x(), 1.0f - std::exp(-2.5f * 0.4f), 1e-3f);
    EXPECT_NEAR(obs.f_e_hat.z() / f_ext.z(), 1.0f - std::exp(-3.0f * 0.4f), 1e-3f);
}

TEST(ForceObserver, MassMismatchAppearsAsDownwardForce) {
    // The true vehicle is heavier (0.034 kg) than the nominal 0.033 kg: hovering needs more
    // thrust than m_nom g, and the observer reports the difference as a downward force.
    ForceObserver obs;
    const float m_true = 0.034f;
    const float thrust = m_true * kGravity_m_s2;
    const Quat q = Quat::Identity();
    for (int i = 0; i < 500; ++i) {
        obs.step(0.01f, kMass, q, accelerometer(m_true, q, thrust, Vec3::Zero()), thrust);
    }
    EXPECT_NEAR(obs.f_e_hat.z(), (kMass - m_true) * kGravity_m_s2, 1e-5f);
}

TEST(ForceObserver, LandedVehicleSeesWeightUpwards) {
    // Motors off on the ground: f_e = +m g e3 (what the landing detector looks for).
    const Vec3 f = externalForce_N(kMass, Quat::Identity(), Vec3(0, 0, kGravity_m_s2), 0.0f);
    EXPECT_NEAR(f.z(), kMass * kGravity_m_s2, 1e-6f);
    EXPECT_GT(f.z(), 0.11f);
}

TEST(ForceObserver, DisabledKeepsRawButReturnsZero) {
    ForceObserver obs;
    obs.config.enabled = false;
    const Vec3 r = obs.step(0.01f, kMass, Quat::Identity(), Vec3(0, 0, 5.0f), 0.3f);
    EXPECT_EQ(r, Vec3::Zero());
    EXPECT_GT(obs.f_e_raw.norm(), 0.1f);
}

}  // namespace
}  // namespace ns
