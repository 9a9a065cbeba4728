#include "widgets/calibration/calibration_wizard.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace ns::widgets {

bool CalibrationResultData::anythingToApply() const {
    return frame.valid || std::any_of(vehicles.begin(), vehicles.end(),
                                      [](const CalibrationVehicleResult& v) { return v.valid; });
}

namespace {

QString degrees(double v, int decimals = 2) {
    return CalibrationWizard::tr("%1°").arg(v, 0, 'f', decimals);
}

}  // namespace

CalibrationWizard::CalibrationWizard(CalibrationKind kind, QWidget* parent)
    : QWidget(parent), kind_(kind) {
    auto* outer = new QVBoxLayout(this);
    stack_ = new QStackedWidget(this);
    outer->addWidget(stack_);
    // The pages in Page order.
    stack_->addWidget(buildInstructionsPage());
    stack_->addWidget(buildProgressPage());
    stack_->addWidget(buildResultPage());
    stack_->addWidget(buildFinishedPage());
    outer->addLayout(buildCancelRow());
    connectButtons();
    setVehicles({});
    setPage(Page::Instructions);
}

QWidget* CalibrationWizard::buildInstructionsPage() {
    auto* intro = new QWidget(stack_);
    auto* il = new QVBoxLayout(intro);
    instructions_ = new QLabel(intro);
    instructions_->setWordWrap(true);
    instructions_->setText(
        kind_ == CalibrationKind::Marker
            ? tr("Marker calibration (q_bm). Place each vehicle level on the floor, at least "
                 "1 m from obstacles, with room for 0.5 m moves in x and y. The wizard records "
                 "the vehicles standing still, takes them off, rocks them briskly back and forth "
                 "(tilting them about 15°) and turns them for about half a minute, lands them "
                 "facing the other way and records them still again. Keep the area clear; "
                 "Cancel lands them at any time.")
            : tr("Align the motion-capture frame to gravity. Place the vehicles on the floor, "
                 "still. The wizard records their accelerometers, takes them off, turns them "
                 "half a turn, lands them and records again: the two headings separate the "
                 "frame's tilt from each vehicle's own offsets."));
    vehicles_ = new QLabel(intro);
    vehicles_->setWordWrap(true);
    start_ = new QPushButton(tr("Start"), intro);
    il->addWidget(instructions_);
    il->addWidget(vehicles_);
    il->addStretch(1);
    il->addWidget(start_, 0, Qt::AlignRight);
    return intro;
}

QWidget* CalibrationWizard::buildProgressPage() {
    auto* prog = new QWidget(stack_);
    auto* pl = new QVBoxLayout(prog);
    phase_ = new QLabel(prog);
    phase_->setWordWrap(true);
    bar_ = new QProgressBar(prog);
    bar_->setRange(0, 1000);
    residual_ = new QLabel(prog);
    counts_ = new QLabel(prog);
    pl->addWidget(phase_);
    pl->addWidget(bar_);
    pl->addWidget(residual_);
    pl->addWidget(counts_);
    pl->addStretch(1);
    return prog;
}

QWidget* CalibrationWizard::buildResultPage() {
    auto* res = new QWidget(stack_);
    auto* rl = new QVBoxLayout(res);
    table_ = new QTableWidget(0, 6, res);
    table_->setHorizontalHeaderLabels({tr("Vehicle"), tr("q_bm [w, x, y, z] · angle"), tr("Change"),
                                       tr("Residual"), tr("Confidence (1σ)"), tr("Status")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    frame_ = new QLabel(res);
    frame_->setWordWrap(true);
    accept_ = new QPushButton(tr("Accept"), res);
    rl->addWidget(table_, 1);
    rl->addWidget(frame_);
    rl->addWidget(accept_, 0, Qt::AlignRight);
    return res;
}

QWidget* CalibrationWizard::buildFinishedPage() {
    auto* fin = new QWidget(stack_);
    auto* fl = new QVBoxLayout(fin);
    finished_ = new QLabel(fin);
    finished_->setWordWrap(true);
    close_ = new QPushButton(tr("Close"), fin);
    fl->addWidget(finished_);
    fl->addStretch(1);
    fl->addWidget(close_, 0, Qt::AlignRight);
    return fin;
}

// Cancel is always there while something runs or waits for a decision.
QHBoxLayout* CalibrationWizard::buildCancelRow() {
    cancel_ = new QPushButton(tr("Cancel"), this);
    auto* bottom = new QHBoxLayout;
    bottom->addStretch(1);
    bottom->addWidget(cancel_);
    return bottom;
}

void CalibrationWizard::connectButtons() {
    connect(start_, &QPushButton::clicked, this, [this] { Q_EMIT startRequested(); });
    connect(accept_, &QPushButton::clicked, this, [this] { Q_EMIT acceptRequested(); });
    connect(cancel_, &QPushButton::clicked, this, [this] { Q_EMIT cancelRequested(); });
    connect(close_, &QPushButton::clicked, this, [this] { Q_EMIT closeRequested(); });
}

void CalibrationWizard::setVehicles(const QStringList& names) {
    vehicles_->setText(names.isEmpty() ? tr("No vehicle selected: select the vehicles to "
                                            "calibrate in the swarm table.")
                                       : tr("Vehicles: %1").arg(names.join(QStringLiteral(", "))));
    start_->setEnabled(!names.isEmpty());
}

QString CalibrationWizard::phaseName(CalibrationPhase phase) {
    switch (phase) {
        case CalibrationPhase::Preparing:
            return tr("Starting the IMU telemetry…");
        case CalibrationPhase::StillBefore:
            return tr("Recording the vehicles standing still — do not touch them.");
        case CalibrationPhase::TakingOff:
            return tr("Taking off.");
        case CalibrationPhase::Motion:
            return tr("Rocking and turning the vehicles.");
        case CalibrationPhase::Landing:
            return tr("Landing.");
        case CalibrationPhase::Settling:
            return tr("Waiting for the vehicles to settle.");
        case CalibrationPhase::StillAfter:
            return tr("Recording them still at the new heading — do not touch them.");
    }
    return {};
}

void CalibrationWizard::showProgress(const CalibrationProgressData& p) {
    phase_->setText(phaseName(p.phase));
    bar_->setValue(static_cast<int>(std::clamp(p.overall, 0.0, 1.0) * 1000.0));
    residual_->setText(p.live_residual_deg
                           ? tr("Live residual: %1").arg(degrees(*p.live_residual_deg))
                           : tr("Live residual: —"));
    counts_->setText(tr("%1 IMU samples, %2 mocap frames").arg(p.imu_samples).arg(p.mocap_frames));
    cancel_->setEnabled(true);
    setPage(Page::Progress);
}

void CalibrationWizard::showResult(const CalibrationResultData& r) {
    table_->setRowCount(static_cast<int>(r.vehicles.size()));
    int row = 0;
    for (const CalibrationVehicleResult& v : r.vehicles) {
        const auto& q = v.q_bm_wxyz;
        const QString quat = QStringLiteral("[%1, %2, %3, %4] · %5")
                                 .arg(q[0], 0, 'f', 4)
                                 .arg(q[1], 0, 'f', 4)
                                 .arg(q[2], 0, 'f', 4)
                                 .arg(q[3], 0, 'f', 4)
                                 .arg(degrees(v.angle_deg));
        const QStringList cells = {v.vehicle,
                                   quat,
                                   degrees(v.change_deg),
                                   degrees(v.residual_deg),
                                   degrees(v.confidence_deg, 3),
                                   v.valid ? tr("OK") : tr("Not usable: %1").arg(v.problem)};
        for (int c = 0; c < cells.size(); ++c) {
            table_->setItem(row, c, new QTableWidgetItem(cells[c]));
        }
        table_->item(row, 1)->setToolTip(tr("q_bm [w, x, y, z]; roll %1, pitch %2, yaw %3")
                                             .arg(degrees(v.q_bm_rpy_deg[0]),
                                                  degrees(v.q_bm_rpy_deg[1]),
                                                  degrees(v.q_bm_rpy_deg[2])));
        ++row;
    }
    table_->setVisible(!r.vehicles.empty() && kind_ == CalibrationKind::Marker);
    if (!r.frame.estimated) {
        frame_->setText(tr("The mocap frame was not estimated."));
    } else {
        const QString f =
            tr("Mocap frame tilt against gravity: %1 ± %2 (observability %3 %, residual %4).")
                .arg(degrees(r.frame.tilt_deg, 3), degrees(r.frame.confidence_deg, 3))
                .arg(r.frame.observability * 100.0, 0, 'f', 0)
                .arg(degrees(r.frame.residual_deg, 3));
        frame_->setText(
            r.frame.valid ? f : f + QLatin1Char(' ') + tr("Not usable: %1").arg(r.frame.problem));
    }
    accept_->setEnabled(r.anythingToApply());
    cancel_->setEnabled(true);
    setPage(Page::Result);
}

void CalibrationWizard::showFailed(const QString& why) {
    finished_->setText(tr("The calibration stopped: %1").arg(why));
    cancel_->setEnabled(false);
    setPage(Page::Finished);
}

void CalibrationWizard::showFinished(bool ok, const QString& message) {
    finished_->setText(ok ? (message.isEmpty() ? tr("Calibration applied.")
                                               : tr("Calibration applied. %1").arg(message))
                          : tr("Applying the calibration failed: %1").arg(message));
    cancel_->setEnabled(false);
    setPage(Page::Finished);
}

void CalibrationWizard::restart() {
    cancel_->setEnabled(false);
    setPage(Page::Instructions);
}

void CalibrationWizard::setPage(Page p) {
    stack_->setCurrentIndex(static_cast<int>(p));
    if (p == Page::Instructions) {
        cancel_->setEnabled(false);
    }
}

CalibrationWizard::Page CalibrationWizard::page() const {
    return static_cast<Page>(stack_->currentIndex());
}

QString CalibrationWizard::phaseText() const {
    return phase_->text();
}
QString CalibrationWizard::residualText() const {
    return residual_->text();
}
QString CalibrationWizard::finishedText() const {
    return finished_->text();
}

}  // namespace ns::widgets
