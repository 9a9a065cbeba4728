#include "radio/dongle.hpp"

#include <algorithm>
#include <array>

namespace ns::radio {
namespace {

// Runs the steps in order and stops at the first failure (a gone dongle must not cost one USB
// timeout per remaining setting).
template <class... Steps>
DongleError firstError(Steps&&... steps) {
    DongleError e = DongleError::None;
    ((e = e == DongleError::None ? steps() : e), ...);
    return e;
}

}  // namespace

const char* toString(DongleError e) {
    switch (e) {
        case DongleError::None:
            return "ok";
        case DongleError::Disconnected:
            return "dongle disconnected";
        case DongleError::Timeout:
            return "USB transfer timed out";
        case DongleError::Io:
            return "USB transfer failed";
        case DongleError::InvalidArgument:
            return "invalid argument";
        case DongleError::Unsupported:
            return "not supported by this dongle";
    }
    return "?";
}

DongleError Dongle::setChannel(uint8_t channel) {
    std::lock_guard lock(mutex_);
    return setChannelLocked(channel);
}
DongleError Dongle::setDataRate(DataRate rate) {
    std::lock_guard lock(mutex_);
    return setDataRateLocked(rate);
}
DongleError Dongle::setAddress(uint64_t address) {
    std::lock_guard lock(mutex_);
    return setAddressLocked(address);
}
DongleError Dongle::setPower(RadioPower power) {
    std::lock_guard lock(mutex_);
    return setPowerLocked(power);
}
DongleError Dongle::setArc(uint8_t retries) {
    std::lock_guard lock(mutex_);
    return setArcLocked(retries);
}
DongleError Dongle::setArdTime(std::chrono::microseconds wait) {
    std::lock_guard lock(mutex_);
    const auto us = std::max<std::chrono::microseconds::rep>(0, wait.count());
    return setArdLocked(ardForMicroseconds(static_cast<unsigned>(std::min<long long>(us, 100000))));
}
DongleError Dongle::setArdBytes(uint8_t ack_payload_bytes) {
    std::lock_guard lock(mutex_);
    return setArdLocked(ardForAckBytes(ack_payload_bytes));
}
DongleError Dongle::setAckEnable(bool enable) {
    std::lock_guard lock(mutex_);
    return setAckEnableLocked(enable);
}
DongleError Dongle::setContinuousCarrier(bool on) {
    std::lock_guard lock(mutex_);
    if (cache_.carrier == on) {
        return DongleError::None;
    }
    const DongleError e = doSetContinuousCarrier(on);
    cache_.carrier = e == DongleError::None ? std::optional<bool>(on) : std::nullopt;
    return e;
}

DongleError Dongle::apply(const RadioSettings& s) {
    std::lock_guard lock(mutex_);
    return applyLocked(s);
}

RadioSettings Dongle::settings() const {
    std::lock_guard lock(mutex_);
    RadioSettings s;
    s.channel = cache_.channel.value_or(s.channel);
    s.data_rate = cache_.data_rate.value_or(s.data_rate);
    s.address = cache_.address.value_or(s.address);
    s.power = cache_.power.value_or(s.power);
    s.arc = cache_.arc.value_or(s.arc);
    s.ard = cache_.ard.value_or(s.ard);
    s.ack_enable = cache_.ack_enable.value_or(s.ack_enable);
    return s;
}

SendResult Dongle::send(const AirPacket& packet) {
    std::lock_guard lock(mutex_);
    return sendLocked(packet);
}

SendResult Dongle::transfer(const RadioSettings& s, const AirPacket& packet) {
    std::lock_guard lock(mutex_);
    if (packet.size == 0 || packet.size > kMaxAirPayload) {
        return SendResult::failure(DongleError::InvalidArgument);
    }
    if (!doInfo().inline_settings) {
        if (const DongleError e = applyLocked(s); e != DongleError::None) {
            return SendResult::failure(e);
        }
        return sendLocked(packet);
    }
    if (const DongleError e = checkSettingsLocked(s); e != DongleError::None) {
        return SendResult::failure(e);
    }
    // Inline mode carries channel, rate, address and ack; the rest stays a control transfer.
    if (const DongleError e =
            firstError([&] { return setPowerLocked(s.power); }, [&] { return setArcLocked(s.arc); },
                       [&] { return setArdLocked(s.ard); });
        e != DongleError::None) {
        return SendResult::failure(e);
    }
    SendResult r = doSendInline(s, packet.view());
    if (r.error == DongleError::None) {
        cache_.channel = s.channel;
        cache_.data_rate = s.data_rate;
        cache_.address = s.address & kAddressMask;
        cache_.ack_enable = s.ack_enable;
    } else {
        invalidateCacheLocked();
    }
    return r;
}

DongleError Dongle::broadcast(const RadioSettings& s, const AirPacket& packet) {
    RadioSettings b = s;
    b.ack_enable = false;
    return transfer(b, packet).error;
}

DongleError Dongle::broadcastPair(const RadioSettings& s, const AirPacket& first,
                                  const AirPacket& second) {
    RadioSettings b = s;
    b.ack_enable = false;
    {
        std::lock_guard lock(mutex_);
        const DongleInfo inf = doInfo();
        // The dongle splits an OUT transfer longer than 32 bytes into two equal halves, so the
        // pair only works for equal sizes above 16 bytes; shorter pairs would go out as one packet.
        if (inf.double_broadcast && !inf.inline_settings && first.size == second.size &&
            first.size > kMaxAirPayload / 2 && first.size <= kMaxAirPayload) {
            if (const DongleError e = applyLocked(b); e != DongleError::None) {
                return e;
            }
            std::array<uint8_t, 2 * kMaxAirPayload> both{};
            std::copy_n(first.bytes.begin(), first.size, both.begin());
            std::copy_n(second.bytes.begin(), second.size, both.begin() + first.size);
            return doSend(std::span<const uint8_t>(both.data(), 2u * first.size)).error;
        }
    }
    if (const DongleError e = broadcast(b, first); e != DongleError::None) {
        return e;
    }
    return broadcast(b, second);
}

std::vector<ScanHit> Dongle::scan(uint64_t address, std::span<const DataRate> rates, uint8_t first,
                                  uint8_t last, const AirPacket& probe) {
    std::vector<ScanHit> hits;
    const bool cr2 = info().model == DongleModel::Crazyradio2;
    RadioSettings s = settings();
    s.address = address;
    s.ack_enable = true;
    for (DataRate rate : rates) {
        if (cr2 && rate == DataRate::k250K) {
            continue;
        }
        for (unsigned ch = first; ch <= std::min<unsigned>(last, kMaxChannel); ++ch) {
            if (cr2 && ch > 100) {
                break;
            }
            s.channel = static_cast<uint8_t>(ch);
            s.data_rate = rate;
            const SendResult r = transfer(s, probe);
            if (r.error == DongleError::Disconnected) {
                return hits;
            }
            if (r.ok() && r.acked) {
                hits.push_back({s.channel, rate});
            }
        }
    }
    return hits;
}

DongleInfo Dongle::info() const {
    std::lock_guard lock(mutex_);
    return doInfo();
}

Dongle::Nanos Dongle::now() const {
    return std::chrono::duration_cast<Nanos>(Clock::now().time_since_epoch());
}

bool Dongle::present() const {
    std::lock_guard lock(mutex_);
    return doPresent();
}

AirPacket Dongle::nullProbe() {
    AirPacket p;
    p.bytes[0] = 0xFF;
    p.size = 1;
    return p;
}

SendResult Dongle::doSendInline(const RadioSettings&, std::span<const uint8_t>) {
    return SendResult::failure(DongleError::Unsupported);
}

void Dongle::invalidateCacheLocked() {
    cache_ = Cache{};
}

DongleError Dongle::initialiseLocked() {
    invalidateCacheLocked();
    const RadioSettings d;
    return firstError(
        [&] { return setDataRateLocked(d.data_rate); }, [&] { return setChannelLocked(d.channel); },
        [&] {
            const DongleError e = doSetContinuousCarrier(false);
            if (e == DongleError::None) {
                cache_.carrier = false;
            }
            return e;
        },
        [&] { return setAddressLocked(d.address); }, [&] { return setPowerLocked(d.power); },
        [&] { return setArcLocked(d.arc); }, [&] { return setArdLocked(d.ard); },
        [&] { return setAckEnableLocked(d.ack_enable); });
}

DongleError Dongle::checkSettingsLocked(const RadioSettings& s) const {
    if (s.channel > kMaxChannel || s.arc > 15 || static_cast<uint8_t>(s.data_rate) > 2 ||
        static_cast<uint8_t>(s.power) > 3) {
        return DongleError::InvalidArgument;
    }
    if (doInfo().model == DongleModel::Crazyradio2 &&
        (s.data_rate == DataRate::k250K || s.channel > 100)) {
        return DongleError::Unsupported;  // docs/crtp.md, docs/protocol.md
    }
    return DongleError::None;
}

DongleError Dongle::applyLocked(const RadioSettings& s) {
    if (const DongleError e = checkSettingsLocked(s); e != DongleError::None) {
        return e;
    }
    return firstError(
        [&] { return setDataRateLocked(s.data_rate); }, [&] { return setChannelLocked(s.channel); },
        [&] { return setAddressLocked(s.address); }, [&] { return setPowerLocked(s.power); },
        [&] { return setArcLocked(s.arc); }, [&] { return setArdLocked(s.ard); },
        [&] { return setAckEnableLocked(s.ack_enable); });
}

// Each cached setter: skip when unchanged; on failure forget the value (the dongle state is
// unknown, so the next call must send it again).
#define NS_RADIO_CACHED_SET(field, value, call) \
    if (cache_.field == (value)) {              \
        return DongleError::None;               \
    }                                           \
    const DongleError e = (call);               \
    if (e == DongleError::None) {               \
        cache_.field = (value);                 \
    } else {                                    \
        cache_.field.reset();                   \
    }                                           \
    return e

DongleError Dongle::setChannelLocked(uint8_t channel) {
    if (channel > kMaxChannel) {
        return DongleError::InvalidArgument;
    }
    if (doInfo().model == DongleModel::Crazyradio2 && channel > 100) {
        return DongleError::Unsupported;
    }
    NS_RADIO_CACHED_SET(channel, channel, doSetChannel(channel));
}
DongleError Dongle::setDataRateLocked(DataRate rate) {
    if (static_cast<uint8_t>(rate) > 2) {
        return DongleError::InvalidArgument;
    }
    if (doInfo().model == DongleModel::Crazyradio2 && rate == DataRate::k250K) {
        return DongleError::Unsupported;
    }
    NS_RADIO_CACHED_SET(data_rate, rate, doSetDataRate(rate));
}
DongleError Dongle::setAddressLocked(uint64_t address) {
    const uint64_t a = address & kAddressMask;
    NS_RADIO_CACHED_SET(address, a, doSetAddress(a));
}
DongleError Dongle::setPowerLocked(RadioPower power) {
    if (static_cast<uint8_t>(power) > 3) {
        return DongleError::InvalidArgument;
    }
    NS_RADIO_CACHED_SET(power, power, doSetPower(power));
}
DongleError Dongle::setArcLocked(uint8_t arc) {
    if (arc > 15) {
        return DongleError::InvalidArgument;
    }
    NS_RADIO_CACHED_SET(arc, arc, doSetArc(arc));
}
DongleError Dongle::setArdLocked(uint8_t ard) {
    if ((ard & kArdBytesFlag) == 0 ? ard > 0x0F : (ard & 0x7F) > 32) {
        return DongleError::InvalidArgument;
    }
    NS_RADIO_CACHED_SET(ard, ard, doSetArd(ard));
}
DongleError Dongle::setAckEnableLocked(bool enable) {
    NS_RADIO_CACHED_SET(ack_enable, enable, doSetAckEnable(enable));
}

#undef NS_RADIO_CACHED_SET

SendResult Dongle::sendLocked(const AirPacket& packet) {
    if (packet.size == 0 || packet.size > kMaxAirPayload) {
        return SendResult::failure(DongleError::InvalidArgument);
    }
    SendResult r = doSend(packet.view());
    if (r.error == DongleError::Disconnected) {
        invalidateCacheLocked();
    }
    return r;
}

}  // namespace ns::radio
