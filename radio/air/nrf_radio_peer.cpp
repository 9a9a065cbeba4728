#include "radio/air/nrf_radio_peer.hpp"

#include <algorithm>

namespace ns::radio {

NrfRadioPeer::NrfRadioPeer(UplinkHandler handler, std::size_t downlink_capacity)
    : handler_(std::move(handler)), capacity_(downlink_capacity) {
    last_sent_.bytes[0] = 0xF3;
    last_sent_.size = 1;
}

bool NrfRadioPeer::pushDownlink(const ns::crtp::Packet& packet) {
    if (!packet.sizeValid()) {
        return false;
    }
    std::lock_guard lock(mutex_);
    if (downlink_.size() >= capacity_) {
        return false;
    }
    downlink_.push_back(packet);
    return true;
}

std::size_t NrfRadioPeer::downlinkQueued() const {
    std::lock_guard lock(mutex_);
    return downlink_.size();
}

std::deque<ns::crtp::Packet> NrfRadioPeer::takeUplink() {
    std::lock_guard lock(mutex_);
    std::deque<ns::crtp::Packet> out;
    out.swap(uplink_);
    return out;
}

bool NrfRadioPeer::safelinkActive() const {
    std::lock_guard lock(mutex_);
    return safelink_;
}
uint64_t NrfRadioPeer::uplinkDelivered() const {
    std::lock_guard lock(mutex_);
    return delivered_;
}
uint64_t NrfRadioPeer::uplinkDuplicates() const {
    std::lock_guard lock(mutex_);
    return duplicates_;
}
uint64_t NrfRadioPeer::broadcastsDelivered() const {
    std::lock_guard lock(mutex_);
    return broadcasts_;
}

void NrfRadioPeer::deliver(const AirPacket& packet, const AirInfo& info) {
    // Nulls and nRF-local side channels (FF 03 .., FF FE .., P2P FF 8x) never reach the CRTP
    // stack of the STM32.
    if (packet.empty() || packet.isNull()) {
        return;
    }
    const auto crtp = packet.toCrtp();
    if (!crtp) {
        return;
    }
    {
        std::lock_guard lock(mutex_);
        if (info.broadcast_pipe) {
            ++broadcasts_;
        } else {
            ++delivered_;
        }
        if (!handler_) {
            uplink_.push_back(*crtp);
            return;
        }
    }
    handler_(*crtp, info);
}

void NrfRadioPeer::setResetHandler(ResetHandler handler) {
    std::lock_guard lock(mutex_);
    reset_handler_ = std::move(handler);
}

uint64_t NrfRadioPeer::resets() const {
    std::lock_guard lock(mutex_);
    return resets_;
}

namespace {
// crazyflie2-nrf-firmware's bootloader command bytes (cflib/utils/power_switch.py names them).
constexpr uint8_t kBootloaderTarget = 0xFE;  // the nRF51
constexpr uint8_t kCmdResetInit = 0xFF;
constexpr uint8_t kCmdReset = 0xF0;
}  // namespace

bool NrfRadioPeer::bootloaderCommandLocked(const AirPacket& packet, const AirInfo& info) {
    if (packet.bytes[2] == kCmdResetInit) {
        reset_armed_ = true;
        // The answer carries the chip's 6-byte device address; ours is the radio address.
        ns::crtp::Packet reply;
        reply.header = 0xFF;
        reply.data[0] = kBootloaderTarget;
        reply.data[1] = kCmdResetInit;
        const auto a = addressBytes(info.address);
        std::copy(a.begin(), a.end(), reply.data.begin() + 2);
        reply.size = 8;
        if (downlink_.size() < capacity_) {
            downlink_.push_back(reply);
        }
        return false;
    }
    // RESET is exactly FF FE F0 <mode>, and only after RESET_INIT (a stray F0 does nothing).
    return packet.bytes[2] == kCmdReset && packet.size == 4 && reset_armed_;
}

void NrfRadioPeer::restartLocked() {
    safelink_ = false;
    curr_up_ = 1;
    curr_down_ = 1;
    downlink_.clear();
    uplink_.clear();
    last_sent_ = AirPacket{};
    last_sent_.bytes[0] = 0xF3;
    last_sent_.size = 1;
    last_sent_from_queue_ = false;
    reset_armed_ = false;
    ++resets_;
}

AirPacket NrfRadioPeer::nextAckLocked() {
    if (last_sent_from_queue_ && !downlink_.empty()) {
        downlink_.pop_front();  // the host showed it received it
    }
    last_sent_from_queue_ = false;
    AirPacket a;
    if (!downlink_.empty()) {
        a = AirPacket::fromCrtp(downlink_.front());
        if (safelink_) {
            a.bytes[0] = static_cast<uint8_t>((a.bytes[0] & 0xF3) | curr_down_ << 2);
        }
        last_sent_from_queue_ = true;
    } else {
        a.bytes[0] = static_cast<uint8_t>(0xF3 | curr_down_ << 2);  // empty ack
        a.size = 1;
    }
    last_sent_ = a;
    return a;
}

std::optional<AirPacket> NrfRadioPeer::onAirPacket(const AirPacket& packet, const AirInfo& info) {
    if (info.broadcast_pipe) {
        deliver(packet, info);  // Safelink bits are ignored on the broadcast pipe
        return std::nullopt;
    }
    bool is_new = true;
    AirPacket ack;
    {
        std::lock_guard lock(mutex_);
        if (packet.size == 3 && ns::crtp::isNullHeader(packet.bytes[0]) &&
            packet.bytes[1] == 0x05) {
            safelink_ = packet.bytes[2] != 0;
            curr_up_ = 1;
            curr_down_ = 1;
            last_sent_ = packet;  // echo as ack payload
            last_sent_from_queue_ = false;
            return packet;
        }
        if (packet.empty()) {
            return nextAckLocked();
        }
        const uint8_t h = packet.bytes[0];
        if (safelink_ && ((h & 0x08) != 0) == (curr_up_ != 0)) {
            is_new = false;
            ++duplicates_;
        } else {
            curr_up_ = 1 - curr_up_;
        }
        if (!safelink_ || ((h & 0x04) != 0) != (curr_down_ != 0)) {
            curr_down_ = 1 - curr_down_;
            ack = nextAckLocked();
        } else {
            ack = last_sent_;  // the host missed our last ack: send it again
        }
    }
    if (!is_new) {
        return ack;
    }
    if (packet.size >= 3 && packet.isNull() && packet.bytes[1] == kBootloaderTarget) {
        ResetHandler restart;
        {
            std::lock_guard lock(mutex_);
            if (bootloaderCommandLocked(packet, info)) {
                restartLocked();
                restart = reset_handler_;
            }
        }
        if (restart) {
            restart();
        }
        return ack;
    }
    deliver(packet, info);
    return ack;
}

}  // namespace ns::radio
