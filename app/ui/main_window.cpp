#include "app/ui/main_window.hpp"

#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QKeySequence>
#include <QMenuBar>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/plot/plot_presets.hpp"

namespace nsui {

namespace {
QString unitOf(const QString& variable) {
    if (variable.startsWith(QLatin1String("stateEstimate.")) ||
        variable.startsWith(QLatin1String("ctrltarget."))) {
        return QStringLiteral("m");
    }
    return {};
}
}  // namespace

MainWindow::MainWindow(std::shared_ptr<SwarmBackend> backend, QWidget* parent)
    : QMainWindow(parent), backend_(std::move(backend)) {
    setWindowTitle(
        QStringLiteral("nanoswarm — %1").arg(QString::fromStdString(backend_->description())));
    setWindowIcon(QIcon(QStringLiteral(":/icons/nanoswarm.svg")));
    telemetry_ = new ns::widgets::TelemetryModel(this);

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 4);
    banner_ = new QLabel(central);
    banner_->setStyleSheet(QStringLiteral(
        "QLabel { background: #f0ad4e; color: black; font-weight: bold; padding: 4px; }"));
    banner_->setWordWrap(true);
    banner_->hide();
    layout->addWidget(banner_);

    auto* split = new QSplitter(Qt::Horizontal, central);
    table_ = new ns::widgets::SwarmTable(split);
    top_ = new ns::widgets::TopView(split);
    top_->setArea(QRectF(-2.0, -2.0, 4.0, 4.0));
    split->addWidget(table_);
    split->addWidget(top_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setSizes({680, 520});
    layout->addWidget(split, 1);
    setCentralWidget(central);

    targetLabel_ = new QLabel(this);
    linkLabel_ = new QLabel(this);
    statusBar()->addWidget(targetLabel_);
    statusBar()->addPermanentWidget(linkLabel_);

    buildActions();
    buildPlotsMenu();

    connect(table_, &ns::widgets::SwarmTable::vehicleSelectionChanged, this,
            [this](const QList<int>& ids) {
                if (!syncingSelection_) {
                    setSelection(ids);
                }
            });
    connect(top_, &ns::widgets::TopView::selectionChanged, this, [this](const QList<int>& ids) {
        if (!syncingSelection_) {
            setSelection(ids);
        }
    });
    connect(top_, &ns::widgets::TopView::goToRequested, this, [this](int id, double x, double y) {
        const auto* v = top_->vehicle(id);
        const double z = v && v->has_setpoint ? v->setpoint_altitude_m : takeoffHeight_m_;
        report(backend_->goTo(id, ns::Vec3(static_cast<float>(x), static_cast<float>(y),
                                           static_cast<float>(z))),
               tr("Go-to"));
    });

    poll_.setInterval(50);  // 20 Hz
    connect(&poll_, &QTimer::timeout, this, &MainWindow::refresh);
    poll_.start();
    refresh();
    setSelection({});
    resize(1200, 720);
}

void MainWindow::buildActions() {
    auto* bar = addToolBar(tr("Actions"));
    bar->setObjectName(QStringLiteral("actions"));
    bar->setMovable(false);
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto add = [&](const QString& text, const QKeySequence& key, void (MainWindow::*slot)()) {
        QAction* a = bar->addAction(text, this, slot);
        a->setShortcut(key);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
        return a;
    };
    add(tr("Connect"), QKeySequence(Qt::Key_C), &MainWindow::connectTargets);
    add(tr("Take off"), QKeySequence(Qt::Key_T), &MainWindow::takeoffTargets);
    add(tr("Land"), QKeySequence(Qt::Key_L), &MainWindow::landTargets);
    add(tr("Go to…"), QKeySequence(Qt::Key_G), &MainWindow::goToDialog);
    add(tr("Grid"), QKeySequence(Qt::Key_F), &MainWindow::formationGrid);
    add(tr("Circle"), QKeySequence(Qt::Key_O), &MainWindow::formationCircle);
    bar->addSeparator();
    add(tr("◀ Prev"), QKeySequence(Qt::Key_P), &MainWindow::selectPrevious);
    add(tr("Next ▶"), QKeySequence(Qt::Key_N), &MainWindow::selectNext);
    add(tr("All"), QKeySequence(Qt::Key_A), &MainWindow::selectAll);

    auto* spacer = new QWidget(bar);
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    bar->addWidget(spacer);
    estop_ = new QPushButton(tr("E-STOP  (Space / Esc)"), bar);
    estop_->setObjectName(QStringLiteral("estop"));
    estop_->setFocusPolicy(Qt::NoFocus);  // Space must reach the shortcut, not a focused button
    estop_->setMinimumHeight(40);
    estop_->setStyleSheet(QStringLiteral(
        "QPushButton { background: #d9302c; color: white; font-weight: bold; font-size: 16px;"
        " padding: 6px 18px; border: 2px solid #7a1210; border-radius: 4px; }"
        "QPushButton:pressed { background: #8f1d1a; }"));
    connect(estop_, &QPushButton::clicked, this, &MainWindow::emergencyStopAll);
    bar->addWidget(estop_);

    // Application-wide: works with a dialog or a plot dock focused, in every mode.
    for (const auto key : {Qt::Key_Space, Qt::Key_Escape}) {
        auto* sc = new QShortcut(QKeySequence(key), this);
        sc->setContext(Qt::ApplicationShortcut);
        sc->setAutoRepeat(false);
        connect(sc, &QShortcut::activated, this, &MainWindow::emergencyStopAll);
    }

    QMenu* swarm = menuBar()->addMenu(tr("&Swarm"));
    for (QAction* a : bar->actions()) {
        if (!a->text().isEmpty() && a->shortcut() != QKeySequence()) {
            swarm->addAction(a);
        }
    }
    swarm->addSeparator();
    QAction* stop = swarm->addAction(tr("E-STOP all"), this, &MainWindow::emergencyStopAll);
    stop->setShortcutVisibleInContextMenu(true);
    swarm->addSeparator();
    swarm->addAction(tr("Quit"), QKeySequence::Quit, qApp, &QApplication::quit);
}

void MainWindow::buildPlotsMenu() {
    QMenu* plots = menuBar()->addMenu(tr("&Plots"));
    for (const auto preset : ns::widgets::kAllPlotPresets) {
        plots->addAction(
            QString::fromUtf8(ns::widgets::plotPresetName(preset)), this, [this, preset] {
                QList<int> ids;
                for (int id : targetIds()) {
                    ids << id;
                }
                auto* dock = ns::widgets::createPlotDock(preset, ids, telemetry_, unitOf, this);
                dock->setAttribute(Qt::WA_DeleteOnClose);
                addDockWidget(Qt::BottomDockWidgetArea, dock);
            });
    }
}

std::vector<int> MainWindow::targetIds() const {
    std::vector<int> ids(selection_.begin(), selection_.end());
    if (ids.empty()) {
        for (const auto& v : last_.vehicles) {
            ids.push_back(v.status.id);
        }
    }
    return ids;
}

void MainWindow::refresh() {
    last_ = backend_->snapshot();
    QList<ns::widgets::VehicleStatus> rows;
    QList<ns::widgets::TopViewVehicle> tops;
    for (const auto& v : last_.vehicles) {
        rows << v.status;
        ns::widgets::TopViewVehicle t;
        t.id = v.status.id;
        t.name = v.status.name;
        t.position_valid = v.status.position_valid;
        t.position_m = QPointF(v.status.position_m.x(), v.status.position_m.y());
        t.altitude_m = v.status.position_m.z();
        t.has_setpoint = v.has_setpoint;
        t.setpoint_m = QPointF(v.setpoint_m.x(), v.setpoint_m.y());
        t.setpoint_altitude_m = v.setpoint_m.z();
        t.severity =
            ns::widgets::adviseStatus(v.status, table_->swarmModel()->thresholds()).severity;
        tops << t;
        // The built-in views' telemetry: position and setpoint, at the poll rate.
        const auto& p = v.status.position_m;
        telemetry_->push(t.id, QStringLiteral("stateEstimate.x"), last_.time_s, p.x());
        telemetry_->push(t.id, QStringLiteral("stateEstimate.y"), last_.time_s, p.y());
        telemetry_->push(t.id, QStringLiteral("stateEstimate.z"), last_.time_s, p.z());
        if (v.has_setpoint) {
            telemetry_->push(t.id, QStringLiteral("ctrltarget.x"), last_.time_s, v.setpoint_m.x());
            telemetry_->push(t.id, QStringLiteral("ctrltarget.y"), last_.time_s, v.setpoint_m.y());
            telemetry_->push(t.id, QStringLiteral("ctrltarget.z"), last_.time_s, v.setpoint_m.z());
        }
    }
    syncingSelection_ = true;
    // Row updates keep the table's selection; a first fill sets all rows.
    if (table_->swarmModel()->rowCount() != rows.size()) {
        table_->swarmModel()->setVehicles(rows);
    } else {
        for (const auto& r : rows) {
            table_->swarmModel()->updateVehicle(r);
        }
    }
    top_->setVehicles(tops);
    syncingSelection_ = false;
    updateWarnings(last_);
}

void MainWindow::updateWarnings(const SwarmSnapshot& s) {
    const auto& th = table_->swarmModel()->thresholds();
    QStringList warn;
    if (!s.vehicles.empty() && s.mocap_rate_hz < 50.0) {
        warn << tr("mocap %1 Hz (expected ≥ 50)").arg(s.mocap_rate_hz, 0, 'f', 0);
    }
    double worstAck = 100.0;
    for (const auto& v : s.vehicles) {
        const auto& st = v.status;
        const QString n = ns::widgets::vehicleName(st);
        if (st.link == ns::widgets::LinkHealth::Lost) {
            warn << tr("%1 link lost").arg(n);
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
    linkLabel_->setText(tr("mocap %1 Hz · worst link %2 %")
                            .arg(s.mocap_rate_hz, 0, 'f', 0)
                            .arg(worstAck, 0, 'f', 0));
}

void MainWindow::report(const CommandResult& r, const QString& what) {
    const QString text = what + QStringLiteral(": ") + QString::fromStdString(r.message);
    statusBar()->showMessage(text, r.ok ? 4000 : 10000);
    if (!r.ok) {
        banner_->setText(QStringLiteral("✖ ") + text);
        banner_->show();
    }
}

void MainWindow::emergencyStopAll() {
    // First thing, before any GUI work: the backend only queues the e-stop for the radio.
    const auto r = backend_->emergencyStop({});
    Q_EMIT estopRequested();
    report(r, tr("E-STOP all"));
}

void MainWindow::connectTargets() {
    report(backend_->connect(targetIds()), tr("Connect"));
}
void MainWindow::takeoffTargets() {
    report(backend_->takeoff(targetIds(), takeoffHeight_m_), tr("Take off"));
}
void MainWindow::landTargets() {
    report(backend_->land(targetIds()), tr("Land"));
}
void MainWindow::formationGrid() {
    report(backend_->formation(targetIds(), FormationKind::Grid, takeoffHeight_m_), tr("Grid"));
}
void MainWindow::formationCircle() {
    report(backend_->formation(targetIds(), FormationKind::Circle, takeoffHeight_m_), tr("Circle"));
}

void MainWindow::goToDialog() {
    const auto ids = targetIds();
    if (ids.size() != 1) {
        report(CommandResult::fail("select one vehicle (N / P) for a go-to"), tr("Go-to"));
        return;
    }
    const int id = ids.front();
    ns::Vec3 start = ns::Vec3(0.0f, 0.0f, takeoffHeight_m_);
    for (const auto& v : last_.vehicles) {
        if (v.status.id == id) {
            start = v.has_setpoint ? v.setpoint_m : v.status.position_m;
        }
    }
    QDialog dlg(this);
    dlg.setWindowTitle(tr("Go to — cf%1").arg(id));
    auto* form = new QFormLayout(&dlg);
    QDoubleSpinBox* box[3];
    const char* names[3] = {"x (m)", "y (m)", "z (m)"};
    for (int k = 0; k < 3; ++k) {
        box[k] = new QDoubleSpinBox(&dlg);
        box[k]->setRange(k == 2 ? 0.2 : -5.0, 5.0);
        box[k]->setSingleStep(0.1);
        box[k]->setValue(start[k]);
        form->addRow(QString::fromLatin1(names[k]), box[k]);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    if (dlg.exec() == QDialog::Accepted) {
        report(backend_->goTo(id, ns::Vec3(static_cast<float>(box[0]->value()),
                                           static_cast<float>(box[1]->value()),
                                           static_cast<float>(box[2]->value()))),
               tr("Go-to"));
    }
}

void MainWindow::setSelection(const QList<int>& ids) {
    selection_ = ids;
    syncingSelection_ = true;
    table_->selectVehicles(ids);
    top_->setSelectedIds(ids);
    syncingSelection_ = false;
    QStringList names;
    for (int id : ids) {
        names << QStringLiteral("cf%1").arg(id);
    }
    targetLabel_->setText(ids.isEmpty() ? tr("Target: all vehicles")
                                        : tr("Target: %1").arg(names.join(QStringLiteral(", "))));
}

void MainWindow::stepSelection(int delta) {
    QList<int> all;
    for (const auto& v : last_.vehicles) {
        all << v.status.id;
    }
    if (all.isEmpty()) {
        return;
    }
    int index = selection_.size() == 1 ? static_cast<int>(all.indexOf(selection_.front())) : -1;
    if (index < 0) {
        index = delta > 0 ? 0 : static_cast<int>(all.size()) - 1;
    } else {
        index = (index + delta + static_cast<int>(all.size())) % static_cast<int>(all.size());
    }
    setSelection({all[index]});
}

void MainWindow::selectNext() {
    stepSelection(1);
}
void MainWindow::selectPrevious() {
    stepSelection(-1);
}
void MainWindow::selectAll() {
    setSelection({});
}

}  // namespace nsui
