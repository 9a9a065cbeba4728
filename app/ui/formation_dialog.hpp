#pragma once
// Formation (F grid, O circle): the shape and its parameters — centre, height, spacing,
// radius, rotation — for the command's target vehicles, with the number of vehicles it places.
// The values are the FormationSpec the station plans (app/station/formation.hpp); the dialog
// starts from the previous ones with the centre where the targets are now. Not modal: the
// E-STOP stays clickable.
#include <QDialog>

#include "app/station/formation.hpp"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;

namespace ns::ui {

class FormationDialog : public QDialog {
    Q_OBJECT
public:
    FormationDialog(const ns::station::FormationSpec& start, int vehicles,
                    QWidget* parent = nullptr);

    ns::station::FormationSpec spec() const;
    QComboBox* shapeBox() const { return shape_; }
    QDoubleSpinBox* centreX() const { return x_; }
    QDoubleSpinBox* centreY() const { return y_; }
    QDoubleSpinBox* height() const { return z_; }
    QDoubleSpinBox* spacing() const { return spacing_; }
    QDoubleSpinBox* radius() const { return radius_; }
    QDoubleSpinBox* rotation() const { return rotation_; }

Q_SIGNALS:
    void formationRequested(const ns::station::FormationSpec& spec);  // on OK

private:
    QDoubleSpinBox* addBox(const QString& label, double lo, double hi, double step, double value);
    void showShape();

    QComboBox* shape_ = nullptr;
    QDoubleSpinBox* x_ = nullptr;
    QDoubleSpinBox* y_ = nullptr;
    QDoubleSpinBox* z_ = nullptr;
    QDoubleSpinBox* spacing_ = nullptr;
    QDoubleSpinBox* radius_ = nullptr;
    QDoubleSpinBox* rotation_ = nullptr;
    QLabel* summary_ = nullptr;
    QFormLayout* form_ = nullptr;
    int vehicles_ = 0;
};

}  // namespace ns::ui
