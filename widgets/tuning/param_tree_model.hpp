#pragma once
// The parameter TOC as a tree: groups at the top, their parameters below, with type, read-only
// flag, unit, current and default value. The Value column is editable (not for read-only
// parameters); an edit inside the limits does not change what is shown — it asks for a write
// (writeRequested) and the row shows the value once the vehicle confirms it (updateValue), so the
// tree always shows what the vehicle has. Until then the row is marked pending.
#include <QAbstractItemModel>

#include <map>
#include <vector>

#include "widgets/tuning/tuning_types.hpp"

namespace ns::widgets {

class ParamTreeModel : public QAbstractItemModel {
    Q_OBJECT

public:
    enum Column {
        NameColumn,
        ValueColumn,
        DefaultColumn,
        RosterColumn,  // the roster's firmware_params value and level, empty if none
        UnitColumn,
        TypeColumn,
        AccessColumn,
        ColumnCount
    };
    enum Role {
        FullNameRole = Qt::UserRole + 1,  // "group.name" (groups: the group)
        MinRole,
        MaxRole,
        IntegerRole,
        PendingRole,  // a write is on its way
    };

    explicit ParamTreeModel(QObject* parent = nullptr);

    void setParams(const std::vector<TuningParam>& params);
    // A value the vehicle reported (read, confirmed write, push); false if the name is unknown.
    bool updateValue(const QString& fullName, double value);
    // A write failed: the row stops being pending and shows the vehicle's value again.
    void writeFailed(const QString& fullName);
    const TuningParam* param(const QString& fullName) const;
    QModelIndex indexOf(const QString& fullName, int column = NameColumn) const;
    int paramCount() const { return static_cast<int>(rows_.size()); }

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

Q_SIGNALS:
    void writeRequested(const QString& fullName, double value);
    // An edit that could not be sent (outside the limits, not an integer, read-only): why.
    void editRejected(const QString& fullName, const QString& why);

private:
    struct Row {
        TuningParam p;
        bool pending = false;
    };
    struct Group {
        QString name;
        std::vector<int> rows;  // into rows_
    };
    // Internal ids: 0 = a group, row+1 = a parameter.
    const Row* rowAt(const QModelIndex& index) const;
    static QString format(const TuningParam& p, std::optional<double> v);
    static QString toolTip(const TuningParam& p);

    std::vector<Row> rows_;
    std::vector<Group> groups_;
    std::vector<int> group_of_;  // rows_ index → groups_ index
    std::map<QString, int> by_name_;
};

}  // namespace ns::widgets
