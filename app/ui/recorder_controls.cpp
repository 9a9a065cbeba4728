#include "app/ui/recorder_controls.hpp"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>

#include "app/recorder/csv_export.hpp"
#include "app/ui/main_window.hpp"

namespace ns::ui {

namespace {

QString elapsedText(double s) {
    const int total = static_cast<int>(s);
    return QStringLiteral("%1:%2:%3")
        .arg(total / 3600)
        .arg((total / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

RecorderControls::RecorderControls(ns::station::Station& station, QWidget* window,
                                   ns::station::RecorderConfig config)
    : QObject(window), station_(&station), window_(window) {
    recorder_ = std::make_shared<ns::station::StationRecorder>(station.engine(), std::move(config));
    // Direct: on the station's thread right after each tick; the recorder only enqueues. The
    // lambda holds the recorder, so a tick in progress keeps it alive during our destruction.
    tick_ = connect(
        &station, &ns::station::Station::statusUpdated, this, [rec = recorder_] { rec->onTick(); },
        Qt::DirectConnection);

    bar_ = new QToolBar(tr("Recorder"), window);
    bar_->setObjectName(QStringLiteral("recorder"));
    record_ = new QToolButton(bar_);
    record_->setCheckable(true);
    record_->setToolTip(tr("Start or stop recording everything to a flight log"));
    connect(record_, &QToolButton::clicked, this, &RecorderControls::toggleRecording);
    bar_->addWidget(record_);
    auto_ = new QCheckBox(tr("Auto-record"), bar_);
    auto_->setToolTip(tr("Record while any vehicle is flying"));
    auto_->setChecked(recorder_->autoRecord());
    connect(auto_, &QCheckBox::toggled, this, [this](bool on) { recorder_->setAutoRecord(on); });
    bar_->addWidget(auto_);
    label_ = new QLabel(bar_);
    label_->setObjectName(QStringLiteral("recorderIndicator"));
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    bar_->addWidget(label_);

    export_ = new QAction(tr("Export CSV…"), this);
    connect(export_, &QAction::triggered, this, &RecorderControls::exportCsv);
    connect(this, &RecorderControls::exportFinished, this, &RecorderControls::showExportResult,
            Qt::QueuedConnection);
    if (auto* app = QCoreApplication::instance()) {
        connect(app, &QCoreApplication::aboutToQuit, this, &RecorderControls::stopForQuit);
    }
    connect(&timer_, &QTimer::timeout, this, &RecorderControls::refresh);
    timer_.start(250);
    refresh();
}

RecorderControls::~RecorderControls() {
    timer_.stop();
    disconnect(tick_);
    if (exporter_.joinable()) {
        exporter_.join();
    }
    if (!station_) {
        // The console destroyed the station first: the recorder must not touch its engine.
        recorder_->detachEngine();
    }
    recorder_.reset();
}

void RecorderControls::toggleRecording() {
    if (recorder_->info().recording) {
        recorder_->stop();
    } else if (!recorder_->start()) {
        QMessageBox::warning(window_, tr("Recorder"),
                             tr("Cannot start a recording: %1")
                                 .arg(QString::fromStdString(recorder_->info().error)));
    }
    refresh();
}

void RecorderControls::stopForQuit() {
    recorder_->stop();
    recorder_->waitClosed();
}

void RecorderControls::refresh() {
    const ns::station::RecorderInfo i = recorder_->info();
    record_->setChecked(i.recording);
    record_->setText(i.recording ? tr("■ Stop recording") : tr("● Record"));
    const QString file = QFileInfo(QString::fromStdString(i.file)).fileName();
    QString text;
    if (i.recording) {
        text = (i.automatic ? tr("REC (auto) %1  %2") : tr("REC %1  %2"))
                   .arg(elapsedText(i.elapsed_s), file);
        label_->setStyleSheet(QStringLiteral("color: #c00000; font-weight: bold;"));
    } else {
        text = file.isEmpty() ? tr("not recording") : tr("last: %1").arg(file);
        label_->setStyleSheet(QString());
    }
    if (!i.error.empty()) {
        text += QStringLiteral("  ") + tr("(error: %1)").arg(QString::fromStdString(i.error));
        label_->setStyleSheet(QStringLiteral("color: #c00000;"));
    }
    label_->setText(text);
    label_->setToolTip(QString::fromStdString(i.file));
}

void RecorderControls::exportCsv() {
    if (exporter_.joinable()) {
        QMessageBox::information(window_, tr("Export CSV"), tr("An export is still running."));
        return;
    }
    const QString folder = QString::fromStdString(recorder_->folder().string());
    const QString log = QFileDialog::getOpenFileName(window_, tr("Export a flight log as CSV"),
                                                     folder, tr("Flight logs (*.nslog)"));
    if (log.isEmpty()) {
        return;
    }
    const QStringList layouts = {tr("One file per vehicle (time + one column per channel)"),
                                 tr("Long format (t_s, vehicle, channel, value)")};
    bool ok = false;
    const QString layout =
        QInputDialog::getItem(window_, tr("Export CSV"), tr("Layout:"), layouts, 0, false, &ok);
    if (!ok) {
        return;
    }
    const QString out = QFileDialog::getExistingDirectory(window_, tr("Export CSV into"),
                                                          QFileInfo(log).absolutePath());
    if (out.isEmpty()) {
        return;
    }
    ns::rec::CsvExportOptions o;
    o.layout = layout == layouts[1] ? ns::rec::CsvLayout::Long : ns::rec::CsvLayout::Wide;
    const std::string logPath = log.toStdString();
    const std::string outDir = out.toStdString();
    const std::string stem = QFileInfo(log).completeBaseName().toStdString();
    exporter_ = std::thread([this, logPath, outDir, stem, o] {
        const auto r = ns::rec::exportCsv(logPath, outDir, stem, o);
        QString msg;
        if (r.ok) {
            QStringList files;
            for (const auto& f : r.files) {
                files << QString::fromStdString(f);
            }
            msg = tr("%n file(s) written:", "", static_cast<int>(files.size())) +
                  QStringLiteral("\n") + files.join(QLatin1Char('\n'));
        } else {
            msg = QString::fromStdString(r.error);
        }
        Q_EMIT exportFinished(r.ok, msg);
    });
}

void RecorderControls::showExportResult(bool ok, const QString& message) {
    if (exporter_.joinable()) {
        exporter_.join();
    }
    if (ok) {
        QMessageBox::information(window_, tr("Export CSV"), message);
    } else {
        QMessageBox::warning(window_, tr("Export CSV"), tr("Export failed: %1").arg(message));
    }
}

void installRecorder(MainWindow& window) {
    auto* controls = new RecorderControls(window.station(), &window);
    window.addToolBar(Qt::TopToolBarArea, controls->toolBar());
    window.viewMenu()->addAction(controls->toolBar()->toggleViewAction());
    QMenu* file = window.fileMenu();
    // Before Quit, which the console puts last.
    const auto actions = file->actions();
    file->insertAction(actions.isEmpty() ? nullptr : actions.back(), controls->exportAction());
}

}  // namespace ns::ui
