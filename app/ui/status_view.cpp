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
    return w;
}

}  // namespace nsui
