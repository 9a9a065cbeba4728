#pragma once
// The one store of plotted samples: the (time, value) samples of one series in time order,
// with range queries, the min/max over a range and (decimate.hpp) min/max decimation for
// drawing. Live telemetry fills one per (vehicle, variable) as a fixed-capacity ring (history
// length × telemetry rate, so a long session never grows memory; the oldest sample is
// overwritten when full); the log viewer fills unbounded ones from what the log reader
// returned for the window on screen. Times must not decrease: a sample older than the newest
// is dropped, so binary search over time stays valid.
#include <QList>
#include <QPointF>
#include <cstddef>
#include <vector>

namespace ns::widgets {

struct TimedValue {
    double time_s = 0.0;
    double value = 0.0;
};

// The smallest and largest of some values; empty (valid = false) until one is included.
struct ValueRange {
    double min = 0.0;
    double max = 0.0;
    bool valid = false;
    void include(double v);
    void include(const ValueRange& r);
};

class TimeSeries {
public:
    TimeSeries() = default;                     // unbounded
    explicit TimeSeries(std::size_t capacity);  // a ring of this many samples (0 counts as 1)
    // Points in time order (x = time, y = value), as a LogDataSource returns them.
    static TimeSeries fromPoints(const QList<QPointF>& points);

    // false if the sample was dropped (older than the newest).
    bool push(double time_s, double value);
    void clear();

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    bool bounded() const { return bounded_; }
    // i = 0 is the oldest sample still held.
    const TimedValue& at(std::size_t i) const {
        return buf_[bounded_ ? (head_ + i) % buf_.size() : i];
    }
    const TimedValue& newest() const { return at(size_ - 1); }
    // Index of the first sample with time_s >= t (size() if none).
    std::size_t lowerBound(double t) const;
    // Index of the first sample with time_s > t (size() if none).
    std::size_t upperBound(double t) const;
    // The finite values with time in [t0_s, t1_s]; empty if there is none.
    ValueRange valueRange(double t0_s, double t1_s) const;
    // The samples as points (x = time − x_origin_s, y = value).
    QList<QPointF> points(double x_origin_s = 0.0) const;

private:
    std::vector<TimedValue> buf_;
    bool bounded_ = false;
    std::size_t head_ = 0;  // index of the oldest sample (a ring)
    std::size_t size_ = 0;
};

}  // namespace ns::widgets
