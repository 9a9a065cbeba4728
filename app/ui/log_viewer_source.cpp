#include "app/ui/log_viewer_source.hpp"

#include <map>

namespace ns::ui {

ns::widgets::LogEnvelope LogReaderSource::overview(int channel, double t0_s, double t1_s,
                                                   int buckets) const {
    const ns::rec::Overview o = reader_->overview(channel, t0_s, t1_s, buckets);
    ns::widgets::LogEnvelope e;
    e.samples = o.samples;
    e.chunks = o.chunks;
    e.buckets.reserve(static_cast<qsizetype>(o.buckets.size()));
    for (const auto& b : o.buckets) {
        e.buckets.append(ns::widgets::LogBucket{b.t0_s, b.t1_s, b.vmin, b.vmax, b.n});
    }
    return e;
}

QList<QPointF> LogReaderSource::samples(int channel, double t0_s, double t1_s) const {
    const auto s = reader_->samples(channel, t0_s, t1_s);
    QList<QPointF> out;
    out.reserve(static_cast<qsizetype>(s.size()));
    for (const auto& p : s) {
        out.append(QPointF(p.t_s, p.value));
    }
    return out;
}

LogListings logListings(const ns::rec::LogReader& reader) {
    LogListings l;
    std::map<int, QString> names;
    for (const auto& v : reader.vehicles()) {
        const QString name = QString::fromStdString(v.name);
        l.vehicles.append(ns::widgets::LogVehicleDesc{v.id, name});
        names[v.id] = name;
    }
    for (const auto& c : reader.channels()) {
        ns::widgets::LogChannelDesc d;
        d.id = c.id;
        d.vehicle = c.vehicle_id;
        d.vehicle_name = names.count(c.vehicle_id) ? names[c.vehicle_id]
                                                   : QStringLiteral("cf%1").arg(c.vehicle_id);
        d.name = QString::fromStdString(c.name);
        d.unit = QString::fromStdString(c.unit);
        d.kind = QString::fromStdString(c.kind);
        l.channels.append(d);
    }
    for (const auto& e : reader.events()) {
        ns::widgets::PlotEvent pe = ns::widgets::recordedEvent(e.t_s, e.vehicle_id.value_or(-1),
                                                               QString::fromStdString(e.kind),
                                                               QString::fromStdString(e.text));
        if (e.vehicle_id && names.count(*e.vehicle_id)) {
            pe.vehicle_name = names[*e.vehicle_id];  // the marker says "landing cf5", not "cf0"
        }
        l.events.append(pe);
    }
    const auto r = reader.timeRange();
    l.t0_s = r.t0_s;
    l.t1_s = r.empty() || r.t1_s <= r.t0_s ? r.t0_s + 1.0 : r.t1_s;
    return l;
}

}  // namespace ns::ui
