#pragma once
// TOC v2, shared by the param (port 2) and log (port 5) services on their channel 0 (reference
// docs/crtp.md, docs/protocol.md): GET_INFO_V2 [0x03] and GET_ITEM_V2 [0x02, id u16]. Item replies
// carry [0x02, id u16, type u8, group\0, name\0]; an id out of range is answered by [0x02] alone.
// param.hpp and log.hpp wrap these for their port; use those.
#include <cstdint>

#include "core/crtp/packet.hpp"
#include "core/crtp/wire.hpp"

namespace ns::crtp {

enum class TocCommand : uint8_t { GetItemV2 = 0x02, GetInfoV2 = 0x03 };

inline constexpr uint8_t kTocChannel = 0;
inline constexpr std::size_t kMaxTocNameChars = 24;  // group + name, the firmware's limit

// Type-byte flags shared by param and log tables (the group markers of the table itself).
inline constexpr uint8_t kTocGroupFlag = 0x80;
inline constexpr uint8_t kTocGroupStart = 0x81;  // name = group name
inline constexpr uint8_t kTocGroupStop = 0x80;   // the firmware names it "stop_<group>"

struct TocInfo {
    uint16_t count = 0;  // variables, group markers excluded
    uint32_t crc = 0;
    uint8_t max_blocks = 0;  // log only (16 on the stock firmware)
    uint8_t max_ops = 0;     // log only (128)
};

struct TocItem {
    uint16_t id = 0;
    uint8_t type = 0;
    Name group;
    Name name;
};

struct TocItemReply {
    bool found = false;  // false: the 1-byte "no such id" reply; `item` is then empty
    TocItem item;
};

namespace detail {
using TypeCheck = bool (*)(uint8_t type);
Packet encodeTocInfoRequest(Port port);
Decoded<Empty> decodeTocInfoRequest(const Packet& p, Port port);
Packet encodeTocInfo(Port port, const TocInfo& info, bool with_limits);
Decoded<TocInfo> decodeTocInfo(const Packet& p, Port port, bool with_limits);
Packet encodeTocItemRequest(Port port, uint16_t id);
Decoded<uint16_t> decodeTocItemRequest(const Packet& p, Port port);
std::optional<Packet> encodeTocItem(Port port, const TocItem& item, TypeCheck valid);
Packet encodeTocItemNotFound(Port port);
Decoded<TocItemReply> decodeTocItem(const Packet& p, Port port, TypeCheck valid);
}  // namespace detail

}  // namespace ns::crtp
