#pragma once
// The event log dock: everything the station said during the session — its events, the
// commands it refused, the vehicles' console lines — and the console's own command results and
// status-bar messages, with the time (station clock, s since the console started), the vehicle
// and the kind, filtered by vehicle, kind and text. A vehicle's console is the same view showing
// only that vehicle's console lines (View → Vehicle console, or a double-click on the swarm
// table). The status bar still flashes each message; this keeps them.
#include <QDockWidget>
#include <chrono>

#include "app/station/station.hpp"
#include "app/ui/event_log_model.hpp"
#include "app/ui/event_log_view.hpp"

namespace ns::ui {

class EventLogDock : public QDockWidget {
    Q_OBJECT
public:
    explicit EventLogDock(ns::station::Station& station, QWidget* parent = nullptr);

    // A message of the console itself (a command's result, a status-bar note), now.
    void addConsoleEntry(const QString& kind, const QString& vehicle, const QString& text);
    // Shows and raises the dock with only `vehicle`'s console lines.
    void showConsoleOf(const QString& vehicle);
    // Shows and raises the dock with every row.
    void showEverything();

    EventLogModel* model() const { return model_; }
    EventLogView* view() const { return view_; }

private:
    void addStationEvent(const ns::station::StationEvent& e);
    double secondsAt(ns::station::Nanos t) const;

    ns::station::Station& station_;
    ns::station::Nanos origin_;
    uint64_t last_sequence_ = 0;  // the newest station event shown
    EventLogModel* model_ = nullptr;
    EventLogView* view_ = nullptr;
};

}  // namespace ns::ui
