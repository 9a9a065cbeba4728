#include "app/station/frame_order.hpp"

namespace ns::station {

FrameOrder::FrameOrder(std::chrono::nanoseconds restart_after) : restart_after_(restart_after) {}

FrameOrder::Verdict FrameOrder::check(uint64_t frame_number, std::chrono::nanoseconds received) {
    if (last_ && frame_number == *last_) {
        return Verdict::Repeat;
    }
    if (last_ && frame_number < *last_) {
        if (!backwards_since_) {
            backwards_since_ = received;
        }
        if (received - *backwards_since_ < restart_after_) {
            return Verdict::Backwards;
        }
    }
    last_ = frame_number;
    backwards_since_.reset();
    return Verdict::New;
}

void FrameOrder::reset() {
    last_.reset();
    backwards_since_.reset();
}

}  // namespace ns::station
