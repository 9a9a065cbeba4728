#include "app/ui/log_viewer_window.hpp"

#include <QAction>
#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>

#include "app/recorder/csv_export.hpp"
#include "app/recorder/log_reader.hpp"
#include "app/ui/log_viewer_source.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/recorded_events_dock.hpp"

namespace ns::ui {
namespace {

const char* kLogSuffix = "nslog";

// Opens dropped logs in viewers for a window that has no viewer of its own (the console).
class LogDropFilter : public QObject {
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::DragEnter) {
            auto* e = static_cast<QDragEnterEvent*>(event);
            if (!LogViewerWindow::logFileIn(e->mimeData()).isEmpty()) {
                e->acceptProposedAction();
                return true;
            }
        } else if (event->type() == QEvent::Drop) {
            auto* e = static_cast<QDropEvent*>(event);
            const QString file = LogViewerWindow::logFileIn(e->mimeData());
            if (!file.isEmpty()) {
                e->acceptProposedAction();
                openLogViewer(file, qobject_cast<QWidget*>(watched));
                return true;
            }
        }
        return QObject::eventFilter(watched, event);
    }
};

}  // namespace

LogViewerWindow::LogViewerWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("Log viewer"));
    setAcceptDrops(true);
    resize(1400, 850);
    status_ = new QLabel(this);
    statusBar()->addWidget(status_, 1);
    status_timer_ = new QTimer(this);
    status_timer_->setInterval(1000);  // damaged chunks are found while plots fetch
    connect(status_timer_, &QTimer::timeout, this, &LogViewerWindow::updateStatus);
    events_ = new RecordedEventsDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, events_);
    events_->hide();  // View → Events: the plots keep the height until asked
    buildMenus();
    auto* hint =
        new QLabel(tr("Open a flight log (.nslog) with File → Open log…, or drop one here."), this);
    hint->setAlignment(Qt::AlignCenter);
    setCentralWidget(hint);
}

LogViewerWindow::~LogViewerWindow() {
    // The views (and their fetch thread) go before the reader they read from.
    delete viewer_;
    viewer_ = nullptr;
}

void LogViewerWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open log…"), this, &LogViewerWindow::openDialog);
    open->setShortcut(QKeySequence::Open);
    file->addAction(tr("Export visible range to &CSV…"), this, &LogViewerWindow::exportCsvDialog);
    file->addAction(tr("Export panel to &PNG…"), this, &LogViewerWindow::exportPngDialog);
    file->addAction(tr("Check file for &damage"), this, [this] {
        if (reader_) {
            const auto n = reader_->scanDamagedChunks();
            updateStatus();
            QMessageBox::information(
                this, tr("Log viewer"),
                n == 0 ? tr("No damaged chunks.")
                       : tr("%n damaged chunk(s) skipped.", nullptr, static_cast<int>(n)));
        }
    });
    file->addSeparator();
    QAction* close = file->addAction(tr("&Close"), this, &QWidget::close);
    close->setShortcut(QKeySequence::Close);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Add plot panel"), this, [this] {
        if (viewer_) {
            viewer_->addPanel();
        }
    });
    view->addAction(tr("&Remove current panel"), this, [this] {
        if (viewer_ && viewer_->currentPanel()) {
            viewer_->removePanel(viewer_->currentPanel());
        }
    });
    QAction* all = view->addAction(tr("Show &whole recording"), this, [this] {
        if (viewer_) {
            viewer_->timeModel()->showAll();
        }
    });
    all->setShortcut(Qt::CTRL | Qt::Key_0);
    view->addAction(events_->toggleViewAction());
    preset_menu_ = menuBar()->addMenu(tr("&Presets"));
    rebuildPresetMenu();
}

void LogViewerWindow::rebuildPresetMenu() {
    preset_menu_->clear();
    preset_menu_->setEnabled(viewer_ != nullptr);
    if (viewer_ == nullptr) {
        return;
    }
    for (ns::widgets::PlotPreset p : ns::widgets::kAllPlotPresets) {
        QMenu* sub = preset_menu_->addMenu(
            QCoreApplication::translate("ns::widgets", ns::widgets::plotPresetName(p)));
        QList<int> everyone;
        for (const auto& v : viewer_->vehicles()) {
            everyone << v.id;
            sub->addAction(v.name, this, [this, p, id = v.id] { viewer_->applyPreset(p, {id}); });
        }
        if (everyone.size() > 1) {
            sub->addSeparator();
            sub->addAction(tr("All vehicles"), this,
                           [this, p, everyone] { viewer_->applyPreset(p, everyone); });
        }
    }
}

bool LogViewerWindow::openLog(const QString& path, QString* error, bool quiet) {
    std::shared_ptr<const ns::rec::LogReader> reader;
    try {
        reader = std::make_shared<const ns::rec::LogReader>(QFile::encodeName(path).toStdString());
    } catch (const std::exception& e) {
        const QString why = QString::fromUtf8(e.what());
        if (error != nullptr) {
            *error = why;
        }
        if (!quiet) {
            QMessageBox::warning(this, tr("Cannot open the log"), why);
        }
        return false;
    }
    delete viewer_;
    viewer_ = nullptr;
    reader_ = reader;
    path_ = path;
    auto source = std::make_shared<LogReaderSource>(reader_);
    viewer_ = new ns::widgets::LogViewerWidget(source, this);
    const LogListings l = logListings(*reader_);
    viewer_->setLog(l.vehicles, l.channels, l.events, l.t0_s, l.t1_s);
    events_->showEventsOf(*reader_);
    connect(viewer_, &ns::widgets::LogViewerWidget::status, this, [this](const QString& s) {
        note_ = s;
        updateStatus();
    });
    setCentralWidget(viewer_);
    setWindowTitle(tr("Log viewer — %1").arg(QFileInfo(path).fileName()));
    note_.clear();
    rebuildPresetMenu();
    // Start where a reader of the paper would: the position of the first vehicle.
    if (!l.vehicles.isEmpty()) {
        viewer_->applyPreset(ns::widgets::PlotPreset::Position, {l.vehicles.front().id});
    }
    status_timer_->start();
    updateStatus();
    return true;
}

QString LogViewerWindow::statusText() const {
    return status_->text();
}

void LogViewerWindow::updateStatus() {
    if (!reader_) {
        status_->clear();
        return;
    }
    QStringList parts;
    parts << QFileInfo(path_).fileName();
    parts << tr("%1 vehicles, %2 channels, %3 s")
                 .arg(reader_->vehicles().size())
                 .arg(reader_->channels().size())
                 .arg(reader_->timeRange().t1_s - reader_->timeRange().t0_s, 0, 'f', 1);
    if (!reader_->closedCleanly()) {
        parts << tr("not closed cleanly (the recorder stopped early): showing what was saved");
    }
    const auto damaged = reader_->damagedChunksSeen();
    const ns::rec::LogRecovery recovery = reader_->recovery();
    if (recovery.recovered || recovery.chunks_out_of_range + recovery.events_out_of_range > 0) {
        // A truncated or damaged file: what was read and what was lost (the reader's words).
        parts << tr("damaged file, showing what could be read: %1")
                     .arg(QString::fromStdString(reader_->recoveryReport()));
    } else if (damaged > 0) {
        parts << tr("%n damaged chunk(s) skipped", nullptr, static_cast<int>(damaged));
    }
    if (!note_.isEmpty()) {
        parts << note_;
    }
    status_->setText(parts.join(QStringLiteral(" · ")));
}

void LogViewerWindow::openDialog() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Open flight log"), QString(),
                                                      tr("Flight logs (*.nslog);;All files (*)"));
    if (!file.isEmpty()) {
        openLog(file);
    }
}

bool LogViewerWindow::exportVisibleCsv(const QString& path, QString* error) const {
    if (!viewer_ || !reader_) {
        if (error != nullptr) {
            *error = tr("No log to export.");
        }
        return false;
    }
    // The recorder's exporter (long format with units), cut to the visible window and to the
    // series on the panels (docs/log-viewer.md), not every channel of the log.
    const QFileInfo target(path);
    ns::rec::CsvExportOptions options;
    options.layout = ns::rec::CsvLayout::Long;
    options.unit_column = true;
    options.channels = viewer_->plottedChannels();
    if (options.channels.empty()) {
        if (error != nullptr) {
            *error = tr("No series on the panels to export.");
        }
        return false;
    }
    options.t0_s = viewer_->timeModel()->viewStart();
    options.t1_s = viewer_->timeModel()->viewEnd();
    const auto result =
        ns::rec::exportCsv(reader_->path(), QFile::encodeName(target.absolutePath()).toStdString(),
                           QFile::encodeName(target.completeBaseName()).toStdString(), options);
    if (!result.ok && error != nullptr) {
        *error = QString::fromStdString(result.error);
    }
    return result.ok;
}

bool LogViewerWindow::exportPanelPng(const QString& path, QString* error) const {
    QImage image;
    if (viewer_ && viewer_->xyPanel() && !viewer_->currentPanel()) {
        image = viewer_->xyPanel()->renderImage();
    } else if (viewer_ && viewer_->currentPanel()) {
        image = viewer_->currentPanel()->renderImage();
    }
    if (image.isNull()) {
        if (error != nullptr) {
            *error = tr("No plot panel to export.");
        }
        return false;
    }
    if (!image.save(path, "PNG")) {
        if (error != nullptr) {
            *error = tr("Cannot write %1.").arg(path);
        }
        return false;
    }
    return true;
}

void LogViewerWindow::exportCsvDialog() {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export visible range"), QString(),
                                                      tr("CSV files (*.csv)"));
    QString why;
    if (!file.isEmpty() && !exportVisibleCsv(file, &why)) {
        QMessageBox::warning(this, tr("Export failed"), why);
    }
}

void LogViewerWindow::exportPngDialog() {
    const QString file =
        QFileDialog::getSaveFileName(this, tr("Export panel"), QString(), tr("PNG images (*.png)"));
    QString why;
    if (!file.isEmpty() && !exportPanelPng(file, &why)) {
        QMessageBox::warning(this, tr("Export failed"), why);
    }
}

QString LogViewerWindow::logFileIn(const QMimeData* mime) {
    if (mime == nullptr || !mime->hasUrls()) {
        return {};
    }
    for (const QUrl& url : mime->urls()) {
        if (url.isLocalFile() &&
            QFileInfo(url.toLocalFile())
                    .suffix()
                    .compare(QLatin1String(kLogSuffix), Qt::CaseInsensitive) == 0) {
            return url.toLocalFile();
        }
    }
    return {};
}

bool LogViewerWindow::event(QEvent* e) {
    if (e->type() == QEvent::DragEnter) {
        auto* d = static_cast<QDragEnterEvent*>(e);
        if (!logFileIn(d->mimeData()).isEmpty()) {
            d->acceptProposedAction();
            return true;
        }
    } else if (e->type() == QEvent::Drop) {
        auto* d = static_cast<QDropEvent*>(e);
        const QString file = logFileIn(d->mimeData());
        if (!file.isEmpty()) {
            d->acceptProposedAction();
            openLog(file);
            return true;
        }
    }
    return QMainWindow::event(e);
}

LogViewerWindow* openLogViewer(const QString& path, QWidget* parent) {
    auto* w = new LogViewerWindow(parent);
    w->setWindowFlag(Qt::Window, true);
    w->setAttribute(Qt::WA_DeleteOnClose);
    if (!w->openLog(path, nullptr, false)) {
        delete w;
        return nullptr;
    }
    w->show();
    return w;
}

void installLogViewerMenu(MainWindow& window) {
    QMenu* file = window.fileMenu();
    QAction* open =
        new QAction(QCoreApplication::translate("ns::ui::LogViewerWindow", "Open &log…"), &window);
    QObject::connect(open, &QAction::triggered, &window, [&window] {
        const QString path = QFileDialog::getOpenFileName(
            &window, QCoreApplication::translate("ns::ui::LogViewerWindow", "Open flight log"),
            QString(),
            QCoreApplication::translate("ns::ui::LogViewerWindow",
                                        "Flight logs (*.nslog);;All files (*)"));
        if (!path.isEmpty()) {
            openLogViewer(path, &window);
        }
    });
    if (file != nullptr) {
        const auto actions = file->actions();
        file->insertAction(actions.isEmpty() ? nullptr : actions.front(), open);
    }
    window.setAcceptDrops(true);
    window.installEventFilter(new LogDropFilter(&window));
}

}  // namespace ns::ui
