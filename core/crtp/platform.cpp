#include "core/crtp/platform.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t ch(PlatformChannel c) {
    return static_cast<uint8_t>(c);
}
constexpr uint8_t cmd(PlatformCommand c) {
    return static_cast<uint8_t>(c);
}
constexpr uint8_t cmd(VersionCommand c) {
    return static_cast<uint8_t>(c);
}

Packet textReply(VersionCommand c, std::string_view text) {
    Packet p;
    Writer(p, Port::Platform, ch(PlatformChannel::Version), kLinkBitsVehicle)
        .u8(cmd(c))
        .text(text.substr(0, kMaxPayload - 1));
    return p;
}

Decoded<PlatformText> decodeTextReply(const Packet& p, VersionCommand c) {
    const DecodeError e = checkCommand(p, Port::Platform, ch(PlatformChannel::Version), cmd(c));
    if (e != DecodeError::Ok) {
        return decodeFail<PlatformText>(e);
    }
    Reader r(p);
    r.u8();
    PlatformText t;
    r.rest(t);
    // The firmware sends no NUL, but a client that pads with NULs is read up to the first one.
    for (uint8_t i = 0; i < t.length; ++i) {
        if (t.chars[i] == '\0') {
            t.length = i;
            break;
        }
    }
    if (!isPrintableName(t.view())) {
        return decodeFail<PlatformText>(DecodeError::BadString);
    }
    return decodeOk(t);
}

Packet commandWithFlag(PlatformCommand c, bool flag) {
    Packet p;
    Writer(p, Port::Platform, ch(PlatformChannel::Command), kLinkBitsHost).u8(cmd(c)).boolean(flag);
    return p;
}

Decoded<bool> decodeCommandWithFlag(const Packet& p, PlatformCommand c) {
    DecodeError e = checkCommand(p, Port::Platform, ch(PlatformChannel::Command), cmd(c));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 2);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<bool>(e);
    }
    return decodeOk(p.data[1] != 0);
}

Packet statusReply(PlatformCommand c, const PlatformStatusReply& m) {
    Packet p;
    Writer(p, Port::Platform, ch(PlatformChannel::Command), kLinkBitsVehicle)
        .u8(cmd(c))
        .boolean(m.success)
        .boolean(m.state);
    return p;
}

Decoded<PlatformStatusReply> decodeStatusReply(const Packet& p, PlatformCommand c) {
    DecodeError e = checkCommand(p, Port::Platform, ch(PlatformChannel::Command), cmd(c));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 3);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<PlatformStatusReply>(e);
    }
    return decodeOk(PlatformStatusReply{p.data[1] != 0, p.data[2] != 0});
}

}  // namespace

Packet encodeVersionRequest(VersionCommand c) {
    Packet p;
    Writer(p, Port::Platform, ch(PlatformChannel::Version), kLinkBitsHost).u8(cmd(c));
    return p;
}

Decoded<Empty> decodeVersionRequest(const Packet& p, VersionCommand c) {
    DecodeError e = checkCommand(p, Port::Platform, ch(PlatformChannel::Version), cmd(c));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return Decoded<Empty>{e, {}};
}

Packet encodeProtocolVersionReply(int32_t version) {
    Packet p;
    Writer(p, Port::Platform, ch(PlatformChannel::Version), kLinkBitsVehicle)
        .u8(cmd(VersionCommand::GetProtocolVersion))
        .i32(version);
    return p;
}

Decoded<int32_t> decodeProtocolVersionReply(const Packet& p) {
    DecodeError e = checkCommand(p, Port::Platform, ch(PlatformChannel::Version),
                                 cmd(VersionCommand::GetProtocolVersion));
    if (e != DecodeError::Ok) {
        return decodeFail<int32_t>(e);
    }
    // The firmware docs describe a 1-byte version, the code sends 4 bytes: accept both.
    if (p.size == 2) {
        return decodeOk(static_cast<int32_t>(p.data[1]));
    }
    e = checkSize(p, 5);
    if (e != DecodeError::Ok) {
        return decodeFail<int32_t>(e);
    }
    Reader r(p);
    r.u8();
    const int32_t v = r.i32();
    if (v < 0) {
        return decodeFail<int32_t>(DecodeError::OutOfRange);
    }
    return decodeOk(v);
}

Packet encodeFirmwareVersionReply(std::string_view tag) {
    return textReply(VersionCommand::GetFirmwareVersion, tag);
}
Decoded<PlatformText> decodeFirmwareVersionReply(const Packet& p) {
    return decodeTextReply(p, VersionCommand::GetFirmwareVersion);
}
Packet encodeDeviceTypeNameReply(std::string_view name) {
    return textReply(VersionCommand::GetDeviceTypeName, name);
}
Decoded<PlatformText> decodeDeviceTypeNameReply(const Packet& p) {
    return decodeTextReply(p, VersionCommand::GetDeviceTypeName);
}

Packet encodePlatformArmRequest(bool arm) {
    return commandWithFlag(PlatformCommand::RequestArming, arm);
}
Decoded<bool> decodePlatformArmRequest(const Packet& p) {
    return decodeCommandWithFlag(p, PlatformCommand::RequestArming);
}

Packet encodePlatformRecoverRequest() {
    Packet p;
    Writer(p, Port::Platform, ch(PlatformChannel::Command), kLinkBitsHost)
        .u8(cmd(PlatformCommand::RequestCrashRecovery));
    return p;
}

Decoded<Empty> decodePlatformRecoverRequest(const Packet& p) {
    DecodeError e = checkCommand(p, Port::Platform, ch(PlatformChannel::Command),
                                 cmd(PlatformCommand::RequestCrashRecovery));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return Decoded<Empty>{e, {}};
}

Packet encodeContinuousWave(bool enable) {
    return commandWithFlag(PlatformCommand::SetContinuousWave, enable);
}
Decoded<bool> decodeContinuousWave(const Packet& p) {
    return decodeCommandWithFlag(p, PlatformCommand::SetContinuousWave);
}

Packet encodePlatformArmReply(const PlatformStatusReply& m) {
    return statusReply(PlatformCommand::RequestArming, m);
}
Decoded<PlatformStatusReply> decodePlatformArmReply(const Packet& p) {
    return decodeStatusReply(p, PlatformCommand::RequestArming);
}
Packet encodePlatformRecoverReply(const PlatformStatusReply& m) {
    return statusReply(PlatformCommand::RequestCrashRecovery, m);
}
Decoded<PlatformStatusReply> decodePlatformRecoverReply(const Packet& p) {
    return decodeStatusReply(p, PlatformCommand::RequestCrashRecovery);
}

std::optional<Packet> encodeAppChannel(std::span<const uint8_t> data, bool from_vehicle) {
    Packet p;
    Writer w(p, Port::Platform, ch(PlatformChannel::App),
             from_vehicle ? kLinkBitsVehicle : kLinkBitsHost);
    w.bytes(data);
    if (!w.ok()) {
        return std::nullopt;
    }
    return p;
}

Decoded<ByteBuffer<kMaxPayload>> decodeAppChannel(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Platform, ch(PlatformChannel::App));
    if (e != DecodeError::Ok) {
        return decodeFail<ByteBuffer<kMaxPayload>>(e);
    }
    ByteBuffer<kMaxPayload> b;
    b.assign(p.payload());
    return decodeOk(b);
}

}  // namespace ns::crtp
