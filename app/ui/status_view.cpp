#include "app/ui/status_view.hpp"

#include "core/crtp/supervisor.hpp"

namespace nsui {

ns::widgets::LinkHealth linkHealth(radio::LinkState s) {
    switch (s) {
        case radio::LinkState::Connecting:
            return ns::widgets::LinkHealth::Connecting;
        case radio::LinkState::Connected:
            return ns::widgets::LinkHealth::Connected;
        case radio::LinkState::Lost:
            return ns::widgets::LinkHealth::Lost;
        case radio::LinkState::Disconnected:
            break;
    }
    return ns::widgets::LinkHealth::Disconnected;
}

ns::widgets::StationMode stationMode(station::PilotMode m) {
    using W = ns::widgets::StationMode;
    switch (m) {
        case station::PilotMode::Grounded:
            return W::Grounded;
        case station::PilotMode::TakingOff:
            return W::TakingOff;
        case station::PilotMode::Hovering:
            return W::Hovering;
        case station::PilotMode::Moving:
            return W::Moving;
        case station::PilotMode::Landing:
            return W::Landing;
        case station::PilotMode::Touchdown:
            return W::Touchdown;
        case station::PilotMode::Manual:
            return W::Manual;
        case station::PilotMode::Stopped:
            return W::Stopped;
        case station::PilotMode::LinkLost:
            return W::LinkLost;
    }
    return W::Unknown;
}

ns::widgets::VehicleStatus toWidgetStatus(const station::VehicleStatus& s) {
    ns::widgets::VehicleStatus w;
    w.id = vehicleId(s.index);
    w.name = QString::fromStdString(s.name);
    if (s.flightState) {
        w.flight_state_known = true;
        w.flight_state = *s.flightState;
    }
    if (s.supervisorInfo) {
        w.supervisor_known = true;
        w.supervisor = *s.supervisorInfo;
        w.armed = (*s.supervisorInfo & ns::crtp::supervisor_bits::kIsArmed) != 0;
    }
    w.link = linkHealth(s.link);
    if (s.battery_V) {
        w.battery_V = *s.battery_V;
    }
    if (s.link != radio::LinkState::Disconnected) {
        w.link_quality_pct = static_cast<float>(s.linkQuality_pct);
        w.latency_ms = static_cast<float>(s.latency_ms);
    }
    if (s.mocapAge_s) {
        w.mocap_age_ms = static_cast<float>(*s.mocapAge_s * 1e3);
    }
    if (s.hasPose) {
        w.position_valid = true;
        w.position_m = s.position_m;
    } else if (s.estimate_m) {
        w.position_valid = true;
        w.position_m = *s.estimate_m;
    }
    w.station_mode = stationMode(s.mode);
    switch (s.connect.stage) {
        case station::ConnectStage::Idle:
        case station::ConnectStage::Ready:
            break;
        case station::ConnectStage::Failed:
            w.connect_error = QString::fromStdString(s.connect.error);
            break;
        default:
            w.connect_stage = QString::fromStdString(s.connect.describe());
            break;
    }
    if (s.watchdogState) {
        w.watchdog_state = *s.watchdogState;
    }
    return w;
}

}  // namespace nsui
