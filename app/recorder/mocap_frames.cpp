#include "app/recorder/mocap_frames.hpp"

#include <bit>
#include <cmath>

#include "app/recorder/log_limits.hpp"

namespace ns::rec {
namespace {

void put32(std::vector<unsigned char>& out, uint32_t u) {
    for (int shift = 0; shift < 32; shift += 8) {
        out.push_back(static_cast<unsigned char>(u >> shift));
    }
}

uint32_t get32(std::span<const unsigned char> b, std::size_t at) {
    return static_cast<uint32_t>(b[at]) | (static_cast<uint32_t>(b[at + 1]) << 8) |
           (static_cast<uint32_t>(b[at + 2]) << 16) | (static_cast<uint32_t>(b[at + 3]) << 24);
}

}  // namespace

std::vector<unsigned char> encodeRecordedBodies(std::span<const RecordedBody> bodies) {
    std::vector<unsigned char> out;
    out.reserve(bodies.size() * kRecordedBodyBytes);
    for (const RecordedBody& b : bodies) {
        put32(out, static_cast<uint32_t>(b.id));
        put32(out, b.tracked ? 1u : 0u);
        const float values[] = {b.position_m[0], b.position_m[1], b.position_m[2], b.q_mv[0],
                                b.q_mv[1],       b.q_mv[2],       b.q_mv[3],       b.mean_error_m};
        for (float v : values) {
            put32(out, std::bit_cast<uint32_t>(v));
        }
    }
    return out;
}

std::optional<std::vector<RecordedBody>> decodeRecordedBodies(std::span<const unsigned char> blob) {
    if (blob.size() % kRecordedBodyBytes != 0 ||
        blob.size() / kRecordedBodyBytes > kMaxRecordedBodies) {
        return std::nullopt;
    }
    std::vector<RecordedBody> out(blob.size() / kRecordedBodyBytes);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const std::size_t at = i * kRecordedBodyBytes;
        RecordedBody& b = out[i];
        b.id = static_cast<int32_t>(get32(blob, at));
        b.tracked = (get32(blob, at + 4) & 1u) != 0;
        float* fields[] = {&b.position_m[0], &b.position_m[1], &b.position_m[2], &b.q_mv[0],
                           &b.q_mv[1],       &b.q_mv[2],       &b.q_mv[3],       &b.mean_error_m};
        for (std::size_t k = 0; k < 8; ++k) {
            *fields[k] = std::bit_cast<float>(get32(blob, at + 8 + 4 * k));
        }
    }
    return out;
}

bool plausibleRecordedFrame(const RecordedMocapFrame& frame) {
    if (!plausibleLogTime(frame.t_s) || !std::isfinite(frame.source_t_s) ||
        (frame.latency_s && !std::isfinite(*frame.latency_s)) ||
        frame.bodies.size() > kMaxRecordedBodies) {
        return false;
    }
    for (const RecordedBody& b : frame.bodies) {
        for (float v : {b.position_m[0], b.position_m[1], b.position_m[2], b.q_mv[0], b.q_mv[1],
                        b.q_mv[2], b.q_mv[3], b.mean_error_m}) {
            if (!std::isfinite(v)) {
                return false;
            }
        }
    }
    return true;
}

}  // namespace ns::rec
