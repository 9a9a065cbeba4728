#include "widgets/plot_model/plot_event.hpp"

#include <iterator>

namespace ns::widgets {
namespace {

struct KindRow {
    EventKind kind;
    const char* key;  // as recorded
    EventStyle style;
};

// Flight events in colour, alarms with solid lines; link and bookkeeping events neutral.
const KindRow kKinds[] = {
    {EventKind::Takeoff, "takeoff", {QColor(0, 150, 0), "takeoff", Qt::DashLine}},
    {EventKind::Landing, "landing", {QColor(0, 90, 200), "landing", Qt::DashLine}},
    {EventKind::Collision, "collision", {QColor(220, 0, 0), "collision", Qt::SolidLine}},
    {EventKind::EmergencyStop, "estop", {QColor(200, 0, 200), "e-stop", Qt::SolidLine}},
    {EventKind::LinkLost, "link_lost", {QColor(230, 120, 0), "link lost", Qt::SolidLine}},
    {EventKind::LinkUp, "link_up", {QColor(120, 120, 120), "link up", Qt::DotLine}},
    {EventKind::Mode, "mode", {QColor(120, 120, 120), "mode", Qt::DotLine}},
    {EventKind::Note, "note", {QColor(120, 120, 120), "note", Qt::DotLine}},
    {EventKind::Other, "other", {QColor(120, 120, 120), "event", Qt::DotLine}},
};

const KindRow& rowOf(EventKind kind) {
    for (const KindRow& r : kKinds) {
        if (r.kind == kind) {
            return r;
        }
    }
    return kKinds[std::size(kKinds) - 1];
}

constexpr double kMarkerWidth_px = 1.5;

}  // namespace

const EventStyle& eventStyle(EventKind kind) {
    return rowOf(kind).style;
}

EventKind eventKindFromString(QStringView recorded) {
    for (const KindRow& r : kKinds) {
        if (r.kind != EventKind::Other && recorded == QLatin1String(r.key)) {
            return r.kind;
        }
    }
    return EventKind::Other;
}

const char* eventKindKey(EventKind kind) {
    return rowOf(kind).key;
}

PlotEvent recordedEvent(double time_s, int vehicle, const QString& kind, const QString& text) {
    return PlotEvent{time_s, vehicle, eventKindFromString(kind), text, kind, {}};
}

QString eventLabel(const PlotEvent& event) {
    QString label = event.kind == EventKind::Other && !event.recorded_kind.isEmpty()
                        ? event.recorded_kind
                        : QString::fromLatin1(eventStyle(event.kind).label);
    if (!event.vehicle_name.isEmpty()) {
        label += QLatin1Char(' ') + event.vehicle_name;
    } else if (event.vehicle >= 0) {
        label += QStringLiteral(" cf%1").arg(event.vehicle);
    }
    return label;
}

QPen eventPen(EventKind kind) {
    const EventStyle& s = eventStyle(kind);
    QPen pen(s.color, kMarkerWidth_px, s.line);
    pen.setCosmetic(true);
    return pen;
}

}  // namespace ns::widgets
