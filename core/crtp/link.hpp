#pragma once
// Port 15, the link service (docs/crtp.md, docs/protocol.md): echo (ch 0), source (ch 1), sink
// (ch 2) and null packets (ch 3). A lone 0xFF byte on the wire is a poll: header 0xFF, no payload.
#include <span>
#include <string_view>

#include "core/crtp/packet.hpp"
#include "core/crtp/wire.hpp"

namespace ns::crtp {

enum class LinkChannel : uint8_t { Echo = 0, Source = 1, Sink = 2, Null = 3 };

inline constexpr std::string_view kLinkSourceText = "Bitcraze Crazyflie";
inline constexpr uint8_t kPollHeader = 0xFF;

using RawPayload = ByteBuffer<kMaxPayload>;

// Echo: any payload, returned unchanged (header included) by the vehicle.
std::optional<Packet> encodeEcho(std::span<const uint8_t> payload);
Decoded<RawPayload> decodeEcho(const Packet& p);
Packet echoReply(const Packet& request);

// Source: the host sends anything on ch 1 (cflib: [0x00]); the vehicle answers 30 bytes, the
// ASCII text then zeros.
Packet encodeSourceRequest();
Decoded<Empty> decodeSourceRequest(const Packet& p);
Packet encodeSourceReply(std::string_view text = kLinkSourceText);
// The text up to the first NUL; fails on a non-printable byte before it.
Decoded<FixedString<kMaxPayload>> decodeSourceReply(const Packet& p);

Packet encodeSink(std::span<const uint8_t> payload);

// Null packets: the host's poll (0xFF, empty) and the vehicle's empty ack (0xF3, empty).
Packet makePollPacket();
Packet makeNullPacket(uint8_t link_bits = kLinkBitsVehicle);
// Recognises any null packet regardless of link bits or payload (radio side channels such as
// FF 05 01 Safelink or FF 03 radio commands also look like this and stay below CRTP).
bool isNullPacket(const Packet& p);

}  // namespace ns::crtp
