#pragma once
// A recording's events as a list in the log viewer (log_viewer_window.hpp): the station's notes,
// the commands it refused, the vehicles' console lines, take-offs, landings, e-stops, with the
// recording's time and the vehicle's roster name, filtered like the console's event log
// (event_log_view.hpp). The plots mark the same events on their time axis.
#include <QDockWidget>

namespace ns::rec {
class LogReader;
}

namespace ns::ui {

class EventLogModel;
class EventLogView;

class RecordedEventsDock : public QDockWidget {
    Q_OBJECT
public:
    explicit RecordedEventsDock(QWidget* parent = nullptr);
    // Shows the events of `reader` (replacing those of an earlier log).
    void showEventsOf(const ns::rec::LogReader& reader);
    EventLogView* view() const { return view_; }
    EventLogModel* model() const { return model_; }

private:
    EventLogModel* model_ = nullptr;
    EventLogView* view_ = nullptr;
};

}  // namespace ns::ui
