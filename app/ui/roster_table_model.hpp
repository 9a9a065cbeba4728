#pragma once
// The roster as an editable table: one row per vehicle, one column per crazyflies.yaml field.
// Cells are checked as they are typed (a URI must parse, a mass must be in range, ...); a
// refused edit keeps the old value and says why through editRejected(). Whole-roster rules
// (unique names, URIs, rigid bodies) are validateRoster()'s, run by validate().
#include <QAbstractTableModel>
#include <QString>

#include <optional>

#include "app/station/roster.hpp"

namespace ns::ui {

class RosterTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        EnabledColumn,
        NameColumn,
        UriColumn,
        MocapIdColumn,
        XColumn,
        YColumn,
        ZColumn,
        MarkerColumn,  // "roll, pitch, yaw" in degrees; empty: no marker calibration
        MassColumn,    // grams; empty: the vehicle's own
        TypeColumn,
        // Read-only: what the file's robot_types and all give the vehicle (battery levels,
        // firmware_params; roster.hpp). Kept as it is in the file on save.
        SettingsColumn,
        ColumnCount
    };

    explicit RosterTableModel(QObject* parent = nullptr);

    void setRoster(const ns::station::Roster& roster);
    const ns::station::Roster& roster() const { return roster_; }

    // A new row with a free name, URI (next address on the last row's channel) and rigid body.
    int addVehicle();
    void removeVehicle(int row);
    int duplicateVehicle(int row);

    // validateRoster(); on failure the message and, when the field names one, the cell at fault.
    struct Cell {
        int row = 0;
        int column = 0;
    };
    struct Problem {
        QString message;
        std::optional<Cell> cell;
    };
    std::optional<Problem> validate() const;

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    bool modified() const { return modified_; }
    void setModified(bool m) { modified_ = m; }

Q_SIGNALS:
    void editRejected(int row, int column, const QString& why);
    void rosterEdited();

private:
    bool setField(ns::station::VehicleSpec& v, int column, const QVariant& value,
                  QString* why) const;
    // setField's columns that need checking; each refuses (false, `why`) without touching `v`.
    static bool setName(ns::station::VehicleSpec& v, const QString& text, QString* why);
    static bool setUri(ns::station::VehicleSpec& v, const QString& text, QString* why);
    static bool setMocapId(ns::station::VehicleSpec& v, const QString& text, QString* why);
    static bool setInitialPosition(ns::station::VehicleSpec& v, int axis, const QString& text,
                                   QString* why);
    static bool setMarkerCalibration(ns::station::VehicleSpec& v, const QString& text,
                                     QString* why);
    static bool setMass(ns::station::VehicleSpec& v, const QString& text, QString* why);

    ns::station::Roster roster_;
    bool modified_ = false;
};

}  // namespace ns::ui
