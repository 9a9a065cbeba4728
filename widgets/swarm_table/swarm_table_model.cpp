#include "widgets/swarm_table/swarm_table_model.hpp"

#include "widgets/plot_model/number_format.hpp"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace ns::widgets {
namespace {

QString number(float v, int decimals, const char* unit) {
    if (std::isnan(v)) {
        return QStringLiteral("—");
    }
    // formatFixed: a value that rounds to zero is "0", never "-0" ("Mocap age -0 ms").
    return QStringLiteral("%1 %2").arg(formatFixed(static_cast<double>(v), decimals), unit);
}

}  // namespace

SwarmTableModel::SwarmTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void SwarmTableModel::setThresholds(const StatusThresholds& t) {
    thresholds_ = t;
    if (!rows_.isEmpty()) {
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    }
}

void SwarmTableModel::setVehicles(const QList<VehicleSnapshot>& vehicles) {
    beginResetModel();
    rows_ = vehicles;
    std::stable_sort(rows_.begin(), rows_.end(),
                     [](const VehicleSnapshot& a, const VehicleSnapshot& b) { return a.id < b.id; });
    endResetModel();
}

void SwarmTableModel::updateVehicle(const VehicleSnapshot& status) {
    const int row = rowOf(status.id);
    if (row >= 0) {
        rows_[row] = status;
        Q_EMIT dataChanged(index(row, 0), index(row, ColumnCount - 1));
        return;
    }
    const auto it = std::lower_bound(rows_.begin(), rows_.end(), status.id,
                                     [](const VehicleSnapshot& s, int id) { return s.id < id; });
    const int at = static_cast<int>(it - rows_.begin());
    beginInsertRows({}, at, at);
    rows_.insert(at, status);
    endInsertRows();
}

bool SwarmTableModel::removeVehicle(int id) {
    const int row = rowOf(id);
    if (row < 0) {
        return false;
    }
    beginRemoveRows({}, row, row);
    rows_.removeAt(row);
    endRemoveRows();
    return true;
}

int SwarmTableModel::rowOf(int id) const {
    for (int i = 0; i < rows_.size(); ++i) {
        if (rows_[i].id == id) {
            return i;
        }
    }
    return -1;
}

const VehicleSnapshot* SwarmTableModel::vehicle(int id) const {
    const int row = rowOf(id);
    return row < 0 ? nullptr : &rows_[row];
}

QList<int> SwarmTableModel::vehicleIds() const {
    QList<int> ids;
    for (const VehicleSnapshot& s : rows_) {
        ids << s.id;
    }
    return ids;
}

int SwarmTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int SwarmTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString SwarmTableModel::cellText(const VehicleSnapshot& s, int column) const {
    switch (column) {
        case VehicleColumn:
            return vehicleName(s);
        case StateColumn:
            return shortStateText(s);
        case AdviceColumn:
            return adviseStatus(s, thresholds_).text;
        case BatteryColumn:
            return batteryText(s.battery_V);
        case LinkColumn:
            if (s.link != LinkHealth::Connected) {
                return tr(linkHealthName(s.link));
            }
            return number(s.link_quality_pct, 0, "%");
        case LatencyColumn:
            return number(s.latency_ms, 0, "ms");
        case MocapAgeColumn:
            return number(s.mocap_age_ms, 0, "ms");
        case ArmedColumn:
            return s.armed ? tr("armed") : tr("disarmed");
        case PositionColumn:
            if (!s.position_valid) {
                return QStringLiteral("—");
            }
            return QStringLiteral("%1, %2, %3 m")
                .arg(static_cast<double>(s.position_m.x()), 0, 'f', 2)
                .arg(static_cast<double>(s.position_m.y()), 0, 'f', 2)
                .arg(static_cast<double>(s.position_m.z()), 0, 'f', 2);
        default:
            return {};
    }
}

QString SwarmTableModel::rowToolTip(const VehicleSnapshot& s) const {
    // Every column, hidden or not (the table hides the optional ones when narrow), the full
    // state and the connect error: what a cell has no room for.
    QStringList lines;
    lines << QStringLiteral("%1: %2").arg(vehicleName(s), adviseStatus(s, thresholds_).text);
    if (!s.connect_error.isEmpty()) {
        lines << tr("Connect failed: %1").arg(s.connect_error);
    }
    lines << stateDetailText(s);
    for (int c = BatteryColumn; c < ColumnCount; ++c) {
        lines << QStringLiteral("%1: %2").arg(headerData(c, Qt::Horizontal).toString(),
                                              cellText(s, c));
    }
    if (s.battery_warning_V && s.battery_critical_V) {
        lines << tr("Battery warning at %1 V, critical at %2 V (roster)")
                     .arg(static_cast<double>(*s.battery_warning_V), 0, 'f', 2)
                     .arg(static_cast<double>(*s.battery_critical_V), 0, 'f', 2);
    }
    return lines.join(QLatin1Char('\n'));
}

QVariant SwarmTableModel::cellBackground(const VehicleSnapshot& s, int column) const {
    const StatusThresholds& t = thresholds_;
    switch (column) {
        case VehicleColumn:
        case StateColumn:
        case AdviceColumn:
            return severityColor(adviseStatus(s, t).severity);
        case BatteryColumn:
            if (std::isnan(s.battery_V)) {
                return {};
            }
            if (s.battery_V <= batteryCritical_V(s, t)) {
                return severityColor(StatusSeverity::Critical);
            }
            if (s.battery_V <= batteryWarning_V(s, t)) {
                return severityColor(StatusSeverity::Warning);
            }
            return {};
        case LinkColumn:
        case LatencyColumn:
            if (s.link == LinkHealth::Lost) {
                return severityColor(StatusSeverity::Critical);
            }
            if (s.link == LinkHealth::Connected &&
                ((!std::isnan(s.link_quality_pct) &&
                  s.link_quality_pct < t.link_quality_warn_pct) ||
                 (!std::isnan(s.latency_ms) && s.latency_ms > t.latency_warn_ms))) {
                return severityColor(StatusSeverity::Warning);
            }
            return {};
        case MocapAgeColumn:
            if (std::isnan(s.mocap_age_ms)) {
                return {};
            }
            if (s.mocap_age_ms >= t.mocap_age_lost_ms) {
                return severityColor(StatusSeverity::Critical);
            }
            if (s.mocap_age_ms >= t.mocap_age_warn_ms) {
                return severityColor(StatusSeverity::Warning);
            }
            return {};
        default:
            return {};
    }
}

QVariant SwarmTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rows_.size() || index.column() >= ColumnCount) {
        return {};
    }
    const VehicleSnapshot& s = rows_[index.row()];
    switch (role) {
        case Qt::DisplayRole:
            return cellText(s, index.column());
        case Qt::ToolTipRole:
            return rowToolTip(s);
        case Qt::BackgroundRole:
            return cellBackground(s, index.column());
        case Qt::ForegroundRole:
            // Dark text on the light tints, whatever the desktop theme.
            return cellBackground(s, index.column()).isValid() ? QVariant(QColor(Qt::black))
                                                               : QVariant();
        case Qt::TextAlignmentRole:
            if (index.column() >= BatteryColumn && index.column() <= MocapAgeColumn) {
                return QVariant(Qt::AlignRight | Qt::AlignVCenter);
            }
            return {};
        case VehicleIdRole:
            return s.id;
        case SeverityRole:
            return static_cast<int>(adviseStatus(s, thresholds_).severity);
        default:
            return {};
    }
}

QVariant SwarmTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
        case VehicleColumn:
            return tr("Vehicle");
        case StateColumn:
            return tr("State");
        case AdviceColumn:
            return tr("What to do");
        case BatteryColumn:
            return tr("Battery");
        case LinkColumn:
            return tr("Link");
        case LatencyColumn:
            return tr("Latency");
        case MocapAgeColumn:
            return tr("Mocap age");
        case ArmedColumn:
            return tr("Armed");
        case PositionColumn:
            return tr("Position");
        default:
            return {};
    }
}

}  // namespace ns::widgets
