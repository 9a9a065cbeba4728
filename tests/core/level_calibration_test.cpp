#include "core/calib/level_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/calib/marker_calibration.hpp"
#include "core/math/quaternion.hpp"

namespace ns {
namespace {

float angleDeg(const Vec3& a, const Vec3& b) {
    return radToDeg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

Quat horizontalAxis(float angle_deg, float azimuth_deg) {
    const float az = degToRad(azimuth_deg);
    return Quat(Eigen::AngleAxisf(degToRad(angle_deg), Vec3(std::cos(az), std::sin(az), 0.0f)));
}

// A vehicle at rest on a level floor with heading yaw, seen by a mocap frame tilted against
// gravity (q_vg: I_V → G) through markers misaligned from the body (q_bm: B → M coordinates).
struct Bench {
    Quat q_bg;  // body → gravity frame (truth)
    Quat q_vg;
    Quat q_bm_true;
    float accel_noise = 0.02f;  // m/s² per sample
    float mocap_noise_rad = degToRad(0.2f);
    std::mt19937 rng{11};
    std::normal_distribution<float> n{0.0f, 1.0f};

    Bench(float yaw_deg, float tilt_deg, float misalign_deg)
        : q_bg(quatFromYaw(degToRad(yaw_deg))),
          q_vg(horizontalAxis(tilt_deg, 30.0f)),
          q_bm_true(horizontalAxis(misalign_deg, -70.0f)) {}

    Vec3 noise(float s) { return s * Vec3(n(rng), n(rng), n(rng)); }
    Vec3 accel() { return q_bg.conjugate() * Vec3(0.0f, 0.0f, kGravity_m_s2) + noise(accel_noise); }
    Quat q_bv() const { return q_vg.conjugate() * q_bg; }
    Quat mocap() {
        const Quat q_mv = q_bv() * q_bm_true.conjugate();
        return integrateBodyRate(q_mv, noise(mocap_noise_rad), 1.0f);
    }
    // The angle between the estimated body "up" and the true one: what tilts the thrust.
    float tiltErrorDeg(const Quat& q_bv_est) const {
        return angleDeg(q_bv_est.conjugate() * Vec3::UnitZ(), q_bg.conjugate() * Vec3::UnitZ());
    }
};

TEST(LevelCalibration, RecoversMisalignmentPlusFrameTilt) {
    for (float yaw : {0.0f, 75.0f, -160.0f}) {
        Bench bench(yaw, 0.5f, 2.0f);
        LevelCalibration cal;
        while (!cal.done()) {
            ASSERT_TRUE(cal.addSample(bench.accel(), bench.mocap()));
        }
        const Quat q_mv = bench.q_bv() * bench.q_bm_true.conjugate();  // a noise-free pose
        const float before = bench.tiltErrorDeg(q_mv);
        const float after = bench.tiltErrorDeg(applyMarkerCalibration(q_mv, cal.q_bm()));
        EXPECT_GT(before, 1.5f) << "yaw " << yaw;  // 2° and 0.5° at some relative angle
        EXPECT_LT(after, 0.05f) << "yaw " << yaw;
        EXPECT_TRUE(cal.valid());
        EXPECT_NEAR(radToDeg(cal.correctionAngle_rad()), before, 0.05f);
        // Roll/pitch only: the rotation axis lies in the body x–y plane.
        const Vec3 axis = quatToRotationVector(cal.q_bm());
        EXPECT_LT(std::fabs(axis.z()), 1e-3f * axis.norm());
    }
}

TEST(LevelCalibration, ExactAtEveryHeadingForAPureMarkerMisalignment) {
    Bench bench(20.0f, 0.0f, 2.0f);
    LevelCalibration cal;
    while (!cal.done()) {
        cal.addSample(bench.accel(), bench.mocap());
    }
    for (float yaw : {-120.0f, 0.0f, 90.0f, 179.0f}) {
        Bench flown(yaw, 0.0f, 2.0f);
        const Quat q_mv = flown.q_bv() * flown.q_bm_true.conjugate();
        EXPECT_LT(flown.tiltErrorDeg(applyMarkerCalibration(q_mv, cal.q_bm())), 0.05f) << yaw;
    }
}

TEST(LevelCalibration, ProgressAndRejectionOfMotion) {
    Bench bench(0.0f, 0.5f, 2.0f);
    LevelCalibration cal;
    cal.config.samples_required = 100;
    EXPECT_FLOAT_EQ(cal.progress(), 0.0f);
    EXPECT_TRUE(cal.q_bm().isApprox(Quat::Identity()));
    for (int i = 0; i < 50; ++i) {
        cal.addSample(bench.accel(), bench.mocap());
    }
    EXPECT_NEAR(cal.progress(), 0.5f, 1e-6f);
    EXPECT_FALSE(cal.done());
    // Picked up (accelerating) or turning: rejected, not averaged.
    EXPECT_FALSE(cal.addSample(Vec3(0.0f, 4.0f, 9.81f), bench.mocap()));
    ImuSample turning;
    turning.accel_m_s2 = bench.accel();
    turning.gyro_rad_s = Vec3(0.0f, 0.0f, 0.5f);
    EXPECT_FALSE(cal.addSample(turning, bench.mocap()));
    ImuSample still;
    still.accel_m_s2 = bench.accel();
    EXPECT_TRUE(cal.addSample(still, bench.mocap()));
    EXPECT_EQ(cal.sampleCount(), 51);
    EXPECT_EQ(cal.rejectedCount(), 2);
    for (int i = 0; i < 60; ++i) {
        cal.addSample(bench.accel(), bench.mocap());
    }
    EXPECT_TRUE(cal.done());
    EXPECT_FLOAT_EQ(cal.progress(), 1.0f);
    cal.reset();
    EXPECT_EQ(cal.sampleCount(), 0);
}

TEST(LevelCalibration, ResidualReportsNoiseAndMovement) {
    Bench quiet(0.0f, 0.5f, 2.0f);
    LevelCalibration cal;
    while (!cal.done()) {
        cal.addSample(quiet.accel(), quiet.mocap());
    }
    // Per-sample noise: 0.02 m/s² on g is 0.16° rms over two axes; mocap 0.2° per axis, 0.28°.
    EXPECT_NEAR(radToDeg(cal.accelSpread_rad()), 0.16f, 0.04f);
    EXPECT_NEAR(radToDeg(cal.mocapSpread_rad()), 0.28f, 0.05f);
    EXPECT_TRUE(cal.valid());

    // The vehicle is nudged to a 3° slope halfway through: the spread shows it.
    Bench moved(0.0f, 0.5f, 2.0f);
    LevelCalibration bad;
    for (int i = 0; i < bad.config.samples_required; ++i) {
        if (i == bad.config.samples_required / 2) {
            moved.q_bg = horizontalAxis(3.0f, 0.0f);
        }
        bad.addSample(moved.accel(), moved.mocap());
    }
    EXPECT_TRUE(bad.done());
    EXPECT_GT(radToDeg(bad.residual_rad()), 1.5f);
    EXPECT_FALSE(bad.valid());
}

}  // namespace
}  // namespace ns
