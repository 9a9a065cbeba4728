#include "core/control/third_order_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ns {
namespace {

// Reference: RK4 of eq. 18 in double with a tiny step, ZOH input.
struct Reference {
    double lambda, x[3] = {0, 0, 0};
    void step(double dt, double u, int sub = 200) {
        const double h = dt / sub, l = lambda;
        auto f = [&](const double* s, double* d) {
            d[0] = s[1];
            d[1] = s[2];
            d[2] = -l * l * l * s[0] - 3 * l * l * s[1] - 3 * l * s[2] + l * l * l * u;
        };
        for (int i = 0; i < sub; ++i) {
            double k1[3], k2[3], k3[3], k4[3], t[3];
            f(x, k1);
            for (int j = 0; j < 3; ++j)
                t[j] = x[j] + 0.5 * h * k1[j];
            f(t, k2);
            for (int j = 0; j < 3; ++j)
                t[j] = x[j] + 0.5 * h * k2[j];
            f(t, k3);
            for (int j = 0; j < 3; ++j)
                t[j] = x[j] + h * k3[j];
            f(t, k4);
            for (int j = 0; j < 3; ++j)
                x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        }
    }
};

TEST(ThirdOrderFilter, MatchesContinuousSystem) {
    for (float lambda : {5.0f, 30.0f}) {
        ThirdOrderFilter f;
        f.lambda_rad_s = lambda;
        f.reset(0.0f);
        Reference ref{lambda};
        const float dts[] = {0.01f, 0.003f, 0.027f, 0.01f, 0.05f};
        for (int i = 0; i < 200; ++i) {
            const float dt = dts[i % 5];
            const float u = std::sin(0.13f * i) + (i > 50 ? 1.0f : 0.0f);
            f.step(dt, u);
            ref.step(dt, u);
            ASSERT_NEAR(f.p, ref.x[0], 1e-4);
            ASSERT_NEAR(f.v, ref.x[1], 1e-3 * lambda);
            ASSERT_NEAR(f.a, ref.x[2], 1e-3 * lambda * lambda);
        }
    }
}

TEST(ThirdOrderFilter, UnitDcGain) {
    for (float lambda : {5.0f, 30.0f}) {
        ThirdOrderFilter f;
        f.lambda_rad_s = lambda;
        f.reset(0.3f);
        for (int i = 0; i < 1000; ++i) {
            f.step(0.01f, -1.7f);
        }
        EXPECT_NEAR(f.p, -1.7f, 1e-5f);
        EXPECT_NEAR(f.v, 0.0f, 1e-5f);
        EXPECT_NEAR(f.a, 0.0f, 1e-4f);
    }
}

TEST(ThirdOrderFilter, StepResponseHasNoOvershoot) {
    ThirdOrderFilter f;
    f.lambda_rad_s = 5.0f;
    f.reset(0.0f);
    float peak = 0.0f;
    for (int i = 0; i < 500; ++i) {
        f.step(0.01f, 1.0f);
        peak = std::max(peak, f.p);
        ASSERT_GE(f.v, -1e-6f);  // monotone: a triple real pole
    }
    EXPECT_LE(peak, 1.0f + 1e-6f);
    EXPECT_GT(peak, 0.999f);
}

float sineGain(float lambda, float omega) {
    ThirdOrderFilter f;
    f.lambda_rad_s = lambda;
    f.linear_hold = true;
    f.reset(0.0f);
    const float dt = 0.001f;
    const int settle = static_cast<int>(20.0f / lambda / dt) + 1;
    const int period = static_cast<int>(2.0f * kPi / omega / dt) + 1;
    float amp = 0.0f;
    for (int i = 0; i < settle + 2 * period; ++i) {
        f.step(dt, std::sin(omega * (i + 1) * dt));
        if (i >= settle) {
            amp = std::max(amp, std::abs(f.p));
        }
    }
    return amp;
}

TEST(ThirdOrderFilter, BandwidthMatchesLambda) {
    for (float lambda : {5.0f, 30.0f}) {
        // |H(jω)| = (1 + (ω/Λ)²)^(−3/2): −3 dB at ω = Λ·√(2^{1/3} − 1) ≈ 0.51 Λ.
        const float w3 = lambda * std::sqrt(std::cbrt(2.0f) - 1.0f);
        EXPECT_NEAR(sineGain(lambda, w3), 1.0f / std::sqrt(2.0f), 0.01f);
        EXPECT_NEAR(sineGain(lambda, lambda), std::pow(2.0f, -1.5f), 0.01f);
        EXPECT_NEAR(sineGain(lambda, 0.05f * lambda), 1.0f, 0.01f);
    }
}

TEST(ThirdOrderFilter, IrregularStepsEqualRegularStepsForHeldInput) {
    ThirdOrderFilter reg, irr;
    reg.lambda_rad_s = irr.lambda_rad_s = 30.0f;
    reg.reset(0.0f);
    irr.reset(0.0f);
    // Input held at 1 from t = 0; the irregular filter is only stepped at some instants
    // (missing and late samples), the regular one every 1 ms.
    const int ticks[] = {3, 10, 11, 25, 60, 61, 62, 100};
    int t = 0, last = 0;
    for (int target : ticks) {
        while (t < target) {
            reg.step(0.001f, 1.0f);
            ++t;
        }
        irr.step(0.001f * static_cast<float>(target - last), 1.0f);
        last = target;
        EXPECT_NEAR(irr.p, reg.p, 2e-6f);
        EXPECT_NEAR(irr.v, reg.v, 2e-4f);
        EXPECT_NEAR(irr.a, reg.a, 2e-2f);
    }
}

TEST(ThirdOrderFilter, LinearHoldIsExactForRampsUnderIrregularSampling) {
    // A body moving at constant speed sampled at irregular times: stepping with the elapsed time
    // and the newest sample gives the same state as dense regular sampling.
    ThirdOrderFilter reg, irr;
    reg.lambda_rad_s = irr.lambda_rad_s = 30.0f;
    reg.linear_hold = irr.linear_hold = true;
    reg.reset(0.0f);
    irr.reset(0.0f);
    const float speed = 1.5f;
    int t = 0, last = 0;
    for (int target : {10, 20, 40, 47, 80, 90, 130, 200}) {
        while (t < target) {
            ++t;
            reg.step(0.001f, speed * 0.001f * static_cast<float>(t));
        }
        irr.step(0.001f * static_cast<float>(target - last),
                 speed * 0.001f * static_cast<float>(target));
        last = target;
        EXPECT_NEAR(irr.p, reg.p, 1e-5f);
        EXPECT_NEAR(irr.v, reg.v, 1e-3f);
    }
    // In steady ramp tracking the velocity is exact and the lag is 3/Λ.
    for (int i = 0; i < 100; ++i) {
        t += 10;
        irr.step(0.01f, speed * 0.001f * static_cast<float>(t));
    }
    EXPECT_NEAR(irr.v, speed, 1e-3f);
    EXPECT_NEAR(speed * 0.001f * static_cast<float>(t) - irr.p, 3.0f * speed / 30.0f, 1e-3f);
}

TEST(ThirdOrderFilter, VelocityAndAccelerationAreDerivatives) {
    ThirdOrderFilter f;
    f.lambda_rad_s = 5.0f;
    f.reset(0.0f);
    const float dt = 0.0005f;
    float max_v = 0.0f;
    for (int i = 0; i < 4000; ++i) {
        const float u = i < 200 ? 0.0f : (i < 2000 ? 1.0f : -0.5f);
        const float p0 = f.p, v0 = f.v, a0 = f.a;
        f.step(dt, u);
        // trapezoid: p⁺ − p ≈ dt (v + v⁺)/2
        ASSERT_NEAR((f.p - p0) / dt, 0.5f * (v0 + f.v), 2e-3f);
        ASSERT_NEAR((f.v - v0) / dt, 0.5f * (a0 + f.a), 2e-2f);
        max_v = std::max(max_v, std::abs(f.v));
    }
    EXPECT_GT(max_v, 0.5f);
}

TEST(ThirdOrderFilter, ThreeAxisWrapper) {
    ThirdOrderFilter3 f;
    f.setLambda(30.0f);
    f.reset(Vec3(1, 2, 3));
    for (int i = 0; i < 300; ++i) {
        f.step(0.01f, Vec3(-1, 0, 0.6f));
    }
    EXPECT_LT((f.p() - Vec3(-1, 0, 0.6f)).norm(), 1e-5f);
    EXPECT_LT(f.v().norm(), 1e-4f);
    EXPECT_LT(f.a().norm(), 1e-2f);
    EXPECT_FLOAT_EQ(f.axis[2].lambda_rad_s, 30.0f);
}

}  // namespace
}  // namespace ns
