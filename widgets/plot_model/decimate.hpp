#pragma once
// Min/max decimation for drawing (the live docks per frame, the log viewer's fetch thread when
// a window holds too many exact samples): a window of samples is split into as many time columns as
// the plot has pixel columns, and each column keeps only its smallest and its largest sample, in
// the order they happened. Whatever the sample rate, a spike between two pixels still reaches the
// screen, and a series never carries more than two points per pixel.
#include <QList>
#include <QPointF>
#include <optional>

#include "widgets/plot_model/time_series.hpp"

namespace ns::widgets {

struct DecimateRequest {
    double t0_s = 0.0;         // window start
    double t1_s = 1.0;         // window end (inclusive)
    int columns = 1;           // pixel columns across the window
    double x_origin_s = 0.0;   // emitted x = time_s − x_origin_s (a plot axis relative to "now")
    double y_scale = 1.0;      // emitted y = value × y_scale (e.g. rad → deg)
    bool left_context = true;  // prepend the last sample before t0
    // Samples further apart than this are not joined: a break point (finite x in the middle of
    // the gap, y = NaN, which TraceItem does not draw through) goes between them. Empty: always
    // joined.
    std::optional<double> max_gap_s;
};

// The usual time between samples over the newest ones (the median of up to 33 intervals), so a
// gap is judged against the series' own rate; empty with fewer than two samples.
std::optional<double> typicalInterval_s(const TimeSeries& series);
// A sample interval longer than this many typical intervals is a gap in the telemetry, not a
// lost packet or two (docs/station.md, "Live plots").
inline constexpr double kGapIntervals = 5.0;
// max_gap_s for a series: kGapIntervals typical intervals, at least `floor_s`.
std::optional<double> gapThreshold_s(const TimeSeries& series, double floor_s = 0.0);
// Whether a point is a break between two runs of a line.
inline bool isBreakPoint(const QPointF& p) {
    return !(p.y() == p.y());
}

// Replaces `out` with the decimated points. If the window holds at most two samples per column
// the samples go out unchanged. With left_context the last sample before t0 is prepended so the
// line reaches the left edge. Returns the range of the emitted y values inside the window.
ValueRange decimateMinMax(const TimeSeries& series, const DecimateRequest& req,
                          QList<QPointF>& out);
// The same over points in time order (x = time, y = value), as a LogDataSource returns them.
ValueRange decimateMinMax(const QList<QPointF>& points, const DecimateRequest& req,
                          QList<QPointF>& out);

// Drops the points of a polyline (x strictly increasing) that lie within `tolerance` of the line
// drawn without them, measured vertically after scaling x by x_scale and y by y_scale (pixels
// per unit): on screen the line looks the same, but a smooth stretch needs a handful of points
// instead of one per sample. The first and the last point always stay, and so do break points
// and the ends of the runs between them. In place; one pass.
void simplifyPolyline(QList<QPointF>& points, double x_scale, double y_scale, double tolerance);

}  // namespace ns::widgets
