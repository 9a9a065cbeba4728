#include "core/crtp/memory.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t ch(MemChannel c) {
    return static_cast<uint8_t>(c);
}
constexpr uint8_t cmd(MemInfoCommand c) {
    return static_cast<uint8_t>(c);
}

// The [id, addr u32] head shared by read / write requests and replies.
struct Head {
    uint8_t id = 0;
    uint32_t address = 0;
};

Head readHead(Reader& r) {
    Head h;
    h.id = r.u8();
    h.address = r.u32();
    return h;
}

}  // namespace

Packet encodeMemCountRequest() {
    Packet p;
    Writer(p, Port::Mem, ch(MemChannel::Info), kLinkBitsHost).u8(cmd(MemInfoCommand::Count));
    return p;
}

Decoded<Empty> decodeMemCountRequest(const Packet& p) {
    DecodeError e = checkCommand(p, Port::Mem, ch(MemChannel::Info), cmd(MemInfoCommand::Count));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return e == DecodeError::Ok ? decodeOk(Empty{}) : decodeFail<Empty>(e);
}

Packet encodeMemCountReply(const MemCount& m) {
    Packet p;
    Writer(p, Port::Mem, ch(MemChannel::Info), kLinkBitsVehicle)
        .u8(cmd(MemInfoCommand::Count))
        .u8(m.count);
    return p;
}

Decoded<MemCount> decodeMemCountReply(const Packet& p) {
    DecodeError e = checkCommand(p, Port::Mem, ch(MemChannel::Info), cmd(MemInfoCommand::Count));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 2);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<MemCount>(e);
    }
    return decodeOk(MemCount{p.data[1]});
}

Packet encodeMemInfoRequest(const MemInfoRequest& m) {
    Packet p;
    Writer(p, Port::Mem, ch(MemChannel::Info), kLinkBitsHost)
        .u8(cmd(MemInfoCommand::Details))
        .u8(m.id);
    return p;
}

Decoded<MemInfoRequest> decodeMemInfoRequest(const Packet& p) {
    DecodeError e = checkCommand(p, Port::Mem, ch(MemChannel::Info), cmd(MemInfoCommand::Details));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 2);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<MemInfoRequest>(e);
    }
    return decodeOk(MemInfoRequest{p.data[1]});
}

Packet encodeMemInfoReply(const MemInfo& m) {
    Packet p;
    Writer(p, Port::Mem, ch(MemChannel::Info), kLinkBitsVehicle)
        .u8(cmd(MemInfoCommand::Details))
        .u8(m.id)
        .u8(m.type)
        .u32(m.size_bytes)
        .bytes(m.serial);
    return p;
}

Decoded<MemInfo> decodeMemInfoReply(const Packet& p) {
    constexpr std::size_t kHead = 7;  // [2, id, type, size u32]
    constexpr std::size_t kMaxSerial = 12;
    const DecodeError e =
        checkCommand(p, Port::Mem, ch(MemChannel::Info), cmd(MemInfoCommand::Details));
    if (e != DecodeError::Ok) {
        return decodeFail<MemInfo>(e);
    }
    if (p.size < kHead + kMemSerialBytes) {
        return decodeFail<MemInfo>(DecodeError::TooShort);
    }
    if (p.size > kHead + kMaxSerial) {
        return decodeFail<MemInfo>(DecodeError::TooLong);
    }
    Reader r(p);
    r.u8();
    MemInfo m;
    m.id = r.u8();
    m.type = r.u8();
    m.size_bytes = r.u32();
    for (uint8_t& b : m.serial) {
        b = r.u8();
    }
    return decodeOk(m);
}

Packet encodeMemReadRequest(const MemReadRequest& m) {
    Packet p;
    Writer(p, Port::Mem, ch(MemChannel::Read), kLinkBitsHost).u8(m.id).u32(m.address).u8(m.length);
    return p;
}

Decoded<MemReadRequest> decodeMemReadRequest(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Mem, ch(MemChannel::Read));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 6);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<MemReadRequest>(e);
    }
    Reader r(p);
    const Head h = readHead(r);
    return decodeOk(MemReadRequest{h.id, h.address, r.u8()});
}

std::optional<Packet> encodeMemReadReply(const MemReadReply& m) {
    if (m.status != kMemStatusOk && m.data.size != 0) {
        return std::nullopt;  // a failed read carries no data
    }
    Packet p;
    Writer w(p, Port::Mem, ch(MemChannel::Read), kLinkBitsVehicle);
    w.u8(m.id).u32(m.address).u8(m.status).bytes(m.data.view());
    return w.ok() ? std::optional<Packet>(p) : std::nullopt;
}

Decoded<MemReadReply> decodeMemReadReply(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Mem, ch(MemChannel::Read));
    if (e == DecodeError::Ok && p.size < 6) {
        e = DecodeError::TooShort;
    }
    if (e == DecodeError::Ok && p.data[5] != kMemStatusOk && p.size != 6) {
        e = DecodeError::TooLong;
    }
    if (e != DecodeError::Ok) {
        return decodeFail<MemReadReply>(e);
    }
    Reader r(p);
    const Head h = readHead(r);
    MemReadReply m;
    m.id = h.id;
    m.address = h.address;
    m.status = r.u8();
    m.data.assign(r.restBytes());
    return decodeOk(m);
}

std::optional<Packet> encodeMemWriteRequest(const MemWriteRequest& m) {
    Packet p;
    Writer w(p, Port::Mem, ch(MemChannel::Write), kLinkBitsHost);
    w.u8(m.id).u32(m.address).bytes(m.data.view());
    return w.ok() ? std::optional<Packet>(p) : std::nullopt;
}

Decoded<MemWriteRequest> decodeMemWriteRequest(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Mem, ch(MemChannel::Write));
    if (e == DecodeError::Ok && p.size < 5) {
        e = DecodeError::TooShort;
    }
    if (e != DecodeError::Ok) {
        return decodeFail<MemWriteRequest>(e);
    }
    Reader r(p);
    const Head h = readHead(r);
    MemWriteRequest m;
    m.id = h.id;
    m.address = h.address;
    m.data.assign(r.restBytes());
    return decodeOk(m);
}

Packet encodeMemWriteReply(const MemWriteReply& m) {
    Packet p;
    Writer(p, Port::Mem, ch(MemChannel::Write), kLinkBitsVehicle)
        .u8(m.id)
        .u32(m.address)
        .u8(m.status);
    return p;
}

Decoded<MemWriteReply> decodeMemWriteReply(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Mem, ch(MemChannel::Write));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 6);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<MemWriteReply>(e);
    }
    Reader r(p);
    const Head h = readHead(r);
    return decodeOk(MemWriteReply{h.id, h.address, r.u8()});
}

void packPoly4d(const Poly4dPiece& piece, std::span<uint8_t, kPoly4dBytes> out) {
    std::size_t at = 0;
    auto put = [&](float v) {
        const auto bits = std::bit_cast<uint32_t>(v);
        for (int i = 0; i < 4; ++i) {
            out[at++] = static_cast<uint8_t>(bits >> (8 * i));
        }
    };
    for (const auto& axis : piece.axes) {
        for (float c : axis) {
            put(c);
        }
    }
    put(piece.duration_s);
}

Poly4dPiece unpackPoly4d(std::span<const uint8_t, kPoly4dBytes> in) {
    Reader r(in);
    Poly4dPiece piece;
    for (auto& axis : piece.axes) {
        for (float& c : axis) {
            c = r.f32();
        }
    }
    piece.duration_s = r.f32();
    return piece;
}

}  // namespace ns::crtp
