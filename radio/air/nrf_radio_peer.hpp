#pragma once
// The Crazyflie's radio chip (nRF51 ESB receiver) as an EmulatedRadioPeer: Safelink sequence
// bits, the downlink queue that feeds ack payloads, empty acks, the broadcast pipe. It hands
// uplink CRTP packets to the vehicle and takes the vehicle's downlink CRTP packets; a simulated
// vehicle only has to plug its CRTP stack into the two ends. Behaviour follows
// crazyflie2-nrf-firmware src/esb.c as summarised in docs/crtp.md, docs/protocol.md
#include <deque>
#include <functional>
#include <mutex>

#include "core/crtp/packet.hpp"
#include "radio/air/emulated_air.hpp"

namespace ns::radio {

class NrfRadioPeer : public EmulatedRadioPeer {
public:
    // Called (on the dongle's thread) for each new uplink CRTP packet; nulls/side channels and
    // Safelink duplicates are filtered out.
    using UplinkHandler = std::function<void(const ns::crtp::Packet&, const AirInfo&)>;

    explicit NrfRadioPeer(UplinkHandler handler = {}, std::size_t downlink_capacity = 16);

    // The nRF51's own commands (crazyflie2-nrf-firmware, what cflib's utils/power_switch.py
    // sends): air packets FF FE <cmd> ..., port 15 channel 3 with any link bits, never handed to
    // the STM32. RESET_INIT (FF) arms the reset and answers FF FE FF + 6 address bytes; RESET
    // (F0) with one more byte, after RESET_INIT, restarts the platform: the nRF starts over
    // (Safelink off, queues empty) and `handler` boots the flight stack again (the byte is 1 for
    // the firmware, 0 for the bootloader, which a simulated vehicle does not have: it boots the
    // firmware either way). docs/protocol.md, "Reboot".
    using ResetHandler = std::function<void()>;
    void setResetHandler(ResetHandler handler);
    uint64_t resets() const;

    // Queue a packet for the host; false when the queue is full (the firmware then blocks/drops).
    bool pushDownlink(const ns::crtp::Packet& packet);
    std::size_t downlinkQueued() const;
    // Without a handler uplink packets are kept here.
    std::deque<ns::crtp::Packet> takeUplink();

    bool safelinkActive() const;
    uint64_t uplinkDelivered() const;   // CRTP packets handed to the vehicle (unicast)
    uint64_t uplinkDuplicates() const;  // dropped by Safelink
    uint64_t broadcastsDelivered() const;

    std::optional<AirPacket> onAirPacket(const AirPacket& packet, const AirInfo& info) override;

private:
    void deliver(const AirPacket& packet, const AirInfo& info);
    AirPacket nextAckLocked();
    // A bootloader command (FF FE ...): handled here; true if it restarts the platform.
    bool bootloaderCommandLocked(const AirPacket& packet, const AirInfo& info);
    void restartLocked();

    UplinkHandler handler_;
    std::size_t capacity_;
    mutable std::mutex mutex_;
    std::deque<ns::crtp::Packet> downlink_;
    std::deque<ns::crtp::Packet> uplink_;
    bool safelink_ = false;
    int curr_up_ = 1;
    int curr_down_ = 1;
    AirPacket last_sent_;
    bool last_sent_from_queue_ = false;
    uint64_t delivered_ = 0;
    uint64_t duplicates_ = 0;
    uint64_t broadcasts_ = 0;
    bool reset_armed_ = false;
    uint64_t resets_ = 0;
    ResetHandler reset_handler_;
};

}  // namespace ns::radio
