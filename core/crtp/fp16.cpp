#include "core/crtp/fp16.hpp"

#include <bit>

namespace ns::crtp {

uint16_t halfFromFloat(float value) {
    const uint32_t f = std::bit_cast<uint32_t>(value);
    const auto sign = static_cast<uint16_t>((f >> 16) & 0x8000u);
    const uint32_t exp = (f >> 23) & 0xFFu;
    uint32_t mant = f & 0x7FFFFFu;

    if (exp == 0xFFu) {  // inf / NaN (keep NaN quiet and non-zero)
        return static_cast<uint16_t>(sign | 0x7C00u | (mant != 0 ? 0x0200u | (mant >> 13) : 0u));
    }
    const int e = static_cast<int>(exp) - 127 + 15;
    if (e >= 0x1F) {
        return static_cast<uint16_t>(sign | 0x7C00u);
    }
    if (e <= 0) {
        // Subnormal half (or zero): shift the mantissa with its implicit bit into place.
        if (e < -10) {
            return sign;
        }
        mant |= 0x800000u;
        const int shift = 14 - e;  // 24-bit significand down to 10 - (1 - e) bits
        uint32_t h = mant >> shift;
        const uint32_t rem = mant & ((1u << shift) - 1u);
        const uint32_t half_way = 1u << (shift - 1);
        if (rem > half_way || (rem == half_way && (h & 1u))) {
            ++h;  // may carry into the smallest normal, which is the right result
        }
        return static_cast<uint16_t>(sign | h);
    }
    uint32_t h = (static_cast<uint32_t>(e) << 10) | (mant >> 13);
    const uint32_t rem = mant & 0x1FFFu;
    if (rem > 0x1000u || (rem == 0x1000u && (h & 1u))) {
        ++h;  // a carry out of the mantissa bumps the exponent, up to inf: still correct
    }
    return static_cast<uint16_t>(sign | h);
}

float floatFromHalf(uint16_t half) {
    const uint32_t sign = static_cast<uint32_t>(half & 0x8000u) << 16;
    const uint32_t exp = (half >> 10) & 0x1Fu;
    uint32_t mant = half & 0x3FFu;
    uint32_t f = 0;
    if (exp == 0x1Fu) {
        f = sign | 0x7F800000u | (mant << 13);
    } else if (exp != 0) {
        f = sign | ((exp - 15u + 127u) << 23) | (mant << 13);
    } else if (mant == 0) {
        f = sign;
    } else {
        // Subnormal half: normalise into a float.
        int e = -1;
        do {
            ++e;
            mant <<= 1;
        } while ((mant & 0x400u) == 0);
        f = sign | (static_cast<uint32_t>(127 - 15 - e) << 23) | ((mant & 0x3FFu) << 13);
    }
    return std::bit_cast<float>(f);
}

}  // namespace ns::crtp
