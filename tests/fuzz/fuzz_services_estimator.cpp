// The firmware's stateful services with the estimator: one simulated Crazyflie (SimVehicle:
// world, Vehicle, fw::CrtpRouter and every port service) driven by a script of uplink packets.
// Issue 17, item 1's property, checked after every 1 kHz tick:
//   - the position estimate is finite and (with a 1 m allowance for the filter) inside the
//     flight volume, and
//   - the supervisor never reports can-fly while the estimate is not valid.
// The script, byte by byte:
//   0x00..0x3F  a raw CRTP packet of (byte & 0x1F) bytes ([header][payload]) follows
//   0x40..0x7F  good poses: the world's true position at 100 Hz for ((byte & 0x3F) + 1) * 10 ticks
//   0x80..0x9F  an external position of three floats taken from the next 12 bytes (any values)
//   0xA0..0xBF  a high-level take-off to the float in the next 4 bytes, in 2 s
//   0xC0..0xFF  run ((byte & 0x3F) + 1) ticks
// At most 4 s of simulated time per input. The checks use the Vehicle's estimateValid() and
// insideVolume() when the firmware has them (the plausibility checks of item 1), and finiteness
// alone otherwise.
#include <cmath>
#include <cstring>

#include "app/sim/serve_vehicle.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/localization.hpp"
#include "fuzz_common.hpp"

namespace {

using ns::crtp::fuzz::require;

template <class V>
bool estimateValid(const V& v) {
    if constexpr (requires { v.estimateValid(); }) {
        return v.estimateValid();
    } else {
        return v.positionEstimate().allFinite();
    }
}

template <class V>
bool nearVolume(const V& v, const ns::Vec3& p) {
    if constexpr (requires { v.insideVolume(p, 1.0f); }) {
        return v.insideVolume(p, 1.0f);
    } else {
        return true;
    }
}

class Script {
public:
    Script(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool more() const { return at_ < size_ && ticks_ < kMaxTicks; }
    uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    float number() {
        uint8_t b[4] = {byte(), byte(), byte(), byte()};
        float f;
        std::memcpy(&f, b, sizeof f);
        return f;
    }
    void tick(ns::sim::SimVehicle& sim) {
        sim.step();
        ++ticks_;
        const ns::fw::Vehicle& v = sim.vehicle();
        const ns::Vec3 p = v.positionEstimate();
        require(p.allFinite());
        require(nearVolume(v, p));
        if (!estimateValid(v)) {
            require(!sim.router().supervisor().canFly());
        }
        ns::crtp::Packet out;
        while (sim.popOutbound(out)) {
        }
    }

private:
    static constexpr int kMaxTicks = 4000;
    const uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
    int ticks_ = 0;
};

void post(ns::sim::SimVehicle& sim, const ns::crtp::Packet& p) {
    sim.post(p, ns::sim::Transport::Direct);
}

void goodPoses(Script& s, ns::sim::SimVehicle& sim, int ticks) {
    for (int i = 0; i < ticks && s.more(); ++i) {
        if (i % 10 == 0) {
            const ns::sim::Vec3d t = sim.world().truth().position_m;
            post(sim,
                 ns::crtp::encodeExtPosition({static_cast<float>(t.x()), static_cast<float>(t.y()),
                                              static_cast<float>(t.z())}));
        }
        s.tick(sim);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    ns::sim::ServeVehicleConfig config;
    config.world = ns::sim::serveWorldParams();
    config.direct_is_radio = true;
    ns::sim::SimVehicle sim(config);
    Script s(data, size);
    while (s.more()) {
        const uint8_t op = s.byte();
        if (op < 0x40) {
            uint8_t wire[32];
            const std::size_t n = op & 0x1Fu;
            for (std::size_t i = 0; i < n; ++i) {
                wire[i] = s.byte();
            }
            if (const auto p = ns::crtp::packetFromBytes(std::span<const uint8_t>(wire, n))) {
                post(sim, *p);
            }
            s.tick(sim);
        } else if (op < 0x80) {
            goodPoses(s, sim, ((op & 0x3F) + 1) * 10);
        } else if (op < 0xA0) {
            ns::crtp::ExtPosition m;
            m.x_m = s.number();
            m.y_m = s.number();
            m.z_m = s.number();
            post(sim, ns::crtp::encodeExtPosition(m));
            s.tick(sim);
        } else if (op < 0xC0) {
            post(sim, ns::crtp::encodeHlTakeoff({0, s.number(), 2.0f}));
            s.tick(sim);
        } else {
            for (int i = 0; i <= (op & 0x3F) && s.more(); ++i) {
                s.tick(sim);
            }
        }
    }
    return 0;
}
