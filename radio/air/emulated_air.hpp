#pragma once
// The emulated 2.4 GHz medium: emulated radio peers (vehicles) listen on (channel, data rate,
// address), emulated dongles transmit into it. A peer hears a packet when channel and rate match
// and the address is its own (pipe 0, acked) or the broadcast address 0xFFE7E7E7E7 (pipe 1, never
// acked), like the Crazyflie's nRF51 (docs/crtp.md, docs/protocol.md).
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "radio/air/radio_types.hpp"

namespace ns::radio {

struct AirInfo {
    uint8_t channel = 0;
    DataRate data_rate = DataRate::k2M;
    uint64_t address = 0;
    bool broadcast_pipe = false;       // arrived on the broadcast pipe: never acked
    bool ack_requested = true;         // the transmitter waits for an ack
    unsigned attempt = 0;              // 0 = first transmission, n = n-th ESB retransmission
    std::chrono::nanoseconds time{0};  // transmitting dongle's clock at the end of the frame
};

class EmulatedRadioPeer {
public:
    virtual ~EmulatedRadioPeer() = default;
    // Called for every packet that reaches this peer, retransmissions included (the Crazyflie's
    // nRF firmware has no ESB duplicate filter; Safelink is what removes duplicates). Return the
    // ack payload (possibly empty) to acknowledge, nullopt to stay silent. The return value is
    // ignored for broadcast-pipe packets. Called on the transmitting dongle's thread with that
    // dongle locked: do not call back into the dongle from here.
    virtual std::optional<AirPacket> onAirPacket(const AirPacket& packet, const AirInfo& info) = 0;
};

struct PeerTuning {
    uint8_t channel = 80;  // Crazyflie defaults (docs/crtp.md, docs/protocol.md)
    DataRate data_rate = DataRate::k2M;
    uint64_t address = kDefaultAddress;
    bool listen_broadcast = true;
    // Extra per-peer loss on top of the dongle's (distance, a failing vehicle, ...).
    double uplink_loss = 0.0;    // probability a host->peer frame is not received
    double downlink_loss = 0.0;  // probability a peer->host ack is not received
};

class EmulatedAir {
public:
    using PeerId = uint64_t;

    PeerId addPeer(std::shared_ptr<EmulatedRadioPeer> peer, const PeerTuning& tuning);
    void removePeer(PeerId id);
    // The vehicle changed channel/address (e.g. through a param) or its link got worse.
    bool retune(PeerId id, const PeerTuning& tuning);
    std::optional<PeerTuning> tuning(PeerId id) const;
    std::size_t peerCount() const;

    struct Listener {
        PeerId id = 0;
        std::shared_ptr<EmulatedRadioPeer> peer;
        PeerTuning tuning;
        bool broadcast_pipe = false;
    };
    // Snapshot, so peers can be added/removed while a dongle iterates.
    std::vector<Listener> listeners(uint8_t channel, DataRate rate, uint64_t address) const;

private:
    struct Entry {
        std::shared_ptr<EmulatedRadioPeer> peer;
        PeerTuning tuning;
    };
    mutable std::mutex mutex_;
    std::map<PeerId, Entry> peers_;
    PeerId next_ = 1;
};

}  // namespace ns::radio
