// adviseStatus' order of precedence: when several things are wrong at once the swarm table names
// the most urgent one — a fault before a hazard, a hazard before the connect sequence, and only
// then what the vehicle is doing in the air or on the ground.
#include <gtest/gtest.h>

#include "core/crtp/supervisor.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/swarm_table/vehicle_status.hpp"

namespace ns::widgets {
namespace {

namespace sb = ns::crtp::supervisor_bits;

VehicleSnapshot connected(FlightState state) {
    VehicleSnapshot s;
    s.id = 1;
    s.flight_state_known = true;
    s.flight_state = state;
    s.supervisor_known = true;
    s.supervisor = sb::kCanBeArmed | sb::kCanFly | sb::kIsArmed;
    s.link = LinkHealth::Connected;
    s.battery_V = 3.9f;
    s.link_quality_pct = 98.0f;
    s.latency_ms = 4.0f;
    s.mocap_age_ms = 10.0f;
    s.position_valid = true;
    s.station_mode = StationMode::Hovering;
    return s;
}

void expectAdvice(const VehicleSnapshot& s, StatusSeverity severity, const char* text) {
    const StatusAdvice a = adviseStatus(s);
    EXPECT_EQ(a.text, QString::fromUtf8(text));
    EXPECT_EQ(a.severity, severity) << text;
}

class StatusAdviceOrder : public ::testing::Test {
protected:
    void SetUp() override { test::testApp(); }
};

TEST_F(StatusAdviceOrder, AFaultComesBeforeAHazard) {
    VehicleSnapshot s = connected(FlightState::Flying);
    s.battery_V = 3.0f;  // empty
    s.mocap_age_ms = 900.0f;
    s.supervisor |= sb::kIsTumbled;
    expectAdvice(s, StatusSeverity::Critical, "tumbled — set it upright");
    s.supervisor |= sb::kIsCrashed;
    expectAdvice(s, StatusSeverity::Critical, "crashed — recover or reboot");
    s.flight_state = FlightState::Emergency;
    expectAdvice(s, StatusSeverity::Critical, "e-stopped — reset before flying");
    s.supervisor |= sb::kIsLocked;
    expectAdvice(s, StatusSeverity::Critical, "locked — reboot (R)");
    s.connect_error = QStringLiteral("no ack");
    expectAdvice(s, StatusSeverity::Critical, "connect failed — no ack; press C to retry");
    s.link = LinkHealth::Lost;
    expectAdvice(s, StatusSeverity::Critical, "link lost — check power and radio, press C");
}

TEST_F(StatusAdviceOrder, HazardsInTheirOwnOrder) {
    VehicleSnapshot s = connected(FlightState::Flying);
    s.mocap_age_ms = 300.0f;  // stale, not lost
    expectAdvice(s, StatusSeverity::Warning, "mocap stale — check cameras");
    s.latency_ms = 500.0f;
    expectAdvice(s, StatusSeverity::Warning, "high latency — fewer vehicles per radio");
    s.link_quality_pct = 30.0f;
    expectAdvice(s, StatusSeverity::Warning, "weak link — check radio and channel");
    s.battery_V = 3.25f;
    expectAdvice(s, StatusSeverity::Warning, "battery low — land");
    s.mocap_age_ms = 900.0f;
    expectAdvice(s, StatusSeverity::Critical, "mocap lost — landing");
    s.watchdog_state = 2;
    expectAdvice(s, StatusSeverity::Critical, "no setpoints — landing on its own");
    s.battery_V = 3.0f;
    expectAdvice(s, StatusSeverity::Critical, "battery empty — land now");
}

TEST_F(StatusAdviceOrder, AHazardComesBeforeTheConnectSequence) {
    VehicleSnapshot s = connected(FlightState::Idle);
    s.link = LinkHealth::Connecting;
    s.connect_stage = QStringLiteral("log TOC");
    expectAdvice(s, StatusSeverity::Info, "connecting: log TOC");
    s.mocap_age_ms = 900.0f;
    expectAdvice(s, StatusSeverity::Warning, "no mocap — check markers and cameras");
    s.battery_V = 3.25f;  // low, but no mocap was found first
    expectAdvice(s, StatusSeverity::Warning, "no mocap — check markers and cameras");
    s.mocap_age_ms = 10.0f;
    expectAdvice(s, StatusSeverity::Warning, "battery low — charge");
}

TEST_F(StatusAdviceOrder, TheConnectSequenceComesBeforeWhatTheVehicleDoes) {
    VehicleSnapshot s = connected(FlightState::Flying);
    s.link = LinkHealth::Connecting;
    expectAdvice(s, StatusSeverity::Info, "connecting…");
    s.link = LinkHealth::Connected;
    s.connect_stage = QStringLiteral("params");
    expectAdvice(s, StatusSeverity::Info, "connecting: params");
    s.connect_stage.clear();
    s.link = LinkHealth::Disconnected;
    expectAdvice(s, StatusSeverity::Info, "not connected — connect");
}

TEST_F(StatusAdviceOrder, InTheAirTheFlightStateThenWhoFliesIt) {
    VehicleSnapshot s = connected(FlightState::CollisionReaction);
    s.station_mode = StationMode::Grounded;
    expectAdvice(s, StatusSeverity::Warning, "collision — backing off");
    s.flight_state = FlightState::TakingOff;
    expectAdvice(s, StatusSeverity::Ok, "taking off");
    s.flight_state = FlightState::Landing;
    expectAdvice(s, StatusSeverity::Ok, "landing");
    s.flight_state = FlightState::Flying;
    expectAdvice(s, StatusSeverity::Warning, "flying on its own — land or e-stop");
    s.station_mode = StationMode::Stopped;
    expectAdvice(s, StatusSeverity::Warning, "flying on its own — land or e-stop");
    s.station_mode = StationMode::Manual;
    expectAdvice(s, StatusSeverity::Ok, "manual — flown by the gamepad");
    s.station_mode = StationMode::Moving;
    expectAdvice(s, StatusSeverity::Ok, "flying");
}

TEST_F(StatusAdviceOrder, OnTheGroundAPositionIsNeededToTakeOff) {
    VehicleSnapshot s = connected(FlightState::Landed);
    s.station_mode = StationMode::Grounded;
    expectAdvice(s, StatusSeverity::Ok, "ready — take off");
    s.position_valid = false;
    expectAdvice(s, StatusSeverity::Warning, "no position — check mocap rigid body");
    // Without a known flight state the supervisor's flying bit says airborne.
    s.flight_state_known = false;
    s.supervisor |= sb::kIsFlying;
    s.station_mode = StationMode::Hovering;
    expectAdvice(s, StatusSeverity::Ok, "flying");
}

// The vehicle's own word is gone, or it says it holds: red, and what to press.
TEST_F(StatusAdviceOrder, SilenceAndTheWatchdogHoldAreCritical) {
    VehicleSnapshot s = connected(FlightState::Flying);
    s.report_age_ms = 200.0f;
    expectAdvice(s, StatusSeverity::Ok, "flying");
    s.watchdog_state = 1;
    expectAdvice(s, StatusSeverity::Critical, "no setpoints — holding, then landing");
    s.watchdog_state = 0;
    s.report_age_ms = 2500.0f;
    expectAdvice(s, StatusSeverity::Critical, "no reports for 2.5 s — press C to reconnect");
    // Nothing known from the vehicle: the station's mode says it flies, so no "take off".
    VehicleSnapshot blind;
    blind.id = 2;
    blind.link = LinkHealth::Connected;
    blind.position_valid = true;
    blind.station_mode = StationMode::Hovering;
    expectAdvice(blind, StatusSeverity::Ok, "flying");
    blind.station_mode = StationMode::Stopped;
    expectAdvice(blind, StatusSeverity::Critical, "e-stopped — reboot (R) to fly again");
    blind.station_mode = StationMode::Grounded;
    blind.rebooting = true;
    expectAdvice(blind, StatusSeverity::Info, "rebooting…");
}

}  // namespace
}  // namespace ns::widgets
