#pragma once
// Port 0 channel 0: console text from the vehicle, 0..30 bytes per packet, split anywhere (the
// stock firmware flushes at 30 bytes, a newline or an explicit flush). Not necessarily UTF-8.
#include <string_view>

#include "core/crtp/packet.hpp"
#include "core/crtp/wire.hpp"

namespace ns::crtp {

using ConsoleText = FixedString<kMaxPayload>;

// nullopt if `text` is longer than 30 bytes; use consoleChunk to split.
std::optional<Packet> encodeConsole(std::string_view text);
// The first packet-sized piece of `text`, ending after a newline if there is one within 30 bytes;
// `consumed` says how much of `text` it took (0 only for empty text).
Packet consoleChunk(std::string_view text, std::size_t& consumed);
Decoded<ConsoleText> decodeConsole(const Packet& p);

}  // namespace ns::crtp
