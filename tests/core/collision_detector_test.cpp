#include "core/detect/collision_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/filter/lowpass2.hpp"

namespace ns {
namespace {

constexpr float kDt = 0.01f;   // the position loop runs the detector at 100 Hz
constexpr int kSubsteps = 10;  // the raw f_e is made at 1 kHz, like the accelerometer

// The raw disturbance f_e of eq. 23 as the position loop sees it: a constant offset (mass
// mismatch), a bump (half-sine, like a hand's push), white noise, and the firmware's 30 Hz
// accelerometer low-pass in front, sampled every 10th IMU tick.
struct RawForce {
    Vec3 offset{0.0f, 0.0f, -0.0098f};
    Vec3 bump_dir = Vec3::UnitX();
    float bump_peak_N = 0.0f;
    float bump_start_s = 1.0f;
    float bump_len_s = 0.05f;
    float noise_rms_N = 0.0f;
    float ramp_N_s = 0.0f;  // slope of a slow manoeuvre force along bump_dir
    float ramp_len_s = 0.0f;
    std::mt19937 rng{1};
    std::normal_distribution<float> normal{0.0f, 1.0f};
    LowPass2Vec3 accel_lpf{LowPass2::Config{30.0f, 1000.0f}};
    bool first = true;

    Vec3 at(float t) const {
        Vec3 f = offset;
        if (t >= bump_start_s && t < bump_start_s + bump_len_s) {
            f += bump_dir * bump_peak_N * std::sin(kPi * (t - bump_start_s) / bump_len_s);
        }
        if (ramp_len_s > 0.0f && t > 0.5f) {
            f += bump_dir * ramp_N_s * std::fmin(t - 0.5f, ramp_len_s);
        }
        return f;
    }
    // Advances 10 ms from t and returns the filtered sample the 100 Hz loop reads.
    Vec3 sample(float t) {
        if (first) {
            accel_lpf.reset(at(t));
            first = false;
        }
        Vec3 y = Vec3::Zero();
        for (int i = 1; i <= kSubsteps; ++i) {
            y = accel_lpf.step(at(t + static_cast<float>(i) * kDt / kSubsteps));
        }
        return y + noise_rms_N * Vec3(normal(rng), normal(rng), normal(rng));
    }
};

struct RunResult {
    int events = 0;
    float first_time_s = -1.0f;
    CollisionEvent first;
};

RunResult run(CollisionDetector& det, RawForce& f, float duration_s) {
    RunResult r;
    const int n = static_cast<int>(duration_s / kDt);
    for (int k = 0; k < n; ++k) {
        const float t = static_cast<float>(k) * kDt;
        const CollisionEvent e = det.step(kDt, f.sample(t));
        if (e.detected) {
            if (r.events == 0) {
                r.first = e;
                r.first_time_s = t + kDt;  // the sample covers (t, t + dt]
            }
            ++r.events;
        }
    }
    return r;
}

float angleDeg(const Vec3& a, const Vec3& b) {
    return radToDeg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

TEST(CollisionDetector, FiresWithinFiftyMsWithTheBumpDirection) {
    const Vec3 dirs[] = {Vec3::UnitX(),
                         -Vec3::UnitX(),
                         Vec3::UnitY(),
                         -Vec3::UnitY(),
                         Vec3::UnitZ(),
                         -Vec3::UnitZ(),
                         Vec3(1.0f, 1.0f, 0.0f).normalized(),
                         Vec3(-1.0f, 0.5f, 1.0f).normalized()};
    unsigned seed = 10;
    for (const Vec3& dir : dirs) {
        for (float peak : {0.05f, 0.1f, 0.3f}) {
            for (float len : {0.02f, 0.05f, 0.1f}) {
                CollisionDetector det;
                RawForce f;
                f.rng.seed(seed++);
                f.noise_rms_N = 0.001f;
                f.bump_dir = dir;
                f.bump_peak_N = peak;
                f.bump_len_s = len;
                f.bump_start_s = 1.0f + 0.0037f * static_cast<float>(seed % 3);  // off the grid
                const RunResult r = run(det, f, 2.0f);
                SCOPED_TRACE(::testing::Message() << "dir " << dir.transpose() << " peak " << peak
                                                  << " N, " << len * 1000.0f << " ms");
                ASSERT_EQ(r.events, 1);
                EXPECT_GT(r.first_time_s, f.bump_start_s);
                EXPECT_LE(r.first_time_s - f.bump_start_s, 0.05f);
                EXPECT_LT(angleDeg(r.first.direction, dir), 15.0f);
                EXPECT_NEAR(r.first.direction.norm(), 1.0f, 1e-5f);
                EXPECT_GT(r.first.magnitude_N, det.config.threshold_N);
            }
        }
    }
}

TEST(CollisionDetector, QuietOnWhiteNoise) {
    CollisionDetector det;
    RawForce f;
    f.rng.seed(3);
    f.noise_rms_N = 0.003f;  // about 3× what the accelerometer gives through eq. 23
    const RunResult r = run(det, f, 600.0f);
    EXPECT_EQ(r.events, 0);
}

TEST(CollisionDetector, QuietOnSlowManoeuvreForces) {
    const Vec3 dirs[] = {Vec3::UnitX(), Vec3::UnitZ(), Vec3(1.0f, -1.0f, 1.0f).normalized()};
    for (const Vec3& dir : dirs) {
        for (float slope : {0.1f, -0.1f, 0.05f}) {
            CollisionDetector det;
            RawForce f;
            f.rng.seed(4);
            f.noise_rms_N = 0.001f;
            f.bump_dir = dir;
            f.ramp_N_s = slope;
            f.ramp_len_s = 2.0f;  // 0.2 N over 2 s, then constant
            EXPECT_EQ(run(det, f, 5.0f).events, 0) << "slope " << slope;
        }
    }
    // A 0.05 N sine at 0.3 Hz on all axes, as a slow weave would leave in f_e.
    CollisionDetector det;
    for (int k = 0; k < 3000; ++k) {
        const float t = static_cast<float>(k) * kDt;
        const float s = 0.05f * std::sin(2.0f * kPi * 0.3f * t);
        ASSERT_FALSE(det.step(kDt, Vec3(s, -s, 0.5f * s)).detected) << "t = " << t;
    }
}

TEST(CollisionDetector, ConstantForceFromTheStartGivesNoEvent) {
    // Sitting on the ground: f_e holds the full weight from the first sample.
    CollisionDetector det;
    for (int k = 0; k < 200; ++k) {
        ASSERT_FALSE(det.step(kDt, Vec3(0.0f, 0.0f, 0.33f)).detected);
    }
    EXPECT_LT(det.f_cH.norm(), 1e-6f);
    EXPECT_NEAR(det.f_cL.z(), 0.33f, 1e-5f);
}

TEST(CollisionDetector, RefractoryTimeSeparatesBumps) {
    // One strong bump gives one event even though the high-pass swings back past the threshold.
    CollisionDetector det;
    det.reset();
    int events = 0;
    for (int k = 0; k < 300; ++k) {
        const float t = static_cast<float>(k) * kDt;
        const float bump =
            (t >= 0.5f && t < 0.6f) ? 0.3f * std::sin(kPi * (t - 0.5f) / 0.1f) : 0.0f;
        events += det.step(kDt, Vec3(bump, 0.0f, 0.0f)).detected ? 1 : 0;
    }
    EXPECT_EQ(events, 1);
    // Without the refractory time the back-swing is a second, opposite event.
    det.reset();
    det.config.refractory_s = 0.0f;
    int opposite = 0;
    for (int k = 0; k < 300; ++k) {
        const float t = static_cast<float>(k) * kDt;
        const float bump =
            (t >= 0.5f && t < 0.6f) ? 0.3f * std::sin(kPi * (t - 0.5f) / 0.1f) : 0.0f;
        const CollisionEvent e = det.step(kDt, Vec3(bump, 0.0f, 0.0f));
        opposite += (e.detected && e.direction.x() < 0.0f) ? 1 : 0;
    }
    EXPECT_GT(opposite, 0);
}

TEST(CollisionDetector, TwoBumpsASecondApartGiveTwoEvents) {
    CollisionDetector det;
    RunResult r;
    for (int k = 0; k < 300; ++k) {
        const float t = static_cast<float>(k) * kDt;
        Vec3 f = Vec3::Zero();
        if (t >= 0.5f && t < 0.55f) {
            f.y() = 0.1f;
        }
        if (t >= 1.5f && t < 1.55f) {
            f.z() = -0.1f;
        }
        const CollisionEvent e = det.step(kDt, f);
        if (e.detected) {
            ++r.events;
            if (r.events == 1) {
                EXPECT_GT(e.direction.y(), 0.9f);
            } else {
                EXPECT_LT(e.direction.z(), -0.9f);
            }
        }
    }
    EXPECT_EQ(r.events, 2);
}

TEST(CollisionDetector, PrintedAlphaMissesASlowWeakBump) {
    // Why eq. 30 uses t_H/(t_H + dt): the printed dt/(dt + t_H) equals the usual form with a
    // time constant of dt²/t_H (2 ms), i.e. a one-sample differencer. A 0.05 N push over 100 ms
    // then stays under the threshold, while the band-pass sees it clearly.
    auto peakFor = [](float hp_time_s) {
        CollisionDetector det;
        det.config.hp_time_s = hp_time_s;
        det.config.refractory_s = 0.0f;
        float peak = 0.0f;
        for (int k = 0; k < 100; ++k) {
            const float t = static_cast<float>(k) * kDt;
            const float b =
                (t >= 0.2f && t < 0.3f) ? 0.05f * std::sin(kPi * (t - 0.2f) / 0.1f) : 0.0f;
            det.step(kDt, Vec3(b, 0.0f, 0.0f));
            peak = std::fmax(peak, det.f_cH.norm());
        }
        return peak;
    };
    const float t_h = CollisionDetector::Config{}.hp_time_s;
    const float printed = peakFor(kDt * kDt / t_h);
    const float ours = peakFor(t_h);
    EXPECT_LT(printed, 0.015f);
    EXPECT_GT(ours, 1.8f * 0.015f);
}

TEST(CollisionDetector, IgnoresNonFiniteSamples) {
    CollisionDetector det;
    det.step(kDt, Vec3::Zero());
    EXPECT_FALSE(det.step(kDt, Vec3(std::nanf(""), 0.0f, 0.0f)).detected);
    EXPECT_TRUE(det.f_cL.allFinite());
    EXPECT_TRUE(det.f_cH.allFinite());
    // Still works afterwards.
    EXPECT_TRUE(det.step(kDt, Vec3(0.3f, 0.0f, 0.0f)).detected);
}

TEST(CollisionDetector, ThresholdIsAParameter) {
    CollisionDetector det;
    det.config.threshold_N = 0.5f;
    RawForce f;
    f.bump_peak_N = 0.3f;
    f.bump_len_s = 0.1f;
    EXPECT_EQ(run(det, f, 2.0f).events, 0);
}

}  // namespace
}  // namespace ns
