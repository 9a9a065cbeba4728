// The battery in the swarm table: volts and a charge estimate, and the roster's levels for the
// vehicle's type (Crazyswarm2's robot_types.<type>.battery) over the table's defaults.
#include <gtest/gtest.h>

#include "core/model/lipo_charge.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/swarm_table/swarm_table_model.hpp"

namespace ns::widgets {
namespace {

VehicleSnapshot grounded(float battery_V) {
    VehicleSnapshot s;
    s.id = 1;
    s.link = LinkHealth::Connected;
    s.link_quality_pct = 100.0f;
    s.latency_ms = 5.0f;
    s.mocap_age_ms = 5.0f;
    s.position_valid = true;
    s.station_mode = StationMode::Grounded;
    s.battery_V = battery_V;
    return s;
}

QColor batteryColour(const SwarmTableModel& m) {
    return m.index(0, SwarmTableModel::BatteryColumn).data(Qt::BackgroundRole).value<QColor>();
}

}  // namespace

TEST(SwarmTableBattery, VoltsAndPercentFromTheOneCurve) {
    test::testApp();
    EXPECT_EQ(batteryText(3.96f), QStringLiteral("3.96 V · 69 %"));
    EXPECT_EQ(batteryText(4.2f), QStringLiteral("4.20 V · 100 %"));
    EXPECT_EQ(batteryText(2.9f), QStringLiteral("2.90 V · 0 %"));
    EXPECT_EQ(batteryText(VehicleSnapshot::kUnknown), QStringLiteral("—"));
    // The curve is monotonic: more volts, more charge.
    float last = -1.0f;
    for (float v = 2.9f; v < 4.3f; v += 0.01f) {
        const float c = ns::crazyflie::lipoChargeFromVoltage(v);
        EXPECT_GE(c, last) << v;
        last = c;
    }
}

TEST(SwarmTableBattery, TheRostersLevelsMakeTheWarningAndCriticalStates) {
    test::testApp();
    SwarmTableModel m;
    m.setVehicles({grounded(3.75f)});
    // The table's defaults (3.3 V low under load): 3.75 V is fine.
    EXPECT_EQ(adviseStatus(m.at(0), m.thresholds()).severity, StatusSeverity::Ok);
    EXPECT_FALSE(batteryColour(m).isValid());
    // Crazyswarm2's default cf21 levels: 3.8 V warning, 3.7 V critical.
    VehicleSnapshot s = grounded(3.75f);
    s.battery_warning_V = 3.8f;
    s.battery_critical_V = 3.7f;
    m.updateVehicle(s);
    EXPECT_EQ(adviseStatus(m.at(0), m.thresholds()).severity, StatusSeverity::Warning);
    EXPECT_EQ(adviseStatus(m.at(0), m.thresholds()).text, QStringLiteral("battery low — charge"));
    EXPECT_EQ(batteryColour(m), severityColor(StatusSeverity::Warning));
    s.battery_V = 3.65f;
    m.updateVehicle(s);
    EXPECT_EQ(adviseStatus(m.at(0), m.thresholds()).severity, StatusSeverity::Critical);
    EXPECT_EQ(batteryColour(m), severityColor(StatusSeverity::Critical));
    EXPECT_TRUE(m.index(0, SwarmTableModel::VehicleColumn)
                    .data(Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("warning at 3.80 V, critical at 3.70 V")));
}

TEST(SwarmTableBattery, RosterSettingsThatDidNotApplyAreAWarningWithTheirNames) {
    test::testApp();
    SwarmTableModel m;
    VehicleSnapshot s = grounded(4.0f);
    s.config_problems << QStringLiteral("kalman.pNAcc_xy (all): not a parameter of this vehicle");
    m.setVehicles({s});
    const StatusAdvice a = adviseStatus(m.at(0), m.thresholds());
    EXPECT_EQ(a.severity, StatusSeverity::Warning);
    EXPECT_TRUE(m.index(0, SwarmTableModel::StateColumn)
                    .data(Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("kalman.pNAcc_xy")));
}

}  // namespace ns::widgets
