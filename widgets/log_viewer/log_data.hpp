#pragma once
// Plain data the log viewer's views take. They never see a file: the application hands them a
// LogDataSource (app/ui adapts the recorder's LogReader to it) and the listings it read.
#include <QList>
#include <QPointF>
#include <QString>
#include <cstdint>
#include <limits>

#include "widgets/plot_model/plot_event.hpp"

namespace ns::widgets {

struct LogChannelDesc {
    int id = 0;  // the source's channel id
    int vehicle = 0;
    QString vehicle_name;
    QString name;  // "stateEstimate.x"
    QString unit;
    QString kind;  // telemetry | mocap | setpoint | gamepad
};

struct LogVehicleDesc {
    int id = 0;
    QString name;
};

// Min/max of one time bucket; n == 0: no data there.
struct LogBucket {
    double t0_s = 0.0;
    double t1_s = 0.0;
    double vmin = std::numeric_limits<double>::quiet_NaN();
    double vmax = std::numeric_limits<double>::quiet_NaN();
    int64_t n = 0;
};

struct LogEnvelope {
    QList<LogBucket> buckets;
    int64_t samples = 0;  // samples in the chunks that overlap the range
    int64_t chunks = 0;   // stored chunks that overlap the range
};

// What the views ask of a recording. Called from the viewer's fetch thread and from the GUI
// thread, so implementations must be thread-safe.
class LogDataSource {
public:
    virtual ~LogDataSource() = default;
    // Per-bucket min/max from stored summaries only (fast over hours of data).
    virtual LogEnvelope overview(int channel, double t0_s, double t1_s, int buckets) const = 0;
    // Every stored sample in [t0_s, t1_s], in time order (x = t_s, y = value).
    virtual QList<QPointF> samples(int channel, double t0_s, double t1_s) const = 0;
};

// How a shown value relates to the stored one: shown = value × scale + offset.
struct SeriesTransform {
    double scale = 1.0;
    double offset = 0.0;
    double apply(double v) const { return v * scale + offset; }
};

}  // namespace ns::widgets
