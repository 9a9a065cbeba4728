#include "app/sim/serve_vehicle.hpp"

#include <algorithm>

namespace ns::sim {

void VehicleInbox::post(const crtp::Packet& packet, Transport from, bool broadcast) {
    std::lock_guard lock(mutex_);
    if (items_.size() >= kCapacity) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    items_.push_back({packet, from, broadcast});
}

void VehicleInbox::take(std::vector<Item>& out) {
    out.clear();
    std::lock_guard lock(mutex_);
    out.assign(items_.begin(), items_.end());
    items_.clear();
}

void VehicleInbox::clear() {
    std::lock_guard lock(mutex_);
    items_.clear();
}

WorldParams serveWorldParams() {
    WorldParams p;
    p.link.latency_s = 0.0;
    p.link.loss = 0.0;
    return p;
}

SimVehicle::SimVehicle(const ServeVehicleConfig& config)
    : config_(config),
      world_(config.world, config.seed),
      battery_(config.battery, deriveSeed(config.seed, 200)) {
    world_.placeOnSurface(config.x_m, config.y_m, config.yaw_rad);
    boot();
}

void SimVehicle::boot() {
    hal_.router = nullptr;
    router_.reset();
    vehicle_ = std::make_unique<fw::Vehicle>(hal_, config_.flight);
    fw::RouterConfig rc;
    rc.radio_address = config_.radio_address;
    rc.device_type_name = "Crazyflie 2.1 (nanoswarm sim)";
    router_ = std::make_unique<fw::CrtpRouter>(*vehicle_, rc);
    hal_.router = router_.get();
    heard_radio_ = false;
    reply_transport_ = Transport::None;
    ++boots_;
}

void SimVehicle::reboot() {
    inbox_->clear();
    boot();
}

void SimVehicle::occlude(double duration_s) {
    occluded_from_s_ = world_.time_s();
    occluded_until_s_ = world_.time_s() + std::max(0.0, duration_s);
}

void SimVehicle::step() {
    constexpr double kTick_s = 0.001;
    if (inbox_->takeRebootRequest()) {
        reboot();  // the nRF's RESET (radio/air/nrf_radio_peer.hpp) power-cycled the STM32
    }
    ++ticks_;
    world_.setMotorThrusts(hal_.cmd);
    world_.advance(kTick_s);
    const ImuSample imu = world_.sampleImu();

    frames_.clear();
    while (auto f = world_.pollMocapStamped()) {
        f->tracked = f->capture_s < occluded_from_s_ || f->capture_s >= occluded_until_s_;
        frames_.push_back(*f);
        if (config_.onboard_pose && f->tracked) {
            router_->onExternalPose(f->pose);
        }
    }

    battery_.step(kTick_s, world_.truth().motor_thrust_N);
    fw::PowerSample power;
    power.vbat_V = static_cast<float>(battery_.measuredVoltage_V());
    power.current_A = static_cast<float>(battery_.measuredCurrent_A());
    router_->setPower(power);

    // Link activity as the nRF sees it (every unicast frame, polls included).
    const std::uint64_t activity = inbox_->radioActivity();
    if (activity != radio_seen_) {
        radio_seen_ = activity;
        last_radio_tick_ = ticks_;
        heard_radio_ = true;
        router_->onLinkActivity();
    }

    inbox_->take(batch_);
    for (const VehicleInbox::Item& in : batch_) {
        if (!in.broadcast) {
            reply_transport_ = in.from;
            if (in.from == Transport::Radio ||
                (in.from == Transport::Direct && config_.direct_is_radio)) {
                heard_radio_ = true;
                last_radio_tick_ = ticks_;
            }
        }
        router_->handle(in.packet, in.broadcast);
    }

    // Radio: connected while the dongle keeps talking (1 s, like the stock firmware); polls make
    // that continuous, so the high-level commander's link watchdog is meaningful there. UDP and
    // direct clients send nothing while idle: always connected, no link watchdog.
    if (reply_transport_ == Transport::Radio ||
        (reply_transport_ == Transport::Direct && config_.direct_is_radio)) {
        const bool connected =
            heard_radio_ && ticks_ - last_radio_tick_ <= config_.radio_timeout_ms;
        router_->setLinkConnected(connected);
        router_->setLinkWatchdog(true);
    } else {
        router_->setLinkConnected(true);
        router_->setLinkWatchdog(false);
    }
    router_->setRssi(35);

    router_->tick();
    vehicle_->tick(imu);
}

}  // namespace ns::sim
