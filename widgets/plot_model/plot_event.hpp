#pragma once
// Events on a time axis (a landing, a collision, an e-stop, …), live or from a recording, and
// the one table that says how each kind looks. The recorder stores a kind as a string
// ("landing", "estop", …, app/station/station_recorder.cpp); eventKindFromString() is the one
// place that reads it, and a string it does not know gets the neutral style under its own name.
#include <QColor>
#include <QPen>
#include <QString>
#include <QStringView>
#include <cstdint>

namespace ns::widgets {

enum class EventKind : uint8_t {
    Takeoff,
    Landing,
    Collision,
    EmergencyStop,
    LinkLost,
    LinkUp,
    Mode,
    Note,
    Other,  // a kind this table does not know: neutral style
};

struct EventStyle {
    QColor color;
    const char* label;  // marker text (English, as the recorded kinds are)
    Qt::PenStyle line;  // the marker's vertical line
};

const EventStyle& eventStyle(EventKind kind);
// The recorded kind string → its kind; Other for anything unknown (or empty).
EventKind eventKindFromString(QStringView recorded);
// The string the recorder writes for a kind (Other: "other").
const char* eventKindKey(EventKind kind);

struct PlotEvent {
    double time_s = 0.0;
    int vehicle = -1;  // -1: the whole station
    EventKind kind = EventKind::Other;
    QString text;           // what happened, in words (the marker's tooltip)
    QString recorded_kind;  // the kind as the log named it; the label of an Other
    QString vehicle_name;   // the roster's name of `vehicle` ("cf5"); empty: "cf<vehicle>"
};

// A PlotEvent from a recorded kind string.
PlotEvent recordedEvent(double time_s, int vehicle, const QString& kind, const QString& text);
// The marker's text: the kind's label (an unknown kind: its recorded name) and the vehicle's
// name.
QString eventLabel(const PlotEvent& event);
// The marker line's pen.
QPen eventPen(EventKind kind);

}  // namespace ns::widgets
