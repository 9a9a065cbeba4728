#pragma once
// One simulated Crazyflie of `nanoswarm-sim serve`: the world (physics, IMU, mocap), the flight
// stack (Vehicle) and its CRTP stack (CrtpRouter), a battery, and a thread-safe inbox that the
// transports (emulated radio, UDP, direct injection) fill. step() runs one 1 kHz tick in
// lockstep: motors → world → IMU and mocap → uplink packets → CRTP tick → flight-stack tick.
#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "app/sim/serve_battery.hpp"
#include "app/sim/world.hpp"
#include "firmware/crtp_router.hpp"
#include "firmware/vehicle.hpp"

namespace ns::sim {

enum class Transport : std::uint8_t { None, Radio, Udp, Direct };

struct ServeVehicleConfig {
    int index = 0;
    std::uint64_t radio_address = 0xE7E7E7E701ull;
    WorldParams world{};
    fw::FlightParams flight = fw::defaultFlightParams();
    std::uint64_t seed = 1;
    double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;  // where it starts, on the ground
    // Feed the world's mocap straight into the estimator (as an onboard positioning system
    // would), instead of relying on the ground station to forward poses over the link.
    bool onboard_pose = false;
    BatteryParams battery{};
    // The stock firmware resets logging when the radio was silent this long.
    std::uint32_t radio_timeout_ms = 1000;
    // Treat directly injected packets like radio traffic (continuous: link watchdog and link
    // timeout apply). Lockstep tests use this to stand in for a polling radio client.
    bool direct_is_radio = false;
};

// Where the transports leave uplink packets for one vehicle. Shared (not owned by the vehicle
// alone) so a radio peer still registered on the air can never post into a destroyed vehicle.
class VehicleInbox {
public:
    static constexpr std::size_t kCapacity = 1024;  // a flooding client must not eat memory

    struct Item {
        crtp::Packet packet;
        Transport from = Transport::None;
        bool broadcast = false;
    };
    void post(const crtp::Packet& packet, Transport from, bool broadcast);
    void take(std::vector<Item>& out);
    void clear();
    void noteRadioActivity() { activity_.fetch_add(1, std::memory_order_relaxed); }
    std::uint64_t radioActivity() const { return activity_.load(std::memory_order_relaxed); }
    std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
    // The nRF restarted the platform (its RESET command): the next step() boots the flight stack.
    void requestReboot() { reboot_.store(true, std::memory_order_relaxed); }
    bool takeRebootRequest() { return reboot_.exchange(false, std::memory_order_relaxed); }

private:
    std::mutex mutex_;
    std::deque<Item> items_;
    std::atomic<std::uint64_t> activity_{0};
    std::atomic<std::uint64_t> dropped_{0};
    std::atomic<bool> reboot_{false};
};

// The world parameters `serve` uses by default: the real link (emulated radio or UDP) carries
// the loss and latency, so the world's own link model is off.
WorldParams serveWorldParams();

class SimVehicle {
public:
    explicit SimVehicle(const ServeVehicleConfig& config);
    SimVehicle(const SimVehicle&) = delete;
    SimVehicle& operator=(const SimVehicle&) = delete;

    // --- any thread ---
    void post(const crtp::Packet& packet, Transport from, bool broadcast = false) {
        inbox_->post(packet, from, broadcast);
    }
    const std::shared_ptr<VehicleInbox>& inbox() const { return inbox_; }

    // --- the simulation thread ---
    void step();
    // Mocap frames captured (and arrived at the station side) during the last step().
    const std::vector<StampedPose>& mocapFrames() const { return frames_; }
    // The transport the vehicle answers on: the one of the latest unicast uplink packet.
    Transport replyTransport() const { return reply_transport_; }
    bool popOutbound(crtp::Packet& out) { return router_->popOutbound(out); }
    const crtp::Packet* peekOutbound() { return router_->outbox().front(); }
    // A fresh boot of the flight stack (the world keeps its state): every service starts over,
    // an e-stop lock is gone, the tables (and so the TOCs) are the same.
    void reboot();
    std::uint64_t boots() const { return boots_; }
    // The cameras lose the body for `duration_s` from now (a hand in the way, a marker knocked
    // off): its frames say "not tracked", and an onboard-pose vehicle gets no pose meanwhile.
    void occlude(double duration_s);

    World& world() { return world_; }
    const World& world() const { return world_; }
    fw::Vehicle& vehicle() { return *vehicle_; }
    const fw::Vehicle& vehicle() const { return *vehicle_; }
    fw::CrtpRouter& router() { return *router_; }
    BatteryModel& battery() { return battery_; }
    const ServeVehicleConfig& config() const { return config_; }
    std::uint64_t ticks() const { return ticks_; }

private:
    class Hal final : public fw::Hal {
    public:
        void setMotorThrusts(const std::array<float, 4>& thrust_N) override { cmd = thrust_N; }
        void onEvent(fw::VehicleEvent e) override {
            if (router != nullptr) {
                router->onVehicleEvent(e);
            }
        }
        std::array<float, 4> cmd{};
        fw::CrtpRouter* router = nullptr;
    };
    void boot();

    ServeVehicleConfig config_;
    World world_;
    Hal hal_;
    BatteryModel battery_;
    std::unique_ptr<fw::Vehicle> vehicle_;
    std::unique_ptr<fw::CrtpRouter> router_;

    std::shared_ptr<VehicleInbox> inbox_ = std::make_shared<VehicleInbox>();
    std::vector<VehicleInbox::Item> batch_;
    std::uint64_t radio_seen_ = 0;
    std::uint64_t last_radio_tick_ = 0;
    bool heard_radio_ = false;
    Transport reply_transport_ = Transport::None;
    std::vector<StampedPose> frames_;
    double occluded_from_s_ = 0.0, occluded_until_s_ = 0.0;  // world time, capture times
    std::uint64_t ticks_ = 0;
    std::uint64_t boots_ = 0;
};

}  // namespace ns::sim
