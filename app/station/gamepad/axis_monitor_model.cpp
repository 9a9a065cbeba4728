#include "app/station/gamepad/axis_monitor_model.hpp"

#include "app/station/gamepad/mapping_editor_model.hpp"  // actionText
#include "core/math/types.hpp"

namespace ns::station {

namespace {

QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

bool sameValues(const AxisMonitorSnapshot& a, const AxisMonitorSnapshot& b) {
    for (int i = 0; i < AxisMonitorModel::kStickRows; ++i) {
        if (a.sticks[i].raw != b.sticks[i].raw || a.sticks[i].shaped != b.sticks[i].shaped ||
            !(a.sticks[i].source == b.sticks[i].source)) {
            return false;
        }
    }
    return a.device_axes == b.device_axes;
}

}  // namespace

AxisMonitorModel::AxisMonitorModel(QObject* parent) : QAbstractTableModel(parent) {}

QString AxisMonitorModel::deviceText() const {
    return snap_.connected ? QString::fromStdString(snap_.device) : tr("no gamepad");
}

void AxisMonitorModel::update(const AxisMonitorSnapshot& s) {
    const bool device_changed = s.connected != snap_.connected || s.device != snap_.device;
    const bool values_changed = !sameValues(s, snap_);
    snap_ = s;
    // Views repaint only what changed; a still gamepad costs nothing at the poll rate.
    if (values_changed || device_changed) {
        Q_EMIT dataChanged(index(0, 0), index(kRowCount - 1, ColumnCount - 1));
    }
    if (device_changed) {
        Q_EMIT deviceChanged(deviceText());
    }
}

int AxisMonitorModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kRowCount;
}

int AxisMonitorModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant AxisMonitorModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= kRowCount) {
        return {};
    }
    const int row = index.row();
    if (row < kStickRows) {
        const AxisMonitorRow& r = snap_.sticks[row];
        if (role == ValueRole) {
            return static_cast<double>(r.raw);
        }
        if (role == ShapedRole) {
            return static_cast<double>(r.shaped);
        }
        if (role != Qt::DisplayRole) {
            return {};
        }
        switch (index.column()) {
            case NameColumn:
                return actionText(r.action);
            case InputColumn:
                return qs(r.source.name());
            case RawColumn:
                return QString::number(static_cast<double>(r.raw), 'f', 2);
            case ShapedColumn:
                return QString::number(static_cast<double>(r.shaped), 'f', 2);
            case CommandColumn:
                if (r.action == GamepadAction::Yaw) {
                    return tr("%1 °/s").arg(static_cast<double>(ns::radToDeg(r.command)), 0, 'f',
                                            0);
                }
                return tr("%1 m/s").arg(static_cast<double>(r.command), 0, 'f', 2);
            default:
                return {};
        }
    }
    const int axis = row - kStickRows;
    const float v = snap_.device_axes[axis];
    if (role == ValueRole) {
        return static_cast<double>(v);
    }
    if (role != Qt::DisplayRole) {
        return {};
    }
    switch (index.column()) {
        case NameColumn:
            return tr("device axis");
        case InputColumn:
            return qs(axisName(static_cast<GamepadAxis>(axis)));
        case RawColumn:
            return QString::number(static_cast<double>(v), 'f', 2);
        default:
            return {};
    }
}

QVariant AxisMonitorModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case NameColumn:
            return tr("Axis");
        case InputColumn:
            return tr("Input");
        case RawColumn:
            return tr("Raw");
        case ShapedColumn:
            return tr("Shaped");
        case CommandColumn:
            return tr("Command");
        default:
            return {};
    }
}

}  // namespace ns::station
