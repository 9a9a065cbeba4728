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
      wall_start_(Clock::now()) {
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
    config_.uplink_loss = uplink;
    config_.downlink_loss = downlink;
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
    if (config_.real_time) {
        return std::max(clock_, std::chrono::duration_cast<Nanos>(Clock::now() - wall_start_));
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
    if (config_.real_time) {
        clock_ = std::max(clock_, std::chrono::duration_cast<Nanos>(Clock::now() - wall_start_));
    }
    return clock_;
}

void EmulatedDongle::finishLocked(Nanos start, Nanos usb, Nanos air) {
    clock_ = start + usb + air;
    stats_.usb_time += usb;
    stats_.air_time += air;
    if (config_.real_time) {
        std::this_thread::sleep_until(wall_start_ + clock_);
    }
}

DongleError EmulatedDongle::control() {
    if (unplugged_) {
        return DongleError::Disconnected;
    }
    const Nanos start = beginLocked();
    ++stats_.control_transfers;
    finishLocked(start, usb_.control_transfer, Nanos{0});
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
        radio_.data_rate = rate;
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
        radio_.ack_enable = enable;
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
    const Nanos ard = airtime::ardWait(r.ard, r.data_rate);
    const Nanos up = airtime::frameTime(r.data_rate, p.size);
    const auto listeners = air_->listeners(r.channel, r.data_rate, r.address);
    AirInfo info{r.channel, r.data_rate, r.address, false, true, 0, Nanos{0}};
    for (unsigned attempt = 0; attempt <= r.arc; ++attempt) {
        ++stats_.uplink_frames;
        info.attempt = attempt;
        info.time = t_start + airtime::kSettle + static_cast<int>(attempt) * (up + ard) + up;
        std::optional<AirPacket> ack;
        int ackers = 0;
        for (const auto& l : listeners) {
            if (draw(config_.uplink_loss) || draw(l.tuning.uplink_loss)) {
                continue;
            }
            info.broadcast_pipe = l.broadcast_pipe;
            std::optional<AirPacket> a = l.peer->onAirPacket(p, info);
            if (a && !l.broadcast_pipe) {
                ++ackers;
                if (!draw(config_.downlink_loss) && !draw(l.tuning.downlink_loss)) {
                    ack = a;
                }
            }
        }
        // Two transmitters answering at once garble each other.
        const bool heard =
            ackers == 1 && ack.has_value() &&
            (!config_.enforce_ard_window || airtime::ackFitsArd(r.data_rate, ack->size, ard));
        if (heard) {
            ++stats_.ack_frames;
            ++stats_.acked_sends;
            result.acked = true;
            result.power_detector = true;
            result.retries = static_cast<uint8_t>(attempt);
            result.ack = *ack;
            result.status = static_cast<uint8_t>(attempt << 4 | 0x02 | 0x01);
            finish_air_ = airtime::ackedExchange(r.data_rate, p.size, ack->size, attempt, ard);
            return result;
        }
    }
    ++stats_.failed_sends;
    // The PA reports status 0 for a failed transfer; cflib then takes retries = ARC.
    result.retries = r.arc;
    result.status = 0;
    finish_air_ = airtime::failedExchange(r.data_rate, p.size, r.arc, ard);
    return result;
}

void EmulatedDongle::sendNoAck(const Radio& r, std::span<const uint8_t> bytes, Nanos t_start,
                               Nanos& air) {
    const auto p = AirPacket::fromBytes(bytes);
    const auto listeners = air_->listeners(r.channel, r.data_rate, r.address);
    ++stats_.uplink_frames;
    ++stats_.broadcast_frames;
    const Nanos t = airtime::noAckTransmission(r.data_rate, bytes.size());
    AirInfo info{r.channel, r.data_rate, r.address, false, false, 0, t_start + air + t};
    for (const auto& l : listeners) {
        if (draw(config_.uplink_loss) || draw(l.tuning.uplink_loss)) {
            continue;
        }
        info.broadcast_pipe = l.broadcast_pipe;
        l.peer->onAirPacket(*p, info);  // a unicast-pipe receiver would ack; nobody listens
    }
    air += t;
}

SendResult EmulatedDongle::doSend(std::span<const uint8_t> bytes) {
    if (unplugged_) {
        return SendResult::failure(DongleError::Disconnected);
    }
    const Nanos start = beginLocked();
    ++stats_.bulk_transfers;
    if (!radio_.ack_enable) {
        Nanos air{0};
        if (bytes.size() > kMaxAirPayload) {
            if (!doInfo().double_broadcast || bytes.size() % 2 != 0 ||
                bytes.size() > 2 * kMaxAirPayload) {
                return SendResult::failure(DongleError::InvalidArgument);
            }
            const std::size_t half = bytes.size() / 2;
            sendNoAck(radio_, bytes.first(half), start + usb_.bulk_out, air);
            sendNoAck(radio_, bytes.subspan(half), start + usb_.bulk_out, air);
        } else {
            sendNoAck(radio_, bytes, start + usb_.bulk_out, air);
        }
        finishLocked(start, usb_.bulk_out, air);
        return SendResult::unacknowledged();
    }
    if (bytes.size() > kMaxAirPayload) {
        return SendResult::failure(DongleError::InvalidArgument);
    }
    SendResult r = sendAcked(radio_, *AirPacket::fromBytes(bytes), start + usb_.bulk_out);
    finishLocked(start, usb_.bulk_out + usb_.bulk_in, finish_air_);
    return r;
}

SendResult EmulatedDongle::doSendInline(const RadioSettings& s, std::span<const uint8_t> bytes) {
    if (unplugged_) {
        return SendResult::failure(DongleError::Disconnected);
    }
    radio_.channel = s.channel;
    radio_.data_rate = s.data_rate;
    radio_.address = s.address & kAddressMask;
    radio_.ack_enable = s.ack_enable;
    const Nanos start = beginLocked();
    ++stats_.bulk_transfers;
    // Inline mode always answers on the IN endpoint, even without ack.
    if (!s.ack_enable) {
        Nanos air{0};
        sendNoAck(radio_, bytes, start + usb_.bulk_out, air);
        finishLocked(start, usb_.bulk_out + usb_.bulk_in, air);
        return SendResult::unacknowledged();
    }
    SendResult r = sendAcked(radio_, *AirPacket::fromBytes(bytes), start + usb_.bulk_out);
    finishLocked(start, usb_.bulk_out + usb_.bulk_in, finish_air_);
    return r;
}

DongleInfo EmulatedDongle::doInfo() const {
    DongleInfo i;
    i.model = config_.model;
    i.emulated = true;
    i.serial = config_.serial;
    if (config_.model == DongleModel::Crazyradio2) {
        i.name = "Crazyradio 2.0 (emulated)";
        i.firmware_bcd = 0x0504;
        i.inline_settings = config_.inline_settings.value_or(true);
    } else {
        i.name = "Crazyradio PA (emulated)";
        i.firmware_bcd = 0x9955;
        i.inline_settings = config_.inline_settings.value_or(false);
    }
    i.double_broadcast = true;
    return i;
}

bool EmulatedDongle::doPresent() const {
    return !unplugged_;
}

}  // namespace ns::radio
