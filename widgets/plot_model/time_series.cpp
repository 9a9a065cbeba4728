#include "widgets/plot_model/time_series.hpp"

#include <algorithm>
#include <cmath>

namespace ns::widgets {

void ValueRange::include(double v) {
    if (!valid) {
        min = max = v;
        valid = true;
        return;
    }
    min = std::min(min, v);
    max = std::max(max, v);
}

void ValueRange::include(const ValueRange& r) {
    if (r.valid) {
        include(r.min);
        include(r.max);
    }
}

TimeSeries::TimeSeries(std::size_t capacity) : buf_(capacity == 0 ? 1 : capacity), bounded_(true) {}

TimeSeries TimeSeries::fromPoints(const QList<QPointF>& points) {
    TimeSeries s;
    s.buf_.reserve(static_cast<std::size_t>(points.size()));
    for (const QPointF& p : points) {
        s.push(p.x(), p.y());
    }
    return s;
}

bool TimeSeries::push(double time_s, double value) {
    if (size_ > 0 && time_s < newest().time_s) {
        return false;
    }
    if (!bounded_) {
        buf_.push_back({time_s, value});
        ++size_;
    } else if (size_ < buf_.size()) {
        buf_[(head_ + size_) % buf_.size()] = {time_s, value};
        ++size_;
    } else {
        buf_[head_] = {time_s, value};
        head_ = (head_ + 1) % buf_.size();
    }
    return true;
}

void TimeSeries::clear() {
    if (!bounded_) {
        buf_.clear();
    }
    head_ = 0;
    size_ = 0;
}

std::size_t TimeSeries::lowerBound(double t) const {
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

std::size_t TimeSeries::upperBound(double t) const {
    std::size_t lo = 0;
    std::size_t hi = size_;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (at(mid).time_s <= t) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}

ValueRange TimeSeries::valueRange(double t0_s, double t1_s) const {
    ValueRange r;
    const std::size_t end = upperBound(t1_s);
    for (std::size_t i = lowerBound(t0_s); i < end; ++i) {
        const double v = at(i).value;
        if (std::isfinite(v)) {
            r.include(v);
        }
    }
    return r;
}

QList<QPointF> TimeSeries::points(double x_origin_s) const {
    QList<QPointF> out;
    out.reserve(static_cast<qsizetype>(size_));
    for (std::size_t i = 0; i < size_; ++i) {
        const TimedValue& s = at(i);
        out.append(QPointF(s.time_s - x_origin_s, s.value));
    }
    return out;
}

}  // namespace ns::widgets
