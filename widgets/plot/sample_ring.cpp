#include "widgets/plot/sample_ring.hpp"

namespace ns::widgets {

SampleRing::SampleRing(std::size_t capacity) : buf_(capacity == 0 ? 1 : capacity) {}

bool SampleRing::push(double time_s, double value) {
    if (size_ > 0 && time_s < newest().time_s) {
        return false;
    }
    if (size_ < buf_.size()) {
        buf_[(head_ + size_) % buf_.size()] = {time_s, value};
        ++size_;
    } else {
        buf_[head_] = {time_s, value};
        head_ = (head_ + 1) % buf_.size();
    }
    return true;
}

void SampleRing::clear() {
    head_ = 0;
    size_ = 0;
}

std::size_t SampleRing::lowerBound(double t) const {
    std::size_t lo = 0;
    std::size_t hi = size_;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (at(mid).time_s < t) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}

}  // namespace ns::widgets
