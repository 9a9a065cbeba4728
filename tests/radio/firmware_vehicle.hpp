#pragma once
// One firmware vehicle (null HAL, resting IMU) behind its nRF radio on the emulated air: the
// vehicle side of the ground clients' tests, as a simulated vehicle of `nanoswarm-sim serve` is.
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>

#include "firmware/crtp_router.hpp"
#include "firmware/vehicle.hpp"
#include "radio/air/nrf_radio_peer.hpp"

namespace ns::radio::testing {

struct FirmwareVehicle {
    FirmwareVehicle(const std::shared_ptr<EmulatedAir>& air, uint64_t address)
        : router(vehicle, routerConfig(address)) {
        peer = std::make_shared<NrfRadioPeer>(
            [this](const ns::crtp::Packet& p, const AirInfo& info) {
                std::lock_guard lock(m);
                inbox.emplace_back(p, info.broadcast_pipe);
            },
            kDownlink);
        PeerTuning t;
        t.channel = 80;
        t.address = address;
        air->addPeer(peer, t);
    }
    static ns::fw::RouterConfig routerConfig(uint64_t address) {
        ns::fw::RouterConfig c;
        c.radio_address = address;
        return c;
    }
    // One firmware millisecond.
    void tick() {
        std::deque<std::pair<ns::crtp::Packet, bool>> in;
        {
            std::lock_guard lock(m);
            in.swap(inbox);
        }
        for (const auto& [p, broadcast] : in) {
            router.handle(p, broadcast);
            if (!broadcast) {
                router.onLinkActivity();
            }
        }
        router.tick();
        ns::ImuSample imu;
        imu.accel_m_s2 = ns::Vec3(0.0f, 0.0f, ns::kGravity_m_s2);
        vehicle.tick(imu);
        ns::crtp::Packet p;
        while (peer->downlinkQueued() < kDownlink && router.popOutbound(p)) {
            peer->pushDownlink(p);
        }
    }
    static constexpr std::size_t kDownlink = 16;
    ns::fw::NullHal hal;
    ns::fw::Vehicle vehicle{hal};
    ns::fw::CrtpRouter router;
    std::shared_ptr<NrfRadioPeer> peer;
    std::mutex m;
    std::deque<std::pair<ns::crtp::Packet, bool>> inbox;
};

}  // namespace ns::radio::testing
