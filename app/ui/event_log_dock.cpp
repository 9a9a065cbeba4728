#include "app/ui/event_log_dock.hpp"

#include <algorithm>

#include "app/ui/engine_messages.hpp"

namespace ns::ui {

namespace {

const char* kindKey(ns::station::StationEventKind kind) {
    switch (kind) {
        case ns::station::StationEventKind::Refusal:
            return kEventKindRefusal;
        case ns::station::StationEventKind::Console:
            return kEventKindConsole;
        case ns::station::StationEventKind::Event:
            break;
    }
    return kEventKindEvent;
}

}  // namespace

EventLogDock::EventLogDock(ns::station::Station& station, QWidget* parent)
    : QDockWidget(tr("Event log"), parent), station_(station), origin_(station.engine().now()) {
    setObjectName(QStringLiteral("eventLog"));
    model_ = new EventLogModel(this);
    view_ = new EventLogView(model_, this);
    for (const std::string& name : station.engine().vehicleNames()) {
        view_->offerVehicle(QString::fromStdString(name));
    }
    setWidget(view_);
    connect(view_, &EventLogView::filterChanged, this,
            [this](const QString& vehicle, const QString& kind) {
                const bool console = !vehicle.isEmpty() && kind == QLatin1String(kEventKindConsole);
                setWindowTitle(console ? tr("Console of %1").arg(vehicle) : tr("Event log"));
            });
    // Queued: the station raises events on its own thread. Connected before the history is
    // read, so nothing falls between the two; the sequence numbers drop what both bring.
    connect(&station, &ns::station::Station::stationEvent, this,
            [this](const ns::station::StationEvent& e) { addStationEvent(e); });
    const auto history = station.engine().events();  // the session's first connect steps
    if (!history.empty()) {
        origin_ = std::min(origin_, history.front().time);
    }
    for (const auto& e : history) {
        addStationEvent(e);
    }
}

double EventLogDock::secondsAt(ns::station::Nanos t) const {
    return std::chrono::duration<double>(t - origin_).count();
}

void EventLogDock::addStationEvent(const ns::station::StationEvent& e) {
    if (e.sequence <= last_sequence_) {
        return;
    }
    last_sequence_ = e.sequence;
    // A console line's own words, without the "console: " the English log puts before them.
    const bool console = e.kind == ns::station::StationEventKind::Console && !e.what.args.empty();
    const QString text = console ? QString::fromStdString(e.what.args.front()) : engineText(e);
    model_->append({secondsAt(e.time), QString::fromStdString(e.vehicle),
                    QString::fromLatin1(kindKey(e.kind)), text});
}

void EventLogDock::addConsoleEntry(const QString& kind, const QString& vehicle,
                                   const QString& text) {
    model_->append({secondsAt(station_.engine().now()), vehicle, kind, text});
}

void EventLogDock::showConsoleOf(const QString& vehicle) {
    view_->setSearch(QString());
    view_->showOnly(vehicle, QString::fromLatin1(kEventKindConsole));
    show();
    raise();
}

void EventLogDock::showEverything() {
    view_->setSearch(QString());
    view_->showOnly(QString(), QString());
    show();
    raise();
}

}  // namespace ns::ui
