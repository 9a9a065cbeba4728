#pragma once
// The engine's connect sequencing (not part of the API): link, parameter TOC, configuration
// writes (marker calibration, mass), log TOC, status log blocks — per vehicle, driven by the
// replies the param and log clients post back to the engine's thread — and the status telemetry
// those blocks deliver. Its state is each vehicle's ConnectProgress.
#include <string>
#include <vector>

#include "app/station/station_context.hpp"

namespace ns::station {

class ConnectSequence {
public:
    explicit ConnectSequence(StationContext& context) : ctx_(context) {}

    // Starts the sequence for vehicles not connected yet, and over again for those whose link is
    // lost or silent (connected, but no status telemetry for report_stale_s).
    CommandResult connect(const std::vector<std::string>& names);
    CommandResult reboot(const std::vector<std::string>& names);
    // Every tick: a reboot whose packets are out restarts the link and the sequence.
    void advanceReboot(StationVehicle& v);
    // Refetch the TOCs (e.g. after a firmware update): with an unchanged CRC the cache answers.
    CommandResult refreshTocs(const std::string& vehicle);
    // Every tick: a vehicle waiting for its link goes on once the link is up.
    void advance(StationVehicle& v);
    // The link is (back) up: after an outage the vehicle's telemetry restarts.
    void onLinkUp(StationVehicle& v);
    // A log packet of any of the vehicle's blocks (status, extra telemetry).
    void onLogPacket(StationVehicle& v, const ns::radio::LogPacket& p, Nanos arrived);
    // The log block's packets go to onLogPacket() on the engine's thread.
    ns::radio::LogClient::SampleHandler packetsTo(StationVehicle& v);

private:
    bool needsReconnect(const StationVehicle& v) const;
    void restart(StationVehicle& v, StationMessage why);
    void startParamToc(StationVehicle& v);
    void configure(StationVehicle& v);
    // One parameter write of the connect's configuration; `origin` empty: the station's own
    // (its failure fails the connect), else the roster level of a firmware_params entry.
    struct ConfigWrite {
        std::string name;
        double value = 0.0;
        std::string origin;
    };
    std::vector<ConfigWrite> configWrites(StationVehicle& v) const;
    void onConfigWritten(StationVehicle& v, const ConfigWrite& w, const std::string& error);
    void finishConfigure(StationVehicle& v);
    void startLogToc(StationVehicle& v);
    void startLogBlocks(StationVehicle& v);
    void startLogBlock(StationVehicle& v, ns::radio::LogConfigId id,
                       const ns::radio::LogResult& added);
    void failConnect(StationVehicle& v, const std::string& why);

    StationContext& ctx_;
};

}  // namespace ns::station
