// The marker calibration's batch fit on synthetic data with a known truth: q_bm, the lag and the
// gyro bias are recovered, the stated σ covers the real error, mocap glitches are dropped, a
// motion without tilts says so in its yaw σ, and too little data is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "app/station/calibration_marker_fit.hpp"

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Quaterniond rotation(const Vector3d& v) {
    const double a = v.norm();
    return a < 1e-15 ? Quaterniond::Identity() : Quaterniond(Eigen::AngleAxisd(a, v / a));
}

double angleDeg(const Quaterniond& a, const Quaterniond& b) {
    return Eigen::AngleAxisd(a.conjugate() * b).angle() * 180.0 / M_PI;
}

struct Synthetic {
    std::vector<ns::station::MarkerFitImu> imu;
    std::vector<ns::station::MarkerFitPose> poses;
};

// 40 s of body rates (tilting about x and y if `tilt`, turning about z), integrated at 1 kHz;
// gyro at 100 Hz with bias and white noise, mocap at 100 Hz `lag_s` late with 0.1° noise per
// axis, 2 % of the frames lost and a fraction `glitches` of them far off.
Synthetic makeData(const Quaterniond& q_bm, const Vector3d& bias, double lag_s, bool tilt,
                   unsigned seed, double glitches = 0.0) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double gyro_sigma = 3e-3;                 // rad/s per sample
    const double mocap_sigma = 0.1 * M_PI / 180.0;  // rad per axis
    auto rate = [tilt](double t) {
        const double a = tilt ? 1.0 : 0.0;
        return Vector3d(a * std::sin(4.0 * t), a * std::sin(3.3 * t + 1.0),
                        0.8 * std::sin(0.5 * t));
    };
    Synthetic d;
    Quaterniond q_bv = Quaterniond::Identity();
    const double dt = 0.001;
    for (int k = 0; k <= 40000; ++k) {
        const double t = k * dt;
        if (k % 10 == 0) {
            const Vector3d noise(n01(rng), n01(rng), n01(rng));
            d.imu.push_back({t, rate(t) + bias + gyro_sigma * noise});
            if (u01(rng) > 0.02) {
                const Vector3d m(n01(rng), n01(rng), n01(rng));
                // A glitch: the frame 10–30° off (a marker swapped for a moment).
                const double s = u01(rng) < glitches ? (10.0 + 20.0 * u01(rng)) * M_PI / 180.0 /
                                                           std::max(1e-9, m.norm())
                                                     : mocap_sigma;
                const Quaterniond q_mv = q_bv * q_bm.conjugate() * rotation(s * m);
                d.poses.push_back({t + lag_s, q_mv.normalized()});
            }
        }
        q_bv = (q_bv * rotation(rate(t + 0.5 * dt) * dt)).normalized();
    }
    return d;
}

const Quaterniond kTruth = [] {
    const Quaterniond tiltq(Eigen::AngleAxisd(2.0 * M_PI / 180.0, Vector3d(1, 1, 0).normalized()));
    return tiltq * Quaterniond(Eigen::AngleAxisd(1.5 * M_PI / 180.0, Vector3d::UnitZ()));
}();

}  // namespace

TEST(MarkerFit, RecoversTheMarkerRotationLagAndBiasWithinTheStatedSigma) {
    const Vector3d bias(0.01, -0.015, 0.005);
    for (unsigned seed : {1u, 2u, 3u}) {
        const Synthetic d = makeData(kTruth, bias, 0.023, true, seed);
        // Start from no q_bm and a bias off by 2 mrad/s, as a still phase might give.
        const ns::station::MarkerFitResult r = ns::station::fitMarkerCalibration(
            d.imu, d.poses, Quaterniond::Identity(), bias + Vector3d(0.002, 0.0, -0.002));
        ASSERT_TRUE(r.ok);
        const double err = angleDeg(r.q_bm, kTruth);
        const double sigma_deg = r.worstSigma_rad() * 180.0 / M_PI;
        EXPECT_LT(err, 0.05) << seed;
        EXPECT_LE(err, 3.0 * sigma_deg) << seed;
        EXPECT_LT(sigma_deg, 0.05) << seed;
        EXPECT_NEAR(r.lag_s, 0.023, 0.001) << seed;
        EXPECT_LT((r.gyro_bias_rad_s - bias).norm(), 5e-4) << seed;
        // The residual is the mocap's noise (0.1° per axis, 0.17° as a vector).
        EXPECT_NEAR(r.residual_rad * 180.0 / M_PI, 0.17, 0.03) << seed;
        EXPECT_GT(r.windows, 10);
    }
}

TEST(MarkerFit, DropsMocapGlitches) {
    const Synthetic d = makeData(kTruth, Vector3d::Zero(), 0.01, true, 6, 0.01);
    const ns::station::MarkerFitResult r = ns::station::fitMarkerCalibration(
        d.imu, d.poses, Quaterniond::Identity(), Vector3d::Zero());
    ASSERT_TRUE(r.ok);
    // About 1 % of 3900 frames.
    EXPECT_GT(r.rejected, 20);
    EXPECT_LT(r.rejected, 60);
    const double err = angleDeg(r.q_bm, kTruth);
    EXPECT_LT(err, 0.05);
    EXPECT_LE(err, 3.0 * r.worstSigma_rad() * 180.0 / M_PI);
}

TEST(MarkerFit, TurnsAloneLeaveTheYawUndeterminedAndSaySo) {
    const Synthetic d = makeData(kTruth, Vector3d::Zero(), 0.01, false, 4);
    const ns::station::MarkerFitResult r = ns::station::fitMarkerCalibration(
        d.imu, d.poses, Quaterniond::Identity(), Vector3d::Zero());
    ASSERT_TRUE(r.ok);
    // Body z (roll and pitch of q_bm) is still found; the yaw's σ is large.
    const Vector3d z_err = (r.q_bm * Vector3d::UnitZ()) - (kTruth * Vector3d::UnitZ());
    EXPECT_LT(z_err.norm() * 180.0 / M_PI, 0.1);
    EXPECT_GT(r.sigma_rad().z() * 180.0 / M_PI, 1.0);
}

TEST(MarkerFit, RefusesTooLittleData) {
    std::vector<ns::station::MarkerFitImu> imu;
    std::vector<ns::station::MarkerFitPose> poses;
    EXPECT_FALSE(
        ns::station::fitMarkerCalibration(imu, poses, Quaterniond::Identity(), Vector3d::Zero())
            .ok);
    const Synthetic d = makeData(kTruth, Vector3d::Zero(), 0.0, true, 5);
    // Half a second of it: fewer frames than one window needs.
    const std::vector<ns::station::MarkerFitImu> few(d.imu.begin(), d.imu.begin() + 50);
    EXPECT_FALSE(
        ns::station::fitMarkerCalibration(few, d.poses, Quaterniond::Identity(), Vector3d::Zero())
            .ok);
}
