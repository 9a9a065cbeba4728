#pragma once
// The offline log viewer window: opens a .nslog through the recorder's LogReader (read-only,
// no live swarm needed) and shows it in the log viewer views. File → Open log… in the console
// (installLogViewerMenu), a .nslog dropped on the console or on this window, and
// `nanoswarm LOGFILE` all end here.
#include <QMainWindow>
#include <QString>
#include <memory>

#include "widgets/log_viewer/log_viewer_widget.hpp"

QT_BEGIN_NAMESPACE
class QLabel;
class QMenu;
class QTimer;
class QUrl;
class QMimeData;
QT_END_NAMESPACE

namespace ns::rec {
class LogReader;
}

namespace ns::ui {

class MainWindow;
class RecordedEventsDock;

class LogViewerWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit LogViewerWindow(QWidget* parent = nullptr);
    ~LogViewerWindow() override;

    // Opens `path`; on failure keeps what was shown, sets *error and (unless quiet) says why in
    // a message box.
    bool openLog(const QString& path, QString* error = nullptr, bool quiet = false);
    QString logPath() const { return path_; }
    ns::widgets::LogViewerWidget* viewer() const { return viewer_; }
    const ns::rec::LogReader* reader() const { return reader_.get(); }
    // The recording's events as a list (View → Events).
    RecordedEventsDock* eventsDock() const { return events_; }
    QString statusText() const;

    // Every channel over the visible window through the recorder's CSV export (long format:
    // PATH, and the events next to it as <stem>_events.csv); values as stored.
    bool exportVisibleCsv(const QString& path, QString* error = nullptr) const;
    bool exportPanelPng(const QString& path, QString* error = nullptr) const;

    // The first .nslog among dropped URLs, or empty.
    static QString logFileIn(const QMimeData* mime);

public Q_SLOTS:
    void openDialog();
    void exportCsvDialog();
    void exportPngDialog();

protected:
    // Before QMainWindow::event, which keeps drops for its dock and tool bar areas.
    bool event(QEvent* e) override;

private:
    void buildMenus();
    void rebuildPresetMenu();
    void updateStatus();

    std::shared_ptr<const ns::rec::LogReader> reader_;
    ns::widgets::LogViewerWidget* viewer_ = nullptr;
    RecordedEventsDock* events_ = nullptr;
    QMenu* preset_menu_ = nullptr;
    QLabel* status_ = nullptr;
    QTimer* status_timer_ = nullptr;
    QString path_;
    QString note_;
};

// Opens a viewer window for `path` (a new top-level window that deletes itself on close);
// returns null and says why when the file cannot be read.
LogViewerWindow* openLogViewer(const QString& path, QWidget* parent = nullptr);

// File → Open log… in the console's menu, and .nslog files dropped on the console open a viewer.
void installLogViewerMenu(MainWindow& window);

}  // namespace ns::ui
