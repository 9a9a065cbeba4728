#include "firmware/crtp_router.hpp"

#include "core/crtp/localization.hpp"
#include "firmware/services/text.hpp"
#include "firmware/version.hpp"

namespace ns::fw {
namespace {

const char* eventText(VehicleEvent e) {
    switch (e) {
        case VehicleEvent::TakeoffStarted:
            return "EVT: take-off\n";
        case VehicleEvent::LandingStarted:
            return "EVT: landing\n";
        case VehicleEvent::LandingDetected:
            return "EVT: landing detected, motors off\n";
        case VehicleEvent::CollisionDetected:
            return "EVT: collision detected\n";
        case VehicleEvent::EmergencyStop:
            return "EVT: emergency stop\n";
        case VehicleEvent::PoseLost:
            return "EVT: pose lost, levelling out and descending\n";
        case VehicleEvent::PoseRecovered:
            return "EVT: pose recovered\n";
        case VehicleEvent::FailsafeMotorsOff:
            return "EVT: failsafe touch-down, motors off\n";
        case VehicleEvent::CalibrationDone:
            return "EVT: marker calibration done\n";
    }
    return "EVT: ?\n";
}

std::uint16_t clampU16(std::uint32_t v) {
    return static_cast<std::uint16_t>(v > 0xFFFFu ? 0xFFFFu : v);
}

}  // namespace

CrtpRouter::CrtpRouter(Vehicle& vehicle, const RouterConfig& config)
    : vehicle_(vehicle),
      id_(crtp::packedIdFromAddress(config.radio_address)),
      power_(service_params_),
      supervisor_(vehicle, console_, service_params_),
      commander_(vehicle, supervisor_, console_, service_params_),
      param_table_(vehicle, service_params_),
      link_(out_),
      platform_(out_, supervisor_, config.device_type_name),
      supervisor_service_(out_, supervisor_, commander_),
      commander_service_(out_, commander_, id_),
      hl_(out_, commander_, service_params_, vehicle, trajectory_memory_),
      loc_(out_, vehicle, supervisor_, log_frame_, id_),
      params_(out_, param_table_),
      log_(out_, log_table_, vehicle.telemetry(), log_frame_),
      mem_(out_, memories_),
      stock_(vehicle, console_, service_params_, supervisor_, log_) {
    params_.setConsole(&console_);  // refusals in flight say why
    Line banner;
    banner.add("SYS: nanoswarm ")
        .add(firmwareVersion())
        .add(", CRTP protocol ")
        .add(static_cast<std::int32_t>(crtp::kProtocolVersion))
        .add("\n");
    console_.print(banner.view());
    Line id;
    id.add("SYS: ")
        .add(config.device_type_name)
        .add(", address ")
        .hex(config.radio_address, 10)
        .add("\n");
    console_.print(id.view());
    commander_.printFlightVolume();
}

void CrtpRouter::handle(const crtp::Packet& in, bool broadcast) {
    if (!in.sizeValid()) {
        ++unroutable_;
        return;
    }
    if (broadcast) {
        log_frame_.radio_rx_bc = static_cast<std::uint16_t>(log_frame_.radio_rx_bc + 1);
    } else {
        log_frame_.radio_rx_uc = static_cast<std::uint16_t>(log_frame_.radio_rx_uc + 1);
        commander_.onLinkActivity(now_ms_);
    }
    if (in.isNull()) {
        return;
    }
    switch (in.port()) {
        case crtp::Port::Link:
            link_.handle(in);
            return;
        case crtp::Port::Param:
            params_.handle(in);
            return;
        case crtp::Port::Log:
            log_.handle(in);
            return;
        case crtp::Port::Setpoint:
        case crtp::Port::SetpointGeneric:
            commander_service_.setNow(now_ms_);
            commander_service_.handle(in);
            return;
        case crtp::Port::SetpointHl:
            hl_.setNow(now_ms_);
            hl_.handle(in);
            return;
        case crtp::Port::Localization:
            loc_.setNow(now_ms_);
            loc_.handle(in);
            return;
        case crtp::Port::Supervisor:
            supervisor_service_.setNow(now_ms_);
            supervisor_service_.handle(in);
            return;
        case crtp::Port::Platform:
            platform_.handle(in);
            return;
        case crtp::Port::Mem:
            mem_.handle(in);
            return;
        default:
            ++unroutable_;  // console is downlink only
            return;
    }
}

void CrtpRouter::setLinkConnected(bool connected) {
    if (connected_ && !connected) {
        log_.reset();
        console_.print("SYS: link lost, log blocks reset\n");
    }
    connected_ = connected;
    log_frame_.radio_connected = connected ? 1 : 0;
}

void CrtpRouter::onExternalPose(const PoseMeasurement& pose) {
    loc_.setNow(now_ms_);
    loc_.deliver(pose);
}

void CrtpRouter::onVehicleEvent(VehicleEvent e) {
    console_.print(eventText(e));
}

std::uint32_t CrtpRouter::rejected() const {
    return link_.rejected() + platform_.rejected() + supervisor_service_.rejected() +
           commander_service_.rejected() + hl_.rejected() + loc_.rejected() + params_.rejected() +
           log_.rejected() + mem_.rejected();
}

void CrtpRouter::fillLog() {
    ServiceLogFrame& f = log_frame_;
    power_.fill(f);
    f.supervisor_info = supervisor_service_.bits();
    f.radio_connected = connected_ ? 1 : 0;
    f.crtp_tx_dropped = clampU16(out_.dropped());
    f.crtp_rx_rejected = clampU16(rejected() + unroutable_);
    const TelemetryFrame& t = vehicle_.telemetry();
    f.stab_roll = t.est_roll_deg;
    f.stab_pitch = t.est_pitch_deg;
    f.stab_yaw = t.est_yaw_deg;
    const FlightParams& p = vehicle_.params();
    const float max_N = 4.0f * p.allocation.motor_max_N;
    f.stab_thrust = max_N > 0.0f ? t.thrust_N / max_N * 65535.0f : 0.0f;
    f.cmdr_source = static_cast<std::uint8_t>(commander_.source());
    f.wdt_state = static_cast<std::uint8_t>(commander_.watchdog());
    f.wdt_age_s = commander_.watchdogAge_s();
    f.hl_state = static_cast<std::uint8_t>(commander_.hlState());
    stock_.fill(f);
}

void CrtpRouter::tick() {
    ++now_ms_;
    power_.tick(now_ms_, Vehicle::kTick_s);
    supervisor_.tick(now_ms_);
    commander_.tick(now_ms_);
    stock_.tick(now_ms_, log_frame_);
    fillLog();
    params_.tick(now_ms_);
    log_.tick(now_ms_);
    console_.flush(out_);
}

}  // namespace ns::fw
