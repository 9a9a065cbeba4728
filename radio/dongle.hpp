#pragma once
// The layer right above USB transfers: one Crazyradio (real or emulated). Everything above it
// (links, broadcasts, the swarm scheduler) only talks to this interface, so it runs unchanged
// against the emulated dongle.
//
// Settings are cached: a setter whose value the dongle already has costs nothing (a control
// transfer is the slowest thing a Crazyradio does). All public calls are thread-safe and atomic;
// `transfer` applies settings and sends under one lock so several links can share a dongle.
// Errors come back as values (DongleError), never as exceptions: an unplugged dongle gives
// DongleError::Disconnected from every later call.
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radio/air/radio_types.hpp"

namespace ns::radio {

enum class DongleError : uint8_t {
    None = 0,
    Disconnected,     // unplugged or closed
    Timeout,          // USB transfer timed out
    Io,               // other USB failure
    InvalidArgument,  // packet too long, channel > 125, ...
    Unsupported,      // e.g. 250K or channel > 100 on a Crazyradio 2.0
};
const char* toString(DongleError e);

enum class DongleModel : uint8_t { CrazyradioPA, Crazyradio2 };

struct DongleInfo {
    DongleModel model = DongleModel::CrazyradioPA;
    bool emulated = false;
    std::string name;              // USB product string
    std::string serial;            // USB serial string (upper case hex for real dongles)
    uint16_t firmware_bcd = 0;     // bcdDevice
    bool double_broadcast = false;  // two same-size no-ack packets per USB transfer
    bool inline_settings = false;   // Crazyradio 2.0 inline mode: settings ride with each packet
};

// Result of one send: status byte decoded (docs/crtp.md, docs/protocol.md).
struct SendResult {
    DongleError error = DongleError::None;
    bool ack_requested = true;  // false: sent in no-ack mode, nothing was waited for
    bool acked = false;
    bool power_detector = false;
    uint8_t retries = 0;  // retransmissions (status bits 4..7); ARC when no ack came back
    uint8_t status = 0;   // raw status byte
    std::optional<uint8_t> rssi_dBm;  // positive magnitude, Crazyradio 2.0 inline-RSSI mode only
    AirPacket ack;                    // ack payload, empty if none

    bool ok() const { return error == DongleError::None; }
    static SendResult failure(DongleError e) {
        SendResult r;
        r.error = e;
        return r;
    }
    static SendResult unacknowledged() {
        SendResult r;
        r.ack_requested = false;
        return r;
    }
};

struct ScanHit {
    uint8_t channel = 0;
    DataRate data_rate = DataRate::k2M;
    friend bool operator==(const ScanHit&, const ScanHit&) = default;
};

class Dongle {
public:
    using Clock = std::chrono::steady_clock;
    using Nanos = std::chrono::nanoseconds;

    virtual ~Dongle() = default;
    Dongle(const Dongle&) = delete;
    Dongle& operator=(const Dongle&) = delete;

    DongleError setChannel(uint8_t channel);
    DongleError setDataRate(DataRate rate);
    DongleError setAddress(uint64_t address);
    DongleError setPower(RadioPower power);
    DongleError setArc(uint8_t retries);  // 0..15
    DongleError setArdTime(std::chrono::microseconds wait);
    DongleError setArdBytes(uint8_t ack_payload_bytes);
    DongleError setAckEnable(bool enable);
    DongleError setContinuousCarrier(bool on);
    // Only the fields that differ from what the dongle has.
    DongleError apply(const RadioSettings& s);
    RadioSettings settings() const;

    // One packet (1..32 bytes) with the current settings. In no-ack mode the result has
    // ack_requested = false and nothing is read back.
    SendResult send(const AirPacket& packet);
    // Settings + send as one atomic step (uses Crazyradio 2.0 inline mode when available).
    SendResult transfer(const RadioSettings& s, const AirPacket& packet);
    // Broadcast: settings with ack forced off. Returns the error of the USB transfer.
    DongleError broadcast(const RadioSettings& s, const AirPacket& packet);
    // Two broadcasts; one USB transfer if both have the same size and the dongle supports it
    // (docs/crtp.md, docs/protocol.md), two otherwise.
    DongleError broadcastPair(const RadioSettings& s, const AirPacket& first,
                              const AirPacket& second);
    // Software scan (like cflib): sends `probe` on every channel of every rate, reports which
    // acked. Leaves the dongle on the last scanned channel.
    std::vector<ScanHit> scan(uint64_t address, std::span<const DataRate> rates, uint8_t first = 0,
                              uint8_t last = kMaxChannel, const AirPacket& probe = nullProbe());

    DongleInfo info() const;
    // The dongle's clock: steady_clock for hardware, the virtual air-time clock when emulated.
    virtual Nanos now() const;
    bool present() const;

    static AirPacket nullProbe();  // single 0xFF byte, what cflib and link-cpp poll with

protected:
    Dongle() = default;

    // Implementations: called with mutex_ held; must not call public members.
    virtual DongleError doSetChannel(uint8_t channel) = 0;
    virtual DongleError doSetDataRate(DataRate rate) = 0;
    virtual DongleError doSetAddress(uint64_t address) = 0;
    virtual DongleError doSetPower(RadioPower power) = 0;
    virtual DongleError doSetArc(uint8_t arc) = 0;
    virtual DongleError doSetArd(uint8_t ard) = 0;
    virtual DongleError doSetAckEnable(bool enable) = 0;
    virtual DongleError doSetContinuousCarrier(bool on) = 0;
    // bytes: 1..32, or 2..64 (two equal halves) in no-ack mode when double_broadcast is supported.
    virtual SendResult doSend(std::span<const uint8_t> bytes) = 0;
    // Inline mode: channel, rate, address and ack travel with the packet. Only called when
    // info().inlineSettings; the cache is updated by the caller.
    virtual SendResult doSendInline(const RadioSettings& s, std::span<const uint8_t> bytes);
    virtual DongleInfo doInfo() const = 0;
    virtual bool doPresent() const = 0;
    // Forget cached settings (after a reset or reconnect).
    void invalidateCacheLocked();
    // Run the cflib/link-cpp open sequence (2M, channel 2, no carrier, E7E7E7E7E7, 0 dBm, ARC 3,
    // ARD for 32-byte acks, ack on) through the cache. Call from the implementation's constructor.
    DongleError initialiseLocked();

    mutable std::mutex mutex_;

private:
    DongleError applyLocked(const RadioSettings& s);
    DongleError checkSettingsLocked(const RadioSettings& s) const;
    DongleError setChannelLocked(uint8_t channel);
    DongleError setDataRateLocked(DataRate rate);
    DongleError setAddressLocked(uint64_t address);
    DongleError setPowerLocked(RadioPower power);
    DongleError setArcLocked(uint8_t arc);
    DongleError setArdLocked(uint8_t ard);
    DongleError setAckEnableLocked(bool enable);
    SendResult sendLocked(const AirPacket& packet);

    struct Cache {
        std::optional<uint8_t> channel;
        std::optional<DataRate> data_rate;
        std::optional<uint64_t> address;
        std::optional<RadioPower> power;
        std::optional<uint8_t> arc;
        std::optional<uint8_t> ard;
        std::optional<bool> ack_enable;
        std::optional<bool> carrier;
    } cache_;
};

}  // namespace ns::radio
