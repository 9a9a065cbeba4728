#include "widgets/tuning/step_test_page.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

#include "widgets/tuning/step_plot.hpp"

namespace ns::widgets {

namespace {
enum ResultRow { RiseRow, OvershootRow, SettlingRow, RmseRow, RowCount };
}

StepTestPage::StepTestPage(QWidget* parent)
    : QWidget(parent),
      axis_(new QComboBox(this)),
      amplitude_(new QDoubleSpinBox(this)),
      hold_(new QDoubleSpinBox(this)),
      run_(new QPushButton(tr("Run step test"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      table_(new QTableWidget(RowCount, 2, this)),
      plot_(new StepPlot(this)),
      status_(new QLabel(this)) {
    axis_->addItem(tr("x"), QStringLiteral("x"));
    axis_->addItem(tr("y"), QStringLiteral("y"));
    axis_->addItem(tr("z"), QStringLiteral("z"));
    amplitude_->setRange(-1.0, 1.0);
    amplitude_->setDecimals(2);
    amplitude_->setSingleStep(0.1);
    amplitude_->setValue(0.5);
    amplitude_->setSuffix(tr(" m"));
    hold_->setRange(1.0, 10.0);
    hold_->setDecimals(1);
    hold_->setValue(3.0);
    hold_->setSuffix(tr(" s"));
    hold_->setToolTip(tr("How long the stepped setpoint is held, and then the original one"));
    run_->setToolTip(tr("Step the hovering vehicle's setpoint on the axis, hold, and step back"));

    table_->setHorizontalHeaderLabels({tr("Step"), tr("Step back")});
    table_->setVerticalHeaderLabels(
        {tr("Rise time 10–90 %"), tr("Overshoot"), tr("Settling time"), tr("RMSE")});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setMaximumHeight(table_->verticalHeader()->length() +
                             table_->horizontalHeader()->height() + 4);

    auto* form = new QFormLayout;
    form->addRow(tr("Axis"), axis_);
    form->addRow(tr("Amplitude"), amplitude_);
    form->addRow(tr("Hold"), hold_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(table_);
    layout->addWidget(plot_, 1);
    layout->addWidget(status_);
    status_->setWordWrap(true);

    connect(run_, &QPushButton::clicked, this,
            [this] { Q_EMIT runRequested(axis(), amplitude_m(), hold_s()); });
    connect(cancel_, &QPushButton::clicked, this, &StepTestPage::cancelRequested);
    updateButtons();
}

void StepTestPage::setVehicle(const QString& name) {
    vehicle_ = name;
    updateButtons();
}

void StepTestPage::setRunning(bool running) {
    running_ = running;
    if (running) {
        setStatusText(tr("Step test on %1 running…").arg(vehicle_));
    }
    updateButtons();
}

void StepTestPage::updateButtons() {
    run_->setEnabled(!running_ && !vehicle_.isEmpty());
    cancel_->setEnabled(running_);
    if (vehicle_.isEmpty() && !running_) {
        setStatusText(tr("Select one flying vehicle."));
    }
}

void StepTestPage::setResult(const StepTestView& r) {
    running_ = false;
    updateButtons();
    const auto cell = [this](int row, int col, const QString& text) {
        auto* item = new QTableWidgetItem(text);
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(row, col, item);
    };
    const auto seconds = [this](double s) {
        return std::isfinite(s) ? tr("%1 s").arg(s, 0, 'f', 2) : tr("not reached");
    };
    const StepScores* both[] = {&r.out, &r.back};
    for (int c = 0; c < 2; ++c) {
        const StepScores& s = *both[c];
        if (s.rmse_m == 0.0 && !s.valid && !s.error.isEmpty()) {
            for (int row = 0; row < RowCount; ++row) {
                cell(row, c, tr("—"));
            }
            continue;
        }
        cell(RiseRow, c, seconds(s.rise_time_s));
        cell(OvershootRow, c, tr("%1 %").arg(s.overshoot_pct, 0, 'f', 1));
        cell(SettlingRow, c,
             std::isfinite(s.settling_time_s)
                 ? tr("%1 s (±%2 cm)")
                       .arg(s.settling_time_s, 0, 'f', 2)
                       .arg(s.settle_band_m * 100.0, 0, 'f', 1)
                 : tr("not settled (±%1 cm)").arg(s.settle_band_m * 100.0, 0, 'f', 1));
        cell(RmseRow, c, tr("%1 cm").arg(s.rmse_m * 100.0, 0, 'f', 1));
    }
    plot_->setData(r.position, r.setpoint);
    if (r.error.isEmpty()) {
        setStatusText(
            tr("%1: %2 m step on %3 done.").arg(r.vehicle).arg(r.amplitude_m).arg(r.axis));
    } else {
        setStatusText(tr("%1: step test: %2").arg(r.vehicle, r.error));
    }
}

void StepTestPage::setStatusText(const QString& text) {
    status_->setText(text);
}

QString StepTestPage::statusText() const {
    return status_->text();
}

QString StepTestPage::axis() const {
    return axis_->currentData().toString();
}

void StepTestPage::setAxis(const QString& a) {
    axis_->setCurrentIndex(std::max(0, axis_->findData(a)));
}

double StepTestPage::amplitude_m() const {
    return amplitude_->value();
}

void StepTestPage::setAmplitude_m(double a) {
    amplitude_->setValue(a);
}

double StepTestPage::hold_s() const {
    return hold_->value();
}

}  // namespace ns::widgets
