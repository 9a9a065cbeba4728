#include "core/math/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ns {
namespace {

Quat axisAngle(const Vec3& axis, float angle) {
    return Quat(Eigen::AngleAxisf(angle, axis.normalized()));
}

float angleBetween(const Quat& a, const Quat& b) {
    return std::abs(a.angularDistance(b));
}

TEST(Quaternion, ErrorIsIdentityWhenAligned) {
    const Quat q = eulerToQuat(0.3f, -0.2f, 1.1f);
    const Quat e = quatError(q, q);
    EXPECT_NEAR(e.w(), 1.0f, 1e-6f);
    EXPECT_LT(e.vec().norm(), 1e-6f);
}

TEST(Quaternion, ErrorIsAntipodalSafe) {
    const Quat q = eulerToQuat(0.3f, -0.2f, 1.1f);
    Quat neg = q;
    neg.coeffs() = -neg.coeffs();
    const Quat e = quatError(q, neg);
    EXPECT_NEAR(e.w(), 1.0f, 1e-6f);
    EXPECT_LT(e.vec().norm(), 1e-6f);
    // Non-trivial error, either sign of either input: the same, w ≥ 0 result.
    const Quat qb = q * axisAngle(Vec3(1, 2, 3), 0.4f);
    Quat qb_neg = qb;
    qb_neg.coeffs() = -qb_neg.coeffs();
    const Quat e1 = quatError(q, qb), e2 = quatError(q, qb_neg), e3 = quatError(neg, qb);
    EXPECT_GE(e1.w(), 0.0f);
    EXPECT_LT((e1.coeffs() - e2.coeffs()).norm(), 1e-6f);
    EXPECT_LT((e1.coeffs() - e3.coeffs()).norm(), 1e-6f);
}

TEST(Quaternion, ErrorIsTheBodyToDesiredRotation) {
    // q_b = q_d ⊗ δ: the body is rotated by δ (in its own frame) away from D, so q̃ = δ.
    const Quat q_d = eulerToQuat(0.1f, 0.5f, -2.0f);
    const Quat delta = axisAngle(Vec3(0.2f, -1.0f, 0.4f), 0.7f);
    const Quat e = quatError(q_d, q_d * delta);
    EXPECT_LT(angleBetween(e, delta), 1e-5f);
}

TEST(Quaternion, EulerRoundTrip) {
    for (float r : {-2.5f, -0.4f, 0.0f, 0.9f, 3.0f}) {
        for (float p : {-1.4f, -0.3f, 0.0f, 0.7f, 1.4f}) {
            for (float y : {-3.0f, -1.0f, 0.2f, 2.9f}) {
                const Vec3 e = quatToEuler(eulerToQuat(r, p, y));
                EXPECT_NEAR(e.x(), r, 1e-4f);
                EXPECT_NEAR(e.y(), p, 1e-4f);
                EXPECT_NEAR(e.z(), y, 1e-4f);
            }
        }
    }
}

TEST(Quaternion, EulerMatchesZyxComposition) {
    const float r = 0.3f, p = -0.6f, y = 1.7f;
    const Quat expected =
        axisAngle(Vec3::UnitZ(), y) * axisAngle(Vec3::UnitY(), p) * axisAngle(Vec3::UnitX(), r);
    EXPECT_LT(angleBetween(eulerToQuat(r, p, y), expected), 1e-5f);
}

TEST(Quaternion, YawQuaternionRotatesAboutWorldZ) {
    const Quat q = quatFromYaw(0.8f);
    const Vec3 x = q * Vec3::UnitX();
    EXPECT_NEAR(x.x(), std::cos(0.8f), 1e-6f);
    EXPECT_NEAR(x.y(), std::sin(0.8f), 1e-6f);
    EXPECT_NEAR(x.z(), 0.0f, 1e-6f);
    EXPECT_NEAR(quatToEuler(q).z(), 0.8f, 1e-6f);
}

TEST(Quaternion, TiltAngle) {
    EXPECT_NEAR(tiltAngle_rad(quatFromYaw(2.0f)), 0.0f, 1e-6f);
    EXPECT_NEAR(tiltAngle_rad(eulerToQuat(0.4f, 0.0f, 1.0f)), 0.4f, 1e-5f);
    EXPECT_NEAR(tiltAngle_rad(eulerToQuat(0.0f, -0.3f, -2.0f)), 0.3f, 1e-5f);
    EXPECT_NEAR(tiltAngle_rad(axisAngle(Vec3(1, 1, 0), 2.6f)), 2.6f, 1e-5f);
    EXPECT_NEAR(tiltAngle_rad(axisAngle(Vec3(1, 0, 0), kPi)), kPi, 1e-5f);
    EXPECT_NEAR(tiltAngle_rad(axisAngle(Vec3(0, 1, 0), 1e-4f)), 1e-4f, 1e-7f);
}

TEST(Quaternion, IntegrateConstantBodyRateMatchesClosedForm) {
    const Quat q0 = eulerToQuat(0.2f, 0.1f, -0.5f);
    const Vec3 w(1.0f, -2.0f, 0.5f);
    Quat q = q0;
    const int n = 1000;
    const float dt = 0.001f;
    for (int i = 0; i < n; ++i) {
        q = integrateBodyRate(q, w, dt);
    }
    const Quat expected = q0 * axisAngle(w, w.norm() * n * dt);
    EXPECT_LT(angleBetween(q, expected), 1e-4f);
    EXPECT_NEAR(q.norm(), 1.0f, 1e-6f);
    // zero rate is a no-op
    EXPECT_LT(angleBetween(integrateBodyRate(q0, Vec3::Zero(), 0.01f), q0), 1e-6f);
}

TEST(Quaternion, RotationVectorInvertsExpMap) {
    const Vec3 rv(0.3f, -1.2f, 0.8f);
    const Quat q = integrateBodyRate(Quat::Identity(), rv, 1.0f);
    EXPECT_LT((quatToRotationVector(q) - rv).norm(), 1e-5f);
    Quat neg = q;
    neg.coeffs() = -neg.coeffs();
    EXPECT_LT((quatToRotationVector(neg) - rv).norm(), 1e-5f);
}

TEST(Quaternion, WrapAngle) {
    EXPECT_NEAR(wrapAngle_rad(3.0f * kPi / 2.0f), -kPi / 2.0f, 1e-5f);
    EXPECT_NEAR(wrapAngle_rad(-3.0f * kPi / 2.0f), kPi / 2.0f, 1e-5f);
    EXPECT_NEAR(wrapAngle_rad(0.3f), 0.3f, 1e-6f);
    EXPECT_NEAR(wrapAngle_rad(0.3f + 4.0f * kPi), 0.3f, 1e-5f);
}

}  // namespace
}  // namespace ns
