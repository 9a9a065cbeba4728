#pragma once
// The 32-bit "smallest three" quaternion of packed poses and the full-state setpoint (reference
// docs/crtp.md, docs/protocol.md, FW quatcompress.h). Component order is x, y, z, w as in the
// firmware's quaternion_t overlay. Bits 31..30 = index of the largest |component| (dropped,
// recovered as sqrt(1 − Σ others²) ≥ 0); then three 10-bit fields, lowest index first: sign bit,
// 9-bit magnitude in units of (1/√2)/511. The largest component comes back non-negative: the
// decoder returns q or −q, the same rotation.
#include <cstdint>

#include "core/math/types.hpp"

namespace ns::crtp {

struct WireQuat {
    float x = 0.0f, y = 0.0f, z = 0.0f, w = 1.0f;
};

inline Quat toQuat(const WireQuat& q) {
    return Quat(q.w, q.x, q.y, q.z);
}
inline WireQuat fromQuat(const Quat& q) {
    return WireQuat{q.x(), q.y(), q.z(), q.w()};
}

// All four components finite and the norm close enough to 1 that the sender meant a rotation.
bool quatUsable(const WireQuat& q);

// Normalises first (as cflib does), so any usable quaternion compresses; an unusable one (zero,
// NaN) yields the identity's code.
uint32_t compressQuat(const WireQuat& q);

// Exact inverse layout. False when the three stored components already exceed unit norm, which
// no compressed unit quaternion does; `out` is then the identity.
bool decompressQuat(uint32_t code, WireQuat& out);

}  // namespace ns::crtp
