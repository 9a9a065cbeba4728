#pragma once
// The live axis monitor: a table over any item model (one row per axis), with bars painted from
// a number role in chosen columns, and a light per gamepad button under it. It shows what it is
// given; the glue in app/ui feeds the model and the button states.
#include <QLabel>
#include <QTableView>
#include <QWidget>

#include "widgets/gamepad/button_lights.hpp"

namespace ns::widgets {

class AxisMonitorView : public QWidget {
    Q_OBJECT
public:
    explicit AxisMonitorView(QWidget* parent = nullptr);

    void setModel(QAbstractItemModel* model);
    // Column `column` paints the number in `value_role` as a bar.
    void setBarColumn(int column, int value_role);
    void setButtons(const std::vector<ButtonLight>& buttons) { lights_->setButtons(buttons); }
    void setDeviceText(const QString& text);

    QTableView* table() const { return table_; }
    ButtonLights* buttonLights() const { return lights_; }
    QString deviceText() const { return device_->text(); }

private:
    QLabel* device_ = nullptr;
    QTableView* table_ = nullptr;
    ButtonLights* lights_ = nullptr;
};

}  // namespace ns::widgets
