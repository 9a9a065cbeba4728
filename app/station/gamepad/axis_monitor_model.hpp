#pragma once
// The live axis monitor's model (Qt Core; the view comes with the main window). Rows 0–3: the
// flight axes x, y, z, yaw with their input, raw and shaped value and the command they make;
// rows 4–9: the device's six axes as SDL reports them. ValueRole/ShapedRole carry the numbers
// for bar delegates. Fed on the GUI thread with snapshots the station sends over.
#include <QAbstractTableModel>

#include "app/station/gamepad/axis_monitor.hpp"

namespace ns::station {

class AxisMonitorModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, InputColumn, RawColumn, ShapedColumn, CommandColumn, ColumnCount };
    enum Role { ValueRole = Qt::UserRole + 1, ShapedRole };
    static constexpr int kStickRows = 4;
    static constexpr int kRowCount = kStickRows + kGamepadAxisCount;

    explicit AxisMonitorModel(QObject* parent = nullptr);

    void update(const AxisMonitorSnapshot& snapshot);
    const AxisMonitorSnapshot& snapshot() const { return snap_; }
    QString deviceText() const;  // "Xbox Controller" or "no gamepad"

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

Q_SIGNALS:
    void deviceChanged(const QString& text);

private:
    AxisMonitorSnapshot snap_;
};

}  // namespace ns::station
