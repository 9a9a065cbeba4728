// The gamepad dock's settings reaching the engine's manual pilot (station.hpp's startManual /
// setSticks): the dock shapes the sticks itself (per-axis deadband and expo of its mapping), so
// it sets the pilot's own shaping to the identity and its speeds to the operator's.
#include "app/station/station_flight.hpp"

namespace ns::station {

void FlightService::setManualPilotConfig(const ns::ManualPilot::Config& c) {
    const ns::Vec3 lo = ctx_.config.manual.bounds_min_m, hi = ctx_.config.manual.bounds_max_m;
    ctx_.config.manual = c;
    ctx_.config.manual.bounds_min_m = lo;  // the flight area is the station's, not the gamepad's
    ctx_.config.manual.bounds_max_m = hi;
    if (manual_vehicle_ != nullptr) {
        // Live: startManual() set the bounds of this flight; keep them.
        ns::ManualPilot::Config live = pilot_.config;
        live.max_speed_m_s = c.max_speed_m_s;
        live.max_vertical_speed_m_s = c.max_vertical_speed_m_s;
        live.max_yaw_rate_rad_s = c.max_yaw_rate_rad_s;
        live.deadband = c.deadband;
        live.expo = c.expo;
        live.heading_frame = c.heading_frame;
        pilot_.config = live;
    }
}

ns::ManualPilot::Config FlightService::manualPilotConfig() const {
    return ctx_.config.manual;
}

}  // namespace ns::station
