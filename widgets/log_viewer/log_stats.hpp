#pragma once
// Statistics over a visible range, on exact samples (x = t_s, y = value as shown).
#include <QList>
#include <QPointF>
#include <cstdint>
#include <optional>

namespace ns::widgets {

struct SeriesStats {
    int64_t n = 0;
    double mean = 0.0;
    double min = 0.0;
    double max = 0.0;
    double rms = 0.0;
};

SeriesStats computeStats(const QList<QPointF>& samples);

// The value of a sampled signal at t by linear interpolation between its neighbours; empty
// outside [first, last] sample time.
std::optional<double> interpolateAt(const QList<QPointF>& samples, double t_s);

// The last sample at or before t_s (what the signal last said), if any within max_age_s.
std::optional<QPointF> sampleAtOrBefore(const QList<QPointF>& samples, double t_s,
                                        double max_age_s);

// RMSE between two traces sampled at different times: b is interpolated at each sample time of
// a that lies within b's time span. Empty when they do not overlap.
struct RmseResult {
    double rmse = 0.0;
    int64_t pairs = 0;
};
std::optional<RmseResult> rmseBetween(const QList<QPointF>& a, const QList<QPointF>& b);

}  // namespace ns::widgets
