#include "app/ui/recorded_events_dock.hpp"

#include <map>

#include "app/recorder/log_reader.hpp"
#include "app/ui/event_log_view.hpp"

namespace ns::ui {

RecordedEventsDock::RecordedEventsDock(QWidget* parent) : QDockWidget(tr("Events"), parent) {
    setObjectName(QStringLiteral("recordedEvents"));
    model_ = new EventLogModel(this);
    view_ = new EventLogView(model_, this);
    setWidget(view_);
}

void RecordedEventsDock::showEventsOf(const ns::rec::LogReader& reader) {
    model_->clear();
    view_->showOnly(QString(), QString());
    std::map<int, QString> names;
    for (const auto& v : reader.vehicles()) {
        names[v.id] = QString::fromStdString(v.name);
        view_->offerVehicle(names[v.id]);
    }
    for (const auto& e : reader.events()) {
        const QString vehicle =
            e.vehicle_id ? (names.count(*e.vehicle_id) ? names[*e.vehicle_id]
                                                       : QStringLiteral("cf%1").arg(*e.vehicle_id))
                         : QString();
        model_->append(
            {e.t_s, vehicle, QString::fromStdString(e.kind), QString::fromStdString(e.text)});
    }
}

}  // namespace ns::ui
