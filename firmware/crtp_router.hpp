#pragma once
// The vehicle's CRTP stack: every service of a stock Crazyflie (protocol version 12) on top of
// one Vehicle, with one outbound queue that the link layer drains (radio ack payloads, UDP).
//
//   link  ──handle(packet)──▶ CrtpRouter ──▶ port services ──▶ Commander / Supervisor ──▶ Vehicle
//   link  ◀──popOutbound()─── Outbox ◀── replies, log data, console text, value updates
//
// Per firmware tick (1 kHz): hand over the uplink packets that arrived (handle), then tick(),
// then Vehicle::tick(). No heap, no clock: time is the tick count (ms since boot).
#include <array>
#include <cstdint>
#include <string_view>

#include "firmware/hal.hpp"
#include "firmware/services/commander.hpp"
#include "firmware/services/console.hpp"
#include "firmware/services/log_service.hpp"
#include "firmware/services/memory_service.hpp"
#include "firmware/services/packet_ring.hpp"
#include "firmware/services/param_service.hpp"
#include "firmware/services/port_services.hpp"
#include "firmware/services/power_monitor.hpp"
#include "firmware/services/service_log.hpp"
#include "firmware/services/service_params.hpp"
#include "firmware/services/stock_compat.hpp"
#include "firmware/services/supervisor.hpp"
#include "firmware/vehicle.hpp"

namespace ns::fw {

struct RouterConfig {
    // Radio address; its low byte is the id in packed position / pose broadcasts.
    std::uint64_t radio_address = 0xE7E7E7E7E7ull;
    std::string_view device_type_name = "Crazyflie 2.1";
};

class CrtpRouter {
public:
    explicit CrtpRouter(Vehicle& vehicle, const RouterConfig& config = {});
    CrtpRouter(const CrtpRouter&) = delete;
    CrtpRouter& operator=(const CrtpRouter&) = delete;

    // One uplink CRTP packet. `broadcast`: it arrived on the radio's broadcast pipe.
    void handle(const crtp::Packet& in, bool broadcast = false);
    // The transport heard the ground station (any unicast packet, polls included).
    void onLinkActivity() { commander_.onLinkActivity(now_ms_); }
    // Link up/down as the transport sees it; going down resets logging like the stock firmware
    // (radio silent for 1 s). Whether the transport's activity is continuous (radio polls),
    // which arms the link watchdog of the high-level commander.
    void setLinkConnected(bool connected);
    void setLinkWatchdog(bool continuous) { commander_.setLinkWatchdog(continuous); }
    void setRssi(std::uint8_t rssi_dBm) { log_frame_.radio_rssi = rssi_dBm; }
    void setPower(const PowerSample& s) { power_.sample(s); }
    // A pose from an onboard source (not through CRTP), e.g. the simulator's direct mocap feed.
    void onExternalPose(const PoseMeasurement& pose);
    // Console lines for the vehicle's events.
    void onVehicleEvent(VehicleEvent e);

    // Once per firmware tick, before Vehicle::tick.
    void tick();

    bool popOutbound(crtp::Packet& out) { return out_.pop(out); }
    std::size_t outboundCount() const { return out_.size(); }
    Outbox& outbox() { return out_; }
    std::uint32_t nowMs() const { return now_ms_; }
    std::uint8_t ownId() const { return id_; }

    Vehicle& vehicle() { return vehicle_; }
    Commander& commander() { return commander_; }
    Supervisor& supervisor() { return supervisor_; }
    Console& console() { return console_; }
    ParamTable& paramTable() { return param_table_; }
    ParamService& paramService() { return params_; }
    const LogTable& logTable() const { return log_table_; }
    LogService& logService() { return log_; }
    LocalizationService& localization() { return loc_; }
    MemoryService& memoryService() { return mem_; }
    // The uploaded trajectories (port 4, memory type 0x12), read-only for the planner.
    const TrajectoryMemory& trajectoryMemory() const { return trajectory_memory_; }
    ServiceParams& serviceParams() { return service_params_; }
    const ServiceLogFrame& serviceLog() const { return log_frame_; }
    const PowerMonitor& power() const { return power_; }
    // The stock names for bitcraze's clients (docs/stock-surface.md).
    const StockCompat& stockCompat() const { return stock_; }
    std::uint32_t rejected() const;
    std::uint32_t unroutable() const { return unroutable_; }

private:
    void fillLog();

    Vehicle& vehicle_;
    std::uint8_t id_;
    std::uint32_t now_ms_ = 0;
    bool connected_ = true;
    std::uint32_t unroutable_ = 0;

    Outbox out_;
    Console console_;
    ServiceParams service_params_;
    ServiceLogFrame log_frame_;
    PowerMonitor power_;
    Supervisor supervisor_;
    Commander commander_;
    ParamTable param_table_;
    LogTable log_table_;
    // Before the services, so any of them may be handed the trajectory memory.
    TrajectoryMemory trajectory_memory_;
    std::array<MemoryDevice*, 1> memories_{&trajectory_memory_};

    LinkService link_;
    PlatformService platform_;
    SupervisorService supervisor_service_;
    CommanderService commander_service_;
    HlCommanderService hl_;
    LocalizationService loc_;
    ParamService params_;
    LogService log_;
    MemoryService mem_;
    StockCompat stock_;
};

}  // namespace ns::fw
