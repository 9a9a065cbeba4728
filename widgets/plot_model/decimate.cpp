#include "widgets/plot_model/decimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ns::widgets {
namespace {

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
    if (req.left_context && first > 0 && first <= ring.size()) {
        const TimedValue& s = ring.at(first - 1);
        out.append(QPointF(s.time_s - req.x_origin_s, s.value * req.y_scale));
    }
    const std::size_t n = end - first;
    const int columns = std::max(1, req.columns);
    if (n <= 2 * static_cast<std::size_t>(columns)) {
        out.reserve(out.size() + static_cast<qsizetype>(n));
        for (std::size_t i = first; i < end; ++i) {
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

void simplifyPolyline(QList<QPointF>& points, double x_scale, double y_scale, double tolerance) {
    const qsizetype n = points.size();
    if (n < 3 || !(tolerance > 0.0) || !(x_scale > 0.0) || !(y_scale > 0.0)) {
        return;
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // Sliding cone: every point skipped since the last kept one (the anchor) must stay within the
    // tolerance band of the segment, which bounds the slope [lo, hi] that segment may have. Writes
    // go to index `kept`, never ahead of the point being read.
    const auto px = [&](qsizetype i) {
        return QPointF(points[i].x() * x_scale, points[i].y() * y_scale);
    };
    qsizetype kept = 1;  // points[0] stays
    QPointF anchor = px(0);
    qsizetype last = -1;  // the farthest point the current segment can end at
    double lo = -kInf;
    double hi = kInf;
    for (qsizetype i = 1; i < n; ++i) {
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
    points.resize(kept);
}

}  // namespace ns::widgets
