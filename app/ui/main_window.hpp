#pragma once
// The operator console: swarm table and top view fed from the backend's snapshot (polled at
// 20 Hz on the GUI thread — the snapshot is a copy, so no radio work happens here), an action
// toolbar for the selection or, with nothing selected, everyone, an always-visible E-STOP on
// Space / Esc that works in every window of the application, plot docks, and link-health
// warnings in a banner above the views.
#include <QLabel>
#include <QMainWindow>
#include <QPushButton>
#include <QTimer>
#include <memory>

#include "app/ui/swarm_backend.hpp"
#include "widgets/plot/telemetry_model.hpp"
#include "widgets/swarm_table/swarm_table.hpp"
#include "widgets/top_view/top_view.hpp"

namespace nsui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(std::shared_ptr<SwarmBackend> backend, QWidget* parent = nullptr);

    SwarmBackend& backend() { return *backend_; }
    ns::widgets::SwarmTable* swarmTable() const { return table_; }
    ns::widgets::TopView* topView() const { return top_; }
    QPushButton* estopButton() const { return estop_; }
    QString bannerText() const { return banner_->isVisible() ? banner_->text() : QString(); }
    // Vehicles the actions apply to: the selection, or every vehicle when nothing is selected.
    std::vector<int> targetIds() const;
    float takeoffHeight_m() const { return takeoffHeight_m_; }

public Q_SLOTS:
    void refresh();  // poll the backend now
    void emergencyStopAll();
    void connectTargets();
    void takeoffTargets();
    void landTargets();
    void goToDialog();
    void formationGrid();
    void formationCircle();
    void selectNext();
    void selectPrevious();
    void selectAll();

Q_SIGNALS:
    void estopRequested();  // emitted right after the e-stop went to the backend

private:
    void buildActions();
    void buildPlotsMenu();
    void report(const CommandResult& r, const QString& what);
    void setSelection(const QList<int>& ids);
    void stepSelection(int delta);
    void updateWarnings(const SwarmSnapshot& s);

    std::shared_ptr<SwarmBackend> backend_;
    ns::widgets::SwarmTable* table_ = nullptr;
    ns::widgets::TopView* top_ = nullptr;
    ns::widgets::TelemetryModel* telemetry_ = nullptr;
    QLabel* banner_ = nullptr;
    QLabel* targetLabel_ = nullptr;
    QLabel* linkLabel_ = nullptr;
    QPushButton* estop_ = nullptr;
    QTimer poll_;
    QList<int> selection_;
    bool syncingSelection_ = false;
    float takeoffHeight_m_ = 1.0f;
    SwarmSnapshot last_;
};

}  // namespace nsui
