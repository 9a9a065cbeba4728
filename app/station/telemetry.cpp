#include "app/station/telemetry.hpp"

#include <algorithm>

namespace ns::station {

void VehicleClockMap::reset() {
    valid_ = false;
    settled_ = false;
    offset_s_ = 0.0;
}

double VehicleClockMap::toStation_s(uint64_t vehicle_ms, Nanos arrived) {
    const double arrived_s = std::chrono::duration<double>(arrived).count();
    const double proposal = arrived_s - static_cast<double>(vehicle_ms) * 1e-3;
    if (!valid_) {
        valid_ = true;
        first_ = arrived;
        offset_s_ = proposal;
    } else if (!settled_) {
        offset_s_ = std::min(offset_s_, proposal);
        if (arrived - first_ >= settle_) {
            settled_ = true;
        }
    }
    return static_cast<double>(vehicle_ms) * 1e-3 + offset_s_;
}

TelemetryHub::Token TelemetryHub::subscribe(Subscriber s) {
    std::lock_guard lock(mutex_);
    const Token t = next_++;
    subs_.emplace(t, std::move(s));
    return t;
}

void TelemetryHub::unsubscribe(Token t) {
    std::lock_guard lock(mutex_);
    subs_.erase(t);
}

void TelemetryHub::publish(const Batch& batch) {
    if (batch.empty()) {
        return;
    }
    std::vector<Subscriber> subs;
    {
        std::lock_guard lock(mutex_);
        published_ += batch.size();
        for (auto& [t, s] : subs_) {
            subs.push_back(s);
        }
    }
    for (auto& s : subs) {
        s(batch);
    }
}

uint64_t TelemetryHub::published() const {
    std::lock_guard lock(mutex_);
    return published_;
}

}  // namespace ns::station
