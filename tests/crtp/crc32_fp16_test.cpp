#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <random>
#include <string_view>

#include "core/crtp/crc32.hpp"
#include "core/crtp/fp16.hpp"

namespace ns::crtp {
namespace {

std::span<const uint8_t> bytesOf(std::string_view s) {
    return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

TEST(CrtpCrc32, StandardCheckValue) {
    // The firmware's CHECK_VALUE for its CRC-32 (crc32.c).
    EXPECT_EQ(crc32(bytesOf("123456789")), 0xCBF43926u);
    EXPECT_EQ(crc32({}), 0u);
    // Incremental equals one-shot.
    uint32_t s = kCrc32Init;
    s = crc32Update(s, bytesOf("1234"));
    s = crc32Update(s, bytesOf("56789"));
    EXPECT_EQ(crc32Final(s), 0xCBF43926u);
}

TEST(CrtpCrc32, TocChainHashesPreviousCrcTypeAndName) {
    // crc_n = CRC32(crc_{n-1} LE ‖ type ‖ name), starting from 0 (FW param_logic.c).
    const uint32_t c1 = tocCrcAppend(0, 0x81, "pid");
    const std::array<uint8_t, 8> b1{0, 0, 0, 0, 0x81, 'p', 'i', 'd'};
    EXPECT_EQ(c1, crc32(b1));
    const uint32_t c2 = tocCrcAppend(c1, 0x06, "kp");
    const std::array<uint8_t, 7> b2{static_cast<uint8_t>(c1),
                                    static_cast<uint8_t>(c1 >> 8),
                                    static_cast<uint8_t>(c1 >> 16),
                                    static_cast<uint8_t>(c1 >> 24),
                                    0x06,
                                    'k',
                                    'p'};
    EXPECT_EQ(c2, crc32(b2));
    // Any change of type, name or order changes the CRC (the client's cache key).
    EXPECT_NE(tocCrcAppend(c1, 0x46, "kp"), c2);
    EXPECT_NE(tocCrcAppend(c1, 0x06, "kd"), c2);
    EXPECT_NE(tocCrcAppend(tocCrcAppend(0, 0x06, "kp"), 0x81, "pid"), c2);
}

TEST(CrtpFp16, KnownEncodings) {
    EXPECT_EQ(halfFromFloat(0.0f), 0x0000);
    EXPECT_EQ(halfFromFloat(-0.0f), 0x8000);
    EXPECT_EQ(halfFromFloat(1.0f), 0x3C00);
    EXPECT_EQ(halfFromFloat(-2.0f), 0xC000);
    EXPECT_EQ(halfFromFloat(0.5f), 0x3800);
    EXPECT_EQ(halfFromFloat(65504.0f), 0x7BFF);  // largest half
    EXPECT_EQ(halfFromFloat(65520.0f), 0x7C00);  // rounds up to inf
    EXPECT_EQ(halfFromFloat(1e6f), 0x7C00);
    EXPECT_EQ(halfFromFloat(-INFINITY), 0xFC00);
    EXPECT_EQ(halfFromFloat(std::ldexp(1.0f, -24)), 0x0001);  // smallest subnormal
    EXPECT_EQ(halfFromFloat(std::ldexp(1.0f, -14)), 0x0400);  // smallest normal
    const uint16_t nan = halfFromFloat(NAN);
    EXPECT_EQ(nan & 0x7C00, 0x7C00);
    EXPECT_NE(nan & 0x03FF, 0);
    EXPECT_TRUE(std::isnan(floatFromHalf(nan)));
    // 1 + 2^-11 is half-way between 1 and the next half: ties go to even (1.0).
    EXPECT_EQ(halfFromFloat(1.0f + std::ldexp(1.0f, -11)), 0x3C00);
    EXPECT_EQ(halfFromFloat(1.0f + 3.0f * std::ldexp(1.0f, -11)), 0x3C02);
}

TEST(CrtpFp16, EveryHalfSurvivesARoundTrip) {
    for (uint32_t h = 0; h <= 0xFFFF; ++h) {
        const float f = floatFromHalf(static_cast<uint16_t>(h));
        if (std::isnan(f)) {
            EXPECT_EQ(h & 0x7C00u, 0x7C00u);
            continue;
        }
        EXPECT_EQ(halfFromFloat(f), h) << std::hex << h;
    }
}

TEST(CrtpFp16, RandomFloatsRoundToTheNearestHalf) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> mag(-30.0f, 15.9f);
    for (int i = 0; i < 20000; ++i) {
        const float f = std::exp2(mag(rng)) * (i % 2 ? -1.0f : 1.0f);
        const uint16_t h = halfFromFloat(f);
        const float back = floatFromHalf(h);
        ASSERT_TRUE(std::isfinite(back));
        // Neither neighbour of h is closer to f.
        const double err = std::fabs(double(back) - double(f));
        for (int d : {-1, 1}) {
            const uint16_t n = static_cast<uint16_t>(h + d);
            const float nf = floatFromHalf(n);
            if (std::isfinite(nf) && (n & 0x7FFF) != 0x7C00 &&
                std::signbit(nf) == std::signbit(back)) {
                EXPECT_LE(err, std::fabs(double(nf) - double(f))) << f;
            }
        }
    }
}

}  // namespace
}  // namespace ns::crtp
