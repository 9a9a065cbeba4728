#pragma once
// The engine's calibration service (not part of the API; station_engine.hpp and
// docs/calibration.md have the contracts): extra telemetry for the procedures, the marker
// calibration taken over by the station, the procedures' own motion, and the mocap frame
// correction. The correction and the mocap observer are read on the mocap thread: they have their
// own lock; everything else runs on the engine's thread.
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station_context.hpp"

namespace ns::station {

class ConnectSequence;
class FlightService;
class StationParamService;

class CalibrationService {
public:
    CalibrationService(StationContext& context, ConnectSequence& connect,
                       StationParamService& params, FlightService& flight)
        : ctx_(context), connect_(connect), params_(params), flight_(flight) {}

    CommandResult startExtraTelemetry(const std::vector<std::string>& names,
                                      const std::vector<std::string>& variables, uint16_t period_ms,
                                      StationEngine::TelemetryStarted done,
                                      const std::string& owner = {});
    void stopExtraTelemetry(const std::vector<std::string>& names, const std::string& owner = {});
    std::vector<StationEngine::LogTocVariable> logToc(const std::string& vehicle) const;
    CommandResult setMarkerCalibration(const std::string& vehicle, const ns::Quat& q_bm,
                                       std::function<void(CommandResult)> done);
    CommandResult flyCalibrationMotion(const std::vector<PlannedPath>& paths);
    Roster currentRoster() const;

    // Thread-safe.
    void setFrameCorrection(const ns::Quat& q);
    ns::Quat frameCorrection() const;
    void setMocapObserver(StationEngine::MocapObserver observer);
    // On the mocap thread: the frame as everything else sees it (corrected, then observed).
    MocapFrame calibrateFrame(const MocapFrame& raw);

private:
    std::optional<StationMessage> extraTelemetryRefusal(const std::vector<StationVehicle*>& vs,
                                                        const std::vector<std::string>& variables);
    void writeMarkerCalibrationParams(const std::string& vehicle,
                                      std::function<void(CommandResult)> done);
    // The path as `v` would fly it from `t`, or why it may not.
    std::optional<StationMessage> motionRefusal(const PlannedPath& path, const StationVehicle* v,
                                                const Trajectory& tr, double t) const;
    bool insideMotionLimits(const Trajectory& tr, double t) const;

    StationContext& ctx_;
    ConnectSequence& connect_;
    StationParamService& params_;
    FlightService& flight_;
    // By (owner, vehicle name): the calibration's block (owner "") and the plots' chosen
    // variables ("plots") live side by side.
    std::map<std::pair<std::string, std::string>, ns::radio::LogConfigId> extra_logs_;

    mutable std::mutex frame_mutex_;
    ns::Quat frame_correction_ = ns::Quat::Identity();
    bool has_frame_correction_ = false;  // not the identity: the frames are rotated
    StationEngine::MocapObserver mocap_observer_;
};

}  // namespace ns::station
