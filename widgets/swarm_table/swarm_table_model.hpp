#pragma once
// One row per vehicle, ordered by id. The station pushes whole VehicleSnapshot structs; only the
// row that changed is repainted.
#include <QAbstractTableModel>
#include <QList>

#include "widgets/swarm_table/vehicle_status.hpp"

namespace ns::widgets {

class SwarmTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column : int {
        VehicleColumn,
        StateColumn,
        AdviceColumn,  // what to do
        BatteryColumn,
        LinkColumn,
        LatencyColumn,
        MocapAgeColumn,
        ArmedColumn,
        PositionColumn,
        ColumnCount
    };
    enum Role : int { VehicleIdRole = Qt::UserRole + 1, SeverityRole };

    explicit SwarmTableModel(QObject* parent = nullptr);

    void setThresholds(const StatusThresholds& t);
    const StatusThresholds& thresholds() const { return thresholds_; }
    void setVehicles(const QList<VehicleSnapshot>& vehicles);
    void updateVehicle(const VehicleSnapshot& status);  // inserts a new id in order
    bool removeVehicle(int id);
    int rowOf(int id) const;  // −1 if absent
    const VehicleSnapshot* vehicle(int id) const;
    const VehicleSnapshot& at(int row) const { return rows_.at(row); }
    QList<int> vehicleIds() const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    QString cellText(const VehicleSnapshot& s, int column) const;
    QString rowToolTip(const VehicleSnapshot& s) const;
    QVariant cellBackground(const VehicleSnapshot& s, int column) const;

    QList<VehicleSnapshot> rows_;
    StatusThresholds thresholds_;
};

}  // namespace ns::widgets
