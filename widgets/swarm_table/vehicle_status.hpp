#pragma once
// What the swarm table shows for one vehicle, and the rule that turns it into a colour and a few
// words telling the operator what to do. The console fills a VehicleSnapshot from the station's
// VehicleStatus (app/ui/status_view.cpp); nothing here talks to a radio.
#include <QColor>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <limits>
#include <optional>

// FlightStateMachine has a member named emit, which Qt's keyword macro would rewrite; keep this
// header usable from code that has Qt keywords on.
#pragma push_macro("emit")
#undef emit
#include "core/flight/state_machine.hpp"
#pragma pop_macro("emit")
#include "core/math/types.hpp"

namespace ns::widgets {

enum class LinkHealth : uint8_t { Disconnected, Connecting, Connected, Lost };
const char* linkHealthName(LinkHealth link);

// What the ground station does with the vehicle (the station engine's pilot mode).
enum class StationMode : uint8_t {
    Unknown,
    Grounded,
    TakingOff,
    Hovering,
    Moving,
    Landing,
    Touchdown,
    Manual,
    Stopped,
    LinkLost,  // lost in the air: the vehicle's watchdog holds, then lands
};
const char* stationModeName(StationMode mode);

struct VehicleSnapshot {
    static constexpr float kUnknown = std::numeric_limits<float>::quiet_NaN();

    int id = 0;
    QString name;  // empty = "cf<id>"
    bool flight_state_known = false;
    FlightState flight_state = FlightState::Idle;
    bool supervisor_known = false;
    uint16_t supervisor = 0;  // ns::crtp::supervisor_bits
    LinkHealth link = LinkHealth::Disconnected;
    float battery_V = kUnknown;
    float link_quality_pct = kUnknown;  // acked / sent over the last second
    float latency_ms = kUnknown;
    float mocap_age_ms = kUnknown;  // since the last pose sent to this vehicle
    bool armed = false;
    bool position_valid = false;
    Vec3 position_m = Vec3::Zero();
    StationMode station_mode = StationMode::Unknown;
    QString connect_stage;    // while connecting: "parameter TOC 120/300"; empty otherwise
    QString connect_error;    // the connect failed: why
    int watchdog_state = -1;  // the vehicle's setpoint watchdog: 0 ok, 1 hold, 2 land; -1 unknown
    bool pose_failsafe = false;  // it lost its pose in the air and descends blind
    // Since the vehicle last said anything (status telemetry, a watchdog line); none: never.
    std::optional<float> report_age_ms;
    bool rebooting = false;  // a reboot was sent, the station connects again after it
    // The roster's battery levels for this vehicle's type (Crazyswarm2's robot_types.<type>.
    // battery); none: StatusThresholds' battery_low_V / battery_critical_V.
    std::optional<float> battery_warning_V;
    std::optional<float> battery_critical_V;
    // Roster settings (firmware_params) the connect could not apply, "group.name (level): why".
    QStringList config_problems;
};

struct StatusThresholds {
    float battery_low_V = 3.3f;  // a 1S LiPo under hover load; land soon
    float battery_critical_V = 3.1f;
    float link_quality_warn_pct = 70.0f;
    float latency_warn_ms = 30.0f;
    float mocap_age_warn_ms = 100.0f;  // a few dropped frames
    float mocap_age_lost_ms = 500.0f;  // the pose failsafe will act
    // The status telemetry comes every 100 ms: a second without it means the vehicle's word on
    // what it does is gone (it rebooted, reset its logging, or the radio cannot carry it).
    float report_stale_ms = 1000.0f;
};

enum class StatusSeverity : uint8_t { Ok, Info, Warning, Critical };

struct StatusAdvice {
    StatusSeverity severity = StatusSeverity::Ok;
    QString text;
};

// The most urgent problem wins: link, silence, supervisor lock, e-stop, crash, battery, watchdog,
// mocap, link quality, connection state, then the normal state. Where the vehicle's own report
// is missing the station's view (its pilot mode) says whether it is in the air.
StatusAdvice adviseStatus(const VehicleSnapshot& s, const StatusThresholds& t = {});
// The battery levels that hold for `s`: its roster's, else those of `t`.
float batteryWarning_V(const VehicleSnapshot& s, const StatusThresholds& t);
float batteryCritical_V(const VehicleSnapshot& s, const StatusThresholds& t);
// "3.92 V · 63 %" (the charge from core/model/lipo_charge.hpp), "—" when unknown.
QString batteryText(float battery_V);
// The parts of stateText() the State column shows: the vehicle's state and the station's mode
// ("Flying · hovering"); the supervisor's words go to stateDetailText() (the tooltip).
QString shortStateText(const VehicleSnapshot& s);
QString stateDetailText(const VehicleSnapshot& s);
bool isAirborne(const VehicleSnapshot& s);
QString vehicleName(const VehicleSnapshot& s);
// "Flying · armed, can fly · station: hovering"
QString stateText(const VehicleSnapshot& s);
QString supervisorText(uint16_t bits);
QColor severityColor(StatusSeverity severity);

}  // namespace ns::widgets
