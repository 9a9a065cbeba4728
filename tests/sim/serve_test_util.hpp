#pragma once
// Lockstep rigs around the serve engine: vehicles stepped on the test's thread, packets injected
// directly (the Direct transport), poses either fed onboard or forwarded by the test as
// packed-pose broadcasts (so the test can cut them, as a lost link would).
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "app/sim/serve_engine.hpp"
#include "core/crtp/crtp.hpp"

namespace ns::sim::test {

inline ServeConfig lockstepConfig(int vehicles, bool onboard_pose) {
    ServeConfig c;
    c.vehicles = vehicles;
    c.udp_base_port = 0;
    c.radio = false;
    c.natnet.enabled = false;
    c.onboard_pose = onboard_pose;
    c.seed = 11;
    return c;
}

struct Rig {
    explicit Rig(ServeConfig c) : engine(std::move(c)) {}

    // Per-tick options.
    bool forward_poses = false;  // the test plays the ground station's mocap broadcast
    bool polls = false;          // a unicast null packet to every vehicle every 10 ms (radio idle)
    std::function<void(double t)> each_tick;

    void run(double seconds) {
        const int n = static_cast<int>(seconds * 1000.0 + 0.5);
        for (int k = 0; k < n; ++k) {
            engine.step(1);
            const double t = engine.time_s();
            if (forward_poses) {
                forwardPoses();
            }
            if (polls && static_cast<long>(t * 1000.0 + 0.5) % 10 == 0) {
                for (std::size_t i = 0; i < engine.vehicleCount(); ++i) {
                    engine.post(i, crtp::makePollPacket());
                }
            }
            if (each_tick) {
                each_tick(t);
            }
        }
    }
    void forwardPoses() {
        for (std::size_t i = 0; i < engine.vehicleCount(); ++i) {
            std::vector<StampedPose> frames;
            engine.withVehicle(i, [&](SimVehicle& v) { frames = v.mocapFrames(); });
            for (const StampedPose& f : frames) {
                crtp::PackedPose item;
                item.id = static_cast<std::uint8_t>(engine.radioAddress(i) & 0xFF);
                item.x_m = f.pose.position_m.x();
                item.y_m = f.pose.position_m.y();
                item.z_m = f.pose.position_m.z();
                item.q = crtp::fromQuat(f.pose.attitude_mv);
                const auto p = crtp::encodePackedPoses(std::span<const crtp::PackedPose>(&item, 1));
                for (std::size_t j = 0; j < engine.vehicleCount(); ++j) {
                    engine.post(j, *p, true);  // a broadcast: every vehicle hears it
                }
            }
        }
    }
    void broadcast(const crtp::Packet& p) {
        for (std::size_t i = 0; i < engine.vehicleCount(); ++i) {
            engine.post(i, p, true);
        }
    }
    // Runs until `pred` holds or `timeout` passes; returns the simulated time it took (or < 0).
    double until(const std::function<bool()>& pred, double timeout) {
        const double t0 = engine.time_s();
        while (engine.time_s() - t0 < timeout) {
            run(0.001);
            if (pred()) {
                return engine.time_s() - t0;
            }
        }
        return -1.0;
    }
    template <class F>
    auto with(std::size_t i, F&& f) {
        using R = decltype(f(std::declval<SimVehicle&>()));
        if constexpr (std::is_void_v<R>) {
            engine.withVehicle(i, [&](SimVehicle& v) { f(v); });
        } else {
            R out{};
            engine.withVehicle(i, [&](SimVehicle& v) { out = f(v); });
            return out;
        }
    }
    std::vector<crtp::Packet> replies(std::size_t i, crtp::Port port) {
        std::vector<crtp::Packet> got;
        for (const crtp::Packet& p : engine.takeDirect(i)) {
            if (p.port() == port) {
                got.push_back(p);
            }
        }
        return got;
    }

    ServeEngine engine;
};

}  // namespace ns::sim::test
