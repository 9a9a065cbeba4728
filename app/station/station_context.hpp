#pragma once
// What the station engine's services share (not part of the API): the configuration, the clock,
// the vehicles, the mocap tracker, the radio, and the engine's inbox and event log. The engine
// owns all of it and keeps the thread; each service (station_connect.hpp, station_flight.hpp,
// station_params.hpp, station_step.hpp, station_calibration.hpp) keeps its own state besides and
// reaches the rest through here. Everything here is used on the engine's thread only, except
// `post` and the tracker, which are thread-safe.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station_engine.hpp"
#include "app/station/station_internal.hpp"

namespace ns::station {

struct StationContext {
    StationConfig& config;  // mutable: the manual pilot's settings change at run time
    Clock clock;
    ns::radio::SwarmRadio* radio = nullptr;  // null when the roster has no radio:// vehicle
    PoseSink& poses;
    std::vector<std::unique_ptr<StationVehicle>>& vehicles;
    MocapTracker& tracker;
    TelemetryHub& telemetry;
    std::function<void(std::function<void()>)> post;  // work for the engine's thread
    std::function<void(const StationVehicle*, StationMessage)> event;  // the event log

    Nanos now() const { return clock(); }
    double seconds() const { return toSeconds(now()); }
    StationVehicle* find(const std::string& name) const;
    // An empty list: every enabled vehicle. Refuses unknown and disabled names.
    CommandResult select(const std::vector<std::string>& names,
                         std::vector<StationVehicle*>& out) const;
    // The mocap position now; none if the body is not tracked (or lost).
    std::optional<ns::Vec3> mocapPosition(const StationVehicle& v) const;
    // Sends a request (high priority, not a setpoint) over the vehicle's link.
    void sendRequest(StationVehicle& v, const ns::crtp::Packet& p) const;
};

}  // namespace ns::station
