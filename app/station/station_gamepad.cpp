// The gamepad dock's settings reaching the engine's manual pilot (station.hpp's startManual /
// setSticks): the dock shapes the sticks itself (per-axis deadband and expo of its mapping), so
// it sets the pilot's own shaping to the identity and its speeds to the operator's.
#include "app/station/station_engine.hpp"

namespace ns::station {

void StationEngine::setManualPilotConfig(const ns::ManualPilot::Config& c) {
    const ns::Vec3 lo = config_.manual.bounds_min_m, hi = config_.manual.bounds_max_m;
    config_.manual = c;
    config_.manual.bounds_min_m = lo;  // the flight area is the station's, not the gamepad's
    config_.manual.bounds_max_m = hi;
    if (manualVehicle_ != nullptr) {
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

ns::ManualPilot::Config StationEngine::manualPilotConfig() const {
    return config_.manual;
}

}  // namespace ns::station
