#pragma once
// The small CRTP services: link (port 15), platform (13), supervisor (9), commander (3 and 7),
// high-level commander (8) and localization (6). Each decodes with core/crtp, acts on the
// vehicle through the commander / supervisor, and answers exactly as the stock firmware does
// (docs/crtp.md, docs/protocol.md).
#include <array>
#include <cstdint>
#include <string_view>

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "firmware/services/commander.hpp"
#include "firmware/services/crtp_service.hpp"
#include "firmware/services/hl_trajectory.hpp"
#include "firmware/services/memory_service.hpp"
#include "firmware/services/service_log.hpp"
#include "firmware/services/supervisor.hpp"

namespace ns::fw {

// §1.5: echo, source ("Bitcraze Crazyflie"), sink; null packets are ignored.
class LinkService final : public CrtpService {
public:
    explicit LinkService(Outbox& out) : CrtpService(out) {}
    crtp::Port port() const override { return crtp::Port::Link; }
    void handle(const crtp::Packet& in) override;
};

// §7.1: versions (protocol 12, firmware tag, device type name), legacy arming and recovery.
class PlatformService final : public CrtpService {
public:
    PlatformService(Outbox& out, Supervisor& supervisor, std::string_view device_type_name)
        : CrtpService(out), supervisor_(supervisor), device_(device_type_name) {}
    crtp::Port port() const override { return crtp::Port::Platform; }
    void handle(const crtp::Packet& in) override;
    std::uint32_t appPackets() const { return app_packets_; }

private:
    Supervisor& supervisor_;
    std::string_view device_;
    std::uint32_t app_packets_ = 0;
};

// §7.2: state queries, arming, recovery, emergency stop and its watchdog.
class SupervisorService final : public CrtpService {
public:
    SupervisorService(Outbox& out, Supervisor& supervisor, const Commander& commander)
        : CrtpService(out), supervisor_(supervisor), commander_(commander) {}
    crtp::Port port() const override { return crtp::Port::Supervisor; }
    void handle(const crtp::Packet& in) override;
    void setNow(std::uint32_t now_ms) { now_ms_ = now_ms; }
    std::uint16_t bits() const;

private:
    Supervisor& supervisor_;
    const Commander& commander_;
    std::uint32_t now_ms_ = 0;
};

// §3: legacy RPYT (port 3) and generic setpoints + meta commands (port 7).
class CommanderService final : public CrtpService {
public:
    // `own_id`: this vehicle's item id in packed setpoints (low radio address byte).
    CommanderService(Outbox& out, Commander& commander, std::uint8_t own_id = 0)
        : CrtpService(out), commander_(commander), id_(own_id) {}
    crtp::Port port() const override { return crtp::Port::SetpointGeneric; }
    void handle(const crtp::Packet& in) override;
    void setNow(std::uint32_t now_ms) { now_ms_ = now_ms; }

private:
    void handleRpyt(const crtp::Packet& in);
    void handleGeneric(const crtp::Packet& in);
    bool handleGenericSetpoint(crtp::GenericType type, const crtp::Packet& in);
    bool genericStop(const crtp::Packet& in);
    bool genericVelocityWorld(const crtp::Packet& in);
    bool genericZDistance(const crtp::Packet& in);
    bool genericCppmEmu(const crtp::Packet& in);
    bool genericAltHold(const crtp::Packet& in);
    bool genericHover(const crtp::Packet& in);
    bool genericFullState(const crtp::Packet& in);
    bool genericPosition(const crtp::Packet& in);
    bool genericManual(const crtp::Packet& in);
    void handlePacked(const crtp::Packet& in);
    Commander& commander_;
    std::uint8_t id_;
    std::uint32_t now_ms_ = 0;
};

// §9: take-off, land, go-to, stop, uploaded trajectories (DEFINE_TRAJECTORY into a fixed table,
// START_TRAJECTORY(_2) flying poly4d pieces of the trajectory memory) with group masks; every
// command is answered with [request bytes 0..2, result]. Spirals and the compressed trajectory
// format: ENOEXEC.
class HlCommanderService final : public CrtpService {
public:
    static constexpr std::uint8_t kErrNoExec = 8;

    HlCommanderService(Outbox& out, Commander& commander, ServiceParams& params,
                       const Vehicle& vehicle, const TrajectoryMemory& memory)
        : CrtpService(out),
          commander_(commander),
          params_(params),
          vehicle_(vehicle),
          memory_(memory) {}
    crtp::Port port() const override { return crtp::Port::SetpointHl; }
    void handle(const crtp::Packet& in) override;
    void setNow(std::uint32_t now_ms) { now_ms_ = now_ms; }

private:
    std::uint8_t execute(const crtp::Packet& in, bool& decoded);
    bool applies(std::uint8_t group_mask) const;  // the command is for this vehicle's groups
    std::uint8_t takeoffOrLand(bool takeoff, const crtp::Packet& in, bool& decoded);
    std::uint8_t takeoffOrLand2(bool takeoff, const crtp::Packet& in, bool& decoded);
    std::uint8_t takeoffOrLandWithVelocity(bool takeoff, const crtp::Packet& in, bool& decoded);
    std::uint8_t goTo(bool version2, const crtp::Packet& in, bool& decoded);
    std::uint8_t defineTrajectory(const crtp::HlDefineTrajectory& m);
    std::uint8_t startTrajectory(const crtp::HlStartTrajectory& m);
    Commander& commander_;
    ServiceParams& params_;
    const Vehicle& vehicle_;
    const TrajectoryMemory& memory_;
    TrajectoryTable trajectories_;
    std::array<crtp::Poly4dPiece, PiecewiseTrajectory::kMaxPieces> pieces_{};  // decoding scratch
    std::uint32_t now_ms_ = 0;
};

// Positions of other vehicles heard in packed broadcasts (the firmware's peer localization).
struct PeerPosition {
    std::uint8_t id = 0;
    Vec3 position_m = Vec3::Zero();
    std::uint32_t time_ms = 0;
    bool valid = false;
};

// §4: external position and pose, packed positions and poses (own id = low address byte),
// legacy emergency stop and its watchdog.
class LocalizationService final : public CrtpService {
public:
    static constexpr std::size_t kMaxPeers = 32;

    LocalizationService(Outbox& out, Vehicle& vehicle, Supervisor& supervisor, ServiceLogFrame& log,
                        std::uint8_t own_id)
        : CrtpService(out), vehicle_(vehicle), supervisor_(supervisor), log_(log), id_(own_id) {}
    crtp::Port port() const override { return crtp::Port::Localization; }
    void handle(const crtp::Packet& in) override;
    void setNow(std::uint32_t now_ms) { now_ms_ = now_ms; }

    // Hands a measurement to the estimator (also used by onboard pose sources).
    void deliver(const PoseMeasurement& pose);
    std::uint32_t posesDelivered() const { return delivered_; }
    const std::array<PeerPosition, kMaxPeers>& peers() const { return peers_; }
    std::uint8_t ownId() const { return id_; }

private:
    void handleExtPosition(const crtp::Packet& in);
    void handleExtPositionPacked(const crtp::Packet& in);
    void handleGeneric(const crtp::Packet& in);
    bool handleExtPose(const crtp::Packet& in);  // false: the packet does not decode
    bool handleExtPosePacked(const crtp::Packet& in);
    void peer(std::uint8_t id, const Vec3& p);
    Vehicle& vehicle_;
    Supervisor& supervisor_;
    ServiceLogFrame& log_;
    std::uint8_t id_;
    std::uint32_t now_ms_ = 0;
    std::uint32_t delivered_ = 0;
    std::array<PeerPosition, kMaxPeers> peers_{};
};

}  // namespace ns::fw
