// IMU and motion-capture models: noise levels, biases, vibration, rate, latency, loss and the
// frame tilt / marker misalignment conventions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/sim/world.hpp"

namespace ns::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

void run(World& w, double seconds) {
    const int ticks = static_cast<int>(std::lround(seconds / 0.001));
    for (int i = 0; i < ticks; ++i) {
        w.advance(0.001);
    }
}

struct Stats {
    double mean = 0.0;
    double std = 0.0;
};

Stats stats(const std::vector<double>& x) {
    Stats s;
    for (double v : x) {
        s.mean += v;
    }
    s.mean /= static_cast<double>(x.size());
    for (double v : x) {
        s.std += (v - s.mean) * (v - s.mean);
    }
    s.std = std::sqrt(s.std / static_cast<double>(x.size() - 1));
    return s;
}

// A hovering vehicle far from everything: exact hover thrust, so the truth stays put.
World hoveringWorld(const WorldParams& p, std::uint64_t seed) {
    World w(p, seed);
    const double hover = p.vehicle.mass_kg * p.world.gravity_m_s2 / 4.0;
    w.resetMotors(hover);
    w.resetState(Vec3d(0.4, -0.3, 1.5), Quatd(Eigen::AngleAxisd(0.3, Vec3d::UnitZ())));
    return w;
}

TEST(WorldImu, GyroNoiseAndBiasMatchTheParameters) {
    WorldParams p;
    p.imu.vibration_m_s2 = 0.0;
    World w(p, 11);
    std::vector<double> gx, gy, az;
    for (int i = 0; i < 20000; ++i) {
        w.advance(0.001);
        const ImuSample s = w.sampleImu();
        gx.push_back(s.gyro_rad_s.x());
        gy.push_back(s.gyro_rad_s.y());
        az.push_back(s.accel_m_s2.z());
    }
    const double gyro_sigma = p.imu.gyro_noise * std::sqrt(p.imu.rate_hz);
    const double accel_sigma = p.imu.accel_noise * std::sqrt(p.imu.rate_hz);
    const Stats sx = stats(gx);
    const Stats sy = stats(gy);
    const Stats sz = stats(az);
    EXPECT_NEAR(sx.std, gyro_sigma, 0.03 * gyro_sigma);
    EXPECT_NEAR(sz.std, accel_sigma, 0.03 * accel_sigma);
    // The mean is the per-seed bias (resting vehicle), within 5 standard errors.
    EXPECT_NEAR(sx.mean, w.gyroBias().x(), 5.0 * gyro_sigma / std::sqrt(20000.0));
    EXPECT_NEAR(sy.mean, w.gyroBias().y(), 5.0 * gyro_sigma / std::sqrt(20000.0));
    EXPECT_NEAR(sz.mean, p.world.gravity_m_s2 + w.accelBias().z(),
                5.0 * accel_sigma / std::sqrt(20000.0));
}

TEST(WorldImu, BiasesAreBoundedConstantPerSeedAndDifferAcrossSeeds) {
    const WorldParams p;
    World a(p, 1);
    World a2(p, 1);
    World b(p, 2);
    EXPECT_EQ(a.gyroBias(), a2.gyroBias());
    EXPECT_EQ(a.accelBias(), a2.accelBias());
    EXPECT_NE(a.gyroBias(), b.gyroBias());
    double largest = 0.0;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        World w(p, seed);
        EXPECT_LE(w.gyroBias().cwiseAbs().maxCoeff(), p.imu.gyro_bias_rad_s);
        EXPECT_LE(w.accelBias().cwiseAbs().maxCoeff(), p.imu.accel_bias);
        largest = std::max(largest, w.gyroBias().cwiseAbs().maxCoeff());
    }
    EXPECT_GT(largest, 0.5 * p.imu.gyro_bias_rad_s);  // the range is actually used
}

TEST(WorldImu, VibrationScalesWithThrustAndIsBandLimited) {
    WorldParams p;
    p.imu.accel_noise = 0.0;
    p.imu.accel_bias = 0.0;
    auto measure = [&](double thrust_fraction, double& lag1_corr) {
        World w(p, 5);
        const double t = thrust_fraction * p.vehicle.mass_kg * p.world.gravity_m_s2 / 4.0;
        w.resetMotors(t);
        w.resetState(Vec3d(0, 0, 1e4), Quatd::Identity());  // plenty of room to fall
        std::vector<double> ax;
        for (int i = 0; i < 20000; ++i) {
            w.advance(0.001);
            ax.push_back(w.sampleImu().accel_m_s2.x());
        }
        const Stats s = stats(ax);
        double c = 0.0;
        for (std::size_t i = 1; i < ax.size(); ++i) {
            c += (ax[i] - s.mean) * (ax[i - 1] - s.mean);
        }
        lag1_corr = c / (static_cast<double>(ax.size() - 1) * s.std * s.std);
        return s.std;
    };
    double corr_full = 0.0;
    double corr_half = 0.0;
    const double full = measure(1.0, corr_full);
    const double half = measure(0.5, corr_half);
    EXPECT_NEAR(full, p.imu.vibration_m_s2, 0.1 * p.imu.vibration_m_s2);
    EXPECT_NEAR(half / full, 0.5, 0.05);
    // Narrow band around 200 Hz at 1 kHz: lag-1 correlation near cos(2π·0.2) ≈ 0.31, far from
    // white noise (0).
    EXPECT_GT(corr_full, 0.2);
    EXPECT_LT(corr_full, 0.45);
}

TEST(WorldImu, FreeFallReadsZeroSpecificForce) {
    WorldParams p;
    p.imu.accel_noise = 0.0;
    p.imu.accel_bias = 0.0;
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(0, 0, 50), Quatd(Eigen::AngleAxisd(0.8, Vec3d(1, 2, 3).normalized())));
    run(w, 0.5);
    EXPECT_LT(w.sampleImu().accel_m_s2.norm(), 1e-6f);
}

TEST(WorldMocap, RateLatencyAndLossMatchTheParameters) {
    const WorldParams p;
    World w = hoveringWorld(p, 21);
    const double seconds = 200.0;
    int delivered = 0;
    double max_age = 0.0;
    double min_age = 1.0;
    double last_capture = -1.0;
    for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
        w.advance(0.001);
        while (auto f = w.pollMocapStamped()) {
            ++delivered;
            const double age = w.time_s() - f->capture_s;
            min_age = std::min(min_age, age);
            max_age = std::max(max_age, age);
            EXPECT_GT(f->capture_s, last_capture);  // in order
            last_capture = f->capture_s;
            EXPECT_NEAR(f->due_s - f->capture_s, p.mocap.latency_s + p.link.latency_s, 1e-12);
        }
    }
    const double frames = seconds * p.mocap.rate_hz;
    EXPECT_NEAR(static_cast<double>(w.mocapFramesCaptured()), frames, 1.0);
    const double loss = 1.0 - delivered / static_cast<double>(w.mocapFramesCaptured());
    const double loss_sigma = std::sqrt(p.link.loss * (1.0 - p.link.loss) / frames);
    EXPECT_NEAR(loss, p.link.loss, 5.0 * loss_sigma);
    // Every frame is delivered, lost, or still in flight (latency × rate of them).
    const auto accounted = static_cast<std::uint64_t>(delivered) + w.mocapFramesLost();
    EXPECT_LE(accounted, w.mocapFramesCaptured());
    EXPECT_GE(accounted + 2, w.mocapFramesCaptured());
    // Delivered on the first tick at or after capture + latency.
    EXPECT_GE(min_age, p.mocap.latency_s + p.link.latency_s - 1e-9);
    EXPECT_LT(max_age, p.mocap.latency_s + p.link.latency_s + 0.001 + 1e-9);
}

TEST(WorldMocap, OtherRatesAndNoLoss) {
    WorldParams p;
    p.mocap.rate_hz = 250.0;
    p.link.loss = 0.0;
    World w = hoveringWorld(p, 3);
    int delivered = 0;
    for (int i = 0; i < 10000; ++i) {
        w.advance(0.001);
        while (w.pollMocap()) {
            ++delivered;
        }
    }
    EXPECT_NEAR(delivered, 2500 - 250.0 * (p.mocap.latency_s + p.link.latency_s), 2.0);
}

TEST(WorldMocap, NoiseHasTheConfiguredStd) {
    WorldParams p;
    p.link.loss = 0.0;
    World w = hoveringWorld(p, 8);
    const TruthState truth = w.truth();  // hover: the truth does not move
    std::vector<double> ex, ez, ax, ay;
    for (int i = 0; i < 100000; ++i) {
        w.advance(0.001);
        if (auto m = w.pollMocap()) {
            ex.push_back(m->position_m.x() - truth.position_v_m.x());
            ez.push_back(m->position_m.z() - truth.position_v_m.z());
            const Quatd err = truth.q_mv.conjugate() * m->attitude_mv.cast<double>();
            const Eigen::AngleAxisd aa(err);
            const Vec3d rv = aa.axis() * aa.angle();
            ax.push_back(rv.x());
            ay.push_back(rv.y());
        }
    }
    ASSERT_GT(ex.size(), 9000u);
    const double sigma = p.mocap.noise_m;
    EXPECT_NEAR(stats(ex).std, sigma, 0.05 * sigma);
    EXPECT_NEAR(stats(ez).std, sigma, 0.05 * sigma);
    EXPECT_NEAR(stats(ex).mean, 0.0, 5.0 * sigma / std::sqrt(ex.size()) + 1e-7);
    const double att_sigma = p.mocap.att_noise_deg * kDeg;
    EXPECT_NEAR(stats(ax).std, att_sigma, 0.06 * att_sigma);
    EXPECT_NEAR(stats(ay).std, att_sigma, 0.06 * att_sigma);
}

TEST(WorldMocap, FrameTiltAndMarkerMisalignmentShowTheConfiguredAngles) {
    WorldParams p;
    p.mocap.noise_m = 0.0;
    p.mocap.att_noise_deg = 0.0;
    p.link.loss = 0.0;
    p.imu.accel_bias = 0.0;  // a 0.05 m/s² bias alone would tilt the reading by 0.3°
    p.imu.accel_noise = 0.0;
    p.imu.vibration_m_s2 = 0.0;
    p.mocap.frame_tilt_deg = 0.7;
    p.marker.misalign_deg = 2.5;
    World w(p, 4);  // resting level on the floor, yaw 0
    const Quatd q_vg = w.trueFrameTilt();
    const Quatd q_bm = w.trueMarkerCalibration();
    EXPECT_NEAR(Eigen::AngleAxisd(q_vg).angle() / kDeg, 0.7, 1e-9);
    EXPECT_NEAR(Eigen::AngleAxisd(q_bm).angle() / kDeg, 2.5, 1e-9);
    EXPECT_NEAR((q_vg * Vec3d::UnitZ()).z(), std::cos(0.7 * kDeg), 1e-12);  // axis horizontal

    for (double yaw : {0.0, 1.0, 2.5}) {
        w.placeOnSurface(0.0, 0.0, yaw);
        run(w, 0.3);
        std::optional<PoseMeasurement> m;
        while (auto next = w.pollMocap()) {
            m = next;
        }
        ASSERT_TRUE(m.has_value());
        ASSERT_TRUE(m->has_attitude);
        const Quatd q_mv = m->attitude_mv.cast<double>();
        // q_bv = q_mv · q_bm (the paper's q_bm ⊗ q_mv) recovers the body attitude in I_V.
        const Quatd q_bv = q_mv * q_bm;
        EXPECT_LT(q_bv.angularDistance(w.truth().q_bv), 1e-6);
        // The level body looks tilted by exactly the frame tilt in I_V...
        EXPECT_NEAR(tiltDeg(q_bv), 0.7, 1e-4);
        // ...and the raw marker attitude is off by the misalignment on top of that.
        EXPECT_NEAR(q_mv.angularDistance(q_bv) / kDeg, 2.5, 1e-4);
        // The resting accelerometer, rotated into I_V with the calibrated attitude, shows gravity
        // 0.7° away from I_V's z: what a ground calibration of the frame tilt would measure.
        const Vec3d up_v = q_bv * w.sampleImu().accel_m_s2.cast<double>().normalized();
        EXPECT_NEAR(std::acos(up_v.z()) / kDeg, 0.7, 1e-3);
    }
}

TEST(WorldMocap, PositionIsTheBodyOriginInTheTiltedFrame) {
    WorldParams p;
    p.mocap.noise_m = 0.0;
    p.link.loss = 0.0;
    World w = hoveringWorld(p, 2);
    run(w, 0.1);
    const auto m = w.pollMocap();
    ASSERT_TRUE(m.has_value());
    const Vec3d expected = w.trueFrameTilt().conjugate() * w.truth().position_m;
    EXPECT_LT((m->position_m.cast<double>() - expected).norm(), 1e-6);
    // A tilt of 0.5° moves a point 0.5 m from the origin by about 4 mm: it is visible.
    EXPECT_GT((expected - w.truth().position_m).norm(), 1e-3);
}

TEST(WorldMocap, PositionOnlyModeSendsNoAttitude) {
    WorldParams p;
    p.mocap.attitude = false;
    p.link.loss = 0.0;
    World w = hoveringWorld(p, 2);
    run(w, 0.1);
    const auto m = w.pollMocap();
    ASSERT_TRUE(m.has_value());
    EXPECT_FALSE(m->has_attitude);
}

}  // namespace
}  // namespace ns::sim
