#include "core/crtp/link.hpp"

namespace ns::crtp {
namespace {
constexpr uint8_t ch(LinkChannel c) {
    return static_cast<uint8_t>(c);
}
}  // namespace

std::optional<Packet> encodeEcho(std::span<const uint8_t> payload) {
    Packet p;
    Writer w(p, Port::Link, ch(LinkChannel::Echo), kLinkBitsHost);
    w.bytes(payload);
    if (!w.ok()) {
        return std::nullopt;
    }
    return p;
}

Decoded<RawPayload> decodeEcho(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Link, ch(LinkChannel::Echo));
    if (e != DecodeError::Ok) {
        return decodeFail<RawPayload>(e);
    }
    RawPayload r;
    r.assign(p.payload());
    return decodeOk(r);
}

Packet echoReply(const Packet& request) {
    Packet p = request;
    if (!p.sizeValid()) {
        p.size = 0;
    }
    return p;
}

Packet encodeSourceRequest() {
    Packet p;
    Writer(p, Port::Link, ch(LinkChannel::Source), kLinkBitsHost).u8(0);
    return p;
}

Decoded<Empty> decodeSourceRequest(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Link, ch(LinkChannel::Source));
    if (e != DecodeError::Ok) {
        return decodeFail<Empty>(e);
    }
    return decodeOk(Empty{});
}

Packet encodeSourceReply(std::string_view text) {
    Packet p;
    Writer w(p, Port::Link, ch(LinkChannel::Source), kLinkBitsVehicle);
    const std::string_view t = text.substr(0, kMaxPayload);
    w.text(t);
    while (w.size() < kMaxPayload) {
        w.u8(0);
    }
    return p;
}

Decoded<FixedString<kMaxPayload>> decodeSourceReply(const Packet& p) {
    using R = FixedString<kMaxPayload>;
    const DecodeError e = checkRoute(p, Port::Link, ch(LinkChannel::Source));
    if (e != DecodeError::Ok) {
        return decodeFail<R>(e);
    }
    if (p.size == 0) {
        return decodeFail<R>(DecodeError::TooShort);
    }
    R r;
    for (uint8_t b : p.payload()) {
        if (b == 0) {
            break;
        }
        if (b < 0x20u || b >= 0x7Fu) {
            return decodeFail<R>(DecodeError::BadString);
        }
        r.chars[r.length++] = static_cast<char>(b);
    }
    return decodeOk(r);
}

Packet encodeSink(std::span<const uint8_t> payload) {
    Packet p;
    Writer w(p, Port::Link, ch(LinkChannel::Sink), kLinkBitsHost);
    w.bytes(payload.subspan(0, payload.size() < kMaxPayload ? payload.size() : kMaxPayload));
    return p;
}

Packet makePollPacket() {
    Packet p;
    p.header = kPollHeader;
    return p;
}

Packet makeNullPacket(uint8_t link_bits) {
    Packet p;
    p.setHeader(Port::Link, ch(LinkChannel::Null), link_bits);
    return p;
}

bool isNullPacket(const Packet& p) {
    return p.isNull();
}

}  // namespace ns::crtp
