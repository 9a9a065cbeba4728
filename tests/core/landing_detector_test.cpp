#include "core/detect/landing_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ns {
namespace {

constexpr float kDt = 0.01f;  // position loop, 100 Hz

// The force observer of eq. 24 (first order, gain K per axis), exactly discretised, so the
// detector sees what it sees in flight: a lagged f̂_e, not the raw force.
struct ObserverModel {
    Vec3 gain{2.5f, 2.5f, 3.0f};
    Vec3 f_hat = Vec3::Zero();
    Vec3 step(const Vec3& f_raw) {
        for (int i = 0; i < 3; ++i) {
            f_hat[i] += (1.0f - std::exp(-gain[i] * kDt)) * (f_raw[i] - f_hat[i]);
        }
        return f_hat;
    }
};

TEST(LandingDetector, FiresOnSyntheticLanding) {
    // Hover with the nominal/true mass mismatch (−0.01 N), contact at t = 1 s, after which the
    // ground carries the weight as the controller lowers the thrust (support ramps to 0.3 N).
    LandingDetector det;
    ObserverModel obs;
    obs.f_hat = Vec3(0.0f, 0.0f, -0.01f);
    const float t_contact = 1.0f;
    float t_fire = -1.0f;
    for (int k = 0; k < 300; ++k) {
        const float t = static_cast<float>(k) * kDt;
        const float support = t < t_contact ? 0.0f : std::fmin(0.3f, (t - t_contact) * 1.0f);
        const Vec3 f_hat = obs.step(Vec3(0.002f, -0.003f, -0.01f + support));
        if (det.step(kDt, f_hat) && t_fire < 0.0f) {
            t_fire = t;
        }
    }
    ASSERT_GT(t_fire, t_contact);
    EXPECT_LT(t_fire - t_contact, 0.8f);
    EXPECT_TRUE(det.detected);
}

TEST(LandingDetector, InputFilterOnRawForceIsFasterThanTheObserver) {
    // Same touch-down as above; one detector behind the observer (the paper), one fed the raw
    // f_e through its own 10 s⁻¹ low-pass.
    LandingDetector paper;
    LandingDetector fast;
    fast.config.input_gain = 10.0f;
    fast.reset(Vec3(0.0f, 0.0f, -0.01f));
    ObserverModel obs;
    obs.f_hat = Vec3(0.0f, 0.0f, -0.01f);
    float t_paper = -1.0f, t_fast = -1.0f;
    for (int k = 0; k < 300; ++k) {
        const float t = static_cast<float>(k) * kDt;
        const float support = t < 1.0f ? 0.0f : std::fmin(0.3f, (t - 1.0f) * 1.0f);
        const Vec3 raw(0.0f, 0.0f, -0.01f + support);
        if (paper.step(kDt, obs.step(raw)) && t_paper < 0.0f) {
            t_paper = t;
        }
        if (fast.step(kDt, raw) && t_fast < 0.0f) {
            t_fast = t;
        }
    }
    ASSERT_GT(t_fast, 1.0f);
    ASSERT_GT(t_paper, 1.0f);
    EXPECT_LT(t_fast, t_paper - 0.1f);
}

TEST(LandingDetector, InputFilterStaysQuietOnRawHoverNoise) {
    LandingDetector det;
    det.config.input_gain = 10.0f;
    std::mt19937 rng(9);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    for (int k = 0; k < 60 * 100; ++k) {
        ASSERT_FALSE(det.step(kDt, Vec3(noise(rng), noise(rng), -0.01f + noise(rng))));
    }
}

TEST(LandingDetector, QuietOnHoverNoise) {
    LandingDetector det;
    ObserverModel obs;
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 0.01f);  // 3× the noise of a real f_e
    for (int k = 0; k < 60 * 100; ++k) {
        const Vec3 f_raw(noise(rng), noise(rng), -0.01f + noise(rng));
        ASSERT_FALSE(det.step(kDt, obs.step(f_raw))) << "at step " << k;
    }
}

TEST(LandingDetector, QuietOnManoeuvreForces) {
    // ±0.05 N on every axis at once (|f| up to 0.087 N), as steps and as sines, both signs.
    LandingDetector det;
    ObserverModel obs;
    for (int k = 0; k < 40 * 100; ++k) {
        const float t = static_cast<float>(k) * kDt;
        const float s = (static_cast<int>(t / 2.0f) % 2 == 0) ? 0.05f : -0.05f;
        const Vec3 f_raw =
            t < 20.0f ? Vec3(s, -s, s)
                      : 0.05f * Vec3(std::sin(3.0f * t), std::cos(2.0f * t), std::sin(5.0f * t));
        ASSERT_FALSE(det.step(kDt, obs.step(f_raw))) << "at t = " << t;
    }
}

TEST(LandingDetector, NeedsTheForceToPointUp) {
    LandingDetector det;
    EXPECT_FALSE(det.step(kDt, Vec3(0.0f, 0.0f, -0.3f)));  // pushed down hard: not a landing
    EXPECT_FALSE(det.step(kDt, Vec3(0.3f, 0.0f, 0.0f)));   // sideways (a wall): not a landing
    EXPECT_TRUE(det.step(kDt, Vec3(0.0f, 0.0f, 0.12f)));
    EXPECT_TRUE(det.step(kDt, Vec3(0.2f, 0.0f, 0.01f)));  // |f| counts, z only needs to be > 0
}

TEST(LandingDetector, IgnoresNonFiniteSamples) {
    LandingDetector det;
    det.config.input_gain = 10.0f;
    EXPECT_FALSE(det.step(kDt, Vec3(0.0f, std::nanf(""), 0.0f)));
    EXPECT_TRUE(det.force_N.allFinite());
}

TEST(LandingDetector, ThresholdIsAParameter) {
    LandingDetector det;
    det.config.threshold_N = 0.2f;
    EXPECT_FALSE(det.step(kDt, Vec3(0.0f, 0.0f, 0.15f)));
    EXPECT_TRUE(det.step(kDt, Vec3(0.0f, 0.0f, 0.25f)));
}

TEST(LandingDetector, HoldTimeRejectsShortExcursions) {
    LandingDetector det;
    det.config.hold_s = 0.1f;
    const Vec3 up(0.0f, 0.0f, 0.2f);
    for (int k = 0; k < 5; ++k) {  // 50 ms above the threshold
        EXPECT_FALSE(det.step(kDt, up));
    }
    EXPECT_FALSE(det.step(kDt, Vec3::Zero()));  // the break restarts the hold
    int steps = 0;
    while (!det.step(kDt, up) && steps < 100) {
        ++steps;
    }
    EXPECT_GE(steps, 9);
    EXPECT_LE(steps, 11);
    det.reset();
    EXPECT_FALSE(det.detected);
    EXPECT_FLOAT_EQ(det.held_s, 0.0f);
}

}  // namespace
}  // namespace ns
