#include "core/control/thrust_to_attitude.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/math/quaternion.hpp"

namespace ns {
namespace {

// Twist of q about body z (swing–twist decomposition q = swing ⊗ twist, twist about z).
float twistAboutBodyZ(const Quat& q) {
    return 2.0f * std::atan2(q.z(), q.w());
}

TEST(ThrustToAttitude, BodyZIsAlongForceAndThrustIsItsNorm) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> xy(-0.4f, 0.4f), z(-0.6f, 0.6f), yaw(-3.1f, 3.1f);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 f(xy(rng), xy(rng), z(rng));
        const float psi = yaw(rng);
        const ThrustAttitude ta = thrustToAttitude(f, psi);
        ASSERT_NEAR(ta.thrust_N, f.norm(), 1e-6f);
        ASSERT_NEAR(ta.q_di.norm(), 1.0f, 1e-5f);
        const Vec3 body_z = ta.q_di * Vec3::UnitZ();
        ASSERT_LT((body_z * ta.thrust_N - f).norm(), 1e-5f);  // R(q_di) [0 0 T] = f
    }
}

TEST(ThrustToAttitude, YawIsPreserved) {
    for (float psi : {-2.5f, -0.3f, 0.0f, 1.0f, 3.0f}) {
        // Vertical force: the attitude is the pure yaw.
        const ThrustAttitude level = thrustToAttitude(Vec3(0, 0, 0.32f), psi);
        EXPECT_NEAR(quatToEuler(level.q_di).z(), psi, 1e-5f);
        EXPECT_NEAR(tiltAngle_rad(level.q_di), 0.0f, 1e-6f);
        // Tilted: q_f carries no twist about z, so the body-z twist of q_di is exactly ψ.
        const ThrustAttitude tilted = thrustToAttitude(Vec3(0.2f, -0.1f, 0.3f), psi);
        EXPECT_NEAR(wrapAngle_rad(twistAboutBodyZ(tilted.q_di) - psi), 0.0f, 1e-5f);
    }
}

TEST(ThrustToAttitude, ForwardForcePitchesNoseDownWithoutRoll) {
    const ThrustAttitude ta = thrustToAttitude(Vec3(0.1f, 0.0f, 0.3f), 0.0f);
    const Vec3 e = quatToEuler(ta.q_di);
    EXPECT_NEAR(e.x(), 0.0f, 1e-6f);
    EXPECT_NEAR(e.y(), std::atan2(0.1f, 0.3f), 1e-5f);  // +pitch about +y tilts thrust to +x
    EXPECT_NEAR(e.z(), 0.0f, 1e-6f);
}

TEST(ThrustToAttitude, DegenerateForces) {
    const ThrustAttitude zero = thrustToAttitude(Vec3::Zero(), 0.7f);
    EXPECT_EQ(zero.thrust_N, 0.0f);
    EXPECT_TRUE(zero.q_di.coeffs().allFinite());
    EXPECT_NEAR(zero.q_di.angularDistance(quatFromYaw(0.7f)), 0.0f, 1e-6f);

    const ThrustAttitude down = thrustToAttitude(Vec3(0, 0, -0.2f), 0.7f);
    EXPECT_TRUE(down.q_di.coeffs().allFinite());
    EXPECT_NEAR(down.thrust_N, 0.2f, 1e-7f);
    EXPECT_LT((down.q_di * Vec3::UnitZ() + Vec3::UnitZ()).norm(), 1e-5f);

    const ThrustAttitude almost = thrustToAttitude(Vec3(1e-7f, -2e-7f, -0.2f), 0.0f);
    EXPECT_TRUE(almost.q_di.coeffs().allFinite());
    EXPECT_LT((almost.q_di * Vec3::UnitZ() + Vec3::UnitZ()).norm(), 1e-4f);
}

}  // namespace
}  // namespace ns
