#pragma once
// The operator console on a ns::station::Station: swarm table and top view from the station's
// status (a copy polled at 20 Hz on the GUI thread — no radio work happens here), an action
// toolbar for the selection or, with nothing selected, everyone, an always-visible E-STOP on
// Space / Esc that works in every window of the application, plot docks fed with the station's
// telemetry, and link-health warnings in a banner above the views. Commands go to the station
// thread; their results are picked up by a timer, so the window never waits for the station.
//
// Other panels join through addDock() and the menus, from installPanels() (install_panels.hpp).
#include "app/ui/console_session.hpp"

#include <QCoreApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QPushButton>
#include <QTimer>
#include <QToolBar>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "widgets/plot/telemetry_model.hpp"
#include "widgets/swarm_table/swarm_table.hpp"
#include "widgets/top_view/top_view.hpp"

namespace ns::ui {

class EStopKeyFilter;
class EventLogDock;
class PlotDocks;
class QuitGuard;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // Null: the built-in simulated swarm with default options.
    explicit MainWindow(std::unique_ptr<ConsoleSession> session = nullptr,
                        QWidget* parent = nullptr);
    ~MainWindow() override;

    // --- for the panels (install_panels.cpp) ---
    ns::station::Station& station() { return session_->station(); }
    ConsoleSession& session() { return *session_; }
    // The vehicles the operator selected (table or top view), in roster order; empty: none.
    std::vector<std::string> selectedVehicleNames() const;
    // Docks `dock` and lists it in the View menu.
    void addDock(QDockWidget* dock, Qt::DockWidgetArea area = Qt::RightDockWidgetArea);
    QMenu* fileMenu() const { return file_menu_; }
    QMenu* viewMenu() const { return view_menu_; }
    QMenu* toolsMenu() const { return tools_menu_; }
    QToolBar* mainToolBar() const { return tool_bar_; }
    ns::widgets::TelemetryModel* telemetry() const { return telemetry_; }
    // Every station event, refusal, console line and status message of the session.
    EventLogDock* eventLog() const { return event_log_; }
    // Flashes `text` in the status bar for `timeout_ms` and keeps it in the event log.
    void showStatus(const QString& text, int timeout_ms = 6000);
    // The live plot docks: presets, chosen log variables, kept between runs (plot_docks.hpp).
    PlotDocks* plotDocks() const { return plot_docks_; }

    // --- views and state, for tests ---
    ns::widgets::SwarmTable* swarmTable() const { return table_; }
    ns::widgets::TopView* topView() const { return top_; }
    QPushButton* estopButton() const { return estop_; }
    QString bannerText() const { return banner_->isVisible() ? banner_->text() : QString(); }
    QString problemText() const { return problem_->isVisible() ? problem_->text() : QString(); }
    // Vehicles the actions apply to: the selection, or every vehicle when nothing is selected.
    std::vector<int> targetIds() const;
    // The names for the station's commands: empty (the whole swarm, by broadcast) when nothing
    // or everything is selected.
    std::vector<std::string> targetNames() const;
    // "Commands go to: all 8" / "Commands go to: cf2, cf5 (2 of 8)" (in the tool bar).
    QString targetText() const { return target_label_->text(); }
    const std::vector<ns::station::VehicleStatus>& lastStatus() const { return last_; }
    float takeoffHeight_m() const { return takeoff_height_m_; }
    // Asks before the window closes with vehicles in the air (quit_guard.hpp).
    QuitGuard* quitGuard() const { return quit_guard_; }

public Q_SLOTS:
    void refresh();  // poll the station's status now
    void emergencyStopAll();
    void landAll();      // every vehicle, whatever is selected
    void requestQuit();  // File → Quit: closes the window (the quit guard may ask), then the app
    void connectTargets();
    void rebootTargets();  // the selection, or every vehicle
    void rebootAll();
    void takeoffTargets();
    void landTargets();
    void goToDialog();
    void formationGrid();
    void formationCircle();
    void selectNext();
    void selectPrevious();
    void selectAll();
    // The event log showing only the console lines of the one selected vehicle (or the first).
    void showVehicleConsole();

Q_SIGNALS:
    void estopRequested();  // emitted right after the e-stop was queued to the station
    void selectionChanged();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    struct Pending {
        std::future<ns::station::CommandResult> result;
        QString what;
    };

    // Steps of the constructor (which also runs buildMenus, buildActions and buildPlotsMenu).
    void subscribeTelemetry();
    void buildCentralWidget();  // the problem and warning banners over the table and top view
    void buildStatusBar();
    void showSessionProblem();
    void connectViews();  // selection between table and top view, top-view go-to, events
    void goToFromTopView(int id, double x_m, double y_m);
    void startPolling();
    void buildMenus();
    void buildActions();
    void buildPlotsMenu();
    void openPlotDock(int preset, const QList<int>& vehicles);
    // After the panels are in: the side panels as tabs, the first vehicle's attitude traces
    // live at the bottom (what an operator watches first).
    void arrangeDefaultLayout();
    void track(std::future<ns::station::CommandResult> result, const QString& what);
    void collectResults();
    // `from_station`: a refusal the station raised itself, already in the event log.
    void report(const ns::station::CommandResult& r, const QString& what, bool from_station = true);
    void installEventLog();  // after the panels: the event log is the last of the side tabs
    void setSelection(const QList<int>& ids);
    void stepSelection(int delta);
    void updateWarnings();
    void formation(int shape, const QString& what);
    ns::Vec3 targetsCentre() const;  // mean position of the targets
    bool everyoneTargeted() const;
    void showTargets();
    void goTo(int id, const ns::Vec3& position_m);
    std::string nameOf(int id) const;

    std::unique_ptr<ConsoleSession> session_;
    std::vector<std::string> names_;  // roster order; widget id = index + 1
    ns::widgets::SwarmTable* table_ = nullptr;
    ns::widgets::TopView* top_ = nullptr;
    ns::widgets::TelemetryModel* telemetry_ = nullptr;
    uint64_t telemetry_token_ = 0;
    QLabel* problem_ = nullptr;
    QLabel* banner_ = nullptr;
    QLabel* target_label_ = nullptr;
    QLabel* link_label_ = nullptr;
    QPushButton* estop_ = nullptr;
    EStopKeyFilter* estop_keys_ = nullptr;
    QuitGuard* quit_guard_ = nullptr;
    EventLogDock* event_log_ = nullptr;
    QMenu* file_menu_ = nullptr;
    QMenu* swarm_menu_ = nullptr;
    QMenu* view_menu_ = nullptr;
    QMenu* plots_menu_ = nullptr;
    PlotDocks* plot_docks_ = nullptr;
    QMenu* tools_menu_ = nullptr;
    QToolBar* tool_bar_ = nullptr;
    QTimer poll_;
    QTimer results_;
    std::vector<Pending> pending_;
    QList<int> selection_;
    bool syncing_selection_ = false;
    float takeoff_height_m_ = 1.0f;
    // The last formation's parameters: the dialog starts from them.
    ns::station::FormationSpec formation_{ns::station::FormationShape::Grid,
                                          ns::Vec3(0.0f, 0.0f, 1.0f), 0.6f, 0.0f, 0.0f};
    std::vector<ns::station::VehicleStatus> last_;
};

}  // namespace ns::ui
