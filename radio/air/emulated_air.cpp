#include "radio/air/emulated_air.hpp"

namespace ns::radio {

EmulatedAir::PeerId EmulatedAir::addPeer(std::shared_ptr<EmulatedRadioPeer> peer,
                                         const PeerTuning& tuning) {
    std::lock_guard lock(mutex_);
    const PeerId id = next_++;
    peers_.emplace(id, Entry{std::move(peer), tuning});
    return id;
}

void EmulatedAir::removePeer(PeerId id) {
    std::lock_guard lock(mutex_);
    peers_.erase(id);
}

bool EmulatedAir::retune(PeerId id, const PeerTuning& tuning) {
    std::lock_guard lock(mutex_);
    const auto it = peers_.find(id);
    if (it == peers_.end()) {
        return false;
    }
    it->second.tuning = tuning;
    return true;
}

std::optional<PeerTuning> EmulatedAir::tuning(PeerId id) const {
    std::lock_guard lock(mutex_);
    const auto it = peers_.find(id);
    if (it == peers_.end()) {
        return std::nullopt;
    }
    return it->second.tuning;
}

std::size_t EmulatedAir::peerCount() const {
    std::lock_guard lock(mutex_);
    return peers_.size();
}

std::vector<EmulatedAir::Listener> EmulatedAir::listeners(uint8_t channel, DataRate rate,
                                                          uint64_t address) const {
    std::vector<Listener> out;
    const uint64_t a = address & kAddressMask;
    std::lock_guard lock(mutex_);
    for (const auto& [id, e] : peers_) {
        if (e.tuning.channel != channel || e.tuning.data_rate != rate) {
            continue;
        }
        if ((e.tuning.address & kAddressMask) == a) {
            out.push_back({id, e.peer, e.tuning, false});
        } else if (a == kBroadcastAddress && e.tuning.listen_broadcast) {
            out.push_back({id, e.peer, e.tuning, true});
        }
    }
    return out;
}

}  // namespace ns::radio
