#include "core/crtp/hl_commander.hpp"

#include <cmath>
#include <initializer_list>

#include "core/crtp/wire.hpp"

namespace ns::crtp {
namespace {

constexpr uint8_t code(HlCommand c) {
    return static_cast<uint8_t>(c);
}

Writer start(Packet& p, HlCommand c) {
    Writer w(p, Port::SetpointHl, 0, kLinkBitsHost);
    w.u8(code(c));
    return w;
}

// Command byte and exact payload size (command byte included).
DecodeError head(const Packet& p, HlCommand c, std::size_t size) {
    const DecodeError e = checkCommand(p, Port::SetpointHl, 0, code(c));
    return e != DecodeError::Ok ? e : checkSize(p, size);
}

bool finite(std::initializer_list<float> values) {
    for (float v : values) {
        if (!std::isfinite(v)) {
            return false;
        }
    }
    return true;
}

template <class T>
Decoded<T> check(const T& m, std::initializer_list<float> values, bool ranges_ok) {
    if (!finite(values)) {
        return decodeFail<T>(DecodeError::NotFinite);
    }
    if (!ranges_ok) {
        return decodeFail<T>(DecodeError::OutOfRange);
    }
    return decodeOk(m);
}

Packet maskOnly(HlCommand c, const HlGroupMask& m) {
    Packet p;
    start(p, c).u8(m.group_mask);
    return p;
}

Decoded<HlGroupMask> decodeMaskOnly(const Packet& p, HlCommand c) {
    const DecodeError e = head(p, c, 2);
    if (e != DecodeError::Ok) {
        return decodeFail<HlGroupMask>(e);
    }
    return decodeOk(HlGroupMask{p.data[1]});
}

Packet takeoffLand(HlCommand c, const HlTakeoffLand& m) {
    Packet p;
    start(p, c).u8(m.group_mask).f32(m.height_m).f32(m.duration_s);
    return p;
}

Decoded<HlTakeoffLand> decodeTakeoffLand(const Packet& p, HlCommand c) {
    const DecodeError e = head(p, c, 10);
    if (e != DecodeError::Ok) {
        return decodeFail<HlTakeoffLand>(e);
    }
    Reader r(p);
    r.u8();
    HlTakeoffLand m;
    m.group_mask = r.u8();
    m.height_m = r.f32();
    m.duration_s = r.f32();
    return check(m, {m.height_m, m.duration_s}, m.duration_s >= 0.0f);
}

Packet takeoffLand2(HlCommand c, const HlTakeoffLand2& m) {
    Packet p;
    start(p, c)
        .u8(m.group_mask)
        .f32(m.height_m)
        .f32(m.yaw_rad)
        .boolean(m.use_current_yaw)
        .f32(m.duration_s);
    return p;
}

Decoded<HlTakeoffLand2> decodeTakeoffLand2(const Packet& p, HlCommand c) {
    const DecodeError e = head(p, c, 15);
    if (e != DecodeError::Ok) {
        return decodeFail<HlTakeoffLand2>(e);
    }
    Reader r(p);
    r.u8();
    HlTakeoffLand2 m;
    m.group_mask = r.u8();
    m.height_m = r.f32();
    m.yaw_rad = r.f32();
    m.use_current_yaw = r.boolean();
    m.duration_s = r.f32();
    return check(m, {m.height_m, m.yaw_rad, m.duration_s}, m.duration_s >= 0.0f);
}

Packet takeoffLandVelocity(HlCommand c, const HlTakeoffLandVelocity& m) {
    Packet p;
    start(p, c)
        .u8(m.group_mask)
        .f32(m.height_m)
        .boolean(m.height_is_relative)
        .f32(m.yaw_rad)
        .boolean(m.use_current_yaw)
        .f32(m.velocity_m_s);
    return p;
}

Decoded<HlTakeoffLandVelocity> decodeTakeoffLandVelocity(const Packet& p, HlCommand c) {
    const DecodeError e = head(p, c, 16);
    if (e != DecodeError::Ok) {
        return decodeFail<HlTakeoffLandVelocity>(e);
    }
    Reader r(p);
    r.u8();
    HlTakeoffLandVelocity m;
    m.group_mask = r.u8();
    m.height_m = r.f32();
    m.height_is_relative = r.boolean();
    m.yaw_rad = r.f32();
    m.use_current_yaw = r.boolean();
    m.velocity_m_s = r.f32();
    return check(m, {m.height_m, m.yaw_rad, m.velocity_m_s}, true);
}

Packet goTo(HlCommand c, const HlGoTo& m) {
    Packet p;
    Writer w = start(p, c);
    w.u8(m.group_mask).boolean(m.relative);
    if (c == HlCommand::GoTo2) {
        w.boolean(m.linear);
    }
    w.f32(m.x_m).f32(m.y_m).f32(m.z_m).f32(m.yaw_rad).f32(m.duration_s);
    return p;
}

Decoded<HlGoTo> decodeGoTo(const Packet& p, HlCommand c) {
    const bool v2 = c == HlCommand::GoTo2;
    const DecodeError e = head(p, c, v2 ? 24 : 23);
    if (e != DecodeError::Ok) {
        return decodeFail<HlGoTo>(e);
    }
    Reader r(p);
    r.u8();
    HlGoTo m;
    m.group_mask = r.u8();
    m.relative = r.boolean();
    m.linear = v2 ? r.boolean() : false;
    m.x_m = r.f32();
    m.y_m = r.f32();
    m.z_m = r.f32();
    m.yaw_rad = r.f32();
    m.duration_s = r.f32();
    return check(m, {m.x_m, m.y_m, m.z_m, m.yaw_rad, m.duration_s}, m.duration_s >= 0.0f);
}

Packet startTrajectory(HlCommand c, const HlStartTrajectory& m) {
    Packet p;
    Writer w = start(p, c);
    w.u8(m.group_mask).boolean(m.relative_position);
    if (c == HlCommand::StartTrajectory2) {
        w.boolean(m.relative_yaw);
    }
    w.boolean(m.reversed).u8(m.trajectory_id).f32(m.time_scale);
    return p;
}

Decoded<HlStartTrajectory> decodeStartTrajectory(const Packet& p, HlCommand c) {
    const bool v2 = c == HlCommand::StartTrajectory2;
    const DecodeError e = head(p, c, v2 ? 10 : 9);
    if (e != DecodeError::Ok) {
        return decodeFail<HlStartTrajectory>(e);
    }
    Reader r(p);
    r.u8();
    HlStartTrajectory m;
    m.group_mask = r.u8();
    m.relative_position = r.boolean();
    m.relative_yaw = v2 ? r.boolean() : false;
    m.reversed = r.boolean();
    m.trajectory_id = r.u8();
    m.time_scale = r.f32();
    return check(m, {m.time_scale}, m.time_scale > 0.0f);
}

}  // namespace

std::optional<HlCommand> hlCommandOf(const Packet& p) {
    if (checkRoute(p, Port::SetpointHl, 0) != DecodeError::Ok || p.size < 1 ||
        p.data[0] > code(HlCommand::StartTrajectory2)) {
        return std::nullopt;
    }
    return static_cast<HlCommand>(p.data[0]);
}

std::optional<uint8_t> hlGroupMaskOf(const Packet& p) {
    const auto c = hlCommandOf(p);
    if (!c || *c == HlCommand::DefineTrajectory || p.size < 2) {
        return std::nullopt;
    }
    return p.data[1];
}

Packet encodeHlSetGroupMask(const HlGroupMask& m) {
    return maskOnly(HlCommand::SetGroupMask, m);
}
Decoded<HlGroupMask> decodeHlSetGroupMask(const Packet& p) {
    return decodeMaskOnly(p, HlCommand::SetGroupMask);
}
Packet encodeHlStop(const HlGroupMask& m) {
    return maskOnly(HlCommand::Stop, m);
}
Decoded<HlGroupMask> decodeHlStop(const Packet& p) {
    return decodeMaskOnly(p, HlCommand::Stop);
}

Packet encodeHlTakeoff(const HlTakeoffLand& m) {
    return takeoffLand(HlCommand::Takeoff, m);
}
Decoded<HlTakeoffLand> decodeHlTakeoff(const Packet& p) {
    return decodeTakeoffLand(p, HlCommand::Takeoff);
}
Packet encodeHlLand(const HlTakeoffLand& m) {
    return takeoffLand(HlCommand::Land, m);
}
Decoded<HlTakeoffLand> decodeHlLand(const Packet& p) {
    return decodeTakeoffLand(p, HlCommand::Land);
}

Packet encodeHlTakeoff2(const HlTakeoffLand2& m) {
    return takeoffLand2(HlCommand::Takeoff2, m);
}
Decoded<HlTakeoffLand2> decodeHlTakeoff2(const Packet& p) {
    return decodeTakeoffLand2(p, HlCommand::Takeoff2);
}
Packet encodeHlLand2(const HlTakeoffLand2& m) {
    return takeoffLand2(HlCommand::Land2, m);
}
Decoded<HlTakeoffLand2> decodeHlLand2(const Packet& p) {
    return decodeTakeoffLand2(p, HlCommand::Land2);
}

Packet encodeHlTakeoffWithVelocity(const HlTakeoffLandVelocity& m) {
    return takeoffLandVelocity(HlCommand::TakeoffWithVelocity, m);
}
Decoded<HlTakeoffLandVelocity> decodeHlTakeoffWithVelocity(const Packet& p) {
    return decodeTakeoffLandVelocity(p, HlCommand::TakeoffWithVelocity);
}
Packet encodeHlLandWithVelocity(const HlTakeoffLandVelocity& m) {
    return takeoffLandVelocity(HlCommand::LandWithVelocity, m);
}
Decoded<HlTakeoffLandVelocity> decodeHlLandWithVelocity(const Packet& p) {
    return decodeTakeoffLandVelocity(p, HlCommand::LandWithVelocity);
}

Packet encodeHlGoTo(const HlGoTo& m) {
    return goTo(HlCommand::GoTo, m);
}
Decoded<HlGoTo> decodeHlGoTo(const Packet& p) {
    return decodeGoTo(p, HlCommand::GoTo);
}
Packet encodeHlGoTo2(const HlGoTo& m) {
    return goTo(HlCommand::GoTo2, m);
}
Decoded<HlGoTo> decodeHlGoTo2(const Packet& p) {
    return decodeGoTo(p, HlCommand::GoTo2);
}

Packet encodeHlSpiral(const HlSpiral& m) {
    Packet p;
    start(p, HlCommand::Spiral)
        .u8(m.group_mask)
        .boolean(m.sideways)
        .boolean(m.clockwise)
        .f32(m.phi_rad)
        .f32(m.r0_m)
        .f32(m.rf_m)
        .f32(m.dz_m)
        .f32(m.duration_s);
    return p;
}

Decoded<HlSpiral> decodeHlSpiral(const Packet& p) {
    const DecodeError e = head(p, HlCommand::Spiral, 24);
    if (e != DecodeError::Ok) {
        return decodeFail<HlSpiral>(e);
    }
    Reader r(p);
    r.u8();
    HlSpiral m;
    m.group_mask = r.u8();
    m.sideways = r.boolean();
    m.clockwise = r.boolean();
    m.phi_rad = r.f32();
    m.r0_m = r.f32();
    m.rf_m = r.f32();
    m.dz_m = r.f32();
    m.duration_s = r.f32();
    return check(m, {m.phi_rad, m.r0_m, m.rf_m, m.dz_m, m.duration_s}, m.duration_s >= 0.0f);
}

Packet encodeHlStartTrajectory(const HlStartTrajectory& m) {
    return startTrajectory(HlCommand::StartTrajectory, m);
}
Decoded<HlStartTrajectory> decodeHlStartTrajectory(const Packet& p) {
    return decodeStartTrajectory(p, HlCommand::StartTrajectory);
}
Packet encodeHlStartTrajectory2(const HlStartTrajectory& m) {
    return startTrajectory(HlCommand::StartTrajectory2, m);
}
Decoded<HlStartTrajectory> decodeHlStartTrajectory2(const Packet& p) {
    return decodeStartTrajectory(p, HlCommand::StartTrajectory2);
}

Packet encodeHlDefineTrajectory(const HlDefineTrajectory& m) {
    Packet p;
    start(p, HlCommand::DefineTrajectory)
        .u8(m.trajectory_id)
        .u8(m.location)
        .u8(m.type)
        .u32(m.offset)
        .u8(m.n_pieces);
    return p;
}

Decoded<HlDefineTrajectory> decodeHlDefineTrajectory(const Packet& p) {
    const DecodeError e = head(p, HlCommand::DefineTrajectory, 9);
    if (e != DecodeError::Ok) {
        return decodeFail<HlDefineTrajectory>(e);
    }
    Reader r(p);
    r.u8();
    HlDefineTrajectory m;
    m.trajectory_id = r.u8();
    m.location = r.u8();
    m.type = r.u8();
    m.offset = r.u32();
    m.n_pieces = r.u8();
    if (m.type > 1) {
        return decodeFail<HlDefineTrajectory>(DecodeError::OutOfRange);
    }
    return decodeOk(m);
}

Packet encodeHlReply(const Packet& request, uint8_t result) {
    Packet p;
    Writer w(p, Port::SetpointHl, 0, kLinkBitsVehicle);
    const auto req = request.payload();
    for (std::size_t i = 0; i < 3; ++i) {
        w.u8(i < req.size() ? req[i] : 0);
    }
    w.u8(result);
    return p;
}

Decoded<HlReply> decodeHlReply(const Packet& p) {
    DecodeError e = checkRoute(p, Port::SetpointHl, 0);
    if (e == DecodeError::Ok) {
        e = checkSize(p, 4);
    }
    if (e != DecodeError::Ok) {
        return decodeFail<HlReply>(e);
    }
    return decodeOk(HlReply{p.data[0], p.data[1], p.data[2], p.data[3]});
}

}  // namespace ns::crtp
