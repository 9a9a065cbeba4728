#pragma once
// Telemetry fan-out: every log sample of every vehicle as (vehicle, variable, vehicle time,
// value), with the vehicle's clock (ms since its boot) mapped onto the station clock once per
// link, so plots, the recorder and calibration procedures all see one time axis.
//
// The map is an offset, station = vehicle + offset. While a link is young (the first `settle`
// of samples) each log packet proposes arrival − vehicle time and the smallest proposal wins —
// the packet that waited least in queues; after that the offset is frozen, so a later radio
// hiccup cannot bend the time axis. A new link (reconnect, reboot) starts a new map.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "app/station/mocap_source.hpp"

namespace ns::station {

struct TelemetrySample {
    std::size_t vehicle = 0;  // index in the station's vehicle list
    std::string variable;     // "group.name"
    uint64_t vehicle_time_ms = 0;
    double station_time_s = 0.0;
    double value = 0.0;
};

class VehicleClockMap {
public:
    explicit VehicleClockMap(Nanos settle = std::chrono::seconds(2)) : settle_(settle) {}
    void reset();
    // Station time (s) of a vehicle timestamp that arrived at `arrived`.
    double toStation_s(uint64_t vehicle_ms, Nanos arrived);
    bool valid() const { return valid_; }
    bool settled() const { return settled_; }
    double offset_s() const { return offset_s_; }

private:
    Nanos settle_;
    bool valid_ = false;
    bool settled_ = false;
    Nanos first_{0};
    double offset_s_ = 0.0;
};

class TelemetryHub {
public:
    using Batch = std::vector<TelemetrySample>;
    using Subscriber = std::function<void(const Batch&)>;
    using Token = uint64_t;

    // Subscribers are called on the publishing thread (the station's), in subscription order.
    Token subscribe(Subscriber s);
    void unsubscribe(Token t);
    void publish(const Batch& batch);
    uint64_t published() const;

private:
    mutable std::mutex mutex_;
    std::map<Token, Subscriber> subs_;
    Token next_ = 1;
    uint64_t published_ = 0;
};

}  // namespace ns::station
