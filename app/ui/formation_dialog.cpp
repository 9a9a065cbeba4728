#include "app/ui/formation_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>

#include <numbers>

namespace ns::ui {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

FormationDialog::FormationDialog(const ns::station::FormationSpec& start, int vehicles,
                                 QWidget* parent)
    : QDialog(parent), vehicles_(vehicles) {
    setObjectName(QStringLiteral("formationDialog"));
    setWindowTitle(tr("Formation — %n vehicle(s)", nullptr, vehicles));
    form_ = new QFormLayout(this);
    shape_ = new QComboBox(this);
    shape_->addItem(tr("Grid"), static_cast<int>(ns::station::FormationShape::Grid));
    shape_->addItem(tr("Circle"), static_cast<int>(ns::station::FormationShape::Circle));
    shape_->addItem(tr("Line"), static_cast<int>(ns::station::FormationShape::Line));
    shape_->setCurrentIndex(shape_->findData(static_cast<int>(start.shape)));
    form_->addRow(tr("Shape"), shape_);
    x_ = addBox(tr("Centre x (m)"), -5.0, 5.0, 0.1, start.center_m.x());
    y_ = addBox(tr("Centre y (m)"), -5.0, 5.0, 0.1, start.center_m.y());
    z_ = addBox(tr("Height (m)"), 0.2, 3.0, 0.1, start.center_m.z());
    spacing_ = addBox(tr("Spacing (m)"), 0.2, 3.0, 0.05, start.spacing_m);
    radius_ = addBox(tr("Radius (m)"), 0.0, 5.0, 0.1, start.radius_m);
    radius_->setSpecialValueText(tr("as small as the spacing allows"));
    rotation_ = addBox(tr("Rotation (°)"), -180.0, 180.0, 15.0, start.rotation_rad * kRadToDeg);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    form_->addRow(summary_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form_->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(shape_, &QComboBox::currentIndexChanged, this, &FormationDialog::showShape);
    connect(this, &QDialog::accepted, this, [this] { Q_EMIT formationRequested(spec()); });
    showShape();
}

QDoubleSpinBox* FormationDialog::addBox(const QString& label, double lo, double hi, double step,
                                        double value) {
    auto* box = new QDoubleSpinBox(this);
    box->setRange(lo, hi);
    box->setSingleStep(step);
    box->setDecimals(step < 1.0 ? 2 : 0);
    box->setValue(value);
    form_->addRow(label, box);
    return box;
}

void FormationDialog::showShape() {
    const bool circle = spec().shape == ns::station::FormationShape::Circle;
    // The radius is the circle's; a grid and a line only have a pitch.
    radius_->setEnabled(circle);
    form_->labelForField(radius_)->setEnabled(circle);
    summary_->setText(
        circle ? tr("%n vehicle(s) on a circle, at least the spacing apart.", nullptr, vehicles_)
               : tr("%n vehicle(s), the spacing apart.", nullptr, vehicles_));
}

ns::station::FormationSpec FormationDialog::spec() const {
    ns::station::FormationSpec s;
    s.shape = static_cast<ns::station::FormationShape>(shape_->currentData().toInt());
    s.center_m = ns::Vec3(static_cast<float>(x_->value()), static_cast<float>(y_->value()),
                          static_cast<float>(z_->value()));
    s.spacing_m = static_cast<float>(spacing_->value());
    s.radius_m = static_cast<float>(radius_->value());
    s.rotation_rad = static_cast<float>(rotation_->value() / kRadToDeg);
    return s;
}

}  // namespace ns::ui
