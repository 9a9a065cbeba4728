// Port 6 (localization) decoders, including the compressed quaternion.
#include <cmath>

#include "core/crtp/localization.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::Localization, data, size);
    (void)locGenericTypeOf(p);
    if (const auto d = decodeExtPosition(p); accepted(d, p)) {
        require(samePayload(encodeExtPosition(*d), p));
    }
    if (const auto d = decodeExtPose(p); accepted(d, p)) {
        require(quatUsable(d->q));
        require(samePayload(encodeExtPose(*d), p));
    }
    if (const auto d = decodePackedPositions(p); accepted(d, p)) {
        require(d->count >= 1 && d->count <= kMaxPackedPositions);
        require(samePayload(*encodePackedPositions(std::span(d->items.data(), d->count)), p));
    }
    if (const auto d = decodePackedPoses(p); accepted(d, p)) {
        require(d->count >= 1 && d->count <= kMaxPackedPoses);
        for (uint8_t i = 0; i < d->count; ++i) {
            const WireQuat& q = d->items[i].q;
            const float n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
            require(std::fabs(n - 1.0f) < 1e-3f);
        }
        const auto again = encodePackedPoses(std::span(d->items.data(), d->count));
        require(again && decodePackedPoses(*again).ok());
    }
    (void)accepted(decodeLocEmergencyStop(p), p);
    (void)accepted(decodeLocEmergencyStopWatchdog(p), p);
    // Raw codes: whatever decompresses is a unit quaternion.
    if (size >= 4) {
        const uint32_t code =
            data[0] | (data[1] << 8) | (data[2] << 16) | (static_cast<uint32_t>(data[3]) << 24);
        WireQuat q;
        if (decompressQuat(code, q)) {
            require(quatUsable(q));
        }
    }
    return 0;
}
