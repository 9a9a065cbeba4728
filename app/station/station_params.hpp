#pragma once
// The engine's parameter service (not part of the API; station_engine.hpp has the contracts):
// reads and writes over each vehicle's param client, the catalogue for the tuning views, and the
// fan-out of every value a vehicle tells. Replies arrive on the radio's threads and are posted to
// the engine's. Its own state is the update handler.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/station/recording_taps.hpp"
#include "app/station/station_context.hpp"

namespace ns::station {

class StationParamService {
public:
    // `tap`: the recorder's tap, asked at every confirmed write (thread-safe).
    StationParamService(StationContext& context, const RecordingTaps& taps)
        : ctx_(context), taps_(taps) {}

    CommandResult setParam(const std::string& vehicle, const std::string& param, double value,
                           StationEngine::ParamDone done);
    CommandResult readParam(const std::string& vehicle, const std::string& param,
                            StationEngine::ParamDone done);
    std::optional<ParamCatalog> paramCatalog(const std::string& vehicle);
    CommandResult readAllParams(const std::string& vehicle,
                                std::function<void(std::size_t, std::size_t)> progress,
                                std::function<void(std::size_t failed)> done);
    CommandResult writeParam(const std::string& vehicle, const std::string& param, double value,
                             StationEngine::ParamDone done);
    void setParamUpdateHandler(StationEngine::ParamUpdateHandler handler);

private:
    StationVehicle* withParams(const std::string& vehicle);  // null: unknown, or no link

    StationContext& ctx_;
    const RecordingTaps& taps_;  // confirmed writes go to the recorder
    StationEngine::ParamUpdateHandler on_param_update_;
};

}  // namespace ns::station
