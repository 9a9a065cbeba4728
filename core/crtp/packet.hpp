#pragma once
// The CRTP packet as it travels on radio, USB and UDP: one header byte and up to 30 payload bytes
// (docs/crtp.md, docs/protocol.md). Header = port (bits 7..4) | link bits (3..2) | channel (1..0).
// The link bits carry Safelink sequence numbers on the radio; receivers never route on them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace ns::crtp {

inline constexpr std::size_t kMaxPayload = 30;    // CRTP_MAX_DATA_SIZE
inline constexpr std::size_t kMaxWireBytes = 31;  // header + payload
inline constexpr int32_t kProtocolVersion = 12;   // CRTP_PROTOCOL_VERSION we implement

enum class Port : uint8_t {
    Console = 0,
    Param = 2,
    Setpoint = 3,
    Mem = 4,
    Log = 5,
    Localization = 6,
    SetpointGeneric = 7,
    SetpointHl = 8,
    Supervisor = 9,
    Platform = 13,
    Link = 15,
};

// cflib sets both link bits on every uplink packet when Safelink is off ("bootloader legacy");
// the stock firmware leaves them clear on its own packets. Our encoders do the same, so a capture
// of our traffic looks like one of the stock pair.
inline constexpr uint8_t kLinkBitsHost = 0x0C;
inline constexpr uint8_t kLinkBitsVehicle = 0x00;

constexpr uint8_t makeHeader(Port port, uint8_t channel, uint8_t link_bits) {
    return static_cast<uint8_t>((static_cast<uint8_t>(port) & 0x0Fu) << 4 | (link_bits & 0x0Cu) |
                                (channel & 0x03u));
}

struct Packet {
    uint8_t header = 0;
    uint8_t size = 0;  // payload bytes; a value above kMaxPayload marks a malformed packet
    std::array<uint8_t, kMaxPayload> data{};

    constexpr Port port() const { return static_cast<Port>(header >> 4); }
    constexpr uint8_t channel() const { return header & 0x03u; }
    constexpr uint8_t linkBits() const { return header & 0x0Cu; }
    constexpr bool is(Port p, uint8_t ch) const { return port() == p && channel() == ch; }
    // Port 15 channel 3 with any link bits: polls, empty acks and radio side channels.
    constexpr bool isNull() const { return (header & 0xF3u) == 0xF3u; }
    constexpr bool sizeValid() const { return size <= kMaxPayload; }

    void setHeader(Port p, uint8_t ch, uint8_t link_bits) { header = makeHeader(p, ch, link_bits); }
    void setLinkBits(uint8_t link_bits) {
        header = static_cast<uint8_t>((header & 0xF3u) | (link_bits & 0x0Cu));
    }
    // Never longer than kMaxPayload, even when `size` is corrupt.
    std::span<const uint8_t> payload() const {
        return {data.data(), size <= kMaxPayload ? size : kMaxPayload};
    }
};

constexpr bool isNullHeader(uint8_t header) {
    return (header & 0xF3u) == 0xF3u;
}

// Wire form: header byte then payload. 1..31 bytes, otherwise nullopt.
std::optional<Packet> packetFromBytes(std::span<const uint8_t> wire);
// Writes header + payload into `out`, returns the byte count (0 if the packet is malformed).
std::size_t packetToBytes(const Packet& packet, std::span<uint8_t, kMaxWireBytes> out);

// Why a decoder refused a packet. Decoders never read past `size` and never trust it beyond 30.
enum class DecodeError : uint8_t {
    Ok = 0,
    WrongPort,
    WrongChannel,
    WrongCommand,  // first payload byte (command / type) is not the one this decoder handles
    BadSize,       // size field above 30
    TooShort,
    TooLong,
    BadLength,   // not a valid item count (packed items, log variable list)
    NotFinite,   // NaN or infinity where a number is required
    OutOfRange,  // a field outside its documented range
    BadString,   // missing NUL terminator, empty or non-printable name
};

const char* toString(DecodeError e);

template <class T>
struct Decoded {
    DecodeError error = DecodeError::TooShort;
    T value{};

    constexpr explicit operator bool() const { return error == DecodeError::Ok; }
    constexpr bool ok() const { return error == DecodeError::Ok; }
    constexpr const T& operator*() const { return value; }
    constexpr const T* operator->() const { return &value; }
};

template <class T>
constexpr Decoded<T> decodeFail(DecodeError e) {
    return Decoded<T>{e, T{}};
}
template <class T>
constexpr Decoded<T> decodeOk(const T& v) {
    return Decoded<T>{DecodeError::Ok, v};
}

// Common first checks of every decoder: port, channel and a sane size field.
DecodeError checkRoute(const Packet& p, Port port, uint8_t channel);
// Same plus the first payload byte.
DecodeError checkCommand(const Packet& p, Port port, uint8_t channel, uint8_t command);

// Exact payload length: TooShort / TooLong otherwise.
DecodeError checkSize(const Packet& p, std::size_t expected);

// For messages without content (requests, commands with no arguments).
struct Empty {};

}  // namespace ns::crtp
