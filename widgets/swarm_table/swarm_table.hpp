#pragma once
// The swarm table view: rows select whole vehicles, several at once; Enter or a double click
// activates one (the main window decides what that means, e.g. open its plots).
#include <QList>
#include <QTableView>

#include "widgets/swarm_table/swarm_table_model.hpp"

namespace ns::widgets {

class SwarmTable : public QTableView {
    Q_OBJECT
public:
    explicit SwarmTable(QWidget* parent = nullptr);
    SwarmTableModel* swarmModel() const { return model_; }
    QList<int> selectedVehicleIds() const;
    void selectVehicles(const QList<int>& ids);

Q_SIGNALS:
    void vehicleSelectionChanged(const QList<int>& ids);
    void vehicleActivated(int id);

private:
    SwarmTableModel* model_;
};

}  // namespace ns::widgets
