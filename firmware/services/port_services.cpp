#include "firmware/services/port_services.hpp"

#include <cmath>

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/link.hpp"
#include "core/crtp/localization.hpp"
#include "core/crtp/packed_setpoint.hpp"
#include "core/crtp/platform.hpp"
#include "core/crtp/setpoint.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/crtp/supervisor.hpp"
#include "firmware/version.hpp"

namespace ns::fw {
namespace {

// An echo of the request with the vehicle's link bits (what the firmware's in-place replies are).
crtp::Packet echoOf(const crtp::Packet& in) {
    crtp::Packet p = in;
    p.setLinkBits(crtp::kLinkBitsVehicle);
    return p;
}

float yawOf(const crtp::WireQuat& q) {
    return std::atan2(2.0f * (q.w * q.z + q.x * q.y), 1.0f - 2.0f * (q.y * q.y + q.z * q.z));
}

constexpr float kThrustFullScale = 65535.0f;

// CPPM channels (1000..2000 µs, mid 1500) to [−1, 1]; the stock defaults of params cppm.*.
constexpr float kCppmAngle_deg = 50.0f;
constexpr float kCppmRate_deg_s = 720.0f;
constexpr float kCppmYawRate_deg_s = 400.0f;
float cppmUnit(std::uint16_t us) {
    const float u = (static_cast<float>(us) - 1500.0f) / 500.0f;
    return u < -1.0f ? -1.0f : (u > 1.0f ? 1.0f : u);
}

}  // namespace

// --- link -------------------------------------------------------------------------------------

void LinkService::handle(const crtp::Packet& in) {
    switch (static_cast<crtp::LinkChannel>(in.channel())) {
        case crtp::LinkChannel::Echo:
            if (!crtp::decodeEcho(in)) {
                reject();
                return;
            }
            accepted();
            reply(crtp::echoReply(in));
            return;
        case crtp::LinkChannel::Source:
            if (!crtp::decodeSourceRequest(in)) {
                reject();
                return;
            }
            accepted();
            reply(crtp::encodeSourceReply());
            return;
        case crtp::LinkChannel::Sink:
            accepted();
            return;
        case crtp::LinkChannel::Null:
            return;  // polls and side channels: not for the CRTP stack
    }
}

// --- platform ---------------------------------------------------------------------------------

void PlatformService::handle(const crtp::Packet& in) {
    using crtp::PlatformChannel;
    using crtp::VersionCommand;
    switch (static_cast<PlatformChannel>(in.channel())) {
        case PlatformChannel::Version:
            if (crtp::decodeVersionRequest(in, VersionCommand::GetProtocolVersion)) {
                accepted();
                reply(crtp::encodeProtocolVersionReply(crtp::kProtocolVersion));
            } else if (crtp::decodeVersionRequest(in, VersionCommand::GetFirmwareVersion)) {
                accepted();
                reply(crtp::encodeFirmwareVersionReply(firmwareVersion()));
            } else if (crtp::decodeVersionRequest(in, VersionCommand::GetDeviceTypeName)) {
                accepted();
                reply(crtp::encodeDeviceTypeNameReply(device_));
            } else {
                reject();
            }
            return;
        case PlatformChannel::Command: {
            if (const auto arm = crtp::decodePlatformArmRequest(in)) {
                accepted();
                crtp::PlatformStatusReply r;
                r.success = supervisor_.requestArming(arm.value);
                r.state = supervisor_.armed();
                reply(crtp::encodePlatformArmReply(r));
            } else if (crtp::decodePlatformRecoverRequest(in)) {
                accepted();
                crtp::PlatformStatusReply r;
                r.success = supervisor_.requestRecovery();
                r.state = !supervisor_.crashed();
                reply(crtp::encodePlatformRecoverReply(r));
            } else if (crtp::decodeContinuousWave(in)) {
                accepted();  // a radio test mode: acknowledged, never switched on in simulation
                reply(echoOf(in));
            } else if (in.size == 2 && in.data[0] == static_cast<std::uint8_t>(
                                                         crtp::PlatformCommand::UserNotification)) {
                accepted();  // LED / sound notification: nothing to show
            } else {
                reject();
            }
            return;
        }
        case PlatformChannel::App:
            if (crtp::decodeAppChannel(in)) {
                accepted();
                ++app_packets_;  // no onboard app to deliver to
            } else {
                reject();
            }
            return;
        default:
            reject();
            return;
    }
}

// --- supervisor -------------------------------------------------------------------------------

std::uint16_t SupervisorService::bits() const {
    return supervisor_.bits(commander_.hlActive(), commander_.hlFinished(),
                            commander_.hlDisabled());
}

void SupervisorService::handle(const crtp::Packet& in) {
    using crtp::SupervisorChannel;
    if (static_cast<SupervisorChannel>(in.channel()) == SupervisorChannel::Info) {
        const auto q = crtp::decodeSupervisorQuery(in);
        if (!q) {
            reject();
            return;
        }
        accepted();
        reply(crtp::encodeSupervisorQueryReply(q.value, bits()));
        return;
    }
    if (static_cast<SupervisorChannel>(in.channel()) != SupervisorChannel::Command) {
        reject();
        return;
    }
    if (const auto arm = crtp::decodeSupervisorArm(in)) {
        accepted();
        crtp::SupervisorCommandReply r;
        r.command = crtp::SupervisorCommand::Arm;
        r.success = supervisor_.requestArming(arm.value);
        r.state = supervisor_.armed();
        if (auto p = crtp::encodeSupervisorCommandReply(r)) {
            reply(*p);
        }
    } else if (crtp::decodeSupervisorRecover(in)) {
        accepted();
        crtp::SupervisorCommandReply r;
        r.command = crtp::SupervisorCommand::Recover;
        r.success = supervisor_.requestRecovery();
        r.state = !supervisor_.crashed();
        if (auto p = crtp::encodeSupervisorCommandReply(r)) {
            reply(*p);
        }
    } else if (crtp::decodeSupervisorEmergencyStop(in)) {
        accepted();
        supervisor_.emergencyStop(StopReason::Command);
    } else if (crtp::decodeSupervisorWatchdog(in)) {
        accepted();
        supervisor_.watchdogKeepAlive(now_ms_);
    } else {
        reject();
    }
}

// --- commander --------------------------------------------------------------------------------

void CommanderService::handle(const crtp::Packet& in) {
    if (in.port() == crtp::Port::Setpoint) {
        handleRpyt(in);
    } else {
        handleGeneric(in);
    }
}

void CommanderService::handleRpyt(const crtp::Packet& in) {
    const auto m = crtp::decodeRpyt(in);
    if (!m) {
        reject();
        return;
    }
    accepted();
    // Thrust lock: zero thrust until a zero-thrust packet arrived (docs/crtp.md, docs/protocol.md).
    if (m.value.thrust == 0) {
        commander_.unlockThrust();
    }
    const std::uint16_t thrust =
        commander_.thrustLocked() ? 0 : crtp::rpytEffectiveThrust(m.value.thrust);
    AttitudeCommand c;
    c.roll_rad = degToRad(m.value.roll);
    c.pitch_rad = -degToRad(m.value.pitch);     // the wire's pitch is the legacy (nose-up) one
    c.yaw_rate_rad_s = -degToRad(m.value.yaw);  // rate mode: the firmware negates yaw
    c.vertical = AttitudeCommand::Vertical::Thrust;
    c.thrust_frac = static_cast<float>(thrust) / kThrustFullScale;
    commander_.attitude(c, now_ms_);
}

// Nanoswarm packed setpoints (broadcast): only our own item counts; a packet for others is still
// a valid packet, not a rejection.
void CommanderService::handlePacked(const crtp::Packet& in) {
    const auto m = crtp::decodePackedSetpoints(in);
    if (!m) {
        reject();
        return;
    }
    accepted();
    for (std::uint8_t i = 0; i < m->count; ++i) {
        const crtp::PackedSetpoint& it = m->items[i];
        if (it.id != id_) {
            continue;
        }
        Setpoint sp;
        sp.position_m = Vec3(it.position_m[0], it.position_m[1], it.position_m[2]);
        sp.velocity_m_s = Vec3(it.velocity_m_s[0], it.velocity_m_s[1], it.velocity_m_s[2]);
        sp.yaw_rad = 0.0f;
        commander_.position(sp, now_ms_);
        return;
    }
}

void CommanderService::handleGeneric(const crtp::Packet& in) {
    if (in.channel() == static_cast<std::uint8_t>(crtp::GenericChannel::Meta)) {
        if (crtp::decodeNotifySetpointStop(in)) {
            accepted();
            commander_.notifySetpointStop(now_ms_);
        } else {
            reject();
        }
        return;
    }
    if (in.channel() == crtp::kPackedSetpointChannel) {
        handlePacked(in);
        return;
    }
    if (in.channel() != static_cast<std::uint8_t>(crtp::GenericChannel::Setpoint)) {
        reject();
        return;
    }
    const auto type = crtp::genericSetpointType(in);
    if (!type || !handleGenericSetpoint(*type, in)) {
        reject();
    }
}

// One handler per generic setpoint type; each returns false when the packet does not decode.
bool CommanderService::handleGenericSetpoint(crtp::GenericType type, const crtp::Packet& in) {
    using crtp::GenericType;
    switch (type) {
        case GenericType::Stop:
            return genericStop(in);
        case GenericType::VelocityWorldLegacy:
        case GenericType::VelocityWorld:
            return genericVelocityWorld(in);
        case GenericType::ZDistanceLegacy:
        case GenericType::ZDistance:
            return genericZDistance(in);
        case GenericType::CppmEmu:
            return genericCppmEmu(in);
        case GenericType::AltHold:
            return genericAltHold(in);
        case GenericType::HoverLegacy:
        case GenericType::Hover:
            return genericHover(in);
        case GenericType::FullState:
            return genericFullState(in);
        case GenericType::Position:
            return genericPosition(in);
        case GenericType::Manual:
            return genericManual(in);
    }
    return false;
}

bool CommanderService::genericStop(const crtp::Packet& in) {
    if (!crtp::decodeStopSetpoint(in)) {
        return false;
    }
    accepted();
    commander_.stop(now_ms_);
    return true;
}

bool CommanderService::genericVelocityWorld(const crtp::Packet& in) {
    const auto m = crtp::decodeVelocityWorld(in);
    if (!m) {
        return false;
    }
    accepted();
    commander_.velocityWorld(Vec3(m->vx_m_s, m->vy_m_s, m->vz_m_s), degToRad(m->yaw_rate_deg_s),
                             now_ms_);
    return true;
}

bool CommanderService::genericZDistance(const crtp::Packet& in) {
    const auto m = crtp::decodeZDistance(in);
    if (!m) {
        return false;
    }
    accepted();
    AttitudeCommand c;
    c.roll_rad = degToRad(m->roll_deg);
    c.pitch_rad = -degToRad(m->pitch_deg);
    c.yaw_rate_rad_s = degToRad(m->yaw_rate_deg_s);
    c.vertical = AttitudeCommand::Vertical::Height;
    c.z_m = m->z_m;
    commander_.attitude(c, now_ms_);
    return true;
}

bool CommanderService::genericCppmEmu(const crtp::Packet& in) {
    const auto m = crtp::decodeCppmEmu(in);
    if (!m) {
        return false;
    }
    accepted();
    AttitudeCommand c;
    c.rates = m->num_aux > 0 && m->aux[0] < 1500;
    const float scale = c.rates ? kCppmRate_deg_s : kCppmAngle_deg;
    c.roll_rad = degToRad(cppmUnit(m->roll) * scale);
    c.pitch_rad = degToRad(cppmUnit(m->pitch) * scale);
    c.yaw_rate_rad_s = -degToRad(cppmUnit(m->yaw) * kCppmYawRate_deg_s);
    c.vertical = AttitudeCommand::Vertical::Thrust;
    const float t = (static_cast<float>(m->thrust) - 1000.0f) / 1000.0f;
    c.thrust_frac = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
    commander_.attitude(c, now_ms_);
    return true;
}

bool CommanderService::genericAltHold(const crtp::Packet& in) {
    const auto m = crtp::decodeAltHold(in);
    if (!m) {
        return false;
    }
    accepted();
    AttitudeCommand c;
    c.roll_rad = degToRad(m->roll);
    c.pitch_rad = -degToRad(m->pitch);
    c.yaw_rate_rad_s = degToRad(m->yaw_rate_deg_s);
    c.vertical = AttitudeCommand::Vertical::Speed;
    c.vz_m_s = m->vz_m_s;
    commander_.attitude(c, now_ms_);
    return true;
}

bool CommanderService::genericHover(const crtp::Packet& in) {
    const auto m = crtp::decodeHover(in);
    if (!m) {
        return false;
    }
    accepted();
    commander_.hover(m->vx_m_s, m->vy_m_s, degToRad(m->yaw_rate_deg_s), m->z_m, now_ms_);
    return true;
}

bool CommanderService::genericFullState(const crtp::Packet& in) {
    const auto m = crtp::decodeFullState(in);
    if (!m) {
        return false;
    }
    accepted();
    Setpoint sp;
    sp.position_m = Vec3(m->position_m[0], m->position_m[1], m->position_m[2]);
    sp.velocity_m_s = Vec3(m->velocity_m_s[0], m->velocity_m_s[1], m->velocity_m_s[2]);
    sp.accel_m_s2 = Vec3(m->accel_m_s2[0], m->accel_m_s2[1], m->accel_m_s2[2]);
    sp.yaw_rad = yawOf(m->attitude);
    sp.yaw_rate_rad_s = m->rate_rad_s[2];
    commander_.position(sp, now_ms_);
    return true;
}

bool CommanderService::genericPosition(const crtp::Packet& in) {
    const auto m = crtp::decodePositionSetpoint(in);
    if (!m) {
        return false;
    }
    accepted();
    Setpoint sp;
    sp.position_m = Vec3(m->x_m, m->y_m, m->z_m);
    sp.yaw_rad = degToRad(m->yaw_deg);
    commander_.position(sp, now_ms_);
    return true;
}

bool CommanderService::genericManual(const crtp::Packet& in) {
    const auto m = crtp::decodeManualSetpoint(in);
    if (!m) {
        return false;
    }
    accepted();
    AttitudeCommand c;
    c.rates = m->rate;
    c.roll_rad = degToRad(m->roll);
    c.pitch_rad = -degToRad(m->pitch);  // cflib sends −pitch, as for RPYT
    c.yaw_rate_rad_s = degToRad(m->yaw_rate_deg_s);
    c.vertical = AttitudeCommand::Vertical::Thrust;
    c.thrust_frac = static_cast<float>(crtp::rpytEffectiveThrust(m->thrust)) / kThrustFullScale;
    commander_.attitude(c, now_ms_);
    return true;
}

// --- high-level commander ---------------------------------------------------------------------

std::uint8_t HlCommanderService::defineTrajectory(const crtp::HlDefineTrajectory& m) {
    TrajectoryDescription d;
    d.location = m.location;
    d.type = m.type;
    d.offset = m.offset;
    d.n_pieces = m.n_pieces;
    // ENOEXEC is the stock answer for a bad id; pieces outside the memory get it too.
    return trajectories_.define(m.trajectory_id, d, memory_.size()) ? 0 : kErrNoExec;
}

std::uint8_t HlCommanderService::startTrajectory(const crtp::HlStartTrajectory& m) {
    const auto d = trajectories_.find(m.trajectory_id);
    if (!d) {
        // Stock answers 0 and does nothing; a script must learn that nothing flies.
        commander_.console().print("HL: trajectory refused: id not defined\n");
        return kErrNoExec;
    }
    if (d->type != TrajectoryTable::kTypePoly4d) {
        commander_.console().print("HL: trajectory refused: compressed format not supported\n");
        return kErrNoExec;
    }
    auto& pieces = pieces_;  // a member: 4 KB is too much for a task stack
    if (d->n_pieces > pieces.size()) {
        return kErrNoExec;
    }
    for (std::uint32_t i = 0; i < d->n_pieces; ++i) {
        const auto p = memory_.poly4d(d->offset, i);
        if (!p) {
            return kErrNoExec;  // defined inside the memory, so not reached
        }
        pieces[i] = *p;
    }
    TrajectoryStart how;
    how.time_scale = m.time_scale;
    how.reversed = m.reversed;
    how.relative_position = m.relative_position;
    how.relative_yaw = m.relative_position && m.relative_yaw;
    return commander_.hlStartTrajectory(std::span(pieces.data(), d->n_pieces), how, now_ms_);
}

bool HlCommanderService::applies(std::uint8_t group_mask) const {
    return crtp::hlGroupMaskApplies(group_mask, params_.hl_groupmask);
}

std::uint8_t HlCommanderService::execute(const crtp::Packet& in, bool& decoded) {
    using crtp::HlCommand;
    decoded = false;
    const auto cmd = crtp::hlCommandOf(in);
    if (!cmd) {
        return 0;
    }
    switch (*cmd) {
        case HlCommand::SetGroupMask: {
            const auto m = crtp::decodeHlSetGroupMask(in);
            if (!m) {
                return 0;
            }
            decoded = true;
            params_.hl_groupmask = m->group_mask;
            return 0;
        }
        case HlCommand::Takeoff:
        case HlCommand::Land:
            return takeoffOrLand(*cmd == HlCommand::Takeoff, in, decoded);
        case HlCommand::Takeoff2:
        case HlCommand::Land2:
            return takeoffOrLand2(*cmd == HlCommand::Takeoff2, in, decoded);
        case HlCommand::TakeoffWithVelocity:
        case HlCommand::LandWithVelocity:
            return takeoffOrLandWithVelocity(*cmd == HlCommand::TakeoffWithVelocity, in, decoded);
        case HlCommand::Stop: {
            const auto m = crtp::decodeHlStop(in);
            if (!m) {
                return 0;
            }
            decoded = true;
            return applies(m->group_mask) ? commander_.hlStop(now_ms_) : 0;
        }
        case HlCommand::GoTo:
        case HlCommand::GoTo2:
            return goTo(*cmd == HlCommand::GoTo2, in, decoded);
        case HlCommand::StartTrajectory:
        case HlCommand::StartTrajectory2: {
            const auto m = *cmd == HlCommand::StartTrajectory ? crtp::decodeHlStartTrajectory(in)
                                                              : crtp::decodeHlStartTrajectory2(in);
            if (!m) {
                return 0;
            }
            decoded = true;
            return applies(m->group_mask) ? startTrajectory(*m) : 0;
        }
        case HlCommand::DefineTrajectory: {
            const auto m = crtp::decodeHlDefineTrajectory(in);
            if (!m) {
                return 0;
            }
            decoded = true;
            return defineTrajectory(*m);  // no group mask, as stock
        }
        case HlCommand::Spiral: {
            const auto m = crtp::decodeHlSpiral(in);
            if (!m) {
                return 0;
            }
            decoded = true;
            return applies(m->group_mask) ? kErrNoExec : 0;
        }
    }
    return 0;
}

std::uint8_t HlCommanderService::takeoffOrLand(bool takeoff, const crtp::Packet& in,
                                               bool& decoded) {
    const auto m = takeoff ? crtp::decodeHlTakeoff(in) : crtp::decodeHlLand(in);
    if (!m) {
        return 0;
    }
    decoded = true;
    if (!applies(m->group_mask)) {
        return 0;
    }
    return takeoff ? commander_.hlTakeoff(m->height_m, 0.0f, true, m->duration_s, now_ms_)
                   : commander_.hlLand(m->height_m, 0.0f, true, m->duration_s, now_ms_);
}

std::uint8_t HlCommanderService::takeoffOrLand2(bool takeoff, const crtp::Packet& in,
                                                bool& decoded) {
    const auto m = takeoff ? crtp::decodeHlTakeoff2(in) : crtp::decodeHlLand2(in);
    if (!m) {
        return 0;
    }
    decoded = true;
    if (!applies(m->group_mask)) {
        return 0;
    }
    return takeoff ? commander_.hlTakeoff(m->height_m, m->yaw_rad, m->use_current_yaw,
                                          m->duration_s, now_ms_)
                   : commander_.hlLand(m->height_m, m->yaw_rad, m->use_current_yaw, m->duration_s,
                                       now_ms_);
}

// The velocity variants: the duration follows from the distance and the speed (the default speed
// parameter when the packet gives none); a relative height counts from the estimate.
std::uint8_t HlCommanderService::takeoffOrLandWithVelocity(bool takeoff, const crtp::Packet& in,
                                                           bool& decoded) {
    const auto m =
        takeoff ? crtp::decodeHlTakeoffWithVelocity(in) : crtp::decodeHlLandWithVelocity(in);
    if (!m) {
        return 0;
    }
    decoded = true;
    if (!applies(m->group_mask)) {
        return 0;
    }
    const float z = vehicle_.positionEstimate().z();
    float target = m->height_m;
    if (m->height_is_relative) {
        target = takeoff ? z + m->height_m : z - m->height_m;
    }
    const float v = m->velocity_m_s > 0.0f
                        ? m->velocity_m_s
                        : (takeoff ? params_.hl_vtoff_m_s : params_.hl_vland_m_s);
    const float duration = std::fabs(target - z) / v;
    return takeoff ? commander_.hlTakeoff(target, m->yaw_rad, m->use_current_yaw, duration, now_ms_)
                   : commander_.hlLand(target, m->yaw_rad, m->use_current_yaw, duration, now_ms_);
}

std::uint8_t HlCommanderService::goTo(bool version2, const crtp::Packet& in, bool& decoded) {
    const auto m = version2 ? crtp::decodeHlGoTo2(in) : crtp::decodeHlGoTo(in);
    if (!m) {
        return 0;
    }
    decoded = true;
    if (!applies(m->group_mask)) {
        return 0;
    }
    return commander_.hlGoTo(m->relative, m->linear, Vec3(m->x_m, m->y_m, m->z_m), m->yaw_rad,
                             m->duration_s, now_ms_);
}

void HlCommanderService::handle(const crtp::Packet& in) {
    bool decoded = false;
    const std::uint8_t result = execute(in, decoded);
    if (!decoded) {
        reject();
        return;
    }
    accepted();
    reply(crtp::encodeHlReply(in, result));
}

// --- localization -----------------------------------------------------------------------------

void LocalizationService::deliver(const PoseMeasurement& pose) {
    vehicle_.onExternalPose(pose);
    supervisor_.notePose(now_ms_);
    ++delivered_;
    log_.loc_x = pose.position_m.x();
    log_.loc_y = pose.position_m.y();
    log_.loc_z = pose.position_m.z();
    if (pose.has_attitude) {
        log_.loc_qx = pose.attitude_mv.x();
        log_.loc_qy = pose.attitude_mv.y();
        log_.loc_qz = pose.attitude_mv.z();
        log_.loc_qw = pose.attitude_mv.w();
    }
    log_.ext_x = pose.position_m.x();
    log_.ext_y = pose.position_m.y();
    log_.ext_z = pose.position_m.z();
}

void LocalizationService::peer(std::uint8_t id, const Vec3& p) {
    PeerPosition* slot = nullptr;
    for (PeerPosition& e : peers_) {
        if (e.valid && e.id == id) {
            slot = &e;
            break;
        }
        if (!e.valid && slot == nullptr) {
            slot = &e;
        }
    }
    if (slot == nullptr) {
        // Full: reuse the stalest entry.
        slot = &peers_[0];
        for (PeerPosition& e : peers_) {
            if (e.time_ms < slot->time_ms) {
                slot = &e;
            }
        }
    }
    slot->id = id;
    slot->position_m = p;
    slot->time_ms = now_ms_;
    slot->valid = true;
}

void LocalizationService::handle(const crtp::Packet& in) {
    using crtp::LocChannel;
    switch (static_cast<LocChannel>(in.channel())) {
        case LocChannel::ExtPosition:
            handleExtPosition(in);
            return;
        case LocChannel::ExtPositionPacked:
            handleExtPositionPacked(in);
            return;
        case LocChannel::Generic:
            handleGeneric(in);
            return;
        default:
            reject();
            return;
    }
}

void LocalizationService::handleExtPosition(const crtp::Packet& in) {
    const auto m = crtp::decodeExtPosition(in);
    if (!m) {
        reject();
        return;
    }
    accepted();
    PoseMeasurement pose;
    pose.position_m = Vec3(m->x_m, m->y_m, m->z_m);
    pose.has_attitude = false;
    deliver(pose);
}

// Several vehicles' positions in one broadcast: ours is a pose, the others' are peers.
void LocalizationService::handleExtPositionPacked(const crtp::Packet& in) {
    const auto m = crtp::decodePackedPositions(in);
    if (!m) {
        reject();
        return;
    }
    accepted();
    for (std::size_t i = 0; i < m->count; ++i) {
        const crtp::PackedPosition& item = m->items[i];
        const Vec3 p(item.x_m, item.y_m, item.z_m);
        if (item.id == id_) {
            PoseMeasurement pose;
            pose.position_m = p;
            pose.has_attitude = false;
            deliver(pose);
        } else {
            peer(item.id, p);
        }
    }
}

void LocalizationService::handleGeneric(const crtp::Packet& in) {
    using crtp::LocGenericType;
    const auto type = crtp::locGenericTypeOf(in);
    if (!type) {
        reject();
        return;
    }
    bool decoded = false;
    switch (static_cast<LocGenericType>(*type)) {
        case LocGenericType::ExtPose:
            decoded = handleExtPose(in);
            break;
        case LocGenericType::ExtPosePacked:
            decoded = handleExtPosePacked(in);
            break;
        case LocGenericType::EmergencyStop:
            decoded = crtp::decodeLocEmergencyStop(in).ok();
            if (decoded) {
                accepted();
                supervisor_.emergencyStop(StopReason::Command);
            }
            break;
        case LocGenericType::EmergencyStopWatchdog:
            decoded = crtp::decodeLocEmergencyStopWatchdog(in).ok();
            if (decoded) {
                accepted();
                supervisor_.watchdogKeepAlive(now_ms_);
            }
            break;
        default:
            break;  // ranging, LPP, GNSS, lighthouse: no such hardware
    }
    if (!decoded) {
        reject();
    }
}

bool LocalizationService::handleExtPose(const crtp::Packet& in) {
    const auto m = crtp::decodeExtPose(in);
    if (!m) {
        return false;
    }
    accepted();
    PoseMeasurement pose;
    pose.position_m = Vec3(m->x_m, m->y_m, m->z_m);
    pose.attitude_mv = crtp::toQuat(m->q).normalized();
    pose.has_attitude = true;
    deliver(pose);
    return true;
}

bool LocalizationService::handleExtPosePacked(const crtp::Packet& in) {
    const auto m = crtp::decodePackedPoses(in);
    if (!m) {
        return false;
    }
    accepted();
    for (std::size_t i = 0; i < m->count; ++i) {
        const crtp::PackedPose& item = m->items[i];
        const Vec3 p(item.x_m, item.y_m, item.z_m);
        if (item.id == id_) {
            PoseMeasurement pose;
            pose.position_m = p;
            pose.attitude_mv = crtp::toQuat(item.q).normalized();
            pose.has_attitude = true;
            deliver(pose);
        } else {
            peer(item.id, p);
        }
    }
    return true;
}

}  // namespace ns::fw
