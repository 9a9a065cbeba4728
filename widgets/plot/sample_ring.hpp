#pragma once
// A fixed-capacity ring of (time, value) samples for one (vehicle, variable) trace. The capacity
// is set once (history length × telemetry rate), so a long session never grows memory; the oldest
// sample is overwritten when full. Times are expected in arrival order (non-decreasing); a sample
// older than the newest one is dropped so binary search over time stays valid.
#include <cstddef>
#include <vector>

namespace ns::widgets {

struct TimedValue {
    double time_s = 0.0;
    double value = 0.0;
};

class SampleRing {
public:
    explicit SampleRing(std::size_t capacity);

    // false if the sample was dropped (older than the newest).
    bool push(double time_s, double value);
    void clear();

    std::size_t size() const { return size_; }
    std::size_t capacity() const { return buf_.size(); }
    bool empty() const { return size_ == 0; }
    // i = 0 is the oldest sample still held.
    const TimedValue& at(std::size_t i) const { return buf_[(head_ + i) % buf_.size()]; }
    const TimedValue& newest() const { return at(size_ - 1); }
    // Index of the first sample with time_s >= t (size() if none).
    std::size_t lowerBound(double t) const;

private:
    std::vector<TimedValue> buf_;
    std::size_t head_ = 0;  // index of the oldest sample
    std::size_t size_ = 0;
};

}  // namespace ns::widgets
