#pragma once
// The flight recorder in the console: a "Recorder" tool bar (placed after the main tool bar,
// next to the plots) with the Record button, a recording indicator (elapsed time and file
// name), the auto-record switch, and "Export CSV…" in the File menu.
//
// The StationRecorder is fed on the station's thread (after every tick, from statusUpdated with
// a direct connection), the GUI only reads its info() at 4 Hz; a CSV export runs on a worker
// thread, so neither recording nor exporting stalls the window.
#include <QCheckBox>
#include <QLabel>
#include <QObject>
#include <QPointer>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <memory>
#include <thread>

#include "app/station/station.hpp"
#include "app/station/station_recorder.hpp"

namespace ns::ui {

class MainWindow;

class RecorderControls : public QObject {
    Q_OBJECT
public:
    // Builds the tool bar (parented to `window`, not yet added to it) and starts feeding the
    // recorder from the station.
    RecorderControls(ns::station::Station& station, QWidget* window,
                     ns::station::RecorderConfig config = {});
    ~RecorderControls() override;

    QToolBar* toolBar() const { return bar_; }
    QAction* exportAction() const { return export_; }
    ns::station::StationRecorder& recorder() { return *recorder_; }
    QToolButton* recordButton() const { return record_; }
    QCheckBox* autoBox() const { return auto_; }
    QLabel* indicator() const { return label_; }

public Q_SLOTS:
    void toggleRecording();
    void refresh();      // the indicator, from the recorder's info()
    void exportCsv();    // dialogs, then the export on a worker thread
    void stopForQuit();  // clean close (meta.end_t_s) before the application quits

Q_SIGNALS:
    void exportFinished(bool ok, const QString& message);

private:
    void showExportResult(bool ok, const QString& message);

    QPointer<ns::station::Station> station_;
    QWidget* window_ = nullptr;
    std::shared_ptr<ns::station::StationRecorder> recorder_;
    QMetaObject::Connection tick_;
    QToolBar* bar_ = nullptr;
    QToolButton* record_ = nullptr;
    QCheckBox* auto_ = nullptr;
    QLabel* label_ = nullptr;
    QAction* export_ = nullptr;
    QTimer timer_;
    std::thread exporter_;
};

// Adds the tool bar and the File menu entry to the console (install_panels.cpp).
void installRecorder(MainWindow& window);

}  // namespace ns::ui
