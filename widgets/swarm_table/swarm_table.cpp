#include "widgets/swarm_table/swarm_table.hpp"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QScrollBar>
#include <algorithm>

namespace ns::widgets {
namespace {

using C = SwarmTableModel::Column;
constexpr C kEssential[] = {C::VehicleColumn, C::StateColumn, C::AdviceColumn, C::BatteryColumn,
                            C::LinkColumn};
// What an operator looks at next, first.
constexpr C kOptional[] = {C::MocapAgeColumn, C::PositionColumn, C::LatencyColumn, C::ArmedColumn};
// Half a 1366 px laptop screen: beyond it a cell is cut and its tooltip has the rest.
constexpr int kMaxMinimumWidth_px = 720;

}  // namespace

SwarmTable::SwarmTable(QWidget* parent) : QTableView(parent), model_(new SwarmTableModel(this)) {
    setModel(model_);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setAlternatingRowColors(false);  // the row colours carry meaning
    setWordWrap(false);
    setTextElideMode(Qt::ElideRight);
    verticalHeader()->setVisible(false);
    horizontalHeader()->setStretchLastSection(true);
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // columns hide instead
    setTabKeyNavigation(false);
    refit_.setSingleShot(true);
    refit_.setInterval(250);
    connect(&refit_, &QTimer::timeout, this, &SwarmTable::fitColumns);
    const auto later = [this] {
        if (!refit_.isActive()) {
            refit_.start();
        }
    };
    connect(model_, &QAbstractItemModel::dataChanged, this, later);
    connect(model_, &QAbstractItemModel::rowsInserted, this, &SwarmTable::fitColumns);
    connect(model_, &QAbstractItemModel::modelReset, this, &SwarmTable::fitColumns);
    connect(selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] { Q_EMIT vehicleSelectionChanged(selectedVehicleIds()); });
    connect(this, &QAbstractItemView::activated, this, [this](const QModelIndex& index) {
        Q_EMIT vehicleActivated(model_->data(index, SwarmTableModel::VehicleIdRole).toInt());
    });
}

int SwarmTable::columnWidthNeeded(int column) const {
    // The widest cell (the delegate's size hint includes the cell margins) or the header, and
    // the pixel or two the header's own resize-to-contents may round up to (a column that
    // "fits" by the sum of hints overflowed the viewport by 1–2 px).
    constexpr int kSlack_px = 2;
    return std::max(sizeHintForColumn(column), horizontalHeader()->sectionSizeHint(column)) +
           kSlack_px;
}

int SwarmTable::essentialWidth() const {
    int w = 0;
    for (C c : kEssential) {
        w += columnWidthNeeded(c);
    }
    return w;
}

void SwarmTable::fitColumns() {
    int used = essentialWidth();
    // The splitter (or layout) around the table keeps this much for it, so the essential
    // columns are never cut; capped so one long message cannot push the window off the screen.
    const int frame = 2 * frameWidth() + verticalScrollBar()->sizeHint().width();
    const int wanted = std::min(used + frame, kMaxMinimumWidth_px);
    if (wanted != minimumWidth()) {
        setMinimumWidth(wanted);
    }
    const int room = viewport()->width();
    for (C c : kOptional) {
        const int w = columnWidthNeeded(c);
        const bool fits = used + w <= room;
        setColumnHidden(c, !fits);
        if (fits) {
            used += w;
        }
    }
}

QSize SwarmTable::sizeHint() const {
    const QSize base = QTableView::sizeHint();
    const int frame = 2 * frameWidth() + verticalScrollBar()->sizeHint().width();
    return {std::max(base.width(), essentialWidth() + frame), base.height()};
}

void SwarmTable::resizeEvent(QResizeEvent* event) {
    QTableView::resizeEvent(event);
    fitColumns();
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
