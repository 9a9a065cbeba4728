#pragma once
// A vehicle on the emulated air for scheduler tests and the link benchmark: the Crazyflie's radio
// side (NrfRadioPeer: Safelink, ack payloads, broadcast pipe) in front of a recorder of what
// arrived (setpoints, own poses, e-stops, HL commands) and optionally the fake param/log services,
// answered after a configurable processing latency. Telemetry can be generated at a fixed rate.
#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/localization.hpp"
#include "core/crtp/log.hpp"
#include "core/crtp/packed_setpoint.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/crtp/supervisor.hpp"
#include "fake_vehicle.hpp"
#include "radio/air/emulated_air.hpp"
#include "radio/air/nrf_radio_peer.hpp"

namespace fake {

using Nanos = std::chrono::nanoseconds;

class RadioVehicle {
public:
    struct Pose {
        Nanos time;
        ns::crtp::PackedPose pose;
    };

    RadioVehicle(std::shared_ptr<ns::radio::EmulatedAir> air, uint64_t address,
                 uint8_t channel = 80, std::size_t downlink_capacity = 32)
        : air_(std::move(air)), address_(address) {
        peer_ = std::make_shared<ns::radio::NrfRadioPeer>(
            [this](const ns::crtp::Packet& p, const ns::radio::AirInfo& info) {
                onUplink(p, info);
            },
            downlink_capacity);
        ns::radio::PeerTuning t;
        t.channel = channel;
        t.address = address;
        id_ = air_->addPeer(peer_, t);
    }
    ~RadioVehicle() { powerOff(); }

    void powerOff() {
        if (on_) {
            air_->removePeer(id_);
            on_ = false;
        }
    }
    uint8_t mocapId() const { return static_cast<uint8_t>(address_ & 0xFF); }
    ns::radio::NrfRadioPeer& peer() { return *peer_; }

    // What arrived (all guarded by mutex()).
    std::mutex& mutex() const { return m_; }
    std::vector<Nanos> setpoint_times;
    std::vector<ns::crtp::Packet> setpoints;
    std::vector<ns::crtp::PackedSetpoint> packed_setpoints;  // own items of packed broadcasts
    std::vector<Pose> poses;                                // own id only
    std::vector<Nanos> estop_times;
    int estop_broadcast_supervisor = 0;
    int estop_broadcast_legacy = 0;
    int estop_unicast = 0;
    std::vector<std::pair<Nanos, ns::crtp::HlCommand>> hl_commands;
    uint64_t telemetry_sent = 0;
    uint64_t telemetry_dropped = 0;  // downlink queue full

    // Services answer after this delay (vehicle-side processing + queueing latency).
    Nanos service_latency{0};
    std::unique_ptr<FakeServices> services;

    // Call regularly with the dongle clock: delayed service replies, telemetry at `period`.
    void tick(Nanos now) {
        std::vector<ns::crtp::Packet> out;
        {
            std::lock_guard lock(m_);
            while (!pending_.empty() && pending_.front().first <= now) {
                if (services) {
                    for (const auto& r : services->handle(pending_.front().second)) {
                        out.push_back(r);
                    }
                }
                pending_.pop_front();
            }
            if (services) {
                for (const auto& d :
                     services->produce(static_cast<uint64_t>(now.count() / 1000000))) {
                    out.push_back(d);
                }
            }
            if (telemetry_period.count() > 0 && now >= next_telemetry_) {
                next_telemetry_ = now + telemetry_period;
                std::array<uint8_t, 24> values{};
                values[0] = static_cast<uint8_t>(telemetry_sent);
                out.push_back(*ns::crtp::encodeLogData(
                    0, static_cast<uint32_t>(now.count() / 1000000), values));
                ++telemetry_sent;
            }
        }
        for (const auto& p : out) {
            if (!peer_->pushDownlink(p)) {
                std::lock_guard lock(m_);
                ++telemetry_dropped;
            }
        }
    }
    Nanos telemetry_period{0};

    std::size_t setpointCount() const {
        std::lock_guard lock(m_);
        return setpoints.size();
    }
    std::size_t poseCount() const {
        std::lock_guard lock(m_);
        return poses.size();
    }

private:
    void onUplink(const ns::crtp::Packet& p, const ns::radio::AirInfo& info) {
        std::lock_guard lock(m_);
        using ns::crtp::Port;
        if (p.port() == Port::SetpointGeneric && info.broadcast_pipe) {
            // Packed setpoints: only our own item counts, as on the vehicle.
            if (const auto m = ns::crtp::decodePackedSetpoints(p)) {
                for (std::size_t i = 0; i < m->count; ++i) {
                    if (m->items[i].id == mocapId()) {
                        setpoint_times.push_back(info.time);
                        setpoints.push_back(p);
                        packed_setpoints.push_back(m->items[i]);
                    }
                }
            }
            return;
        }
        if (p.port() == Port::SetpointGeneric || p.port() == Port::Setpoint) {
            if (!info.broadcast_pipe) {
                setpoint_times.push_back(info.time);
                setpoints.push_back(p);
            }
            return;
        }
        if (p.port() == Port::Localization) {
            if (const auto poses_in = ns::crtp::decodePackedPoses(p)) {
                for (std::size_t i = 0; i < poses_in->count; ++i) {
                    if (poses_in->items[i].id == mocapId()) {
                        poses.push_back(Pose{info.time, poses_in->items[i]});
                    }
                }
            } else if (ns::crtp::decodePackedPositions(p)) {
                const auto pp = ns::crtp::decodePackedPositions(p);
                for (std::size_t i = 0; i < pp->count; ++i) {
                    if (pp->items[i].id == mocapId()) {
                        ns::crtp::PackedPose q;
                        q.id = pp->items[i].id;
                        q.x_m = pp->items[i].x_m;
                        q.y_m = pp->items[i].y_m;
                        q.z_m = pp->items[i].z_m;
                        poses.push_back(Pose{info.time, q});
                    }
                }
            } else if (ns::crtp::decodeLocEmergencyStop(p)) {
                estop_times.push_back(info.time);
                ++estop_broadcast_legacy;
            }
            return;
        }
        if (p.port() == Port::Supervisor && ns::crtp::decodeSupervisorEmergencyStop(p)) {
            estop_times.push_back(info.time);
            if (info.broadcast_pipe) {
                ++estop_broadcast_supervisor;
            } else {
                ++estop_unicast;
            }
            return;
        }
        if (p.port() == Port::SetpointHl) {
            if (const auto c = ns::crtp::hlCommandOf(p)) {
                hl_commands.emplace_back(info.time, *c);
            }
            return;
        }
        if (p.port() == Port::Param || p.port() == Port::Log) {
            pending_.emplace_back(info.time + service_latency, p);
        }
    }

    std::shared_ptr<ns::radio::EmulatedAir> air_;
    uint64_t address_;
    std::shared_ptr<ns::radio::NrfRadioPeer> peer_;
    ns::radio::EmulatedAir::PeerId id_ = 0;
    bool on_ = true;
    mutable std::mutex m_;
    std::deque<std::pair<Nanos, ns::crtp::Packet>> pending_;
    Nanos next_telemetry_{0};
};

}  // namespace fake
