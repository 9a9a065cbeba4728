#include "core/calib/marker_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/math/quaternion.hpp"

namespace ns {
namespace {

Quat horizontalAxis(float angle_deg, float azimuth_deg) {
    const float az = degToRad(azimuth_deg);
    return Quat(Eigen::AngleAxisf(degToRad(angle_deg), Vec3(std::cos(az), std::sin(az), 0.0f)));
}

float angleBetween_deg(const Quat& a, const Quat& b) {
    return radToDeg(quatToRotationVector(a.conjugate() * b).norm());
}

TEST(MarkerCalibration, ComposesBodyFixedCorrection) {
    // q_bv = q_mv * q_bm: a body vector goes to marker coordinates, then into the mocap frame.
    const Quat q_bm = horizontalAxis(2.0f, 10.0f);
    const Quat q_bv = eulerToQuat(0.1f, -0.2f, 1.3f);
    const Quat q_mv = q_bv * q_bm.conjugate();
    EXPECT_LT(quatToRotationVector(applyMarkerCalibration(q_mv, q_bm).conjugate() * q_bv).norm(),
              1e-5f);
}

TEST(MarkerCalibration, IdentityCalibrationIsTheMarkerAttitude) {
    const Quat q_mv = eulerToQuat(0.3f, 0.2f, -0.4f);
    EXPECT_TRUE(applyMarkerCalibration(q_mv, Quat::Identity()).isApprox(q_mv));
}

TEST(RotationMatcher, RecoversARotationFromNoiseFreePairs) {
    const Quat truth = Quat(Eigen::AngleAxisf(0.7f, Vec3(1.0f, -2.0f, 0.5f).normalized()));
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0.0f, 1.0f);
    RotationMatcher m;
    for (int i = 0; i < 30; ++i) {
        const Vec3 r(n(rng), n(rng), n(rng));
        m.add(r, truth * r);
    }
    const RotationFit f = m.solve();
    EXPECT_EQ(f.pairs, 30);
    EXPECT_LT(angleBetween_deg(f.q, truth), 0.01f);  // b = q · r, not its inverse
    EXPECT_LT(f.residual_rad, 1e-3f);
    EXPECT_GT(f.excitation, 0.4f);
    EXPECT_GT(f.eigen_gap, 0.5f);
}

TEST(RotationMatcher, OneAxisOfMotionLeavesTheRotationAboutItUndetermined) {
    // Pairs all along body z: the fit knows where z goes but not the turn about it.
    const Quat truth = horizontalAxis(2.0f, 40.0f);
    std::mt19937 rng(5);
    std::normal_distribution<float> noise(0.0f, 0.002f);
    RotationMatcher m;
    for (int i = 0; i < 200; ++i) {
        const Vec3 r = Vec3(0.0f, 0.0f, (i % 2 ? 0.3f : -0.3f));
        m.add(r, truth * r + Vec3(noise(rng), noise(rng), noise(rng)));
    }
    const RotationFit f = m.solve();
    EXPECT_LT(f.excitation, 1e-3f);
    EXPECT_GT(f.sigma_rad.z(), degToRad(10.0f));
    EXPECT_LT(f.sigma_rad.x(), degToRad(0.1f));
    // The z axis itself is mapped right.
    EXPECT_LT(
        radToDeg(std::acos(std::fmin(1.0f, (f.q * Vec3::UnitZ()).dot(truth * Vec3::UnitZ())))),
        0.05f);
}

// A simulated calibration: the body turns and tilts; the mocap reports q_mv = q_bv q_bm⁻¹ with
// 0.1° noise per frame at 100 Hz; the gyro reports body rates with a bias and noise.
struct Simulated {
    MarkerCalibrationResult result;
    Quat q_bm;
};

Simulated simulate(const Quat& q_bm, unsigned seed, bool tilts, float mocap_noise_deg = 0.1f) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> n01(0.0f, 1.0f);
    const Vec3 bias(0.01f, -0.015f, 0.008f);
    const float dt = 0.01f;
    auto mocap = [&](const Quat& q_bv) {
        const Vec3 e = degToRad(mocap_noise_deg) * Vec3(n01(rng), n01(rng), n01(rng));
        return (q_bv * q_bm.conjugate() * Quat(Eigen::AngleAxisf(e.norm(), e.normalized())))
            .normalized();
    };
    MarkerCalibration cal;
    Quat q_bv = quatFromYaw(0.3f);
    for (int i = 0; i < 300; ++i) {  // 3 s still on a floor
        const Vec3 up_body = q_bv.conjugate() * Vec3::UnitZ();
        cal.addStill(kGravity_m_s2 * up_body + 0.02f * Vec3(n01(rng), n01(rng), n01(rng)),
                     bias + 0.003f * Vec3(n01(rng), n01(rng), n01(rng)), mocap(q_bv));
    }
    const Vec3 bias_est = cal.gyroBias_rad_s();
    // 12 s of motion: yaw turns at 1 rad/s with roll/pitch oscillations of ±8°.
    Quat q_start = q_bv;
    Quat q_mv_start = mocap(q_bv);
    Vec3 integrated = Vec3::Zero();
    Quat body_increment = Quat::Identity();
    for (int i = 1; i <= 1200; ++i) {
        const float t = static_cast<float>(i) * dt;
        Vec3 w(0.0f, 0.0f, std::sin(0.5f * t) > 0.0f ? 1.0f : -1.0f);
        if (tilts) {
            w.x() += 0.8f * std::cos(2.1f * t);
            w.y() += 0.8f * std::sin(1.7f * t);
        }
        const Vec3 gyro = w + bias + 0.003f * Vec3(n01(rng), n01(rng), n01(rng));
        q_bv = integrateBodyRate(q_bv, w, dt);
        body_increment = integrateBodyRate(body_increment, gyro - bias_est, dt);
        if (i % 20 == 0) {  // 0.2 s windows
            integrated = quatToRotationVector(body_increment);
            const Quat q_mv_end = mocap(q_bv);
            cal.addRotation(integrated, q_mv_start, q_mv_end);
            q_mv_start = q_mv_end;
            body_increment = Quat::Identity();
            q_start = q_bv;
        }
    }
    return {cal.estimate(), q_bm};
}

TEST(MarkerCalibration, RecoversATwoDegreeMisalignmentIncludingYawWithinATenthOfADegree) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const Vec3 axis = Vec3(0.6f, -0.5f, 0.62f).normalized();  // roll, pitch and yaw
        const Quat q_bm(Eigen::AngleAxisf(degToRad(2.0f), axis));
        const Simulated s = simulate(q_bm, seed, true);
        const float err = angleBetween_deg(s.result.q_bm, q_bm);
        EXPECT_LT(err, 0.1f) << "seed " << seed;
        EXPECT_TRUE(s.result.valid) << "seed " << seed;
        // The stated confidence is honest: the error within 4σ of the worst axis.
        EXPECT_LT(degToRad(err), 4.0f * s.result.fit.worstSigma_rad() + degToRad(0.01f));
        EXPECT_LT(radToDeg(s.result.fit.worstSigma_rad()), 0.15f);
        EXPECT_LT((s.result.gyro_bias_rad_s - Vec3(0.01f, -0.015f, 0.008f)).norm(), 1e-3f);
        // The gravity cross-check sees the same tilt (no accelerometer bias in this data).
        EXPECT_LT(radToDeg(s.result.gravity_disagreement_rad), 0.1f);
    }
}

TEST(MarkerCalibration, YawTurnsAloneFixRollPitchButNotYaw) {
    const Quat q_bm(Eigen::AngleAxisf(degToRad(2.0f), Vec3(0.3f, 0.8f, 0.5f).normalized()));
    const Simulated s = simulate(q_bm, 7, false);
    EXPECT_FALSE(s.result.valid);
    EXPECT_GT(s.result.fit.sigma_rad.z(), degToRad(1.0f));
    const float z_err_deg = radToDeg(
        std::acos(std::fmin(1.0f, (s.result.q_bm * Vec3::UnitZ()).dot(q_bm * Vec3::UnitZ()))));
    EXPECT_LT(z_err_deg, 0.1f);
}

TEST(MarkerCalibration, ResidualGrowsWithMocapNoise) {
    const Quat q_bm = horizontalAxis(2.0f, 120.0f);
    const Simulated quiet = simulate(q_bm, 11, true, 0.02f);
    const Simulated noisy = simulate(q_bm, 11, true, 0.5f);
    EXPECT_GT(noisy.result.fit.residual_rad, 3.0f * quiet.result.fit.residual_rad);
    EXPECT_GT(noisy.result.fit.worstSigma_rad(), 3.0f * quiet.result.fit.worstSigma_rad());
}

TEST(MarkerCalibration, RejectsMovingStillSamplesAndOutOfRangeIncrements) {
    MarkerCalibration cal;
    EXPECT_FALSE(cal.addStill(Vec3(0, 0, 12.0f), Vec3::Zero(), Quat::Identity()));
    EXPECT_FALSE(cal.addStill(Vec3(0, 0, kGravity_m_s2), Vec3(0.5f, 0, 0), Quat::Identity()));
    EXPECT_FALSE(cal.addStill(Vec3(0, 0, kGravity_m_s2), Vec3::Zero(), Quat(0, 0, 0, 0)));
    EXPECT_TRUE(cal.addStill(Vec3(0, 0, kGravity_m_s2), Vec3::Zero(), Quat::Identity()));
    EXPECT_FALSE(cal.addRotation(Vec3(0.001f, 0, 0), Quat::Identity(), Quat::Identity()));
    EXPECT_FALSE(cal.addRotation(Vec3(2.0f, 0, 0), Quat::Identity(), Quat::Identity()));
    EXPECT_FALSE(cal.estimate().valid);
    EXPECT_EQ(cal.stillSamples(), 1);
}

}  // namespace
}  // namespace ns
