#include "core/estimate/mahony_ahrs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/math/quaternion.hpp"

namespace ns {
namespace {

constexpr float kDt = 0.002f;   // 500 Hz
constexpr int kMocapEvery = 5;  // 100 Hz

float angleDeg(const Quat& a, const Quat& b) {
    return radToDeg(quatToRotationVector(a.conjugate() * b).norm());
}

// A rigid body turning at a given body rate, with a biased, noisy gyro, an accelerometer that
// reads gravity plus an optional extra specific force, and a noisy mocap attitude.
struct Truth {
    Quat q = Quat::Identity();
    Vec3 omega = Vec3::Zero();
    Vec3 gyro_bias = Vec3::Zero();
    float gyro_noise = 0.0f;               // rad/s per sample
    float accel_noise = 0.0f;              // m/s² per sample
    float mocap_noise_rad = 0.0f;          // per axis
    bool accel_reads_thrust_only = false;  // in flight: the accelerometer sees body z only
    std::mt19937 rng{5};
    std::normal_distribution<float> n{0.0f, 1.0f};

    Vec3 noise(float s) { return s * Vec3(n(rng), n(rng), n(rng)); }
    void advance() { q = integrateBodyRate(q, omega, kDt); }
    ImuSample imu() {
        ImuSample s;
        s.gyro_rad_s = omega + gyro_bias + noise(gyro_noise);
        const Vec3 up_body = q.conjugate() * Vec3::UnitZ();
        s.accel_m_s2 = accel_reads_thrust_only
                           ? Vec3(0.0f, 0.0f, kGravity_m_s2 / std::fmax(up_body.z(), 0.2f))
                           : Vec3(kGravity_m_s2 * up_body);
        s.accel_m_s2 += noise(accel_noise);
        return s;
    }
    Quat mocap() { return integrateBodyRate(q, noise(mocap_noise_rad), 1.0f); }
};

// Runs for `seconds`; returns the largest attitude error (deg) over the last `tail_s` seconds.
float run(MahonyAhrs& ahrs, Truth& truth, float seconds, bool mocap, float tail_s = 0.0f) {
    const int n = static_cast<int>(seconds / kDt);
    const int tail_from = n - static_cast<int>(tail_s / kDt);
    float worst = 0.0f;
    for (int k = 0; k < n; ++k) {
        truth.advance();
        ahrs.update(kDt, truth.imu());
        if (mocap && k % kMocapEvery == 0) {
            ahrs.correctWithMocap(kDt * kMocapEvery, truth.mocap());
        }
        if (k >= tail_from) {
            worst = std::fmax(worst, angleDeg(ahrs.q, truth.q));
        }
    }
    return worst;
}

TEST(MahonyAhrs, ConvergesFromWrongInitialAttitudeWithMocap) {
    MahonyAhrs ahrs;
    ahrs.config.snap_to_first_mocap = false;  // converge through the feedback, not by a reset
    Truth truth;
    truth.q = eulerToQuat(degToRad(10.0f), degToRad(-5.0f), degToRad(120.0f));
    truth.gyro_noise = 0.005f;
    truth.accel_noise = 0.05f;
    truth.mocap_noise_rad = degToRad(0.2f);
    ahrs.reset(Quat::Identity());
    ASSERT_GT(angleDeg(ahrs.q, truth.q), 100.0f);
    run(ahrs, truth, 1.0f, true);
    const float after_1s = angleDeg(ahrs.q, truth.q);
    EXPECT_LT(after_1s, 30.0f);  // mocap_kp = 2: e^−2 of 120°
    // The bias loop (critically damped at 1 rad/s) leaves a slow tail after the big transient.
    EXPECT_LT(run(ahrs, truth, 9.0f, true, 2.0f), 0.3f);
}

TEST(MahonyAhrs, SnapsToTheFirstMocapAttitude) {
    MahonyAhrs ahrs;
    Truth truth;
    truth.q = eulerToQuat(0.2f, 0.1f, -2.5f);
    ahrs.update(kDt, truth.imu());
    ahrs.correctWithMocap(0.01f, truth.q);
    EXPECT_LT(angleDeg(ahrs.q, truth.q), 0.01f);
}

TEST(MahonyAhrs, TracksAConstantRotationRate) {
    for (const Vec3& omega : {Vec3(0.3f, -0.2f, 1.0f), Vec3(6.0f, 0.0f, 0.0f)}) {
        MahonyAhrs ahrs;
        Truth truth;
        truth.omega = omega;
        truth.gyro_noise = 0.002f;
        ahrs.reset(truth.q);
        EXPECT_LT(run(ahrs, truth, 10.0f, false), 1.0f) << omega.transpose();
        EXPECT_TRUE(ahrs.omega_body.isApprox(omega, 0.01f));
    }
}

TEST(MahonyAhrs, AccelerometerLevelsTiltWithoutMocap) {
    MahonyAhrs ahrs;
    Truth truth;  // resting, level
    ahrs.reset(eulerToQuat(degToRad(8.0f), degToRad(-6.0f), 0.0f));
    run(ahrs, truth, 15.0f, false);
    EXPECT_LT(radToDeg(tiltAngle_rad(ahrs.q)), 0.2f);
    EXPECT_TRUE(ahrs.accel_used);
}

TEST(MahonyAhrs, EstimatesAGyroBias) {
    MahonyAhrs ahrs;
    Truth truth;
    truth.gyro_bias = Vec3(0.01f, -0.015f, 0.02f);  // 0.6–1.1 °/s, BMI088 class
    truth.gyro_noise = 0.005f;
    truth.accel_noise = 0.05f;
    truth.mocap_noise_rad = degToRad(0.2f);
    truth.omega = Vec3(0.0f, 0.0f, 0.3f);
    ahrs.reset(truth.q);
    run(ahrs, truth, 30.0f, true);
    EXPECT_LT((ahrs.gyro_bias - truth.gyro_bias).cwiseAbs().maxCoeff(), 0.001f)
        << ahrs.gyro_bias.transpose();
}

TEST(MahonyAhrs, YawDoesNotDriftWithABiasedGyroWhenMocapIsAvailable) {
    Truth truth;
    truth.gyro_bias = Vec3(0.0f, 0.0f, 0.02f);  // 1.1 °/s of yaw drift if uncorrected
    truth.gyro_noise = 0.005f;
    truth.mocap_noise_rad = degToRad(0.2f);
    Truth truth_no_mocap = truth;

    MahonyAhrs ahrs;
    ahrs.reset(truth.q);
    EXPECT_LT(run(ahrs, truth, 120.0f, true, 100.0f), 0.5f);
    EXPECT_LT(
        std::fabs(radToDeg(wrapAngle_rad(quatToEuler(ahrs.q).z() - quatToEuler(truth.q).z()))),
        0.3f);

    // The same gyro without mocap: the accelerometer cannot see yaw, so it drifts.
    MahonyAhrs blind;
    blind.reset(truth_no_mocap.q);
    run(blind, truth_no_mocap, 120.0f, false);
    EXPECT_GT(angleDeg(blind.q, truth_no_mocap.q), 30.0f);
}

TEST(MahonyAhrs, MocapDominatesTheAccelerometerInFlight) {
    // A sustained 15° bank (turning or accelerating flight): the accelerometer reads thrust along
    // body z, never gravity. With mocap the estimate stays on the true tilt.
    Truth truth;
    truth.q = eulerToQuat(degToRad(15.0f), 0.0f, 0.0f);
    truth.accel_reads_thrust_only = true;
    truth.mocap_noise_rad = degToRad(0.1f);
    MahonyAhrs ahrs;
    ahrs.reset(truth.q);
    EXPECT_LT(run(ahrs, truth, 20.0f, true, 10.0f), 0.2f);

    // A small bank passes the gate. Left on with mocap, the accelerometer keeps pulling toward
    // level; the mocap integral then cancels that pull with a false gyro bias, which shows as an
    // attitude error as soon as the bank changes. The default (off while mocap is fresh) does not.
    Truth small = truth;
    small.q = eulerToQuat(degToRad(5.0f), 0.0f, 0.0f);
    Truth small2 = small;
    MahonyAhrs leaky;
    leaky.config.accel_kp_with_mocap = leaky.config.accel_kp;
    leaky.reset(small.q);
    MahonyAhrs gated;
    gated.reset(small2.q);
    run(leaky, small, 20.0f, true);
    run(gated, small2, 20.0f, true);
    EXPECT_GT(leaky.gyro_bias.norm(), 0.02f);
    EXPECT_LT(gated.gyro_bias.norm(), 0.002f);
}

TEST(MahonyAhrs, AccelerometerGatedInAcceleratedFlightWithoutMocap) {
    // 25° bank, thrust-only accelerometer (‖a‖ = g / cos 25° = 10.8 m/s²): the gate rejects it, so
    // the gyro-only estimate keeps the tilt instead of being dragged level.
    Truth truth;
    truth.q = eulerToQuat(degToRad(25.0f), 0.0f, 0.0f);
    truth.accel_reads_thrust_only = true;
    MahonyAhrs ahrs;
    ahrs.reset(truth.q);
    EXPECT_LT(run(ahrs, truth, 10.0f, false), 0.1f);
    EXPECT_FALSE(ahrs.accel_used);
}

TEST(MahonyAhrs, MocapLatencyIsCompensated) {
    // Yawing at 2 rad/s with mocap 30 ms old: without compensation the estimate is dragged back
    // toward where the vehicle was.
    auto trial = [](float assumed_latency_s) {
        Truth truth;
        truth.omega = Vec3(0.0f, 0.0f, 2.0f);
        MahonyAhrs ahrs;
        ahrs.config.mocap_latency_s = assumed_latency_s;
        ahrs.config.mocap_ki = 0.0f;  // isolate the proportional pull
        ahrs.reset(truth.q);
        constexpr int kDelay = 15;  // 30 ms at 500 Hz
        Quat delayed[kDelay];
        for (auto& d : delayed) {
            d = truth.q;
        }
        int head = 0;
        float worst = 0.0f;
        for (int k = 0; k < 5000; ++k) {
            truth.advance();
            const Quat old = delayed[head];  // the truth kDelay samples ago
            delayed[head] = truth.q;
            head = (head + 1) % kDelay;
            ahrs.update(kDt, truth.imu());
            if (k % kMocapEvery == 0) {
                ahrs.correctWithMocap(kDt * kMocapEvery, old);
            }
            if (k > 2500) {
                worst = std::fmax(worst, angleDeg(ahrs.q, truth.q));
            }
        }
        return worst;
    };
    const float uncompensated = trial(0.0f);
    const float compensated = trial(0.03f);
    EXPECT_GT(uncompensated, 1.0f);
    EXPECT_LT(compensated, 0.1f);
}

TEST(MahonyAhrs, IgnoresCorruptInputs) {
    MahonyAhrs ahrs;
    const Quat q0 = eulerToQuat(0.1f, 0.2f, 0.3f);
    ahrs.reset(q0);
    ImuSample bad;
    bad.gyro_rad_s = Vec3(std::nanf(""), 0.0f, 0.0f);
    ahrs.update(kDt, bad);
    ahrs.correctWithMocap(0.01f, Quat(0.0f, 0.0f, 0.0f, 0.0f));
    ahrs.correctWithMocap(0.01f, Quat(std::nanf(""), 0.0f, 0.0f, 0.0f));
    EXPECT_TRUE(ahrs.q.coeffs().allFinite());
    EXPECT_LT(angleDeg(ahrs.q, q0), 1e-4f);
    EXPECT_FALSE(ahrs.mocapFresh());
}

TEST(MahonyAhrs, BiasEstimateIsClamped) {
    MahonyAhrs ahrs;
    ahrs.config.gyro_bias_max_rad_s = 0.05f;
    Truth truth;
    truth.gyro_bias = Vec3(0.3f, 0.0f, 0.0f);
    ahrs.reset(truth.q);
    run(ahrs, truth, 30.0f, true);
    EXPECT_LE(ahrs.gyro_bias.cwiseAbs().maxCoeff(), 0.05f + 1e-6f);
}

}  // namespace
}  // namespace ns
