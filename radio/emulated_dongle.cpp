#include "radio/emulated_dongle.hpp"

#include <algorithm>
#include <thread>

namespace ns::radio {

using airtime::Nanos;

EmulatedDongle::EmulatedDongle(std::shared_ptr<EmulatedAir> air, EmulatedDongleConfig config)
    : air_(std::move(air)),
      config_(std::move(config)),
      usb_(config_.usb.value_or(config_.model == DongleModel::Crazyradio2
                                    ? UsbTiming::crazyradio2()
                                    : UsbTiming::crazyradioPA())),
      rng_(config_.seed),
      wallStart_(Clock::now()) {
    std::lock_guard lock(mutex_);
    initialiseLocked();
}

void EmulatedDongle::setUnplugged(bool unplugged) {
    std::lock_guard lock(mutex_);
    if (unplugged_ && !unplugged) {
        // A replugged dongle powers up in its defaults.
        radio_ = Radio{};
        invalidateCacheLocked();
    }
    unplugged_ = unplugged;
}

void EmulatedDongle::setLoss(double uplink, double downlink) {
    std::lock_guard lock(mutex_);
    config_.uplinkLoss = uplink;
    config_.downlinkLoss = downlink;
}

void EmulatedDongle::advance(Nanos dt) {
    std::lock_guard lock(mutex_);
    if (dt > Nanos{0}) {
        clock_ += dt;
    }
}

void EmulatedDongle::advanceTo(Nanos t) {
    std::lock_guard lock(mutex_);
    clock_ = std::max(clock_, t);
}

Nanos EmulatedDongle::now() const {
    std::lock_guard lock(mutex_);
    if (config_.realTime) {
        return std::max(clock_, std::chrono::duration_cast<Nanos>(Clock::now() - wallStart_));
    }
    return clock_;
}

EmulatedDongleStats EmulatedDongle::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

void EmulatedDongle::resetStats() {
    std::lock_guard lock(mutex_);
    stats_ = EmulatedDongleStats{};
}

Nanos EmulatedDongle::beginLocked() {
    if (config_.realTime) {
        clock_ = std::max(clock_, std::chrono::duration_cast<Nanos>(Clock::now() - wallStart_));
    }
    return clock_;
}

void EmulatedDongle::finishLocked(Nanos start, Nanos usb, Nanos air) {
    clock_ = start + usb + air;
    stats_.usbTime += usb;
    stats_.airTime += air;
    if (config_.realTime) {
        std::this_thread::sleep_until(wallStart_ + clock_);
    }
}

DongleError EmulatedDongle::control() {
    if (unplugged_) {
        return DongleError::Disconnected;
    }
    const Nanos start = beginLocked();
    ++stats_.controlTransfers;
    finishLocked(start, usb_.controlTransfer, Nanos{0});
    return DongleError::None;
}

// Setters mirror the dongle firmware: out-of-range values are ignored by the device, the base
// class already rejects them before they get here.
DongleError EmulatedDongle::doSetChannel(uint8_t channel) {
    const DongleError e = control();
    if (e == DongleError::None) {
        radio_.channel = channel;
    }
    return e;
}
DongleError EmulatedDongle::doSetDataRate(DataRate rate) {
    const DongleError e = control();
    if (e == DongleError::None) {
        radio_.dataRate = rate;
    }
    return e;
}
DongleError EmulatedDongle::doSetAddress(uint64_t address) {
    const DongleError e = control();
    if (e == DongleError::None) {
        radio_.address = address & kAddressMask;
    }
    return e;
}
DongleError EmulatedDongle::doSetPower(RadioPower) {
    return control();
}
DongleError EmulatedDongle::doSetArc(uint8_t arc) {
    const DongleError e = control();
    if (e == DongleError::None) {
        radio_.arc = arc;
    }
    return e;
}
DongleError EmulatedDongle::doSetArd(uint8_t ard) {
    const DongleError e = control();
    if (e == DongleError::None) {
        radio_.ard = ard;
    }
    return e;
}
DongleError EmulatedDongle::doSetAckEnable(bool enable) {
    const DongleError e = control();
    if (e == DongleError::None) {
        radio_.ackEnable = enable;
    }
    return e;
}
DongleError EmulatedDongle::doSetContinuousCarrier(bool on) {
    const DongleError e = control();
    if (e == DongleError::None) {
        radio_.carrier = on;
    }
    return e;
}

bool EmulatedDongle::draw(double probability) {
    if (probability <= 0.0) {
        return false;
    }
    return uniform_(rng_) < probability;
}

SendResult EmulatedDongle::sendAcked(const Radio& r, const AirPacket& p, Nanos t_start) {
    SendResult result;
    const Nanos ard = airtime::ardWait(r.ard, r.dataRate);
    const Nanos up = airtime::frameTime(r.dataRate, p.size);
    const auto listeners = air_->listeners(r.channel, r.dataRate, r.address);
    AirInfo info{r.channel, r.dataRate, r.address, false, true, 0, Nanos{0}};
    for (unsigned attempt = 0; attempt <= r.arc; ++attempt) {
        ++stats_.uplinkFrames;
        info.attempt = attempt;
        info.time = t_start + airtime::kSettle + static_cast<int>(attempt) * (up + ard) + up;
        std::optional<AirPacket> ack;
        int ackers = 0;
        for (const auto& l : listeners) {
            if (draw(config_.uplinkLoss) || draw(l.tuning.uplinkLoss)) {
                continue;
            }
            info.broadcastPipe = l.broadcastPipe;
            std::optional<AirPacket> a = l.peer->onAirPacket(p, info);
            if (a && !l.broadcastPipe) {
                ++ackers;
                if (!draw(config_.downlinkLoss) && !draw(l.tuning.downlinkLoss)) {
                    ack = a;
                }
            }
        }
        // Two transmitters answering at once garble each other.
        const bool heard =
            ackers == 1 && ack.has_value() &&
            (!config_.enforceArdWindow || airtime::ackFitsArd(r.dataRate, ack->size, ard));
        if (heard) {
            ++stats_.ackFrames;
            ++stats_.ackedSends;
            result.acked = true;
            result.powerDetector = true;
            result.retries = static_cast<uint8_t>(attempt);
            result.ack = *ack;
            result.status = static_cast<uint8_t>(attempt << 4 | 0x02 | 0x01);
            finishAir_ = airtime::ackedExchange(r.dataRate, p.size, ack->size, attempt, ard);
            return result;
        }
    }
    ++stats_.failedSends;
    // The PA reports status 0 for a failed transfer; cflib then takes retries = ARC.
    result.retries = r.arc;
    result.status = 0;
    finishAir_ = airtime::failedExchange(r.dataRate, p.size, r.arc, ard);
    return result;
}

void EmulatedDongle::sendNoAck(const Radio& r, std::span<const uint8_t> bytes, Nanos t_start,
                               Nanos& air) {
    const auto p = AirPacket::fromBytes(bytes);
    const auto listeners = air_->listeners(r.channel, r.dataRate, r.address);
    ++stats_.uplinkFrames;
    ++stats_.broadcastFrames;
    const Nanos t = airtime::noAckTransmission(r.dataRate, bytes.size());
    AirInfo info{r.channel, r.dataRate, r.address, false, false, 0, t_start + air + t};
    for (const auto& l : listeners) {
        if (draw(config_.uplinkLoss) || draw(l.tuning.uplinkLoss)) {
            continue;
        }
        info.broadcastPipe = l.broadcastPipe;
        l.peer->onAirPacket(*p, info);  // a unicast-pipe receiver would ack; nobody listens
    }
    air += t;
}

SendResult EmulatedDongle::doSend(std::span<const uint8_t> bytes) {
    if (unplugged_) {
        return SendResult::failure(DongleError::Disconnected);
    }
    const Nanos start = beginLocked();
    ++stats_.bulkTransfers;
    if (!radio_.ackEnable) {
        Nanos air{0};
        if (bytes.size() > kMaxAirPayload) {
            if (!doInfo().doubleBroadcast || bytes.size() % 2 != 0 ||
                bytes.size() > 2 * kMaxAirPayload) {
                return SendResult::failure(DongleError::InvalidArgument);
            }
            const std::size_t half = bytes.size() / 2;
            sendNoAck(radio_, bytes.first(half), start + usb_.bulkOut, air);
            sendNoAck(radio_, bytes.subspan(half), start + usb_.bulkOut, air);
        } else {
            sendNoAck(radio_, bytes, start + usb_.bulkOut, air);
        }
        finishLocked(start, usb_.bulkOut, air);
        return SendResult::unacknowledged();
    }
    if (bytes.size() > kMaxAirPayload) {
        return SendResult::failure(DongleError::InvalidArgument);
    }
    SendResult r = sendAcked(radio_, *AirPacket::fromBytes(bytes), start + usb_.bulkOut);
    finishLocked(start, usb_.bulkOut + usb_.bulkIn, finishAir_);
    return r;
}

SendResult EmulatedDongle::doSendInline(const RadioSettings& s, std::span<const uint8_t> bytes) {
    if (unplugged_) {
        return SendResult::failure(DongleError::Disconnected);
    }
    radio_.channel = s.channel;
    radio_.dataRate = s.dataRate;
    radio_.address = s.address & kAddressMask;
    radio_.ackEnable = s.ackEnable;
    const Nanos start = beginLocked();
    ++stats_.bulkTransfers;
    // Inline mode always answers on the IN endpoint, even without ack.
    if (!s.ackEnable) {
        Nanos air{0};
        sendNoAck(radio_, bytes, start + usb_.bulkOut, air);
        finishLocked(start, usb_.bulkOut + usb_.bulkIn, air);
        return SendResult::unacknowledged();
    }
    SendResult r = sendAcked(radio_, *AirPacket::fromBytes(bytes), start + usb_.bulkOut);
    finishLocked(start, usb_.bulkOut + usb_.bulkIn, finishAir_);
    return r;
}

DongleInfo EmulatedDongle::doInfo() const {
    DongleInfo i;
    i.model = config_.model;
    i.emulated = true;
    i.serial = config_.serial;
    if (config_.model == DongleModel::Crazyradio2) {
        i.name = "Crazyradio 2.0 (emulated)";
        i.firmwareBcd = 0x0504;
        i.inlineSettings = config_.inlineSettings.value_or(true);
    } else {
        i.name = "Crazyradio PA (emulated)";
        i.firmwareBcd = 0x9955;
        i.inlineSettings = config_.inlineSettings.value_or(false);
    }
    i.doubleBroadcast = true;
    return i;
}

bool EmulatedDongle::doPresent() const {
    return !unplugged_;
}

}  // namespace ns::radio
