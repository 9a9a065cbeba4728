#include "core/control/quaternion_prefilter.hpp"

#include <gtest/gtest.h>

#include "core/math/quaternion.hpp"

namespace ns {
namespace {

struct StepStats {
    float final_error_rad;
    float min_progress_rad;  // most negative signed remaining error: < 0 means overshoot
};

StepStats runStep(QuaternionPrefilter f, float seconds) {
    const Quat q0 = eulerToQuat(0.0f, 0.0f, 0.5f);
    const Vec3 axis = Vec3(1.0f, -0.5f, 0.3f).normalized();
    const Quat target = q0 * Quat(Eigen::AngleAxisf(0.6f, axis));
    f.reset(q0);
    const float dt = 0.002f;
    StepStats s{0.0f, 1.0f};
    for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
        f.step(dt, target);
        // Remaining rotation from q_df to the target, projected on the step axis.
        const Vec3 rem = quatToRotationVector(f.q_df.conjugate() * target);
        s.min_progress_rad = std::min(s.min_progress_rad, rem.dot(axis));
    }
    s.final_error_rad = f.q_df.angularDistance(target);
    return s;
}

TEST(QuaternionPrefilter, PaperGainsConvergeToStepWithoutOvershoot) {
    QuaternionPrefilter f;  // stiffness = damping = 36 (the paper's α)
    const StepStats s = runStep(f, 12.0f);
    EXPECT_LT(s.final_error_rad, 1e-3f);
    EXPECT_GT(s.min_progress_rad, -1e-4f);
}

TEST(QuaternionPrefilter, PaperGainsHaveTheSlowPole) {
    // Documented consequence of α = 36 for both gains: a pole at ≈ −1.03 rad/s, so after 1 s
    // about e^{-1} of the step remains.
    QuaternionPrefilter f;
    const StepStats s = runStep(f, 1.0f);
    EXPECT_GT(s.final_error_rad, 0.25f * 0.6f);
    EXPECT_LT(s.final_error_rad, 0.45f * 0.6f);
}

TEST(QuaternionPrefilter, CriticallyDampedGainsConvergeFastWithoutOvershoot) {
    QuaternionPrefilter f;
    const float wn = 20.0f;
    f.config.stiffness = wn * wn;
    f.config.damping = 2.0f * wn;
    const StepStats s = runStep(f, 0.6f);  // 12 time constants
    EXPECT_LT(s.final_error_rad, 1e-3f);
    EXPECT_GT(s.min_progress_rad, -1e-4f);
}

TEST(QuaternionPrefilter, UnderdampedGainsDoOvershoot) {
    // The overshoot check above can fail: with ζ = 0.2 it must.
    QuaternionPrefilter f;
    f.config.stiffness = 400.0f;
    f.config.damping = 8.0f;
    const StepStats s = runStep(f, 2.0f);
    EXPECT_LT(s.min_progress_rad, -0.05f);
}

TEST(QuaternionPrefilter, OmegaIsTheDerivativeOfQ) {
    QuaternionPrefilter f;
    f.config.stiffness = 400.0f;
    f.config.damping = 40.0f;
    f.reset(Quat::Identity());
    const float dt = 0.002f;
    float max_err = 0.0f, max_rate = 0.0f;
    for (int i = 0; i < 500; ++i) {
        // A moving target: yaw ramp plus a roll oscillation.
        const float t = i * dt;
        const Quat target = eulerToQuat(0.4f * std::sin(6.0f * t), 0.2f, 1.5f * t);
        const Quat before = f.q_df;
        f.step(dt, target);
        const Vec3 rate_fd = quatToRotationVector(before.conjugate() * f.q_df) / dt;
        max_err = std::max(max_err, (rate_fd - f.omega_df).norm());
        max_rate = std::max(max_rate, f.omega_df.norm());
    }
    EXPECT_GT(max_rate, 1.0f);  // the check is not vacuous
    EXPECT_LT(max_err, 1e-3f * max_rate);
}

TEST(QuaternionPrefilter, FollowsConstantRateTargetWithRateFeedForward) {
    QuaternionPrefilter f;
    f.config.stiffness = 400.0f;
    f.config.damping = 40.0f;
    f.reset(Quat::Identity());
    const float dt = 0.002f, rate = 1.0f;
    for (int i = 0; i < 1000; ++i) {
        f.step(dt, quatFromYaw(rate * (i + 1) * dt));
    }
    EXPECT_NEAR(f.omega_df.z(), rate, 1e-3f);
    EXPECT_LT(std::abs(f.omega_df.x()) + std::abs(f.omega_df.y()), 1e-4f);
}

}  // namespace
}  // namespace ns
