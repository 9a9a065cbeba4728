#pragma once
// The station engine against `nanoswarm-sim serve`'s engine in lockstep: N simulated vehicles
// on an emulated air, one emulated Crazyradio on its virtual clock, the station's mocap input
// fed in-process with the simulator's NatNet frames (svc's encoder, the station's decoder), and
// everything advanced 1 ms at a time on one thread — deterministic and faster than real time.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "app/sim/serve_engine.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/station_engine.hpp"
#include "radio/emulated_dongle.hpp"

namespace rig {

using namespace std::chrono_literals;

// The roster entry of simulated vehicle i: cf<i+1> on its radio URI, its mocap id the address's
// low byte (what the simulator's NatNet stream uses).
inline ns::station::VehicleSpec vehicleSpecOf(const ns::sim::ServeEngine& serve, std::size_t i) {
    ns::station::VehicleSpec v;
    v.name = "cf" + std::to_string(i + 1);
    v.uri = serve.radioUri(i);
    v.mocap_id = static_cast<int32_t>(serve.radioAddress(i) & 0xFFu);
    return v;
}

struct TempDir {
    TempDir() {
        path = std::filesystem::temp_directory_path() /
               ("ns_station_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    static int& counter() {
        static int c = 0;
        return c;
    }
    std::filesystem::path path;
};

struct Options {
    int vehicles = 4;
    double spacing_m = 0.5;
    uint64_t seed = 1;
    ns::radio::EmulatedDongleConfig dongle = [] {
        ns::radio::EmulatedDongleConfig c;
        c.model = ns::radio::DongleModel::Crazyradio2;
        return c;
    }();
    std::function<void(ns::sim::ServeConfig&)> serve;
    std::function<void(ns::station::StationConfig&)> station;
    std::filesystem::path cache_dir;  // empty: a fresh temporary one
    int dongles = 1;                 // one per radio channel in use
    // Extra latency on the pose path (mocap -> station -> vehicle).
    std::chrono::nanoseconds mocap_delay{0};
};

class ServeRig {
public:
    explicit ServeRig(Options o = {}) : options_(std::move(o)) {
        ns::sim::ServeConfig sc;
        sc.vehicles = options_.vehicles;
        sc.udp_base_port = 0;       // radio only
        sc.natnet.enabled = false;  // frames come through the hook below, not sockets
        sc.spacing_m = options_.spacing_m;
        sc.seed = options_.seed;
        sc.air = air;
        if (options_.serve) {
            options_.serve(sc);
        }
        serve = std::make_unique<ns::sim::ServeEngine>(sc);
        dongle = std::make_shared<ns::radio::EmulatedDongle>(air, options_.dongle);

        ns::station::StationConfig c;
        for (std::size_t i = 0; i < serve->vehicleCount(); ++i) {
            ns::station::VehicleSpec v = vehicleSpecOf(*serve, i);
            const auto p = ns::sim::serveStartPosition(static_cast<int>(i), options_.vehicles,
                                                       options_.spacing_m);
            v.initial_position_m = p.cast<float>();
            c.roster.vehicles.push_back(v);
        }
        c.dongles = {dongle};
        for (int k = 1; k < options_.dongles; ++k) {
            ns::radio::EmulatedDongleConfig dc = options_.dongle;
            dc.serial = "EMULATED" + std::to_string(k);
            dc.seed = options_.dongle.seed + static_cast<uint64_t>(k);
            extra_dongles.push_back(std::make_shared<ns::radio::EmulatedDongle>(air, dc));
            c.dongles.push_back(extra_dongles.back());
        }
        c.radio_threads = false;
        c.toc_cache_dir = options_.cache_dir.empty() ? cache.path : options_.cache_dir;
        if (options_.station) {
            options_.station(c);
        }
        station = std::make_unique<ns::station::StationEngine>(c);
        ns::station::NatNetClientConfig nc;
        nc.send_connect = false;  // no sockets: datagrams are handed over below
        mocap = std::make_unique<ns::station::NatNetClient>(nc);
        station->attachMocap(*mocap);
        serve->onMocapFrame([this](const ns::sim::natnet::Frame& f) {
            auto bytes = ns::sim::natnet::encodeFrame(f);
            if (options_.mocap_delay <= std::chrono::nanoseconds{0}) {
                mocap->handleDatagram(bytes);
            } else {
                delayed_.push_back({next_ + options_.mocap_delay, std::move(bytes)});
            }
        });
    }

    std::chrono::nanoseconds now() const { return dongle->now(); }
    double seconds() const { return std::chrono::duration<double>(now()).count(); }

    // One millisecond: simulation, radio, and every 20 ms the station's tick (returns true then).
    bool step() {
        serve->step(1);
        next_ += 1ms;
        while (!delayed_.empty() && delayed_.front().first <= next_) {
            mocap->handleDatagram(delayed_.front().second);
            delayed_.pop_front();
        }
        station->radio()->runUntil(next_);
        if (next_ >= next_tick_) {
            station->tick();
            next_tick_ += std::chrono::nanoseconds(
                static_cast<int64_t>(1e9 / station->config().setpoint_rate_hz));
            if (after_tick) {
                after_tick();
            }
            return true;
        }
        return false;
    }
    // Steps until `done` (checked after every station tick) or `budget` of simulated time.
    bool runUntil(const std::function<bool()>& done, std::chrono::milliseconds budget) {
        const auto end = next_ + budget;
        while (next_ < end) {
            if (step() && done()) {
                return true;
            }
        }
        return done();
    }
    void run(std::chrono::milliseconds d) {
        runUntil([] { return false; }, d);
    }

    // Vehicle i hears nothing from the dongle (unicast and broadcast) and is not heard: its
    // radio link is gone, the others' stay.
    // With `loss` < 1 the link is only bad: that share of transfers is lost each way.
    void cutLink(std::size_t i, bool cut, double loss = 1.0) {
        for (const auto& l :
             air->listeners(serve->channel(i), ns::radio::DataRate::k2M, serve->radioAddress(i))) {
            if (l.broadcast_pipe) {
                continue;
            }
            ns::radio::PeerTuning t = l.tuning;
            t.uplink_loss = cut ? loss : 0.0;
            t.downlink_loss = cut ? loss : 0.0;
            air->retune(l.id, t);
        }
    }

    // Connect everybody and take off to `height_m`; false (with `why`) if that did not happen.
    bool connectAndTakeOff(float height_m, std::string* why = nullptr) {
        if (!station->connect().ok ||
            !runUntil([&] { return all([](auto& s) { return s.connect.ready(); }); }, 60s)) {
            if (why) {
                *why = "connect: " + describe();
            }
            return false;
        }
        // Mocap for everybody first.
        runUntil([&] { return all([](auto& s) { return s.has_pose && !s.mocap_lost; }); }, 2s);
        const auto r = station->takeoff({}, height_m);
        if (!r.ok) {
            if (why) {
                *why = r.message;
            }
            return false;
        }
        if (!runUntil(
                [&] {
                    return all([](auto& s) { return s.mode == ns::station::PilotMode::Hovering; });
                },
                15s)) {
            if (why) {
                *why = "take-off: " + describe();
            }
            return false;
        }
        return true;
    }

    std::string describe() const {
        std::string out;
        for (const auto& e : station->events()) {
            char buf[320];
            std::snprintf(buf, sizeof buf, "\n  [%.3f] %s: %s",
                          std::chrono::duration<double>(e.time).count(), e.vehicle.c_str(),
                          e.text.c_str());
            out += buf;
        }
        for (const auto& s : station->status()) {
            char buf[320];
            std::snprintf(buf, sizeof buf,
                          "\n  %s: %s, %s, link %s, fsm %d, wdt %d, pos (%.2f %.2f %.2f)%s",
                          s.name.c_str(), s.connect.describe().c_str(),
                          ns::station::toString(s.mode), ns::radio::toString(s.link),
                          s.flight_state ? static_cast<int>(*s.flight_state) : -1,
                          s.watchdog_state ? *s.watchdog_state : -1, s.position_m.x(),
                          s.position_m.y(), s.position_m.z(), s.mocap_lost ? " mocap lost" : "");
            out += buf;
        }
        return out;
    }

    std::vector<ns::station::VehicleStatus> status() const { return station->status(); }
    bool all(const std::function<bool(const ns::station::VehicleStatus&)>& pred) const {
        for (const auto& s : station->status()) {
            if (s.enabled && !pred(s)) {
                return false;
            }
        }
        return true;
    }

    Options options_;
    TempDir cache;
    std::shared_ptr<ns::radio::EmulatedAir> air = std::make_shared<ns::radio::EmulatedAir>();
    std::unique_ptr<ns::sim::ServeEngine> serve;
    std::shared_ptr<ns::radio::EmulatedDongle> dongle;
    std::vector<std::shared_ptr<ns::radio::EmulatedDongle>> extra_dongles;
    std::unique_ptr<ns::station::StationEngine> station;
    std::unique_ptr<ns::station::NatNetClient> mocap;
    std::function<void()> after_tick;

private:
    std::deque<std::pair<std::chrono::nanoseconds, std::vector<uint8_t>>> delayed_;
    std::chrono::nanoseconds next_{0};
    std::chrono::nanoseconds next_tick_{0};
};

}  // namespace rig
