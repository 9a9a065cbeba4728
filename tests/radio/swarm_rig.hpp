#pragma once
// N emulated vehicles on one channel, one emulated dongle, one SwarmScheduler, driven in 1 ms
// slices of virtual time.
#include <functional>
#include <memory>
#include <vector>

#include "radio/emulated_dongle.hpp"
#include "radio/swarm_scheduler.hpp"
#include "radio_vehicle.hpp"

namespace fake {

inline uint64_t vehicleAddress(int i) {
    return 0xE7E7E7E700ull + static_cast<uint64_t>(i + 1);
}

inline std::string vehicleUri(int i, int channel = 80) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "radio://0/%d/2M/E7E7E7E7%02X", channel, i + 1);
    return buf;
}

struct SwarmRig {
    explicit SwarmRig(int n, ns::radio::EmulatedDongleConfig dc = crazyradio2(),
                      ns::radio::SwarmSchedulerConfig sc = {}) {
        dongle = std::make_unique<ns::radio::EmulatedDongle>(air, dc);
        scheduler = std::make_unique<ns::radio::SwarmScheduler>(*dongle, sc);
        for (int i = 0; i < n; ++i) {
            vehicles.push_back(std::make_unique<RadioVehicle>(air, vehicleAddress(i)));
            scheduler->addVehicle(vehicleUri(i));
        }
    }
    static ns::radio::EmulatedDongleConfig crazyradio2() {
        ns::radio::EmulatedDongleConfig c;
        c.model = ns::radio::DongleModel::Crazyradio2;
        return c;
    }
    static ns::radio::EmulatedDongleConfig crazyradioPA() {
        ns::radio::EmulatedDongleConfig c;
        c.model = ns::radio::DongleModel::CrazyradioPA;
        return c;
    }

    Nanos now() const { return dongle->now(); }

    // `each_ms(ms_index)` runs at the start of every 1 ms slice.
    void run(std::chrono::milliseconds duration, const std::function<void(int64_t)>& each_ms = {}) {
        // Slices on an absolute grid, so the overshoot of the last transfer in a slice does not
        // accumulate.
        const int64_t slices = duration.count();
        if (next_slice_ < now()) {
            next_slice_ = now();
        }
        for (int64_t k = 0; k < slices; ++k) {
            if (each_ms) {
                each_ms(ms_);
            }
            ++ms_;
            next_slice_ += std::chrono::milliseconds(1);
            scheduler->runUntil(next_slice_);
            for (auto& v : vehicles) {
                v->tick(now());
            }
            if (after_slice) {
                after_slice();
            }
        }
    }
    std::function<void()> after_slice;

    // Mocap frame with every vehicle at a position that encodes its index and the frame.
    void submitFrame(int64_t frame) {
        std::vector<ns::radio::MocapPose> f;
        for (std::size_t i = 0; i < vehicles.size(); ++i) {
            ns::radio::MocapPose p;
            p.id = vehicles[i]->mocapId();
            p.x_m = 0.1f * static_cast<float>(i);
            p.y_m = 0.001f * static_cast<float>(frame % 1000);
            p.z_m = 1.0f;
            f.push_back(p);
        }
        scheduler->submitPoses(f);
    }
    void submitSetpoints() {
        for (std::size_t i = 0; i < vehicles.size(); ++i) {
            ns::crtp::PositionSetpoint sp{0.1f * static_cast<float>(i), 0.0f, 1.0f, 0.0f};
            scheduler->submitSetpoint(i, ns::crtp::encodePositionSetpoint(sp));
        }
    }
    // 100 Hz poses + 50 Hz setpoints.
    std::function<void(int64_t)> standardLoad() {
        return [this](int64_t ms) {
            if (ms % 10 == 0) {
                submitFrame(ms / 10);
            }
            if (ms % 20 == 0) {
                submitSetpoints();
            }
        };
    }

    std::shared_ptr<ns::radio::EmulatedAir> air = std::make_shared<ns::radio::EmulatedAir>();
    std::unique_ptr<ns::radio::EmulatedDongle> dongle;
    std::unique_ptr<ns::radio::SwarmScheduler> scheduler;
    std::vector<std::unique_ptr<RadioVehicle>> vehicles;
    int64_t ms_ = 0;
    Nanos next_slice_{0};
};

}  // namespace fake
