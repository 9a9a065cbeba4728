#include "core/crtp/supervisor.hpp"

#include "core/crtp/wire.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t kInfo = static_cast<uint8_t>(SupervisorChannel::Info);
constexpr uint8_t kCommand = static_cast<uint8_t>(SupervisorChannel::Command);
constexpr uint8_t code(SupervisorCommand c) {
    return static_cast<uint8_t>(c);
}
constexpr uint8_t code(SupervisorQuery q) {
    return static_cast<uint8_t>(q);
}

constexpr bool queryValid(uint8_t q) {
    return q >= code(SupervisorQuery::CanBeArmed) && q <= code(SupervisorQuery::StateBitfield);
}

Packet bare(SupervisorCommand c) {
    Packet p;
    Writer(p, Port::Supervisor, kCommand, kLinkBitsHost).u8(code(c));
    return p;
}

Decoded<Empty> decodeBare(const Packet& p, SupervisorCommand c) {
    DecodeError e = checkCommand(p, Port::Supervisor, kCommand, code(c));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    return Decoded<Empty>{e, {}};
}

}  // namespace

Packet encodeSupervisorQuery(SupervisorQuery q) {
    Packet p;
    Writer(p, Port::Supervisor, kInfo, kLinkBitsHost).u8(code(q));
    return p;
}

Decoded<SupervisorQuery> decodeSupervisorQuery(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Supervisor, kInfo);
    if (e == DecodeError::Ok) {
        e = checkSize(p, 1);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<SupervisorQuery>(e);
    }
    if (!queryValid(p.data[0])) {
        return decodeFail<SupervisorQuery>(DecodeError::WrongCommand);
    }
    return decodeOk(static_cast<SupervisorQuery>(p.data[0]));
}

Packet encodeSupervisorQueryReply(SupervisorQuery q, uint16_t bitfield) {
    Packet p;
    Writer w(p, Port::Supervisor, kInfo, kLinkBitsVehicle);
    w.u8(static_cast<uint8_t>(kSupervisorResponse | code(q)));
    if (q == SupervisorQuery::StateBitfield) {
        w.u16(bitfield);
    } else {
        w.u8(static_cast<uint8_t>((bitfield >> (code(q) - 1u)) & 1u));
    }
    return p;
}

Decoded<SupervisorQueryReply> decodeSupervisorQueryReply(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Supervisor, kInfo);
    if (e != DecodeError::Ok) {
        return decodeFail<SupervisorQueryReply>(e);
    }
    if (p.size < 1) {
        return decodeFail<SupervisorQueryReply>(DecodeError::TooShort);
    }
    const uint8_t c = p.data[0];
    if ((c & kSupervisorResponse) == 0 || !queryValid(c & 0x7Fu)) {
        return decodeFail<SupervisorQueryReply>(DecodeError::WrongCommand);
    }
    SupervisorQueryReply m;
    m.query = static_cast<SupervisorQuery>(c & 0x7Fu);
    const bool bitfield = m.query == SupervisorQuery::StateBitfield;
    const DecodeError s = checkSize(p, bitfield ? 3 : 2);
    if (s != DecodeError::Ok) {
        return decodeFail<SupervisorQueryReply>(s);
    }
    if (bitfield) {
        m.value = static_cast<uint16_t>(p.data[1] | (p.data[2] << 8));
    } else {
        if (p.data[1] > 1) {
            return decodeFail<SupervisorQueryReply>(DecodeError::OutOfRange);
        }
        m.value = p.data[1];
    }
    return decodeOk(m);
}

Packet encodeSupervisorArm(bool arm) {
    Packet p;
    Writer(p, Port::Supervisor, kCommand, kLinkBitsHost)
        .u8(code(SupervisorCommand::Arm))
        .boolean(arm);
    return p;
}

Decoded<bool> decodeSupervisorArm(const Packet& p) {
    DecodeError e = checkCommand(p, Port::Supervisor, kCommand, code(SupervisorCommand::Arm));
    if (e == DecodeError::Ok) {
        e = checkSize(p, 2);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<bool>(e);
    }
    return decodeOk(p.data[1] != 0);
}

Packet encodeSupervisorRecover() {
    return bare(SupervisorCommand::Recover);
}
Decoded<Empty> decodeSupervisorRecover(const Packet& p) {
    return decodeBare(p, SupervisorCommand::Recover);
}
Packet encodeSupervisorEmergencyStop() {
    return bare(SupervisorCommand::EmergencyStop);
}
Decoded<Empty> decodeSupervisorEmergencyStop(const Packet& p) {
    return decodeBare(p, SupervisorCommand::EmergencyStop);
}
Packet encodeSupervisorWatchdog() {
    return bare(SupervisorCommand::EmergencyStopWatchdog);
}
Decoded<Empty> decodeSupervisorWatchdog(const Packet& p) {
    return decodeBare(p, SupervisorCommand::EmergencyStopWatchdog);
}

std::optional<Packet> encodeSupervisorCommandReply(const SupervisorCommandReply& m) {
    if (m.command != SupervisorCommand::Arm && m.command != SupervisorCommand::Recover) {
        return std::nullopt;  // e-stop and watchdog are never answered
    }
    Packet p;
    Writer(p, Port::Supervisor, kCommand, kLinkBitsVehicle)
        .u8(static_cast<uint8_t>(kSupervisorResponse | code(m.command)))
        .boolean(m.success)
        .boolean(m.state);
    return p;
}

Decoded<SupervisorCommandReply> decodeSupervisorCommandReply(const Packet& p) {
    DecodeError e = checkRoute(p, Port::Supervisor, kCommand);
    if (e == DecodeError::Ok && p.size < 1) {
        e = DecodeError::TooShort;
    }
    if (e != DecodeError::Ok) {
        return decodeFail<SupervisorCommandReply>(e);
    }
    const uint8_t c = p.data[0];
    if (c != (kSupervisorResponse | code(SupervisorCommand::Arm)) &&
        c != (kSupervisorResponse | code(SupervisorCommand::Recover))) {
        return decodeFail<SupervisorCommandReply>(DecodeError::WrongCommand);
    }
    e = checkSize(p, 3);
    if (e != DecodeError::Ok) {
        return decodeFail<SupervisorCommandReply>(e);
    }
    return decodeOk(SupervisorCommandReply{static_cast<SupervisorCommand>(c & 0x7Fu),
                                           p.data[1] != 0, p.data[2] != 0});
}

}  // namespace ns::crtp
