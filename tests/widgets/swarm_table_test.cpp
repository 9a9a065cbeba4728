#include <gtest/gtest.h>

#include <QApplication>
#include <QHeaderView>

#include "core/crtp/supervisor.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/swarm_table/swarm_table.hpp"

namespace ns::widgets {
namespace {

namespace sb = ns::crtp::supervisor_bits;

VehicleSnapshot healthy(int id, FlightState state) {
    VehicleSnapshot s;
    s.id = id;
    s.flight_state_known = true;
    s.flight_state = state;
    s.supervisor_known = true;
    s.supervisor = sb::kCanBeArmed | sb::kCanFly | sb::kIsArmed;
    s.link = LinkHealth::Connected;
    s.battery_V = 3.9f;
    s.link_quality_pct = 98.0f;
    s.latency_ms = 4.0f;
    s.mocap_age_ms = 10.0f;
    s.armed = true;
    s.position_valid = true;
    s.position_m = Vec3(0.5f, -0.25f, 0.6f);
    return s;
}

class SwarmTableTest : public ::testing::Test {
protected:
    void SetUp() override { test::testApp(); }
    QString text(const SwarmTableModel& m, int row, int col) {
        return m.data(m.index(row, col)).toString();
    }
    QColor background(const SwarmTableModel& m, int row, int col) {
        return m.data(m.index(row, col), Qt::BackgroundRole).value<QColor>();
    }
};

TEST_F(SwarmTableTest, AdviceNamesTheProblemAndWhatToDo) {
    struct Case {
        VehicleSnapshot s;
        QString text;
        StatusSeverity severity;
    };
    std::vector<Case> cases;
    {
        VehicleSnapshot s = healthy(1, FlightState::Flying);
        s.link = LinkHealth::Lost;
        cases.push_back({s, "link lost — landing; press C to reconnect", StatusSeverity::Critical});
    }
    {
        VehicleSnapshot s = healthy(2, FlightState::Idle);
        s.supervisor |= sb::kIsLocked;
        cases.push_back({s, "locked — reboot (R)", StatusSeverity::Critical});
    }
    {
        VehicleSnapshot s = healthy(3, FlightState::Flying);
        s.battery_V = 3.25f;
        cases.push_back({s, "battery low — land", StatusSeverity::Warning});
    }
    {
        VehicleSnapshot s = healthy(4, FlightState::Flying);
        cases.push_back({s, "flying", StatusSeverity::Ok});
    }
    {
        VehicleSnapshot s = healthy(5, FlightState::Idle);
        cases.push_back({s, "ready — take off", StatusSeverity::Ok});
    }
    {
        VehicleSnapshot s = healthy(6, FlightState::Emergency);
        cases.push_back({s, "e-stopped — reset before flying", StatusSeverity::Critical});
    }
    {
        VehicleSnapshot s = healthy(7, FlightState::Flying);
        s.mocap_age_ms = 800.0f;
        cases.push_back({s, "mocap lost — landing", StatusSeverity::Critical});
    }
    {
        VehicleSnapshot s = healthy(8, FlightState::Idle);
        s.link = LinkHealth::Lost;
        cases.push_back(
            {s, "link lost — check power and radio, press C", StatusSeverity::Critical});
    }
    {
        VehicleSnapshot s = healthy(9, FlightState::Flying);
        s.link_quality_pct = 40.0f;
        cases.push_back({s, "weak link — check radio and channel", StatusSeverity::Warning});
    }
    {
        VehicleSnapshot s;
        s.id = 10;
        cases.push_back({s, "not connected — connect", StatusSeverity::Info});
    }
    SwarmTableModel model;
    QList<VehicleSnapshot> all;
    for (const Case& c : cases) {
        all << c.s;
    }
    model.setVehicles(all);
    ASSERT_EQ(model.rowCount(), static_cast<int>(cases.size()));
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const int row = model.rowOf(cases[i].s.id);
        ASSERT_GE(row, 0);
        EXPECT_EQ(text(model, row, SwarmTableModel::AdviceColumn), cases[i].text)
            << "id " << cases[i].s.id;
        EXPECT_EQ(background(model, row, SwarmTableModel::AdviceColumn),
                  severityColor(cases[i].severity))
            << "id " << cases[i].s.id;
        EXPECT_EQ(model.data(model.index(row, 0), SwarmTableModel::SeverityRole).toInt(),
                  static_cast<int>(cases[i].severity));
    }
    // The severities really look different.
    EXPECT_NE(severityColor(StatusSeverity::Ok), severityColor(StatusSeverity::Critical));
    EXPECT_NE(severityColor(StatusSeverity::Warning), severityColor(StatusSeverity::Critical));
}

TEST_F(SwarmTableTest, TheStationsSideChangesTheAdvice) {
    // Link lost in the air as the station sees it, before the link state has caught up.
    VehicleSnapshot s = healthy(1, FlightState::Flying);
    s.station_mode = StationMode::LinkLost;
    auto a = adviseStatus(s);
    EXPECT_EQ(a.severity, StatusSeverity::Critical);
    EXPECT_EQ(a.text, QStringLiteral("link lost — landing; press C to reconnect"));
    // The vehicle's watchdog: holding, then landing on its own.
    s = healthy(1, FlightState::Flying);
    s.station_mode = StationMode::Hovering;
    s.watchdog_state = 1;
    EXPECT_EQ(adviseStatus(s).severity, StatusSeverity::Critical);
    EXPECT_TRUE(adviseStatus(s).text.contains(QStringLiteral("holding")));
    s.watchdog_state = 2;
    EXPECT_EQ(adviseStatus(s).severity, StatusSeverity::Critical);
    // A failed connect names why and what to press.
    s = healthy(2, FlightState::Idle);
    s.connect_error = QStringLiteral("no ack");
    a = adviseStatus(s);
    EXPECT_EQ(a.severity, StatusSeverity::Critical);
    EXPECT_TRUE(a.text.contains(QStringLiteral("no ack")) && a.text.contains(QStringLiteral("C")))
        << a.text.toStdString();
    // While connecting, the stage.
    s = healthy(2, FlightState::Idle);
    s.link = LinkHealth::Connecting;
    s.connect_stage = QStringLiteral("param TOC 12/200");
    EXPECT_TRUE(adviseStatus(s).text.contains(QStringLiteral("param TOC 12/200")));
    // The state cell says what the station does with the vehicle.
    s = healthy(3, FlightState::Flying);
    s.station_mode = StationMode::Manual;
    EXPECT_TRUE(stateText(s).contains(QStringLiteral("manual")));
    EXPECT_TRUE(adviseStatus(s).text.contains(QStringLiteral("gamepad")));
}

TEST_F(SwarmTableTest, ATinyNegativeAgeReadsZeroNotMinusZero) {
    // A pose stamped a hair after the station's clock read: the cell said "-0 ms".
    SwarmTableModel model;
    VehicleSnapshot s = healthy(3, FlightState::Flying);
    s.mocap_age_ms = -0.2f;
    model.updateVehicle(s);
    EXPECT_EQ(text(model, 0, SwarmTableModel::MocapAgeColumn), "0 ms");
}

TEST_F(SwarmTableTest, CellsShowStateAndMeasurementsWithUnits) {
    SwarmTableModel model;
    VehicleSnapshot s = healthy(3, FlightState::Flying);
    s.battery_V = 3.2f;
    s.mocap_age_ms = 150.0f;
    model.updateVehicle(s);
    EXPECT_EQ(text(model, 0, SwarmTableModel::VehicleColumn), "cf3");
    EXPECT_TRUE(text(model, 0, SwarmTableModel::StateColumn).startsWith("Flying"))
        << text(model, 0, SwarmTableModel::StateColumn).toStdString();
    // The supervisor's words are in the tooltip; the cell stays short enough to be read whole.
    EXPECT_FALSE(text(model, 0, SwarmTableModel::StateColumn).contains("armed"));
    EXPECT_TRUE(model.data(model.index(0, SwarmTableModel::StateColumn), Qt::ToolTipRole)
                    .toString()
                    .contains("armed"));
    EXPECT_EQ(text(model, 0, SwarmTableModel::BatteryColumn), "3.20 V · 2 %");
    EXPECT_EQ(text(model, 0, SwarmTableModel::LinkColumn), "98 %");
    EXPECT_EQ(text(model, 0, SwarmTableModel::LatencyColumn), "4 ms");
    EXPECT_EQ(text(model, 0, SwarmTableModel::MocapAgeColumn), "150 ms");
    EXPECT_EQ(text(model, 0, SwarmTableModel::ArmedColumn), "armed");
    EXPECT_EQ(text(model, 0, SwarmTableModel::PositionColumn), "0.50, -0.25, 0.60 m");
    EXPECT_EQ(background(model, 0, SwarmTableModel::BatteryColumn),
              severityColor(StatusSeverity::Warning));
    EXPECT_EQ(background(model, 0, SwarmTableModel::MocapAgeColumn),
              severityColor(StatusSeverity::Warning));
    EXPECT_FALSE(
        model.data(model.index(0, SwarmTableModel::LatencyColumn), Qt::BackgroundRole).isValid());

    s.link = LinkHealth::Lost;
    model.updateVehicle(s);
    EXPECT_EQ(text(model, 0, SwarmTableModel::LinkColumn), "lost");
    EXPECT_EQ(background(model, 0, SwarmTableModel::LinkColumn),
              severityColor(StatusSeverity::Critical));

    VehicleSnapshot unknown;
    unknown.id = 1;
    model.updateVehicle(unknown);
    EXPECT_EQ(model.rowOf(1), 0);
    EXPECT_EQ(text(model, 0, SwarmTableModel::BatteryColumn), "—");
    EXPECT_EQ(text(model, 0, SwarmTableModel::StateColumn), "?");
}

TEST_F(SwarmTableTest, UpdatesTouchOneRowAndKeepIdOrder) {
    SwarmTableModel model;
    for (int id : {5, 2, 9}) {
        model.updateVehicle(healthy(id, FlightState::Idle));
    }
    EXPECT_EQ(model.vehicleIds(), (QList<int>{2, 5, 9}));
    int first = -1, last = -1, changes = 0;
    QObject::connect(&model, &QAbstractItemModel::dataChanged,
                     [&](const QModelIndex& a, const QModelIndex& b) {
                         first = a.row();
                         last = b.row();
                         ++changes;
                     });
    model.updateVehicle(healthy(5, FlightState::Flying));
    EXPECT_EQ(changes, 1);
    EXPECT_EQ(first, 1);
    EXPECT_EQ(last, 1);
    EXPECT_TRUE(model.removeVehicle(2));
    EXPECT_FALSE(model.removeVehicle(2));
    EXPECT_EQ(model.vehicleIds(), (QList<int>{5, 9}));
}

TEST_F(SwarmTableTest, ViewSelectsVehiclesAndPaintsTheRowColour) {
    SwarmTable table;
    VehicleSnapshot lost = healthy(2, FlightState::Flying);
    lost.link = LinkHealth::Lost;
    table.swarmModel()->setVehicles(
        {healthy(1, FlightState::Flying), lost, healthy(3, FlightState::Idle)});
    table.resize(1000, 300);
    table.show();
    QApplication::processEvents();

    QList<int> seen;
    QObject::connect(&table, &SwarmTable::vehicleSelectionChanged,
                     [&](const QList<int>& ids) { seen = ids; });
    table.selectVehicles({3, 1});
    EXPECT_EQ(table.selectedVehicleIds(), (QList<int>{1, 3}));
    EXPECT_EQ(seen, (QList<int>{1, 3}));

    // The unselected critical row is drawn in the critical colour.
    const QModelIndex idx = table.swarmModel()->index(1, SwarmTableModel::AdviceColumn);
    const QRect cell = table.visualRect(idx);
    ASSERT_TRUE(cell.isValid());
    const QImage img = table.viewport()->grab().toImage();
    const QColor px = img.pixelColor(cell.left() + 2, cell.center().y());
    const QColor want = severityColor(StatusSeverity::Critical);
    EXPECT_NEAR(px.red(), want.red(), 8);
    EXPECT_NEAR(px.green(), want.green(), 8);
    EXPECT_NEAR(px.blue(), want.blue(), 8);
}

}  // namespace
}  // namespace ns::widgets
