#include "widgets/log_viewer/log_stats.hpp"

#include <algorithm>
#include <cmath>

namespace ns::widgets {

SeriesStats computeStats(const QList<QPointF>& samples) {
    SeriesStats s;
    if (samples.isEmpty()) {
        return s;
    }
    s.min = samples.front().y();
    s.max = s.min;
    double sum = 0.0;
    double sum2 = 0.0;
    for (const auto& p : samples) {
        sum += p.y();
        sum2 += p.y() * p.y();
        s.min = std::min(s.min, p.y());
        s.max = std::max(s.max, p.y());
    }
    s.n = samples.size();
    s.mean = sum / static_cast<double>(s.n);
    s.rms = std::sqrt(sum2 / static_cast<double>(s.n));
    return s;
}

std::optional<double> interpolateAt(const QList<QPointF>& samples, double t_s) {
    if (samples.isEmpty() || t_s < samples.front().x() || t_s > samples.back().x()) {
        return std::nullopt;
    }
    const auto it = std::lower_bound(samples.begin(), samples.end(), t_s,
                                     [](const QPointF& p, double t) { return p.x() < t; });
    if (it->x() == t_s || it == samples.begin()) {
        return it->y();
    }
    const QPointF& b = *it;
    const QPointF& a = *(it - 1);
    const double w = (t_s - a.x()) / (b.x() - a.x());
    return a.y() + w * (b.y() - a.y());
}

std::optional<QPointF> sampleAtOrBefore(const QList<QPointF>& samples, double t_s,
                                        double max_age_s) {
    const auto it = std::upper_bound(samples.begin(), samples.end(), t_s,
                                     [](double t, const QPointF& p) { return t < p.x(); });
    if (it == samples.begin()) {
        return std::nullopt;
    }
    const QPointF p = *(it - 1);
    if (t_s - p.x() > max_age_s) {
        return std::nullopt;
    }
    return p;
}

std::optional<RmseResult> rmseBetween(const QList<QPointF>& a, const QList<QPointF>& b) {
    double sum2 = 0.0;
    int64_t pairs = 0;
    for (const auto& p : a) {
        if (const auto v = interpolateAt(b, p.x())) {
            const double d = p.y() - *v;
            sum2 += d * d;
            ++pairs;
        }
    }
    if (pairs == 0) {
        return std::nullopt;
    }
    return RmseResult{std::sqrt(sum2 / static_cast<double>(pairs)), pairs};
}

}  // namespace ns::widgets
