#include "app/ui/main_window.hpp"

#include <QApplication>
#include <QCloseEvent>
#include <QDoubleSpinBox>
#include <QKeySequence>
#include <QMenuBar>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "app/ui/engine_messages.hpp"
#include "app/ui/estop_keys.hpp"
#include "app/ui/event_log_dock.hpp"
#include "app/ui/formation_dialog.hpp"
#include "app/ui/goto_dialog.hpp"
#include "app/ui/install_panels.hpp"
#include "app/ui/plot_docks.hpp"
#include "app/ui/plot_variables.hpp"
#include "app/ui/quit_guard.hpp"
#include "app/ui/status_view.hpp"
#include "app/ui/window_layout.hpp"
#include "core/math/quaternion.hpp"
#include "widgets/plot/plot_presets.hpp"

// The console's icons are compiled into the static ns_ui library (resources/nanoswarm.qrc); the
// linker drops a static library's resource initialiser unless something calls it, and then
// ":/icons/…" does not exist. It has to be called from the global namespace.
static void initConsoleResources() {
    Q_INIT_RESOURCE(nanoswarm);
}

namespace ns::ui {

namespace {
std::unique_ptr<ConsoleSession> orDefault(std::unique_ptr<ConsoleSession> s) {
    return s ? std::move(s) : std::make_unique<ConsoleSession>();
}

// A word-wrapped strip over the central widget (the problem and warning banners).
QLabel* bannerLabel(QWidget* parent, const QString& objectName, const QString& styleSheet) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setStyleSheet(styleSheet);
    label->setWordWrap(true);
    return label;
}
// The top view's area: ±2 m, grown to 1.5 m around every start position of the roster (a
// large lab's swarm is not cut off); the view pans and zooms within it.
QRectF flightArea(const ns::station::Roster& roster) {
    QRectF area(-2.0, -2.0, 4.0, 4.0);
    for (const auto& v : roster.vehicles) {
        const QPointF p(v.initial_position_m.x(), v.initial_position_m.y());
        area = area.united(QRectF(p - QPointF(1.5, 1.5), QSizeF(3.0, 3.0)));
    }
    return area;
}
}  // namespace

MainWindow::MainWindow(std::unique_ptr<ConsoleSession> session, QWidget* parent)
    : QMainWindow(parent), session_(orDefault(std::move(session))) {
    initConsoleResources();
    // Qt adds the application's display name ("— nanoswarm") to every window title itself.
    setWindowTitle(QString::fromStdString(session_->description()));
    setWindowIcon(QIcon(QStringLiteral(":/icons/nanoswarm.svg")));
    names_ = station().engine().vehicleNames();
    telemetry_ = new ns::widgets::TelemetryModel(this);
    // First: the panels may log into it, and it must see the station's first events. No parent
    // until installEventLog() docks it: it is the last of the side tabs, not the one raised.
    event_log_ = new EventLogDock(station());
    subscribeTelemetry();
    plot_docks_ = new PlotDocks(*this);

    buildCentralWidget();
    buildStatusBar();
    buildMenus();
    buildActions();
    buildPlotsMenu();
    showSessionProblem();
    connectViews();
    startPolling();

    refresh();
    setSelection({});
    resize(defaultConsoleSize(screen()));  // fits a 1366 × 768 laptop (app/ui/window_layout.hpp)
    installPanels(*this);
    installEventLog();
    arrangeDefaultLayout();
}

void MainWindow::subscribeTelemetry() {
    // Telemetry straight from the station's thread into the plots' thread-safe queue: one lock
    // per batch, no per-sample signal through the GUI's event loop.
    telemetry_token_ = station().engine().telemetry().subscribe(
        [model = telemetry_, names = std::unordered_map<std::string, QString>()](
            const ns::station::TelemetryHub::Batch& batch) mutable {
            std::vector<ns::widgets::TraceSample> out;
            out.reserve(batch.size());
            for (const auto& s : batch) {
                auto it = names.find(s.variable);
                if (it == names.end()) {
                    it = names.emplace(s.variable, QString::fromStdString(s.variable)).first;
                }
                out.push_back({vehicleId(s.vehicle), it->second, s.station_time_s, s.value});
            }
            model->push(out);
        });
}

void MainWindow::buildCentralWidget() {
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 4);
    problem_ = bannerLabel(central, QStringLiteral("problem"),
                           QStringLiteral("QLabel { background: #d9302c; color: white; "
                                          "font-weight: bold; padding: 4px; }"));
    problem_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    problem_->hide();
    layout->addWidget(problem_);
    banner_ = bannerLabel(central, QStringLiteral("banner"),
                          QStringLiteral("QLabel { background: #f0ad4e; color: black; "
                                         "font-weight: bold; padding: 4px; }"));
    banner_->hide();
    layout->addWidget(banner_);

    auto* split = new QSplitter(Qt::Horizontal, central);
    table_ = new ns::widgets::SwarmTable(split);
    top_ = new ns::widgets::TopView(split);
    top_->setArea(flightArea(station().engine().config().roster));
    split->addWidget(table_);
    split->addWidget(top_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setSizes({680, 520});
    layout->addWidget(split, 1);
    setCentralWidget(central);
}

void MainWindow::buildStatusBar() {
    link_label_ = new QLabel(this);
    statusBar()->addPermanentWidget(link_label_);
}

void MainWindow::showSessionProblem() {
    if (!session_->problem().empty()) {
        problem_->setText(QStringLiteral("✖ ") + QString::fromStdString(session_->problem()));
        problem_->show();
    }
}

void MainWindow::connectViews() {
    connect(table_, &ns::widgets::SwarmTable::vehicleSelectionChanged, this,
            [this](const QList<int>& ids) {
                if (!syncing_selection_) {
                    setSelection(ids);
                }
            });
    connect(top_, &ns::widgets::TopView::selectionChanged, this, [this](const QList<int>& ids) {
        if (!syncing_selection_) {
            setSelection(ids);
        }
    });
    connect(top_, &ns::widgets::TopView::goToRequested, this, &MainWindow::goToFromTopView);
    connect(&station(), &ns::station::Station::stationEvent, this,
            [this](const ns::station::StationEvent& e) {
                // The event log has it already (event_log_dock.cpp): the status bar only flashes.
                const QString text = engineText(e);
                const QString vehicle = QString::fromStdString(e.vehicle);
                statusBar()->showMessage(vehicle.isEmpty() ? text : tr("%1: %2").arg(vehicle, text),
                                         6000);
            });
    connect(table_, &ns::widgets::SwarmTable::vehicleActivated, this, [this](int id) {
        if (const std::string n = nameOf(id); !n.empty()) {
            event_log_->showConsoleOf(QString::fromStdString(n));
        }
    });
}

void MainWindow::goToFromTopView(int id, double x_m, double y_m) {
    // A drag in the top view keeps the vehicle's setpoint altitude (or the take-off height).
    const auto* v = top_->vehicle(id);
    const double z_m = v && v->has_setpoint ? v->setpoint_altitude_m : takeoff_height_m_;
    goTo(id, ns::Vec3(static_cast<float>(x_m), static_cast<float>(y_m), static_cast<float>(z_m)));
}

void MainWindow::startPolling() {
    poll_.setInterval(50);  // 20 Hz
    connect(&poll_, &QTimer::timeout, this, &MainWindow::refresh);
    poll_.start();
    results_.setInterval(20);
    connect(&results_, &QTimer::timeout, this, &MainWindow::collectResults);
}

MainWindow::~MainWindow() {
    // The telemetry subscriber pushes into telemetry_ from the station's thread: gone first.
    station().engine().telemetry().unsubscribe(telemetry_token_);
    poll_.stop();
    results_.stop();
    session_->stop();
}

void MainWindow::buildMenus() {
    file_menu_ = menuBar()->addMenu(tr("&File"));
    swarm_menu_ = menuBar()->addMenu(tr("&Swarm"));
    view_menu_ = menuBar()->addMenu(tr("&View"));
    plots_menu_ = menuBar()->addMenu(tr("&Plots"));
    tools_menu_ = menuBar()->addMenu(tr("&Tools"));
}

void MainWindow::buildActions() {
    tool_bar_ = addToolBar(tr("Actions"));
    tool_bar_->setObjectName(QStringLiteral("actions"));
    tool_bar_->setMovable(false);
    tool_bar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto add = [&](const QString& text, const QKeySequence& key, void (MainWindow::*slot)()) {
        QAction* a = tool_bar_->addAction(text, this, slot);
        a->setShortcut(key);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
        swarm_menu_->addAction(a);
        return a;
    };
    add(tr("Connect"), QKeySequence(Qt::Key_C), &MainWindow::connectTargets);
    add(tr("Take off"), QKeySequence(Qt::Key_T), &MainWindow::takeoffTargets);
    add(tr("Land"), QKeySequence(Qt::Key_L), &MainWindow::landTargets);
    add(tr("Go to…"), QKeySequence(Qt::Key_G), &MainWindow::goToDialog);
    add(tr("Grid"), QKeySequence(Qt::Key_F), &MainWindow::formationGrid);
    add(tr("Circle"), QKeySequence(Qt::Key_O), &MainWindow::formationCircle);
    tool_bar_->addSeparator();
    swarm_menu_->addSeparator();
    add(tr("◀ Prev"), QKeySequence(Qt::Key_P), &MainWindow::selectPrevious);
    add(tr("Next ▶"), QKeySequence(Qt::Key_N), &MainWindow::selectNext);
    add(tr("All"), QKeySequence(Qt::Key_A), &MainWindow::selectAll);
    // Who the buttons above act on, always in sight (the selection narrows every command).
    target_label_ = new QLabel(tool_bar_);
    target_label_->setObjectName(QStringLiteral("targets"));
    target_label_->setStyleSheet(QStringLiteral(
        "QLabel { background: #dde7f5; color: black; font-weight: bold; padding: 3px 8px; "
        "border-radius: 3px; }"));
    tool_bar_->addWidget(target_label_);

    auto* spacer = new QWidget(tool_bar_);
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    tool_bar_->addWidget(spacer);
    estop_ = new QPushButton(tr("E-STOP  (Space / Esc)"), tool_bar_);
    estop_->setObjectName(QStringLiteral("estop"));
    estop_->setFocusPolicy(Qt::NoFocus);  // never the focus that a dialog returns to
    estop_->setMinimumHeight(40);
    estop_->setStyleSheet(QStringLiteral(
        "QPushButton { background: #d9302c; color: white; font-weight: bold; font-size: 16px;"
        " padding: 6px 18px; border: 2px solid #7a1210; border-radius: 4px; }"
        "QPushButton:pressed { background: #8f1d1a; }"));
    connect(estop_, &QPushButton::clicked, this, &MainWindow::emergencyStopAll);
    tool_bar_->addWidget(estop_);

    // Space / Esc in every window and dialog, modal or not, whatever has the focus: a filter
    // on the application, not a QShortcut (estop_keys.hpp says why).
    estop_keys_ = new EStopKeyFilter([this] { emergencyStopAll(); }, this);
    quit_guard_ = new QuitGuard(*this);

    swarm_menu_->addSeparator();
    swarm_menu_->addAction(tr("E-STOP all (Space / Esc)"), this, &MainWindow::emergencyStopAll);
    // After an e-stop the vehicles are locked until they reboot (docs/station.md).
    QAction* reboot = swarm_menu_->addAction(tr("Reboot"), this, &MainWindow::rebootTargets);
    reboot->setShortcut(QKeySequence(Qt::Key_R));
    reboot->setToolTip(tr("Reboot the selection, or every vehicle (R)"));
    QAction* reboot_all = swarm_menu_->addAction(tr("Reboot all"), this, &MainWindow::rebootAll);
    reboot_all->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_R));
    tool_bar_->insertAction(tool_bar_->actions().value(6), reboot);
    // Ctrl+Q spelled out: QKeySequence::Quit has no binding under some platform themes.
    file_menu_->addAction(tr("Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q), this,
                          &MainWindow::requestQuit);
    view_menu_->addAction(tool_bar_->toggleViewAction());
    view_menu_->addSeparator();
}

void MainWindow::buildPlotsMenu() {
    for (const auto preset : ns::widgets::kAllPlotPresets) {
        plots_menu_->addAction(
            QCoreApplication::translate("ns::widgets", ns::widgets::plotPresetName(preset)), this,
            [this, preset] {
                QList<int> ids;
                for (int id : targetIds()) {
                    ids << id;
                }
                openPlotDock(static_cast<int>(preset), ids);
            });
    }
    plots_menu_->addSeparator();
    QAction* variables =
        plots_menu_->addAction(tr("Log variables…"), plot_docks_, &PlotDocks::chooseVariables);
    variables->setObjectName(QStringLiteral("logVariables"));
}

void MainWindow::openPlotDock(int preset, const QList<int>& vehicles) {
    plot_docks_->openPreset(static_cast<ns::widgets::PlotPreset>(preset), vehicles);
}

void MainWindow::arrangeDefaultLayout() {
    QList<QDockWidget*> side;
    for (auto* d : findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (dockWidgetArea(d) == Qt::RightDockWidgetArea && !d->isFloating()) {
            side << d;
        }
    }
    for (int i = 1; i < side.size(); ++i) {
        tabifyDockWidget(side.front(), side[i]);
    }
    if (!side.isEmpty()) {
        side.front()->raise();
        // The side panels get under a third of the width: the swarm table and the map need it
        // more (their columns are what the operator reads all the time).
        resizeDocks({side.front()}, {width() * 3 / 10}, Qt::Horizontal);
    }
    if (!names_.empty()) {
        openPlotDock(static_cast<int>(ns::widgets::PlotPreset::Attitude), {vehicleId(0)});
        // The side panels keep the full height; the plots share it with the table and map.
        setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
        const auto plots = findChildren<ns::widgets::PlotDock*>();
        if (!plots.isEmpty()) {
            resizeDocks({plots.front()}, {height() * 2 / 5}, Qt::Vertical);
        }
    }
}

void MainWindow::installEventLog() {
    addDock(event_log_, Qt::RightDockWidgetArea);
    auto* console =
        view_menu_->addAction(tr("Vehicle console"), this, &MainWindow::showVehicleConsole);
    console->setObjectName(QStringLiteral("vehicleConsoleAction"));
    console->setToolTip(
        tr("The console lines of the selected vehicle (or double-click it in the "
           "swarm table)"));
}

void MainWindow::showVehicleConsole() {
    const std::vector<std::string> names = targetNames();
    if (!names.empty()) {
        event_log_->showConsoleOf(QString::fromStdString(names.front()));
    }
}

void MainWindow::showStatus(const QString& text, int timeout_ms) {
    statusBar()->showMessage(text, timeout_ms);
    event_log_->addConsoleEntry(QString::fromLatin1(kEventKindCommand), QString(), text);
}

void MainWindow::addDock(QDockWidget* dock, Qt::DockWidgetArea area) {
    if (dock->objectName().isEmpty()) {
        dock->setObjectName(dock->windowTitle());
    }
    addDockWidget(area, dock);
    view_menu_->addAction(dock->toggleViewAction());
}

std::string MainWindow::nameOf(int id) const {
    return id >= 1 && static_cast<std::size_t>(id) <= names_.size()
               ? names_[static_cast<std::size_t>(id - 1)]
               : std::string();
}

std::vector<std::string> MainWindow::selectedVehicleNames() const {
    std::vector<std::string> out;
    for (int id : selection_) {
        if (auto n = nameOf(id); !n.empty()) {
            out.push_back(std::move(n));
        }
    }
    return out;
}

std::vector<int> MainWindow::targetIds() const {
    std::vector<int> ids(selection_.begin(), selection_.end());
    if (ids.empty()) {
        for (std::size_t i = 0; i < names_.size(); ++i) {
            ids.push_back(vehicleId(i));
        }
    }
    return ids;
}

bool MainWindow::everyoneTargeted() const {
    return selection_.isEmpty() || static_cast<std::size_t>(selection_.size()) == names_.size();
}

std::vector<std::string> MainWindow::targetNames() const {
    // Empty for "everyone" (nothing or every vehicle selected): the engine then uses its
    // broadcasts (one packet for the swarm).
    return everyoneTargeted() ? std::vector<std::string>{} : selectedVehicleNames();
}

void MainWindow::refresh() {
    last_ = station().status();
    QList<ns::widgets::VehicleSnapshot> rows;
    QList<ns::widgets::TopViewVehicle> tops;
    const ns::station::Roster& roster = station().engine().config().roster;
    for (const auto& s : last_) {
        const ns::widgets::VehicleSnapshot w = toWidgetStatus(s, roster);
        rows << w;
        ns::widgets::TopViewVehicle t;
        t.id = w.id;
        t.name = w.name;
        t.position_valid = w.position_valid;
        t.position_m = QPointF(w.position_m.x(), w.position_m.y());
        t.altitude_m = w.position_m.z();
        t.has_setpoint = s.streaming;
        t.setpoint_m = QPointF(s.setpoint.p.x(), s.setpoint.p.y());
        t.setpoint_altitude_m = s.setpoint.p.z();
        t.severity = ns::widgets::adviseStatus(w, table_->swarmModel()->thresholds()).severity;
        tops << t;
    }
    syncing_selection_ = true;
    // Row updates keep the table's selection; a first fill sets all rows.
    if (table_->swarmModel()->rowCount() != rows.size()) {
        table_->swarmModel()->setVehicles(rows);
    } else {
        for (const auto& r : rows) {
            table_->swarmModel()->updateVehicle(r);
        }
    }
    top_->setVehicles(tops);
    syncing_selection_ = false;
    updateWarnings();
}

void MainWindow::updateWarnings() {
    const auto& th = table_->swarmModel()->thresholds();
    QStringList warn;
    double mocapRate_hz = 0.0;
    if (auto* m = session_->mocap()) {
        const auto ms = m->stats();
        const bool fresh = ms.last_frame_age && *ms.last_frame_age < std::chrono::milliseconds(500);
        mocapRate_hz = fresh ? ms.rate_hz : 0.0;
        if (!fresh && ms.last_error.rfind("NatNet: ", 0) == 0 &&
            (ms.last_error.find("no answer") != std::string::npos ||
             ms.last_error.find("no frames") != std::string::npos)) {
            warn << QString::fromStdString(ms.last_error);  // natnet_client.hpp: names the PC
        }
        if (ms.last_error.rfind("replay: ", 0) == 0) {
            warn << QString::fromStdString(ms.last_error);  // mocap_replay.hpp: the end of it
        }
    }
    if (!last_.empty() && mocapRate_hz < 50.0) {
        warn << tr("mocap %1 Hz (expected ≥ 50)").arg(mocapRate_hz, 0, 'f', 0);
    }
    double worstAck = 100.0;
    const ns::station::Roster& roster = station().engine().config().roster;
    for (const auto& s : last_) {
        const auto st = toWidgetStatus(s, roster);
        const QString n = ns::widgets::vehicleName(st);
        const ns::widgets::StatusAdvice advice = ns::widgets::adviseStatus(st, th);
        if (advice.severity == ns::widgets::StatusSeverity::Critical) {
            // Every vehicle in trouble, in the words of its row (what is wrong, what to do).
            warn << QStringLiteral("%1: %2").arg(n, advice.text);
        }
        if (st.link != ns::widgets::LinkHealth::Connected) {
            continue;
        }
        if (std::isfinite(st.latency_ms) && st.latency_ms > th.latency_warn_ms) {
            warn << tr("%1 latency %2 ms").arg(n).arg(st.latency_ms, 0, 'f', 0);
        }
        if (std::isfinite(st.link_quality_pct)) {
            worstAck = std::min(worstAck, static_cast<double>(st.link_quality_pct));
            if (st.link_quality_pct < th.link_quality_warn_pct) {
                warn << tr("%1 ack rate %2 %").arg(n).arg(st.link_quality_pct, 0, 'f', 0);
            }
        }
        if (std::isfinite(st.mocap_age_ms) && st.mocap_age_ms > th.mocap_age_warn_ms) {
            warn << tr("%1 mocap %2 ms old").arg(n).arg(st.mocap_age_ms, 0, 'f', 0);
        }
    }
    if (warn.isEmpty()) {
        banner_->hide();
    } else {
        banner_->setText(tr("⚠ Link health: ") + warn.join(QStringLiteral(" · ")));
        banner_->show();
    }
    link_label_->setText(
        tr("mocap %1 Hz · worst link %2 %").arg(mocapRate_hz, 0, 'f', 0).arg(worstAck, 0, 'f', 0));
}

void MainWindow::track(std::future<ns::station::CommandResult> result, const QString& what) {
    pending_.push_back({std::move(result), what});
    if (!results_.isActive()) {
        results_.start();
    }
}

void MainWindow::collectResults() {
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (it->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            ++it;
            continue;
        }
        ns::station::CommandResult r;
        bool from_station = true;
        try {
            r = it->result.get();
        } catch (const std::exception& e) {
            r = ns::station::CommandResult::fail(e.what());
            from_station = false;
        }
        report(r, it->what, from_station);
        it = pending_.erase(it);
    }
    if (pending_.empty()) {
        results_.stop();
    }
}

void MainWindow::report(const ns::station::CommandResult& r, const QString& what,
                        bool from_station) {
    const QString message = engineText(r);
    const QString text = message.isEmpty() ? what + tr(": done") : tr("%1: %2").arg(what, message);
    statusBar()->showMessage(text, r.ok ? 4000 : 10000);
    if (r.ok || !from_station) {
        event_log_->addConsoleEntry(
            QString::fromLatin1(r.ok ? kEventKindCommand : kEventKindRefusal), QString(), text);
    }
    if (!r.ok) {
        banner_->setText(QStringLiteral("✖ ") + text);
        banner_->show();
    }
}

void MainWindow::emergencyStopAll() {
    // First thing, before any GUI work: the station only queues the e-stop for the radio.
    track(station().emergencyStop({}), tr("E-STOP all"));
    Q_EMIT estopRequested();
}

void MainWindow::landAll() {
    track(station().land({}), tr("Land all"));
}

void MainWindow::requestQuit() {
    if (close()) {
        QApplication::quit();  // the log viewers this window opened go with it
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (quit_guard_->mayClose()) {
        event->accept();
    } else {
        event->ignore();  // the guard asked and closes the window itself when answered
    }
}

void MainWindow::rebootTargets() {
    track(station().reboot(targetNames()), tr("Reboot"));
}
void MainWindow::rebootAll() {
    track(station().reboot({}), tr("Reboot all"));
}

void MainWindow::connectTargets() {
    track(station().connectVehicles(targetNames()), tr("Connect"));
}
void MainWindow::takeoffTargets() {
    track(station().takeoff(targetNames(), takeoff_height_m_), tr("Take off"));
}
void MainWindow::landTargets() {
    track(station().land(targetNames()), tr("Land"));
}

ns::Vec3 MainWindow::targetsCentre() const {
    ns::Vec3 centre = ns::Vec3::Zero();
    int n = 0;
    for (int id : targetIds()) {
        for (const auto& s : last_) {
            if (vehicleId(s.index) == id) {
                centre += s.position_m;
                ++n;
            }
        }
    }
    return n > 0 ? ns::Vec3(centre / static_cast<float>(n)) : centre;
}

void MainWindow::formation(int shape, const QString& what) {
    // The previous parameters, centred where the targets are now, at the take-off height the
    // first time.
    ns::station::FormationSpec start = formation_;
    start.shape = static_cast<ns::station::FormationShape>(shape);
    const ns::Vec3 centre = targetsCentre();
    start.center_m.x() = centre.x();
    start.center_m.y() = centre.y();
    auto* dlg = new FormationDialog(start, static_cast<int>(targetIds().size()), this);
    dlg->setAttribute(Qt::WA_DeleteOnClose);
    const std::vector<std::string> names = targetNames();
    connect(dlg, &FormationDialog::formationRequested, this,
            [this, names, what](const ns::station::FormationSpec& spec) {
                formation_ = spec;
                track(station().formation(names, spec), what);
            });
    dlg->show();
}

void MainWindow::formationGrid() {
    formation(static_cast<int>(ns::station::FormationShape::Grid), tr("Grid"));
}
void MainWindow::formationCircle() {
    formation(static_cast<int>(ns::station::FormationShape::Circle), tr("Circle"));
}

void MainWindow::goToDialog() {
    std::vector<GoToStart> from;
    for (int id : targetIds()) {
        for (const auto& s : last_) {
            if (vehicleId(s.index) == id) {
                // From its setpoint while the station streams one (where it is going), else
                // from where the mocap sees it.
                from.push_back({s.name, s.streaming ? s.setpoint.p : s.position_m,
                                s.streaming ? s.setpoint.yaw_rad : ns::quatToEuler(s.q_bv).z()});
            }
        }
    }
    if (from.empty()) {
        report(ns::station::CommandResult::fail(tr("no vehicle for a go-to").toStdString()),
               tr("Go-to"), false);
        return;
    }
    auto* dlg = new GoToDialog(from, this);
    dlg->setAttribute(Qt::WA_DeleteOnClose);
    connect(dlg, &GoToDialog::goToRequested, this,
            [this](const std::vector<ns::station::GoToTarget>& targets) {
                track(station().goTo(targets), tr("Go-to"));
            });
    dlg->show();
    dlg->axis(0)->setFocus();
}

void MainWindow::goTo(int id, const ns::Vec3& position_m) {
    ns::station::GoToTarget t;
    t.vehicle = nameOf(id);
    t.position_m = position_m;
    track(station().goTo({t}), tr("Go-to"));
}

void MainWindow::setSelection(const QList<int>& ids) {
    const bool changed = ids != selection_;
    selection_ = ids;
    syncing_selection_ = true;
    table_->selectVehicles(ids);
    top_->setSelectedIds(ids);
    syncing_selection_ = false;
    showTargets();
    if (changed) {
        Q_EMIT selectionChanged();
    }
}

void MainWindow::showTargets() {
    const int total = static_cast<int>(names_.size());
    if (everyoneTargeted()) {
        target_label_->setText(tr("Commands go to: all %1").arg(total));
        target_label_->setToolTip(
            tr("Nothing or every vehicle is selected: commands go to the "
               "whole swarm. Select rows (N, P, click) to narrow them."));
        return;
    }
    QStringList names;
    for (int id : selection_) {
        names << QString::fromStdString(nameOf(id));
    }
    // A long selection is cut in the label, never in the tooltip.
    QString shown = names.mid(0, 4).join(QStringLiteral(", "));
    if (names.size() > 4) {
        shown += QStringLiteral(", …");
    }
    target_label_->setText(
        tr("Commands go to: %1 (%2 of %3)").arg(shown).arg(names.size()).arg(total));
    target_label_->setToolTip(names.join(QStringLiteral(", ")));
}

void MainWindow::stepSelection(int delta) {
    const int n = static_cast<int>(names_.size());
    if (n == 0) {
        return;
    }
    int index = selection_.size() == 1 ? selection_.front() - 1 : -1;
    if (index < 0 || index >= n) {
        index = delta > 0 ? 0 : n - 1;
    } else {
        index = (index + delta + n) % n;
    }
    setSelection({vehicleId(static_cast<std::size_t>(index))});
}

void MainWindow::selectNext() {
    stepSelection(1);
}
void MainWindow::selectPrevious() {
    stepSelection(-1);
}
void MainWindow::selectAll() {
    QList<int> all;
    for (std::size_t i = 0; i < names_.size(); ++i) {
        all << vehicleId(i);
    }
    setSelection(all);  // every row highlighted; commands go to the swarm as with none
}

}  // namespace ns::ui
