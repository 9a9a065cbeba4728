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
template <class Samples>
ValueRange decimateSamples(const Samples& ring, const DecimateRequest& req, QList<QPointF>& out) {
    out.clear();
    ValueRange range;
    const std::size_t first = ring.lowerBound(req.t0_s);
    std::size_t end = first;
    while (end < ring.size() && ring.at(end).time_s <= req.t1_s) {
        ++end;
    }
    const auto put = [&](std::size_t i) {
        const TimedValue& s = ring.at(i);
        const double y = s.value * req.y_scale;
        out.append(QPointF(s.time_s - req.x_origin_s, y));
        range.include(y);
    };
    // Whether sample i follows sample i − 1 after a gap; if so the break point goes out.
    const auto breaksBefore = [&](std::size_t i) {
        if (!req.max_gap_s || i == 0) {
            return false;
        }
        const double t0 = ring.at(i - 1).time_s;
        const double t1 = ring.at(i).time_s;
        if (!(t1 - t0 > *req.max_gap_s)) {
            return false;
        }
        out.append(QPointF(0.5 * (t0 + t1) - req.x_origin_s, kBreak));
        return true;
    };
    const bool context = req.left_context && first > 0 && first <= ring.size();
    if (context) {
        const TimedValue& s = ring.at(first - 1);
        out.append(QPointF(s.time_s - req.x_origin_s, s.value * req.y_scale));
    }
    const std::size_t n = end - first;
    const int columns = std::max(1, req.columns);
    if (n <= 2 * static_cast<std::size_t>(columns)) {
        out.reserve(out.size() + static_cast<qsizetype>(n));
        for (std::size_t i = first; i < end; ++i) {
            if (i > first || context) {
                breaksBefore(i);
            }
            put(i);
        }
        return range;
    }
    out.reserve(out.size() + 2 * columns);
    const double span = req.t1_s - req.t0_s;
    const double per_s = span > 0.0 ? columns / span : 0.0;
    int column = -1;
    std::size_t lo = first;
    std::size_t hi = first;
    const auto flush = [&] {
        if (lo == hi) {
            put(lo);
        } else {
            put(std::min(lo, hi));
            put(std::max(lo, hi));
        }
    };
    for (std::size_t i = first; i < end; ++i) {
        const TimedValue& s = ring.at(i);
        if (req.max_gap_s && (i > first || context) &&
            s.time_s - ring.at(i - 1).time_s > *req.max_gap_s) {
            if (column >= 0) {
                flush();  // the column before the gap ends there
            }
            breaksBefore(i);
            column = -1;
        }
        const int c =
            std::clamp(static_cast<int>(std::floor((s.time_s - req.t0_s) * per_s)), 0, columns - 1);
        if (c != column) {
            if (column >= 0) {
                flush();
            }
            column = c;
            lo = hi = i;
            continue;
        }
        if (s.value < ring.at(lo).value) {
            lo = i;
        }
        if (s.value > ring.at(hi).value) {
            hi = i;
        }
    }
    if (column >= 0) {
        flush();
    }
    return range;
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
