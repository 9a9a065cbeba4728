#pragma once
// Vocabulary shared by every radio transport: nRF24 settings as the Crazyradio takes them, and the
// raw air packet (what the nRF24 actually carries: up to 32 bytes, usually one CRTP packet but also
// Safelink and bootloader side channels). docs/crtp.md, docs/protocol.md
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "core/crtp/packet.hpp"

namespace ns::radio {

inline constexpr std::size_t kMaxAirPayload = 32;  // nRF24 dynamic payload limit

// Values are the Crazyradio SET_DATA_RATE wValue.
enum class DataRate : uint8_t { k250K = 0, k1M = 1, k2M = 2 };
// Values are the Crazyradio SET_RADIO_POWER wValue.
enum class RadioPower : uint8_t { kMinus18dBm = 0, kMinus12dBm = 1, kMinus6dBm = 2, k0dBm = 3 };

inline constexpr uint64_t kDefaultAddress = 0xE7E7E7E7E7ull;
// Pipe 1 of every Crazyflie: never acked, routed like unicast (docs/crtp.md, docs/protocol.md).
inline constexpr uint64_t kBroadcastAddress = 0xFFE7E7E7E7ull;
inline constexpr uint64_t kAddressMask = 0xFFFFFFFFFFull;  // 5 address bytes
inline constexpr uint8_t kMaxChannel = 125;

std::string_view toString(DataRate rate);  // "250K", "1M", "2M"
std::optional<DataRate> dataRateFromString(std::string_view s);

// SET_RADIO_ARD byte: 0x00..0x0F = (n+1)*250 us; 0x80|N = "long enough for an N-byte ack payload".
inline constexpr uint8_t kArdBytesFlag = 0x80;
constexpr uint8_t ardForAckBytes(uint8_t n) {
    return static_cast<uint8_t>(kArdBytesFlag | (n > 32 ? 32 : n));
}
// Rounds down to the 250 us grid like cflib/link-cpp (minimum 250 us, maximum 4000 us).
uint8_t ardForMicroseconds(unsigned us);

// Everything a Crazyradio needs to address one vehicle. Defaults are the dongle's power-on state
// after the cflib/link-cpp init sequence (docs/crtp.md, docs/protocol.md).
struct RadioSettings {
    uint8_t channel = 2;
    DataRate data_rate = DataRate::k2M;
    uint64_t address = kDefaultAddress;
    RadioPower power = RadioPower::k0dBm;
    uint8_t arc = 3;                   // retransmissions 0..15
    uint8_t ard = ardForAckBytes(32);  // SET_RADIO_ARD encoding
    bool ack_enable = true;

    friend bool operator==(const RadioSettings&, const RadioSettings&) = default;
};

// Address bytes in the order SET_RADIO_ADDRESS and the inline header want them: as written in
// hex, most significant first (E7E7E7E701 -> E7 E7 E7 E7 01).
std::array<uint8_t, 5> addressBytes(uint64_t address);

// Raw bytes of one air packet (0..32).
struct AirPacket {
    std::array<uint8_t, kMaxAirPayload> bytes{};
    uint8_t size = 0;

    std::span<const uint8_t> view() const { return {bytes.data(), size}; }
    bool empty() const { return size == 0; }
    // Port 15 channel 3 (any link bits): polls, empty acks, side channels.
    bool isNull() const { return size >= 1 && ns::crtp::isNullHeader(bytes[0]); }

    // nullopt if longer than 32 bytes.
    static std::optional<AirPacket> fromBytes(std::span<const uint8_t> data);
    static AirPacket fromCrtp(const ns::crtp::Packet& p);
    // nullopt if empty or longer than a CRTP packet (31 bytes).
    std::optional<ns::crtp::Packet> toCrtp() const;

    friend bool operator==(const AirPacket& a, const AirPacket& b);
};

}  // namespace ns::radio
