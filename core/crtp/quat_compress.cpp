#include "core/crtp/quat_compress.hpp"

#include <array>
#include <cmath>

namespace ns::crtp {
namespace {

constexpr float kInvSqrt2 = 0.70710678f;
constexpr uint32_t kMagMask = 0x1FFu;  // 9 bits: 511 steps up to 1/√2
constexpr float kNormTolerance = 0.1f;

}  // namespace

bool quatUsable(const WireQuat& q) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
        return false;
    }
    const float n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    return std::fabs(n - 1.0f) <= kNormTolerance;
}

uint32_t compressQuat(const WireQuat& q_in) {
    std::array<float, 4> q{q_in.x, q_in.y, q_in.z, q_in.w};
    const float n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!std::isfinite(n) || n < 1e-6f) {
        return 3u << 30;  // identity: w largest, the rest zero
    }
    for (float& c : q) {
        c /= n;
    }
    uint32_t largest = 0;
    for (uint32_t i = 1; i < 4; ++i) {
        if (std::fabs(q[i]) > std::fabs(q[largest])) {  // strictly greater: first wins a tie
            largest = i;
        }
    }
    // q and −q are one rotation: flip everything so the dropped component is positive.
    const bool negate = q[largest] < 0.0f;
    uint32_t code = largest;
    for (uint32_t i = 0; i < 4; ++i) {
        if (i == largest) {
            continue;
        }
        const uint32_t sign = ((q[i] < 0.0f) != negate) ? 1u : 0u;
        const float scaled = static_cast<float>(kMagMask) * (std::fabs(q[i]) / kInvSqrt2) + 0.5f;
        uint32_t mag = static_cast<uint32_t>(scaled);
        if (mag > kMagMask) {
            mag = kMagMask;  // only reachable through rounding of a near-tie
        }
        code = (code << 10) | (sign << 9) | mag;
    }
    return code;
}

bool decompressQuat(uint32_t code, WireQuat& out) {
    std::array<float, 4> q{};
    const uint32_t largest = code >> 30;
    float sum_sq = 0.0f;
    for (int i = 3; i >= 0; --i) {
        if (static_cast<uint32_t>(i) == largest) {
            continue;
        }
        const uint32_t mag = code & kMagMask;
        const bool neg = ((code >> 9) & 1u) != 0;
        code >>= 10;
        const float v = kInvSqrt2 * static_cast<float>(mag) / static_cast<float>(kMagMask);
        q[static_cast<std::size_t>(i)] = neg ? -v : v;
        sum_sq += v * v;
    }
    if (sum_sq > 1.0f + 1e-6f) {
        out = WireQuat{};
        return false;
    }
    q[largest] = std::sqrt(std::fmax(0.0f, 1.0f - sum_sq));
    out = WireQuat{q[0], q[1], q[2], q[3]};
    return true;
}

}  // namespace ns::crtp
