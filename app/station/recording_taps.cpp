#include "app/station/recording_taps.hpp"

namespace ns::station {

void RecordingTaps::set(std::shared_ptr<const Handlers> handlers) {
    std::lock_guard lock(mutex_);
    handlers_ = std::move(handlers);
}

std::shared_ptr<const RecordingTaps::Handlers> RecordingTaps::current() const {
    std::lock_guard lock(mutex_);
    return handlers_;
}

void RecordingTaps::mocap(const MocapFrame& frame) const {
    if (const auto h = current(); h && h->mocap) {
        h->mocap(frame);
    }
}

void RecordingTaps::rawMocap(const MocapFrame& frame) const {
    if (const auto h = current(); h && h->raw_mocap) {
        h->raw_mocap(frame);
    }
}

void RecordingTaps::param(const std::string& vehicle, const std::string& param,
                          double value) const {
    if (const auto h = current(); h && h->param) {
        h->param(vehicle, param, value);
    }
}

}  // namespace ns::station
