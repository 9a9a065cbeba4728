// The station engine's taps for the flight recorder (declared in station_engine.hpp).
#include "app/station/station_engine.hpp"

namespace ns::station {

void StationEngine::setRecordingTap(std::shared_ptr<const RecordingTap> tap) {
    std::lock_guard lock(tapMutex_);
    tap_ = std::move(tap);
}

std::shared_ptr<const StationEngine::RecordingTap> StationEngine::recordingTap() const {
    std::lock_guard lock(tapMutex_);
    return tap_;
}

}  // namespace ns::station
