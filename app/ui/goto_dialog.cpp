#include "app/ui/goto_dialog.hpp"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QStringList>

#include <cmath>
#include <numbers>

namespace ns::ui {
namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;
constexpr float kRadToDeg = 180.0f / std::numbers::pi_v<float>;

float wrapPi(float a_rad) {
    return std::remainder(a_rad, 2.0f * std::numbers::pi_v<float>);
}

}  // namespace

std::vector<ns::station::GoToTarget> goToTargets(const GoToRequest& r,
                                                 const std::vector<GoToStart>& from) {
    std::vector<ns::station::GoToTarget> out;
    for (const GoToStart& v : from) {
        ns::station::GoToTarget t;
        t.vehicle = v.name;
        t.position_m = r.relative ? ns::Vec3(v.position_m + r.value_m) : r.value_m;
        if (r.yaw_deg) {
            const float yaw = *r.yaw_deg * kDegToRad;
            t.yaw_rad = wrapPi(r.relative ? v.yaw_rad + yaw : yaw);
        }
        out.push_back(t);
        if (!r.relative) {
            break;
        }
    }
    return out;
}

GoToDialog::GoToDialog(std::vector<GoToStart> vehicles, QWidget* parent)
    : QDialog(parent), vehicles_(std::move(vehicles)) {
    setObjectName(QStringLiteral("goToDialog"));
    QStringList names;
    for (const GoToStart& v : vehicles_) {
        names << QString::fromStdString(v.name);
    }
    setWindowTitle(tr("Go to — %1").arg(names.join(QStringLiteral(", "))));
    auto* form = new QFormLayout(this);
    relative_ = new QCheckBox(tr("Relative: move by, from where each vehicle is"), this);
    relative_->setObjectName(QStringLiteral("goToRelative"));
    // Several vehicles cannot share one point: together they only move by an offset.
    relative_->setChecked(vehicles_.size() > 1);
    relative_->setEnabled(vehicles_.size() == 1);
    form->addRow(relative_);
    const QString labels[3] = {tr("x (m)"), tr("y (m)"), tr("z (m)")};
    for (int k = 0; k < 3; ++k) {
        axes_[static_cast<std::size_t>(k)] = new QDoubleSpinBox(this);
        axis(k)->setSingleStep(0.1);
        axis(k)->setDecimals(2);
        form->addRow(labels[k], axis(k));
    }
    turn_ = new QCheckBox(tr("Turn to yaw (°)"), this);
    turn_->setObjectName(QStringLiteral("goToTurn"));
    yaw_ = new QDoubleSpinBox(this);
    yaw_->setRange(-180.0, 180.0);
    yaw_->setSingleStep(15.0);
    yaw_->setDecimals(0);
    yaw_->setEnabled(false);
    form->addRow(turn_, yaw_);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    form->addRow(summary_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(turn_, &QCheckBox::toggled, yaw_, &QWidget::setEnabled);
    connect(relative_, &QCheckBox::toggled, this, &GoToDialog::showMode);
    connect(this, &QDialog::accepted, this,
            [this] { Q_EMIT goToRequested(goToTargets(request(), vehicles_)); });
    showMode();
}

void GoToDialog::showMode() {
    const bool rel = relative_->isChecked();
    const GoToStart& first = vehicles_.front();
    for (int k = 0; k < 3; ++k) {
        // Absolute: the flight volume the station accepts (z above the floor); relative: a move.
        if (rel) {
            axis(k)->setRange(-5.0, 5.0);
            axis(k)->setValue(0.0);
        } else {
            axis(k)->setRange(k == 2 ? 0.2 : -5.0, 5.0);
            axis(k)->setValue(first.position_m[k]);
        }
    }
    turn_->setText(rel ? tr("Turn by yaw (°)") : tr("Turn to yaw (°)"));
    yaw_->setValue(rel ? 0.0 : static_cast<double>(first.yaw_rad * kRadToDeg));
    summary_->setText(rel ? tr("Each of the %n vehicle(s) moves by the offset.", nullptr,
                               static_cast<int>(vehicles_.size()))
                          : tr("Absolute position in the mocap frame."));
}

GoToRequest GoToDialog::request() const {
    GoToRequest r;
    r.relative = relative_->isChecked();
    r.value_m = ns::Vec3(static_cast<float>(axis(0)->value()), static_cast<float>(axis(1)->value()),
                         static_cast<float>(axis(2)->value()));
    if (turn_->isChecked()) {
        r.yaw_deg = static_cast<float>(yaw_->value());
    }
    return r;
}

}  // namespace ns::ui
