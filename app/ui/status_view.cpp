#include "app/ui/status_view.hpp"

#include "app/ui/engine_messages.hpp"
#include "core/crtp/supervisor.hpp"

namespace ns::ui {

ns::widgets::LinkHealth linkHealth(ns::radio::LinkState s) {
    switch (s) {
        case ns::radio::LinkState::Connecting:
            return ns::widgets::LinkHealth::Connecting;
        case ns::radio::LinkState::Connected:
            return ns::widgets::LinkHealth::Connected;
        case ns::radio::LinkState::Lost:
            return ns::widgets::LinkHealth::Lost;
        case ns::radio::LinkState::Disconnected:
            break;
    }
    return ns::widgets::LinkHealth::Disconnected;
}

ns::widgets::StationMode stationMode(ns::station::PilotMode m) {
    using W = ns::widgets::StationMode;
    switch (m) {
        case ns::station::PilotMode::Grounded:
            return W::Grounded;
        case ns::station::PilotMode::TakingOff:
            return W::TakingOff;
        case ns::station::PilotMode::Hovering:
            return W::Hovering;
        case ns::station::PilotMode::Moving:
        case ns::station::PilotMode::Trajectory:  // moving, on its own planner
            return W::Moving;
        case ns::station::PilotMode::Landing:
            return W::Landing;
        case ns::station::PilotMode::Touchdown:
            return W::Touchdown;
        case ns::station::PilotMode::Manual:
            return W::Manual;
        case ns::station::PilotMode::Stopped:
            return W::Stopped;
        case ns::station::PilotMode::LinkLost:
            return W::LinkLost;
    }
    return W::Unknown;
}

ns::widgets::VehicleSnapshot toWidgetStatus(const ns::station::VehicleStatus& s) {
    ns::widgets::VehicleSnapshot w;
    w.id = vehicleId(s.index);
    w.name = QString::fromStdString(s.name);
    if (s.flight_state) {
        w.flight_state_known = true;
        w.flight_state = *s.flight_state;
    }
    if (s.supervisor_info) {
        w.supervisor_known = true;
        w.supervisor = *s.supervisor_info;
        w.armed = (*s.supervisor_info & ns::crtp::supervisor_bits::kIsArmed) != 0;
    }
    w.link = linkHealth(s.link);
    if (s.battery_V) {
        w.battery_V = *s.battery_V;
    }
    if (s.link != ns::radio::LinkState::Disconnected) {
        w.link_quality_pct = static_cast<float>(s.link_quality_pct);
        w.latency_ms = static_cast<float>(s.latency_ms);
    }
    if (s.mocap_age_s) {
        w.mocap_age_ms = static_cast<float>(*s.mocap_age_s * 1e3);
    }
    if (s.has_pose) {
        w.position_valid = true;
        w.position_m = s.position_m;
    } else if (s.estimate_m) {
        w.position_valid = true;
        w.position_m = *s.estimate_m;
    }
    w.station_mode = stationMode(s.mode);
    switch (s.connect.stage) {
        case ns::station::ConnectStage::Idle:
        case ns::station::ConnectStage::Ready:
            break;
        case ns::station::ConnectStage::Failed:
            w.connect_error = QString::fromStdString(s.connect.error);
            break;
        default:
            w.connect_stage = engineText(s.connect.message());
            break;
    }
    w.pose_failsafe = s.pose_failsafe;
    if (s.watchdog_state) {
        w.watchdog_state = *s.watchdog_state;
    }
    if (s.report_age_s) {
        w.report_age_ms = static_cast<float>(*s.report_age_s * 1e3);
    }
    w.rebooting = s.rebooting;
    for (const std::string& p : s.connect.config_problems) {
        w.config_problems << QString::fromStdString(p);
    }
    return w;
}

ns::widgets::VehicleSnapshot toWidgetStatus(const ns::station::VehicleStatus& s,
                                            const ns::station::Roster& roster) {
    ns::widgets::VehicleSnapshot w = toWidgetStatus(s);
    if (const ns::station::VehicleSpec* spec = roster.find(s.name); spec && spec->battery) {
        w.battery_warning_V = spec->battery->warning_V;
        w.battery_critical_V = spec->battery->critical_V;
    }
    return w;
}

}  // namespace ns::ui
