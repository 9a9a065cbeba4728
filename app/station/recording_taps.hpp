#pragma once
// The flight recorder's taps into the station engine: what a recorder needs beyond status(),
// events() and telemetry(). Every mocap frame as the source gave it (raw_mocap: before the frame
// alignment, every body, for a replay) and as it goes to the vehicles (mocap), both called on
// the mocap thread, and every parameter value a vehicle confirmed after a write (on the radio's
// thread). A recorder installs its handlers and removes them (nullptr) before it goes; set() is
// thread-safe, and a handler that is running when it is replaced finishes on its own copy.
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "app/station/mocap_source.hpp"

namespace ns::station {

class RecordingTaps {
public:
    struct Handlers {
        std::function<void(const MocapFrame&)> mocap;
        std::function<void(const MocapFrame&)> raw_mocap;
        std::function<void(const std::string& vehicle, const std::string& param, double value)>
            param;
    };

    void set(std::shared_ptr<const Handlers> handlers);
    void mocap(const MocapFrame& frame) const;
    void rawMocap(const MocapFrame& frame) const;
    void param(const std::string& vehicle, const std::string& param, double value) const;

private:
    std::shared_ptr<const Handlers> current() const;

    mutable std::mutex mutex_;
    std::shared_ptr<const Handlers> handlers_;
};

}  // namespace ns::station
