#include "widgets/plot_model/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ns::widgets {
namespace {

constexpr double kBreak = std::numeric_limits<double>::quiet_NaN();

// Points in time order (x = time), read in place as samples: the log viewer's exact samples
// are decimated without a copy into a TimeSeries.
class PointSamples {
public:
    explicit PointSamples(const QList<QPointF>& points) : points_(points) {}
    std::size_t size() const { return static_cast<std::size_t>(points_.size()); }
    TimedValue at(std::size_t i) const {
        const QPointF& p = points_[static_cast<qsizetype>(i)];
        return {p.x(), p.y()};
    }
    std::size_t lowerBound(double t) const {
        const auto it = std::lower_bound(points_.begin(), points_.end(), t,
                                         [](const QPointF& p, double x) { return p.x() < x; });
        return static_cast<std::size_t>(it - points_.begin());
    }

private:
    const QList<QPointF>& points_;
};

// Samples: size(), at(i) with time_s and value, lowerBound(t) — a TimeSeries or PointSamples.
// One decimation: the window [first, end) of the samples into `out`, as named steps.
template <class Samples>
class Decimation {
public:
    Decimation(const Samples& ring, const DecimateRequest& req, QList<QPointF>& out)
        : ring_(ring), req_(req), out_(out) {
        first_ = ring.lowerBound(req.t0_s);
        end_ = first_;
        while (end_ < ring.size() && ring.at(end_).time_s <= req.t1_s) {
            ++end_;
        }
        context_ = req.left_context && first_ > 0 && first_ <= ring.size();
    }

    ValueRange run() {
        out_.clear();
        if (context_) {
            const TimedValue& s = ring_.at(first_ - 1);
            out_.append(QPointF(s.time_s - req_.x_origin_s, s.value * req_.y_scale));
        }
        const int columns = std::max(1, req_.columns);
        if (end_ - first_ <= 2 * static_cast<std::size_t>(columns)) {
            exact();
        } else {
            byColumn(columns);
        }
        return range_;
    }

private:
    void put(std::size_t i) {
        const TimedValue& s = ring_.at(i);
        const double y = s.value * req_.y_scale;
        out_.append(QPointF(s.time_s - req_.x_origin_s, y));
        range_.include(y);
    }
    // Whether sample i follows the one before it (the left context too) after a gap.
    bool gapBefore(std::size_t i) const {
        if (!req_.max_gap_s || i == 0 || (i == first_ && !context_)) {
            return false;
        }
        return ring_.at(i).time_s - ring_.at(i - 1).time_s > *req_.max_gap_s;
    }
    void putBreak(std::size_t i) {
        const double mid = 0.5 * (ring_.at(i - 1).time_s + ring_.at(i).time_s);
        out_.append(QPointF(mid - req_.x_origin_s, kBreak));
    }
    void exact() {
        out_.reserve(out_.size() + static_cast<qsizetype>(end_ - first_));
        for (std::size_t i = first_; i < end_; ++i) {
            if (gapBefore(i)) {
                putBreak(i);
            }
            put(i);
        }
    }
    void flush(std::size_t lo, std::size_t hi) {
        if (lo == hi) {
            put(lo);
        } else {
            put(std::min(lo, hi));
            put(std::max(lo, hi));
        }
    }
    void byColumn(int columns) {
        out_.reserve(out_.size() + 2 * columns);
        const double span = req_.t1_s - req_.t0_s;
        const double per_s = span > 0.0 ? columns / span : 0.0;
        int column = -1;
        std::size_t lo = first_;
        std::size_t hi = first_;
        for (std::size_t i = first_; i < end_; ++i) {
            const TimedValue& s = ring_.at(i);
            if (gapBefore(i)) {
                if (column >= 0) {
                    flush(lo, hi);  // the column before the gap ends there
                }
                putBreak(i);
                column = -1;
            }
            const int c = std::clamp(static_cast<int>(std::floor((s.time_s - req_.t0_s) * per_s)),
                                     0, columns - 1);
            if (c != column) {
                if (column >= 0) {
                    flush(lo, hi);
                }
                column = c;
                lo = hi = i;
                continue;
            }
            lo = s.value < ring_.at(lo).value ? i : lo;
            hi = s.value > ring_.at(hi).value ? i : hi;
        }
        if (column >= 0) {
            flush(lo, hi);
        }
    }

    const Samples& ring_;
    const DecimateRequest& req_;
    QList<QPointF>& out_;
    ValueRange range_;
    std::size_t first_ = 0;
    std::size_t end_ = 0;
    bool context_ = false;
};

template <class Samples>
ValueRange decimateSamples(const Samples& ring, const DecimateRequest& req, QList<QPointF>& out) {
    return Decimation<Samples>(ring, req, out).run();
}

}  // namespace

ValueRange decimateMinMax(const TimeSeries& series, const DecimateRequest& req,
                          QList<QPointF>& out) {
    return decimateSamples(series, req, out);
}

ValueRange decimateMinMax(const QList<QPointF>& points, const DecimateRequest& req,
                          QList<QPointF>& out) {
    return decimateSamples(PointSamples(points), req, out);
}

std::optional<double> typicalInterval_s(const TimeSeries& series) {
    constexpr std::size_t kIntervals = 33;
    const std::size_t n = series.size();
    if (n < 2) {
        return std::nullopt;
    }
    std::vector<double> dt;
    const std::size_t from = n > kIntervals + 1 ? n - kIntervals - 1 : 0;
    for (std::size_t i = from + 1; i < n; ++i) {
        dt.push_back(series.at(i).time_s - series.at(i - 1).time_s);
    }
    std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
    return dt[dt.size() / 2];
}

std::optional<double> gapThreshold_s(const TimeSeries& series, double floor_s) {
    const auto dt = typicalInterval_s(series);
    if (!dt || !(*dt > 0.0)) {
        return std::nullopt;
    }
    return std::max(kGapIntervals * *dt, floor_s);
}

namespace {
// simplifyPolyline over points[begin, end), a run without break points, written from `kept` on.
qsizetype simplifyRun(QList<QPointF>& points, qsizetype begin, qsizetype end, qsizetype kept,
                      double x_scale, double y_scale, double tolerance);
}  // namespace

void simplifyPolyline(QList<QPointF>& points, double x_scale, double y_scale, double tolerance) {
    if (points.size() < 3 || !(tolerance > 0.0) || !(x_scale > 0.0) || !(y_scale > 0.0)) {
        return;
    }
    qsizetype kept = 0;
    qsizetype begin = 0;
    const qsizetype n = points.size();
    for (qsizetype i = 0; i <= n; ++i) {
        if (i < n && !isBreakPoint(points[i])) {
            continue;
        }
        kept = simplifyRun(points, begin, i, kept, x_scale, y_scale, tolerance);
        if (i < n) {
            points[kept++] = points[i];  // the break itself
        }
        begin = i + 1;
    }
    points.resize(kept);
}

namespace {
qsizetype simplifyRun(QList<QPointF>& points, qsizetype begin, qsizetype end, qsizetype kept,
                      double x_scale, double y_scale, double tolerance) {
    if (end - begin < 3) {
        for (qsizetype i = begin; i < end; ++i) {
            points[kept++] = points[i];
        }
        return kept;
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // Sliding cone: every point skipped since the last kept one (the anchor) must stay within the
    // tolerance band of the segment, which bounds the slope [lo, hi] that segment may have. Writes
    // go to index `kept`, never ahead of the point being read.
    const auto px = [&](qsizetype i) {
        return QPointF(points[i].x() * x_scale, points[i].y() * y_scale);
    };
    points[kept++] = points[begin];  // the run's first point stays
    QPointF anchor = px(begin);
    qsizetype last = -1;  // the farthest point the current segment can end at
    double lo = -kInf;
    double hi = kInf;
    for (qsizetype i = begin + 1; i < end; ++i) {
        const QPointF q = px(i);
        double dx = q.x() - anchor.x();
        if (dx > 0.0) {
            const double slope = (q.y() - anchor.y()) / dx;
            if (slope >= lo && slope <= hi) {
                lo = std::max(lo, (q.y() - tolerance - anchor.y()) / dx);
                hi = std::min(hi, (q.y() + tolerance - anchor.y()) / dx);
                last = i;
                continue;
            }
        }
        if (last >= 0) {
            // q is out of reach: the segment ends at points[last] (= i − 1) and a new one starts.
            points[kept++] = points[last];
            anchor = px(last);
            dx = q.x() - anchor.x();
            if (dx > 0.0) {
                lo = (q.y() - tolerance - anchor.y()) / dx;
                hi = (q.y() + tolerance - anchor.y()) / dx;
                last = i;
                continue;
            }
        }
        // Not to the right of the anchor: keep it as a vertex of its own.
        points[kept++] = points[i];
        anchor = q;
        lo = -kInf;
        hi = kInf;
        last = -1;
    }
    if (last >= 0) {
        points[kept++] = points[last];
    }
    return kept;
}
}  // namespace

}  // namespace ns::widgets
