#include "widgets/gamepad/axis_monitor_view.hpp"

#include <QHeaderView>
#include <QVBoxLayout>

#include "widgets/gamepad/bar_delegate.hpp"

namespace ns::widgets {

AxisMonitorView::AxisMonitorView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    device_ = new QLabel(tr("no gamepad"), this);
    table_ = new QTableView(this);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setFocusPolicy(Qt::NoFocus);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    lights_ = new ButtonLights(this);
    layout->addWidget(device_);
    layout->addWidget(table_, 1);
    layout->addWidget(new QLabel(tr("Buttons (bold: bound to an action)"), this));
    layout->addWidget(lights_);
}

void AxisMonitorView::setModel(QAbstractItemModel* model) {
    table_->setModel(model);
}

void AxisMonitorView::setBarColumn(int column, int value_role) {
    table_->setItemDelegateForColumn(column, new BarDelegate(value_role, table_));
}

void AxisMonitorView::setDeviceText(const QString& text) {
    device_->setText(text);
}

}  // namespace ns::widgets
