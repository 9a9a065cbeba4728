#pragma once
// The swarm table view: rows select whole vehicles, several at once; Enter or a double click
// activates one (the main window decides what that means, e.g. open its plots).
//
// Its columns fit the width it has: Vehicle, State, What to do, Battery and Link are always
// shown at the width of their longest text (never cut); the optional columns (Mocap age,
// Position, Latency, Armed, in that order) are shown while they fit and hidden otherwise, and
// every row's tooltip carries all of them.
#include <QList>
#include <QTableView>
#include <QTimer>

#include "widgets/swarm_table/swarm_table_model.hpp"

namespace ns::widgets {

class SwarmTable : public QTableView {
    Q_OBJECT
public:
    explicit SwarmTable(QWidget* parent = nullptr);
    SwarmTableModel* swarmModel() const { return model_; }
    QList<int> selectedVehicleIds() const;
    void selectVehicles(const QList<int>& ids);
    // Shows or hides the optional columns for the current width and texts (also runs by itself
    // on resizes and, at most 4 times a second, on new data).
    void fitColumns();
    // The width the always-shown columns need.
    int essentialWidth() const;
    QSize sizeHint() const override;

Q_SIGNALS:
    void vehicleSelectionChanged(const QList<int>& ids);
    void vehicleActivated(int id);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    int columnWidthNeeded(int column) const;

    SwarmTableModel* model_;
    QTimer refit_;
};

}  // namespace ns::widgets
