#include "core/filter/lowpass2.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ns {
namespace {

// Steady-state amplitude of the filter's response to a unit sine at freq_hz.
float sineGain(float fs_hz, float fc_hz, float freq_hz) {
    LowPass2 f(LowPass2::Config{fc_hz, fs_hz});
    const int settle = static_cast<int>(fs_hz);  // 1 s: many time constants at these cutoffs
    const int measure = static_cast<int>(fs_hz * 2.0f);
    float peak = 0.0f;
    for (int k = 0; k < settle + measure; ++k) {
        const float t = static_cast<float>(k) / fs_hz;
        const float y = f.step(std::sin(2.0f * kPi * freq_hz * t));
        if (k >= settle) {
            peak = std::fmax(peak, std::fabs(y));
        }
    }
    return peak;
}

TEST(LowPass2, UnitDcGain) {
    for (float fc : {30.0f, 80.0f}) {
        LowPass2 f(LowPass2::Config{fc, 1000.0f});
        float y = 0.0f;
        for (int k = 0; k < 2000; ++k) {
            y = f.step(2.5f);
        }
        EXPECT_NEAR(y, 2.5f, 2.5f * 1e-5f) << "cutoff " << fc;
    }
}

TEST(LowPass2, MinusThreeDbAtCutoff) {
    for (float fc : {30.0f, 80.0f, 200.0f}) {
        EXPECT_NEAR(sineGain(1000.0f, fc, fc), 1.0f / std::sqrt(2.0f), 0.01f) << "cutoff " << fc;
    }
}

TEST(LowPass2, ButterworthShape) {
    // Flat well inside the pass band, −40 dB/decade well above the cutoff.
    EXPECT_NEAR(sineGain(1000.0f, 80.0f, 8.0f), 1.0f, 0.005f);
    const float g_4fc = sineGain(1000.0f, 30.0f, 120.0f);
    EXPECT_LT(g_4fc, 0.07f);  // analogue Butterworth: 1/sqrt(1 + 4^4) = 0.062
    EXPECT_GT(g_4fc, 0.04f);
    EXPECT_LT(sineGain(1000.0f, 30.0f, 300.0f), 0.015f);
}

TEST(LowPass2, NoOvershootBeyondButterworthOnStep) {
    // A 2nd-order Butterworth overshoots a step by about 4.3 %; more would mean wrong damping.
    LowPass2 f(LowPass2::Config{30.0f, 1000.0f});
    float peak = 0.0f;
    for (int k = 0; k < 500; ++k) {
        peak = std::fmax(peak, f.step(1.0f));
    }
    EXPECT_GT(peak, 1.02f);
    EXPECT_LT(peak, 1.06f);
}

TEST(LowPass2, ResetStartsInSteadyState) {
    LowPass2 f(LowPass2::Config{30.0f, 1000.0f});
    f.reset(-1.25f);
    for (int k = 0; k < 50; ++k) {
        EXPECT_NEAR(f.step(-1.25f), -1.25f, 1e-5f);  // float rounding, amplified by poles near 1
    }
}

TEST(LowPass2, InvalidCutoffPassesThrough) {
    LowPass2 f(LowPass2::Config{600.0f, 1000.0f});  // above Nyquist
    EXPECT_TRUE(f.passThrough());
    EXPECT_FLOAT_EQ(f.step(3.0f), 3.0f);
    LowPass2 g(LowPass2::Config{0.0f, 1000.0f});
    EXPECT_TRUE(g.passThrough());
    EXPECT_FLOAT_EQ(g.step(-2.0f), -2.0f);
}

TEST(LowPass2Vec3, FiltersAxesIndependently) {
    LowPass2Vec3 f(LowPass2::Config{30.0f, 1000.0f});
    LowPass2 ref(LowPass2::Config{30.0f, 1000.0f});
    Vec3 y = Vec3::Zero();
    for (int k = 0; k < 300; ++k) {
        const float x = (k % 7 == 0) ? 1.0f : -0.5f;
        y = f.step(Vec3(x, 2.0f * x, 0.0f));
        const float r = ref.step(x);
        ASSERT_NEAR(y.x(), r, 1e-6f);
        ASSERT_NEAR(y.y(), 2.0f * r, 1e-5f);
        ASSERT_NEAR(y.z(), 0.0f, 1e-9f);
    }
}

}  // namespace
}  // namespace ns
