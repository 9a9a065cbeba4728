#include "widgets/swarm_table/vehicle_status.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <cmath>
#include <optional>

#include "core/crtp/supervisor.hpp"
#include "core/model/lipo_charge.hpp"

namespace ns::widgets {
namespace {

namespace sb = ns::crtp::supervisor_bits;

// lupdate files tr() calls in these free functions under the enclosing namespace, so the
// runtime context is the same name.
QString tr(const char* text) {
    return QCoreApplication::translate("ns::widgets", text);
}
QString tr(const char* text, const char* disambiguation, int n) {
    return QCoreApplication::translate("ns::widgets", text, disambiguation, n);
}

// core's flightStateName() texts (core has no Qt), listed for lupdate; stateText() translates.
[[maybe_unused]] constexpr const char* kFlightStateTexts[] = {
    QT_TRANSLATE_NOOP("ns::widgets", "Idle"),
    QT_TRANSLATE_NOOP("ns::widgets", "TakingOff"),
    QT_TRANSLATE_NOOP("ns::widgets", "Flying"),
    QT_TRANSLATE_NOOP("ns::widgets", "CollisionReaction"),
    QT_TRANSLATE_NOOP("ns::widgets", "Landing"),
    QT_TRANSLATE_NOOP("ns::widgets", "Landed"),
    QT_TRANSLATE_NOOP("ns::widgets", "Emergency"),
};

bool known(float v) {
    return !std::isnan(v);
}

}  // namespace

const char* linkHealthName(LinkHealth link) {
    switch (link) {
        // The swarm table shows these through its tr().
        case LinkHealth::Disconnected:
            return QT_TRANSLATE_NOOP("ns::widgets::SwarmTableModel", "disconnected");
        case LinkHealth::Connecting:
            return QT_TRANSLATE_NOOP("ns::widgets::SwarmTableModel", "connecting");
        case LinkHealth::Connected:
            return QT_TRANSLATE_NOOP("ns::widgets::SwarmTableModel", "connected");
        case LinkHealth::Lost:
            return QT_TRANSLATE_NOOP("ns::widgets::SwarmTableModel", "lost");
    }
    return "?";
}

const char* stationModeName(StationMode mode) {
    switch (mode) {
        case StationMode::Unknown:
            return QT_TRANSLATE_NOOP("ns::widgets", "?");
        case StationMode::Grounded:
            return QT_TRANSLATE_NOOP("ns::widgets", "on the ground");
        case StationMode::TakingOff:
            return QT_TRANSLATE_NOOP("ns::widgets", "taking off");
        case StationMode::Hovering:
            return QT_TRANSLATE_NOOP("ns::widgets", "hovering");
        case StationMode::Moving:
            return QT_TRANSLATE_NOOP("ns::widgets", "moving");
        case StationMode::Landing:
            return QT_TRANSLATE_NOOP("ns::widgets", "landing");
        case StationMode::Touchdown:
            return QT_TRANSLATE_NOOP("ns::widgets", "touching down");
        case StationMode::Manual:
            return QT_TRANSLATE_NOOP("ns::widgets", "manual");
        case StationMode::Stopped:
            return QT_TRANSLATE_NOOP("ns::widgets", "e-stopped");
        case StationMode::LinkLost:
            return QT_TRANSLATE_NOOP("ns::widgets", "link lost");
    }
    return "?";
}

QString vehicleName(const VehicleSnapshot& s) {
    return s.name.isEmpty() ? QStringLiteral("cf%1").arg(s.id) : s.name;
}

bool isAirborne(const VehicleSnapshot& s) {
    if (s.flight_state_known) {
        return ns::isAirborne(s.flight_state);  // this overload hides the core one
    }
    if (s.supervisor_known) {
        return (s.supervisor & sb::kIsFlying) != 0;
    }
    // No word from the vehicle: what the station does with it is the best guess.
    switch (s.station_mode) {
        case StationMode::TakingOff:
        case StationMode::Hovering:
        case StationMode::Moving:
        case StationMode::Landing:
        case StationMode::Touchdown:
        case StationMode::Manual:
        case StationMode::LinkLost:
            return true;
        default:
            return false;
    }
}

QString supervisorText(uint16_t bits) {
    QStringList words;
    if (bits & sb::kIsLocked) {
        words << tr("locked");
    }
    if (bits & sb::kIsCrashed) {
        words << tr("crashed");
    }
    if (bits & sb::kIsTumbled) {
        words << tr("tumbled");
    }
    if (bits & sb::kIsArmed) {
        words << tr("armed");
    }
    if (bits & sb::kIsFlying) {
        words << tr("flying");
    } else if (bits & sb::kCanFly) {
        words << tr("can fly");
    } else if (bits & sb::kCanBeArmed) {
        words << tr("can be armed");
    }
    if (words.isEmpty()) {
        words << tr("not ready");
    }
    return words.join(", ");
}

QString stateText(const VehicleSnapshot& s) {
    QString text = s.flight_state_known ? tr(flightStateName(s.flight_state)) : QStringLiteral("?");
    if (s.supervisor_known) {
        text += QStringLiteral(" · ") + supervisorText(s.supervisor);
    }
    if (s.station_mode != StationMode::Unknown) {
        text += QStringLiteral(" · ") + tr("station: %1").arg(tr(stationModeName(s.station_mode)));
    }
    return text;
}

QString shortStateText(const VehicleSnapshot& s) {
    QString text = s.flight_state_known ? tr(flightStateName(s.flight_state)) : QStringLiteral("?");
    if (s.station_mode != StationMode::Unknown) {
        text += QStringLiteral(" · ") + tr(stationModeName(s.station_mode));
    }
    return text;
}

QString stateDetailText(const VehicleSnapshot& s) {
    QStringList lines{stateText(s)};
    if (!s.config_problems.isEmpty()) {
        lines << tr("Roster settings not applied:") << s.config_problems;
    }
    return lines.join(QLatin1Char('\n'));
}

float batteryWarning_V(const VehicleSnapshot& s, const StatusThresholds& t) {
    return s.battery_warning_V.value_or(t.battery_low_V);
}

float batteryCritical_V(const VehicleSnapshot& s, const StatusThresholds& t) {
    return s.battery_critical_V.value_or(t.battery_critical_V);
}

QString batteryText(float battery_V) {
    if (!known(battery_V)) {
        return QStringLiteral("—");
    }
    const float pct = 100.0f * ns::crazyflie::lipoChargeFromVoltage(battery_V);
    return QStringLiteral("%1 V · %2 %")
        .arg(static_cast<double>(battery_V), 0, 'f', 2)
        .arg(static_cast<double>(pct), 0, 'f', 0);
}

namespace {

using S = StatusSeverity;

// What stops the vehicle flying until the operator acts: a lost link, a failed connect, and the
// supervisor's and the state machine's own fault states.
std::optional<StatusAdvice> faultAdvice(const VehicleSnapshot& s, const StatusThresholds& t,
                                        bool air) {
    const uint16_t sup = s.supervisor_known ? s.supervisor : 0;
    if (s.link == LinkHealth::Lost || s.station_mode == StationMode::LinkLost) {
        // The onboard setpoint timeout lands a vehicle that stops hearing from us.
        return StatusAdvice{S::Critical, air || s.station_mode == StationMode::LinkLost
                                             ? tr("link lost — landing; press C to reconnect")
                                             : tr("link lost — check power and radio, press C")};
    }
    if (s.link == LinkHealth::Connected && s.connect_stage.isEmpty() && !s.rebooting &&
        s.report_age_ms && *s.report_age_ms >= t.report_stale_ms) {
        // Acks, but no telemetry: the row would show what the vehicle did a while ago.
        return StatusAdvice{S::Critical, tr("no reports for %1 s — press C to reconnect")
                                             .arg(*s.report_age_ms / 1000.0f, 0, 'f', 1)};
    }
    if (!s.connect_error.isEmpty()) {
        return StatusAdvice{S::Critical,
                            tr("connect failed — %1; press C to retry").arg(s.connect_error)};
    }
    // E-stopped and still in the air: the e-stop did not reach it (airborneAdvice says so).
    if (s.station_mode == StationMode::Stopped && !air) {
        return StatusAdvice{S::Critical, tr("e-stopped — reboot (R) to fly again")};
    }
    if (sup & sb::kIsLocked) {
        return StatusAdvice{S::Critical, tr("locked — reboot (R)")};
    }
    if (s.flight_state_known && s.flight_state == FlightState::Emergency) {
        return StatusAdvice{S::Critical, tr("e-stopped — reset before flying")};
    }
    if (sup & sb::kIsCrashed) {
        return StatusAdvice{S::Critical, tr("crashed — recover or reboot")};
    }
    if (sup & sb::kIsTumbled) {
        return StatusAdvice{S::Critical, tr("tumbled — set it upright")};
    }
    return std::nullopt;
}

// Battery, setpoint watchdog, motion capture and radio quality against the thresholds, most
// urgent first.
std::optional<StatusAdvice> hazardAdvice(const VehicleSnapshot& s, const StatusThresholds& t,
                                         bool air) {
    if (known(s.battery_V) && s.battery_V <= batteryCritical_V(s, t)) {
        return StatusAdvice{S::Critical,
                            air ? tr("battery empty — land now") : tr("battery empty — replace")};
    }
    if (s.pose_failsafe) {
        // Its pose-loss failsafe: level, blind descent, motors off on the floor.
        return StatusAdvice{S::Critical, tr("pose lost — descending blind; reboot (R) after")};
    }
    if (air && s.watchdog_state == 2) {
        return StatusAdvice{S::Critical, tr("no setpoints — landing on its own")};
    }
    if (air && s.watchdog_state == 1) {
        // The hold lasts until cmdrWdt.landTmo, then it lands: as urgent as the landing.
        return StatusAdvice{S::Critical, tr("no setpoints — holding, then landing")};
    }
    if (known(s.mocap_age_ms) && s.mocap_age_ms >= t.mocap_age_lost_ms) {
        return air ? StatusAdvice{S::Critical, tr("mocap lost — landing")}
                   : StatusAdvice{S::Warning, tr("no mocap — check markers and cameras")};
    }
    if (known(s.battery_V) && s.battery_V <= batteryWarning_V(s, t)) {
        return StatusAdvice{S::Warning,
                            air ? tr("battery low — land") : tr("battery low — charge")};
    }
    if (s.link == LinkHealth::Connected) {
        if (known(s.link_quality_pct) && s.link_quality_pct < t.link_quality_warn_pct) {
            return StatusAdvice{S::Warning, tr("weak link — check radio and channel")};
        }
        if (known(s.latency_ms) && s.latency_ms > t.latency_warn_ms) {
            return StatusAdvice{S::Warning, tr("high latency — fewer vehicles per radio")};
        }
    }
    if (known(s.mocap_age_ms) && s.mocap_age_ms >= t.mocap_age_warn_ms) {
        return StatusAdvice{S::Warning, tr("mocap stale — check cameras")};
    }
    if (!s.config_problems.isEmpty() && !air) {
        // The roster asked for settings the vehicle did not take: it flies, but not as set up.
        return StatusAdvice{S::Warning, tr("%n roster setting(s) not set — see tooltip", nullptr,
                                           static_cast<int>(s.config_problems.size()))};
    }
    return std::nullopt;
}

// Not (yet) connected: what the connect sequence is doing, or that it has not started.
std::optional<StatusAdvice> connectionAdvice(const VehicleSnapshot& s) {
    if (s.rebooting) {
        return StatusAdvice{S::Info, tr("rebooting…")};
    }
    if (s.link == LinkHealth::Connecting) {
        return StatusAdvice{S::Info, s.connect_stage.isEmpty()
                                         ? tr("connecting…")
                                         : tr("connecting: %1").arg(s.connect_stage)};
    }
    if (!s.connect_stage.isEmpty()) {
        return StatusAdvice{S::Info, tr("connecting: %1").arg(s.connect_stage)};
    }
    if (s.link == LinkHealth::Disconnected) {
        return StatusAdvice{S::Info, tr("not connected — connect")};
    }
    return std::nullopt;
}

StatusAdvice airborneAdvice(const VehicleSnapshot& s) {
    if (s.flight_state_known && s.flight_state == FlightState::CollisionReaction) {
        return {S::Warning, tr("collision — backing off")};
    }
    if (s.flight_state_known && s.flight_state == FlightState::TakingOff) {
        return {S::Ok, tr("taking off")};
    }
    if (s.flight_state_known && s.flight_state == FlightState::Landing) {
        return {S::Ok, tr("landing")};
    }
    if (s.station_mode == StationMode::Manual) {
        return {S::Ok, tr("manual — flown by the gamepad")};
    }
    if (s.station_mode == StationMode::Grounded || s.station_mode == StationMode::Stopped) {
        // Airborne without the station streaming to it: nobody is flying it from here.
        return {S::Warning, tr("flying on its own — land or e-stop")};
    }
    return {S::Ok, tr("flying")};
}

StatusAdvice groundAdvice(const VehicleSnapshot& s) {
    if (!s.position_valid) {
        return {S::Warning, tr("no position — check mocap rigid body")};
    }
    return {S::Ok, tr("ready — take off")};
}

}  // namespace

StatusAdvice adviseStatus(const VehicleSnapshot& s, const StatusThresholds& t) {
    const bool air = isAirborne(s);
    if (auto advice = faultAdvice(s, t, air)) {
        return *advice;
    }
    if (auto advice = hazardAdvice(s, t, air)) {
        return *advice;
    }
    if (auto advice = connectionAdvice(s)) {
        return *advice;
    }
    return air ? airborneAdvice(s) : groundAdvice(s);
}

QColor severityColor(StatusSeverity severity) {
    switch (severity) {
        case StatusSeverity::Ok:
            return QColor(198, 239, 206);
        case StatusSeverity::Info:
            return QColor(221, 231, 245);
        case StatusSeverity::Warning:
            return QColor(255, 221, 128);
        case StatusSeverity::Critical:
            return QColor(255, 160, 160);
    }
    return QColor(Qt::white);
}

}  // namespace ns::widgets
