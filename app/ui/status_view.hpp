#pragma once
// The station's per-vehicle status (app/station) turned into what the widgets show
// (ns::widgets::VehicleSnapshot): the glue between engine and table lives here, not in widgets/.
#include "app/station/station_engine.hpp"
#include "widgets/swarm_table/vehicle_status.hpp"

namespace ns::ui {

// Widget id of the station's vehicle index: 1-based, the table's and top view's key.
inline int vehicleId(std::size_t index) {
    return static_cast<int>(index) + 1;
}
ns::widgets::LinkHealth linkHealth(ns::radio::LinkState s);
ns::widgets::StationMode stationMode(ns::station::PilotMode m);
ns::widgets::VehicleSnapshot toWidgetStatus(const ns::station::VehicleStatus& s);
// With the roster's entry for the vehicle: its type's battery levels (roster.hpp).
ns::widgets::VehicleSnapshot toWidgetStatus(const ns::station::VehicleStatus& s,
                                            const ns::station::Roster& roster);

}  // namespace ns::ui
