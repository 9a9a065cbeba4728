#include "widgets/swarm_table/swarm_table.hpp"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <algorithm>

namespace ns::widgets {

SwarmTable::SwarmTable(QWidget* parent) : QTableView(parent), model_(new SwarmTableModel(this)) {
    setModel(model_);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setAlternatingRowColors(false);  // the row colours carry meaning
    verticalHeader()->setVisible(false);
    horizontalHeader()->setStretchLastSection(true);
    horizontalHeader()->setSectionResizeMode(SwarmTableModel::AdviceColumn,
                                             QHeaderView::ResizeToContents);
    setTabKeyNavigation(false);
    connect(selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] { Q_EMIT vehicleSelectionChanged(selectedVehicleIds()); });
    connect(this, &QAbstractItemView::activated, this, [this](const QModelIndex& index) {
        Q_EMIT vehicleActivated(model_->data(index, SwarmTableModel::VehicleIdRole).toInt());
    });
}

QList<int> SwarmTable::selectedVehicleIds() const {
    QList<int> ids;
    for (const QModelIndex& index : selectionModel()->selectedRows()) {
        ids << model_->at(index.row()).id;
    }
    std::sort(ids.begin(), ids.end());
    return ids;
}

void SwarmTable::selectVehicles(const QList<int>& ids) {
    QItemSelection selection;
    for (int id : ids) {
        const int row = model_->rowOf(id);
        if (row >= 0) {
            selection.select(model_->index(row, 0),
                             model_->index(row, SwarmTableModel::ColumnCount - 1));
        }
    }
    selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
}

}  // namespace ns::widgets
