#pragma once
// Raw motion-capture frames in the flight log (docs/log-format.md, table `mocap_frames`, format
// version 2): every frame the station received from its mocap source, as the source gave it —
// before the frame alignment, every body of it (ids no vehicle has, bodies the cameras lost) —
// so that a recording can be replayed into a station (app/station/mocap_replay.hpp) and shows
// what the station saw, occlusions included. Plain C++, no Qt and nothing of the station: the
// station converts its MocapFrame to and from these.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace ns::rec {

struct RecordedBody {
    int32_t id = 0;        // the mocap system's rigid-body id
    bool tracked = false;  // false: the system lost the body in this frame
    float position_m[3] = {0.0f, 0.0f, 0.0f};
    float q_mv[4] = {1.0f, 0.0f, 0.0f, 0.0f};  // [w x y z], the marker frame's attitude
    float mean_error_m = 0.0f;
};

struct RecordedMocapFrame {
    int64_t row = 0;   // the frame's rowid in the log (arrival order), set by the reader
    double t_s = 0.0;  // station time of arrival, seconds since the recording started
    uint64_t frame_number = 0;
    double source_t_s = 0.0;          // the source's own timestamp (Motive: seconds since start)
    std::optional<double> latency_s;  // exposure to transmit, when the source tells
    std::vector<RecordedBody> bodies;
};

// One body in the `bodies` blob: int32 id, uint32 flags (bit 0: tracked), then float32 x y z,
// qw qx qy qz and mean_error_m; little-endian, 40 bytes.
inline constexpr std::size_t kRecordedBodyBytes = 40;
// More bodies than this in one frame is not a motion-capture frame (the writer refuses it).
inline constexpr std::size_t kMaxRecordedBodies = 4096;

std::vector<unsigned char> encodeRecordedBodies(std::span<const RecordedBody> bodies);
// Nothing when the blob is not a whole number of bodies (a damaged row).
std::optional<std::vector<RecordedBody>> decodeRecordedBodies(std::span<const unsigned char> blob);

// Every number finite and the time within the log's limits (log_limits.hpp).
bool plausibleRecordedFrame(const RecordedMocapFrame& frame);

}  // namespace ns::rec
