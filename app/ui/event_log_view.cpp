#include "app/ui/event_log_view.hpp"

#include <QComboBox>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QScrollBar>
#include <QTableView>
#include <QVBoxLayout>

namespace ns::ui {

void EventLogFilter::setVehicle(const QString& vehicle) {
    vehicle_ = vehicle;
    invalidateFilter();
}

void EventLogFilter::setKind(const QString& kind) {
    kind_ = kind;
    invalidateFilter();
}

void EventLogFilter::setSearch(const QString& text) {
    search_ = text.trimmed();
    invalidateFilter();
}

bool EventLogFilter::filterAcceptsRow(int source_row, const QModelIndex& source_parent) const {
    const auto* m = qobject_cast<const EventLogModel*>(sourceModel());
    if (m == nullptr || source_parent.isValid()) {
        return false;
    }
    const EventLogEntry& e = m->entry(source_row);
    // A recorded "note" is the station's own event, as the live log names it.
    const QString kind = e.kind == QLatin1String("note") ? QString(kEventKindEvent) : e.kind;
    if ((!vehicle_.isEmpty() && e.vehicle != vehicle_) || (!kind_.isEmpty() && kind != kind_)) {
        return false;
    }
    if (search_.isEmpty()) {
        return true;
    }
    for (int c = 0; c < EventLogModel::ColumnCount; ++c) {
        const QString cell = m->index(source_row, c).data().toString();
        if (cell.contains(search_, Qt::CaseInsensitive)) {
            return true;
        }
    }
    return false;
}

EventLogView::EventLogView(EventLogModel* model, QWidget* parent)
    : QWidget(parent), model_(model), filter_(new EventLogFilter(this)) {
    filter_->setSourceModel(model_);
    vehicles_ = new QComboBox(this);
    vehicles_->setObjectName(QStringLiteral("eventLogVehicle"));
    vehicles_->addItem(tr("All vehicles"), QString());
    kinds_ = new QComboBox(this);
    kinds_->setObjectName(QStringLiteral("eventLogKind"));
    kinds_->addItem(tr("All kinds"), QString());
    for (const char* k :
         {kEventKindEvent, kEventKindRefusal, kEventKindConsole, kEventKindCommand}) {
        offerKind(QString::fromLatin1(k));
    }
    search_ = new QLineEdit(this);
    search_->setObjectName(QStringLiteral("eventLogSearch"));
    search_->setPlaceholderText(tr("Search"));
    search_->setClearButtonEnabled(true);
    dropped_ = new QLabel(this);
    dropped_->hide();
    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("eventLogTable"));
    table_->setModel(filter_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 4);
    table_->horizontalHeader()->setStretchLastSection(true);
    // Fixed widths (not ResizeToContents, which measures every one of 20 000 rows): the text
    // gets the rest.
    const QFontMetrics fm = table_->fontMetrics();
    table_->setColumnWidth(EventLogModel::TimeColumn,
                           fm.horizontalAdvance(QStringLiteral("00000.00")) + 12);
    table_->setColumnWidth(EventLogModel::VehicleColumn,
                           fm.horizontalAdvance(QStringLiteral("cf00")) + 16);
    table_->setColumnWidth(
        EventLogModel::KindColumn,
        fm.horizontalAdvance(eventKindLabel(QString::fromLatin1(kEventKindCommand))) + 12);
    table_->setWordWrap(false);

    auto* bar = new QHBoxLayout;
    bar->addWidget(vehicles_);
    bar->addWidget(kinds_);
    bar->addWidget(search_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(bar);
    layout->addWidget(dropped_);
    layout->addWidget(table_, 1);

    connect(vehicles_, &QComboBox::currentIndexChanged, this, &EventLogView::applyChoice);
    connect(kinds_, &QComboBox::currentIndexChanged, this, &EventLogView::applyChoice);
    connect(search_, &QLineEdit::textChanged, filter_, &EventLogFilter::setSearch);
    connect(model_, &QAbstractItemModel::rowsInserted, this,
            [this](const QModelIndex&, int first, int last) { rowsArrived(first, last); });
    connect(model_, &EventLogModel::rowsDropped, this, &EventLogView::showDropped);
    connect(table_->verticalScrollBar(), &QScrollBar::valueChanged, this,
            [this](int v) { follow_ = v == table_->verticalScrollBar()->maximum(); });
    for (int r = 0; r < model_->rowCount(); ++r) {
        rowsArrived(r, r);
    }
}

void EventLogView::applyChoice() {
    const QString vehicle = vehicles_->currentData().toString();
    const QString kind = kinds_->currentData().toString();
    filter_->setVehicle(vehicle);
    filter_->setKind(kind);
    Q_EMIT filterChanged(vehicle, kind);
}

void EventLogView::offerVehicle(const QString& vehicle) {
    if (!vehicle.isEmpty() && vehicles_->findData(vehicle) < 0) {
        vehicles_->addItem(vehicle, vehicle);
    }
}

void EventLogView::offerKind(const QString& kind) {
    const QString k = kind == QLatin1String("note") ? QString(kEventKindEvent) : kind;
    if (!k.isEmpty() && kinds_->findData(k) < 0) {
        kinds_->addItem(eventKindLabel(k), k);
    }
}

void EventLogView::rowsArrived(int first, int last) {
    for (int r = first; r <= last; ++r) {
        offerVehicle(model_->entry(r).vehicle);
        offerKind(model_->entry(r).kind);
    }
    if (follow_) {
        table_->scrollToBottom();
    }
}

void EventLogView::showDropped(std::size_t dropped) {
    dropped_->setText(tr("Older entries dropped: %1 (the log keeps the newest %2).")
                          .arg(dropped)
                          .arg(kMaxEventLogRows));
    dropped_->show();
}

void EventLogView::selectData(QComboBox* box, const QString& data) {
    const int i = box->findData(data);
    box->setCurrentIndex(i < 0 ? 0 : i);
}

void EventLogView::showOnly(const QString& vehicle, const QString& kind) {
    offerVehicle(vehicle);
    offerKind(kind);
    selectData(vehicles_, vehicle);
    selectData(kinds_, kind);
}

void EventLogView::setSearch(const QString& text) {
    search_->setText(text);
}

int EventLogView::shownRows() const {
    return filter_->rowCount();
}

}  // namespace ns::ui
