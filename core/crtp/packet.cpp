#include "core/crtp/packet.hpp"

namespace ns::crtp {

std::optional<Packet> packetFromBytes(std::span<const uint8_t> wire) {
    if (wire.empty() || wire.size() > kMaxWireBytes) {
        return std::nullopt;
    }
    Packet p;
    p.header = wire[0];
    p.size = static_cast<uint8_t>(wire.size() - 1);
    for (std::size_t i = 1; i < wire.size(); ++i) {
        p.data[i - 1] = wire[i];
    }
    return p;
}

std::size_t packetToBytes(const Packet& packet, std::span<uint8_t, kMaxWireBytes> out) {
    if (!packet.sizeValid()) {
        return 0;
    }
    out[0] = packet.header;
    for (std::size_t i = 0; i < packet.size; ++i) {
        out[i + 1] = packet.data[i];
    }
    return packet.size + 1u;
}

const char* toString(DecodeError e) {
    switch (e) {
        case DecodeError::Ok:
            return "ok";
        case DecodeError::WrongPort:
            return "wrong port";
        case DecodeError::WrongChannel:
            return "wrong channel";
        case DecodeError::WrongCommand:
            return "wrong command";
        case DecodeError::BadSize:
            return "bad size field";
        case DecodeError::TooShort:
            return "too short";
        case DecodeError::TooLong:
            return "too long";
        case DecodeError::BadLength:
            return "bad item count";
        case DecodeError::NotFinite:
            return "not finite";
        case DecodeError::OutOfRange:
            return "out of range";
        case DecodeError::BadString:
            return "bad string";
    }
    return "?";
}

DecodeError checkRoute(const Packet& p, Port port, uint8_t channel) {
    if (!p.sizeValid()) {
        return DecodeError::BadSize;
    }
    if (p.port() != port) {
        return DecodeError::WrongPort;
    }
    if (p.channel() != channel) {
        return DecodeError::WrongChannel;
    }
    return DecodeError::Ok;
}

DecodeError checkCommand(const Packet& p, Port port, uint8_t channel, uint8_t command) {
    const DecodeError e = checkRoute(p, port, channel);
    if (e != DecodeError::Ok) {
        return e;
    }
    if (p.size < 1) {
        return DecodeError::TooShort;
    }
    if (p.data[0] != command) {
        return DecodeError::WrongCommand;
    }
    return DecodeError::Ok;
}

DecodeError checkSize(const Packet& p, std::size_t expected) {
    if (p.size < expected) {
        return DecodeError::TooShort;
    }
    if (p.size > expected) {
        return DecodeError::TooLong;
    }
    return DecodeError::Ok;
}

}  // namespace ns::crtp
