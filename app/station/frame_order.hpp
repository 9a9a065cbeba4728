#pragma once
// Whether a mocap frame continues its stream, by frame number. The same frame twice (it came on
// both of a client's sockets, or the network repeated it) and a frame from the past (reordered
// on the way) are refused: a pose must never step back in time. A server that restarted counts
// from 1 again: its frames are taken after `restart_after` of nothing but old numbers, or at
// once after reset() (a new server session).
#include <chrono>
#include <cstdint>
#include <optional>

namespace ns::station {

class FrameOrder {
public:
    enum class Verdict : uint8_t { New, Repeat, Backwards };

    explicit FrameOrder(std::chrono::nanoseconds restart_after = std::chrono::seconds(1));

    // `received`: when the frame arrived (any clock, the same for every call).
    Verdict check(uint64_t frame_number, std::chrono::nanoseconds received);
    void reset();

private:
    std::chrono::nanoseconds restart_after_;
    std::optional<uint64_t> last_;
    std::optional<std::chrono::nanoseconds> backwards_since_;
};

}  // namespace ns::station
