#include "core/crtp/toc.hpp"

namespace ns::crtp::detail {
namespace {
constexpr uint8_t cmd(TocCommand c) {
    return static_cast<uint8_t>(c);
}

bool nameValid(std::string_view s, bool allow_empty) {
    return (allow_empty || !s.empty()) && isPrintableName(s);
}
}  // namespace

Packet encodeTocInfoRequest(Port port) {
    Packet p;
    Writer(p, port, kTocChannel, kLinkBitsHost).u8(cmd(TocCommand::GetInfoV2));
    return p;
}

Decoded<Empty> decodeTocInfoRequest(const Packet& p, Port port) {
    DecodeError e = checkCommand(p, port, kTocChannel, cmd(TocCommand::GetInfoV2));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return Decoded<Empty>{e, {}};
}

Packet encodeTocInfo(Port port, const TocInfo& info, bool with_limits) {
    Packet p;
    Writer w(p, port, kTocChannel, kLinkBitsVehicle);
    w.u8(cmd(TocCommand::GetInfoV2)).u16(info.count).u32(info.crc);
    if (with_limits) {
        w.u8(info.max_blocks).u8(info.max_ops);
    }
    return p;
}

Decoded<TocInfo> decodeTocInfo(const Packet& p, Port port, bool with_limits) {
    DecodeError e = checkCommand(p, port, kTocChannel, cmd(TocCommand::GetInfoV2));
    if (e == DecodeError::Ok) {
        e = checkSize(p, with_limits ? 9 : 7);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<TocInfo>(e);
    }
    Reader r(p);
    r.u8();
    TocInfo info;
    info.count = r.u16();
    info.crc = r.u32();
    if (with_limits) {
        info.max_blocks = r.u8();
        info.max_ops = r.u8();
    }
    return decodeOk(info);
}

Packet encodeTocItemRequest(Port port, uint16_t id) {
    Packet p;
    Writer(p, port, kTocChannel, kLinkBitsHost).u8(cmd(TocCommand::GetItemV2)).u16(id);
    return p;
}

Decoded<uint16_t> decodeTocItemRequest(const Packet& p, Port port) {
    DecodeError e = checkCommand(p, port, kTocChannel, cmd(TocCommand::GetItemV2));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 3);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<uint16_t>(e);
    }
    return decodeOk(static_cast<uint16_t>(p.data[1] | (p.data[2] << 8)));
}

std::optional<Packet> encodeTocItem(Port port, const TocItem& item, TypeCheck valid) {
    if (!valid(item.type) || !nameValid(item.group.view(), true) ||
        !nameValid(item.name.view(), false) ||
        item.group.length + item.name.length > kMaxTocNameChars) {
        return std::nullopt;
    }
    Packet p;
    Writer w(p, port, kTocChannel, kLinkBitsVehicle);
    w.u8(cmd(TocCommand::GetItemV2)).u16(item.id).u8(item.type);
    w.cstring(item.group.view()).cstring(item.name.view());
    if (!w.ok()) {
        return std::nullopt;
    }
    return p;
}

Packet encodeTocItemNotFound(Port port) {
    Packet p;
    Writer(p, port, kTocChannel, kLinkBitsVehicle).u8(cmd(TocCommand::GetItemV2));
    return p;
}

Decoded<TocItemReply> decodeTocItem(const Packet& p, Port port, TypeCheck valid) {
    const DecodeError e = checkCommand(p, port, kTocChannel, cmd(TocCommand::GetItemV2));
    if (e != DecodeError::Ok) {
        return decodeFail<TocItemReply>(e);
    }
    if (p.size == 1) {
        return decodeOk(TocItemReply{});
    }
    // id, type and two NULs at least
    if (p.size < 1 + 2 + 1 + 1 + 1) {
        return decodeFail<TocItemReply>(DecodeError::TooShort);
    }
    Reader r(p);
    r.u8();
    TocItemReply reply;
    reply.found = true;
    reply.item.id = r.u16();
    reply.item.type = r.u8();
    if (!valid(reply.item.type)) {
        return decodeFail<TocItemReply>(DecodeError::OutOfRange);
    }
    if (!r.cstring(reply.item.group) || !r.cstring(reply.item.name)) {
        return decodeFail<TocItemReply>(DecodeError::BadString);
    }
    if (!r.atEnd()) {
        return decodeFail<TocItemReply>(DecodeError::TooLong);
    }
    if (!nameValid(reply.item.group.view(), true) || !nameValid(reply.item.name.view(), false)) {
        return decodeFail<TocItemReply>(DecodeError::BadString);
    }
    return decodeOk(reply);
}

}  // namespace ns::crtp::detail
