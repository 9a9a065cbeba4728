#include "core/crtp/quat_compress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ns::crtp {
namespace {

WireQuat randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> n(0.0f, 1.0f);
    WireQuat q{n(rng), n(rng), n(rng), n(rng)};
    const float s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    return WireQuat{q.x / s, q.y / s, q.z / s, q.w / s};
}

float dot(const WireQuat& a, const WireQuat& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

// Rotation angle between the rotations a and b (sign-agnostic).
float angleBetween(const WireQuat& a, const WireQuat& b) {
    const float d = std::fmin(1.0f, std::fabs(dot(a, b)));
    return 2.0f * std::acos(d);
}

TEST(CrtpQuatCompress, HandComputedCodesFromTheReferenceAlgorithm) {
    // Identity: w (index 3) largest, the three others zero.
    EXPECT_EQ(compressQuat(WireQuat{0, 0, 0, 1}), 0xC0000000u);
    // (0.5, 0.5, 0.5, 0.5): ties keep index 0; m = floor(511·0.5/0.70710678 + 0.5) = 361 = 0x169.
    EXPECT_EQ(compressQuat(WireQuat{0.5f, 0.5f, 0.5f, 0.5f}), 0x1695A569u);
    // (−0.5, 0.5, 0.5, −0.5): largest (index 0) negative → every sign bit flipped; y, z get
    // sign 1, w (negative, flipped) gets 0.
    EXPECT_EQ(compressQuat(WireQuat{-0.5f, 0.5f, 0.5f, -0.5f}), 0x369DA569u);
    // 90° about z: (0, 0, √½, √½); |z| == |w| and the scan keeps the first, index 2; fields
    // x = 0, y = 0, w = 511.
    const float h = std::sqrt(0.5f);
    EXPECT_EQ(compressQuat(WireQuat{0, 0, h, h}), (2u << 30) | 511u);
}

TEST(CrtpQuatCompress, DecodeLayoutIsTheExactInverse) {
    WireQuat q;
    ASSERT_TRUE(decompressQuat(0xC0000000u, q));
    EXPECT_FLOAT_EQ(q.w, 1.0f);
    EXPECT_FLOAT_EQ(q.x, 0.0f);
    ASSERT_TRUE(decompressQuat(0x369DA569u, q));
    // Comes back as −(original): the largest component is made positive.
    EXPECT_NEAR(q.x, 0.5f, 2e-3f);
    EXPECT_NEAR(q.y, -0.5f, 2e-3f);
    EXPECT_NEAR(q.z, -0.5f, 2e-3f);
    EXPECT_NEAR(q.w, 0.5f, 2e-3f);
}

TEST(CrtpQuatCompress, RoundTripErrorBoundOverRandomRotations) {
    std::mt19937 rng(42);
    float worst = 0.0f;
    for (int i = 0; i < 200000; ++i) {
        const WireQuat q = randomUnit(rng);
        WireQuat d;
        ASSERT_TRUE(decompressQuat(compressQuat(q), d));
        const float n = std::sqrt(dot(d, d));
        EXPECT_NEAR(n, 1.0f, 2e-3f);
        const float a = angleBetween(q, d);
        worst = std::fmax(worst, a);
    }
    // 9-bit components of at most 1/√2: per-component error ≤ 0.0007, so ≈ 0.004 rad at worst.
    EXPECT_LT(worst, 0.01f);
    EXPECT_GT(worst, 1e-4f);  // it is lossy: a zero here would mean the test is not comparing
}

TEST(CrtpQuatCompress, LargestComponentComesBackNonNegative) {
    std::mt19937 rng(3);
    for (int i = 0; i < 20000; ++i) {
        const WireQuat q = randomUnit(rng);
        const float c[4] = {q.x, q.y, q.z, q.w};
        int largest = 0;
        for (int k = 1; k < 4; ++k) {
            if (std::fabs(c[k]) > std::fabs(c[largest])) {
                largest = k;
            }
        }
        WireQuat d;
        ASSERT_TRUE(decompressQuat(compressQuat(q), d));
        const float dc[4] = {d.x, d.y, d.z, d.w};
        EXPECT_GE(dc[largest], 0.0f);
        const float sign = c[largest] < 0 ? -1.0f : 1.0f;
        for (int k = 0; k < 4; ++k) {
            EXPECT_NEAR(dc[k], sign * c[k], 2e-3f);
        }
        // q and −q are one rotation and give one code.
        EXPECT_EQ(compressQuat(q), compressQuat(WireQuat{-q.x, -q.y, -q.z, -q.w}));
    }
}

TEST(CrtpQuatCompress, NonUnitInputIsNormalisedAndGarbageRejected) {
    const WireQuat big{0.0f, 0.0f, 2.0f * std::sqrt(0.5f), 2.0f * std::sqrt(0.5f)};
    EXPECT_EQ(compressQuat(big), compressQuat(WireQuat{0, 0, std::sqrt(0.5f), std::sqrt(0.5f)}));
    EXPECT_EQ(compressQuat(WireQuat{0, 0, 0, 0}), 0xC0000000u);
    EXPECT_EQ(compressQuat(WireQuat{NAN, 0, 0, 1}), 0xC0000000u);
    EXPECT_FALSE(quatUsable(WireQuat{NAN, 0, 0, 1}));
    EXPECT_FALSE(quatUsable(WireQuat{0, 0, 0, 0}));
    EXPECT_FALSE(quatUsable(WireQuat{0, 0, 0, 1.5f}));
    EXPECT_TRUE(quatUsable(WireQuat{0, 0, 0, 1.05f}));
    // Three stored components at full magnitude cannot belong to a unit quaternion.
    WireQuat d;
    EXPECT_FALSE(decompressQuat((3u << 30) | (511u << 20) | (511u << 10) | 511u, d));
}

}  // namespace
}  // namespace ns::crtp
