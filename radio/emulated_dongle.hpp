#pragma once
// A Crazyradio PA or 2.0 in software, transmitting into an EmulatedAir. Honours channel, data
// rate, address, ack enable, ARC/ARD (ESB retransmissions), ack payloads, broadcast and the
// double-broadcast transfer. Time is a clock advanced by what the real dongle would spend: USB
// transfers plus nRF24 air time (air_time.hpp). In the default virtual mode nothing sleeps; in
// real-time mode every call sleeps until its modelled completion, so a GUI sees real pacing.
// Packet loss is drawn per frame and direction from a seeded RNG, so runs are reproducible.
#include <chrono>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "radio/air/air_time.hpp"
#include "radio/air/emulated_air.hpp"
#include "radio/dongle.hpp"

namespace ns::radio {

// Host-side USB cost of one operation.
struct UsbTiming {
    std::chrono::nanoseconds control_transfer{0};  // one vendor request (settings)
    std::chrono::nanoseconds bulk_out{0};          // packet to the dongle
    std::chrono::nanoseconds bulk_in{0};           // status + ack back to the host

    // Crazyradio 2.0: a vendor request measured at ~2.5 ms, a bulk OUT+IN round trip at ~0.7 ms
    // including the air exchange (bitcraze/crazyradio2-firmware issue #9, 2025). PA: its USB
    // protocol doc says a setup transaction "takes about 1ms"; bulk assumed as for the 2.0.
    static UsbTiming crazyradio2() { return {std::chrono::microseconds(2500), us(150), us(150)}; }
    static UsbTiming crazyradioPA() { return {std::chrono::microseconds(1000), us(150), us(150)}; }
    static UsbTiming instant() { return {}; }

private:
    static std::chrono::nanoseconds us(int v) { return std::chrono::microseconds(v); }
};

struct EmulatedDongleConfig {
    DongleModel model = DongleModel::CrazyradioPA;
    std::string serial = "EMULATED0";
    uint64_t seed = 1;
    double uplink_loss = 0.0;      // probability a host->vehicle frame is lost (every attempt)
    double downlink_loss = 0.0;    // probability a vehicle->host ack is lost
    std::optional<UsbTiming> usb;  // default: the model's (see UsbTiming)
    bool real_time = false;
    // An ack that cannot arrive within ARD (turnaround + ack frame) is missed, as on the nRF24.
    bool enforce_ard_window = true;
    std::optional<bool> inline_settings;  // default: on for the 2.0 (firmware >= 5.4), off for PA
};

struct EmulatedDongleStats {
    uint64_t control_transfers = 0;
    uint64_t bulk_transfers = 0;  // OUT transfers
    uint64_t uplink_frames = 0;   // frames put on air, retransmissions included
    uint64_t ack_frames = 0;      // acks that reached the dongle
    uint64_t acked_sends = 0;
    uint64_t failed_sends = 0;             // acked mode, no ack after ARC retransmissions
    uint64_t broadcast_frames = 0;         // no-ack frames
    std::chrono::nanoseconds air_time{0};  // radio busy (settle, frames, ARD waits)
    std::chrono::nanoseconds usb_time{0};
};

class EmulatedDongle final : public Dongle {
public:
    explicit EmulatedDongle(std::shared_ptr<EmulatedAir> air, EmulatedDongleConfig config = {});

    // Simulated unplug / replug: while unplugged every call fails with Disconnected.
    void setUnplugged(bool unplugged);
    // Change the dongle-wide loss (fault tests).
    void setLoss(double uplink, double downlink);
    // Let host idle time pass on the virtual clock (no-op beyond the present in real-time mode).
    void advance(Nanos dt);
    void advanceTo(Nanos t);
    Nanos now() const override;
    EmulatedDongleStats stats() const;
    void resetStats();
    const EmulatedDongleConfig& config() const { return config_; }

protected:
    DongleError doSetChannel(uint8_t channel) override;
    DongleError doSetDataRate(DataRate rate) override;
    DongleError doSetAddress(uint64_t address) override;
    DongleError doSetPower(RadioPower power) override;
    DongleError doSetArc(uint8_t arc) override;
    DongleError doSetArd(uint8_t ard) override;
    DongleError doSetAckEnable(bool enable) override;
    DongleError doSetContinuousCarrier(bool on) override;
    SendResult doSend(std::span<const uint8_t> bytes) override;
    SendResult doSendInline(const RadioSettings& s, std::span<const uint8_t> bytes) override;
    DongleInfo doInfo() const override;
    bool doPresent() const override;

private:
    struct Radio {
        uint8_t channel = 2;
        DataRate data_rate = DataRate::k2M;
        uint64_t address = kDefaultAddress;
        uint8_t arc = 3;
        uint8_t ard = ardForAckBytes(32);
        bool ack_enable = true;
        bool carrier = false;
    };

    DongleError control();
    Nanos beginLocked();
    void finishLocked(Nanos start, Nanos usb, Nanos air);
    bool draw(double probability);
    SendResult sendAcked(const Radio& r, const AirPacket& p, Nanos t_start);
    void sendNoAck(const Radio& r, std::span<const uint8_t> bytes, Nanos t_start, Nanos& air);

    std::shared_ptr<EmulatedAir> air_;
    EmulatedDongleConfig config_;
    UsbTiming usb_;
    Radio radio_;
    std::mt19937_64 rng_;
    std::uniform_real_distribution<double> uniform_{0.0, 1.0};
    bool unplugged_ = false;
    Nanos clock_{0};
    Clock::time_point wall_start_;
    EmulatedDongleStats stats_;
    Nanos finish_air_{0};  // air time of the last sendAcked
};

}  // namespace ns::radio
