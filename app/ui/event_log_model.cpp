#include "app/ui/event_log_model.hpp"

#include <QColor>
#include <algorithm>

namespace ns::ui {

QString eventKindLabel(const QString& kind) {
    if (kind == QLatin1String(kEventKindEvent) || kind == QLatin1String("note")) {
        return EventLogModel::tr("event");
    }
    if (kind == QLatin1String(kEventKindRefusal)) {
        return EventLogModel::tr("refusal");
    }
    if (kind == QLatin1String(kEventKindConsole)) {
        return EventLogModel::tr("console");
    }
    if (kind == QLatin1String(kEventKindCommand)) {
        return EventLogModel::tr("command result");
    }
    return kind;  // a recorded kind ("takeoff", "estop"): an identifier of the log format
}

EventLogModel::EventLogModel(QObject* parent, std::size_t max_rows)
    : QAbstractTableModel(parent), max_rows_(std::max<std::size_t>(1, max_rows)) {}

void EventLogModel::append(const EventLogEntry& e) {
    if (rows_.size() >= max_rows_) {
        beginRemoveRows({}, 0, 0);
        rows_.pop_front();
        ++dropped_;
        endRemoveRows();
        Q_EMIT rowsDropped(dropped_);
    }
    const int row = static_cast<int>(rows_.size());
    beginInsertRows({}, row, row);
    rows_.push_back(e);
    endInsertRows();
}

void EventLogModel::clear() {
    beginResetModel();
    rows_.clear();
    dropped_ = 0;
    endResetModel();
}

int EventLogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int EventLogModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant EventLogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const EventLogEntry& e = entry(index.row());
    if (role == Qt::ForegroundRole && e.kind == QLatin1String(kEventKindRefusal)) {
        return QColor(0xb0, 0x20, 0x20);  // a refusal stands out from the connect chatter
    }
    if (role == Qt::TextAlignmentRole && index.column() == TimeColumn) {
        return static_cast<int>(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole) {
        return {};
    }
    switch (index.column()) {
        case TimeColumn:
            return QString::number(e.time_s, 'f',
                                   2);  // C locale, as every number (docs/translations.md)
        case VehicleColumn:
            return e.vehicle;
        case KindColumn:
            return eventKindLabel(e.kind);
        case TextColumn:
            return e.text;
        default:
            return {};
    }
}

QVariant EventLogModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case TimeColumn:
            return tr("t (s)");
        case VehicleColumn:
            return tr("Vehicle");
        case KindColumn:
            return tr("Kind");
        case TextColumn:
            return tr("Message");
        default:
            return {};
    }
}

}  // namespace ns::ui
