#include "core/calib/frame_alignment.hpp"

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

// The world: I_V tilted by q_vg (v_G = q_vg v_V). A vehicle rests on a floor that is level in
// G at `yaw`; its accelerometer has a bias, its q_bm estimate is off by `marker_err`.
struct Rig {
    Quat q_vg = horizontalAxis(0.5f, 30.0f);
    std::mt19937 rng{1};
    std::normal_distribution<float> n01{0.0f, 1.0f};
    float accel_noise = 0.02f;

    void rest(FrameAlignment& fa, int slot, float yaw_deg, const Vec3& bias, const Quat& marker_err,
              int samples = 200) {
        const Quat q_bg = quatFromYaw(degToRad(yaw_deg)) * horizontalAxis(0.3f, 10.0f * slot);
        // What the mocap (through the station's q_bm, off by marker_err) says about the body.
        const Quat q_bv_seen = q_vg.conjugate() * q_bg * marker_err;
        for (int i = 0; i < samples; ++i) {
            const Vec3 f = kGravity_m_s2 * (q_bg.conjugate() * Vec3::UnitZ()) + bias +
                           accel_noise * Vec3(n01(rng), n01(rng), n01(rng));
            ASSERT_TRUE(fa.addSample(slot, f, q_bv_seen));
        }
    }
    float tiltError_deg(const FrameAlignmentResult& r) const {
        return radToDeg(quatToRotationVector(r.q_correction.conjugate() * q_vg).norm());
    }
};

TEST(FrameAlignment, SeparatesFrameTiltFromBodyFixedTermsWithTwoHeadings) {
    Rig rig;
    FrameAlignment fa;
    const Vec3 bias1(0.05f, -0.04f, 0.03f), bias2(-0.03f, 0.05f, -0.02f);
    const Quat err1 = horizontalAxis(0.3f, 70.0f), err2 = Quat::Identity();
    rig.rest(fa, 0, 10.0f, bias1, err1);
    rig.rest(fa, 0, 190.0f, bias1, err1);
    rig.rest(fa, 3, -40.0f, bias2, err2);
    rig.rest(fa, 3, 50.0f, bias2, err2);
    const FrameAlignmentResult r = fa.estimate();
    EXPECT_EQ(r.vehicles, 2);
    EXPECT_EQ(r.samples, 800);
    EXPECT_TRUE(r.valid);
    EXPECT_NEAR(radToDeg(r.tilt_rad), 0.5f, 0.02f);
    EXPECT_LT(rig.tiltError_deg(r), 0.02f);
    EXPECT_GT(r.observability, 0.4f);
    EXPECT_LT(radToDeg(r.worstSigma_rad()), 0.01f);
    // Vehicle 3 has a perfect q_bm: its body term is its accelerometer bias (horizontally).
    EXPECT_LT((fa.bodyTerm_m_s2(3) - bias2).head<2>().norm(), 0.005f);
    // The correction carries no yaw: its axis is horizontal.
    EXPECT_LT(std::fabs(quatToRotationVector(r.q_correction).z()), 1e-6f);
}

TEST(FrameAlignment, NaiveAveragingWouldBeOffByTheBias) {
    // One heading per vehicle: unobservable, flagged, and the estimate is not trusted.
    Rig rig;
    FrameAlignment fa;
    rig.rest(fa, 0, 0.0f, Vec3(0.05f, 0.05f, 0.0f), Quat::Identity());
    rig.rest(fa, 1, 0.0f, Vec3(0.05f, 0.05f, 0.0f), Quat::Identity());
    const FrameAlignmentResult r = fa.estimate();
    EXPECT_LT(r.observability, 1e-3f);
    EXPECT_FALSE(r.valid);
}

TEST(FrameAlignment, ObservabilityFollowsTheHeadingSpread) {
    Rig rig;
    rig.accel_noise = 0.0f;
    FrameAlignment a, b;
    rig.rest(a, 0, 0.0f, Vec3::Zero(), Quat::Identity());
    rig.rest(a, 0, 180.0f, Vec3::Zero(), Quat::Identity());
    rig.rest(b, 0, 0.0f, Vec3::Zero(), Quat::Identity());
    rig.rest(b, 0, 90.0f, Vec3::Zero(), Quat::Identity());
    EXPECT_NEAR(a.estimate().observability, 1.0f, 0.02f);
    EXPECT_NEAR(b.estimate().observability, 0.5f, 0.02f);
    EXPECT_LT(rig.tiltError_deg(b.estimate()), 0.01f);
}

TEST(FrameAlignment, RejectsMovingSamplesAndBadSlots) {
    FrameAlignment fa;
    EXPECT_FALSE(fa.addSample(0, Vec3(0, 0, 12.0f), Quat::Identity()));
    EXPECT_FALSE(fa.addSample(-1, Vec3(0, 0, kGravity_m_s2), Quat::Identity()));
    EXPECT_FALSE(
        fa.addSample(FrameAlignment::kMaxVehicles, Vec3(0, 0, kGravity_m_s2), Quat::Identity()));
    EXPECT_FALSE(fa.addSample(0, Vec3(0, 0, NAN), Quat::Identity()));
    const FrameAlignmentResult r = fa.estimate();
    EXPECT_EQ(r.samples, 0);
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(r.q_correction.isApprox(Quat::Identity()));
}

}  // namespace
}  // namespace ns
