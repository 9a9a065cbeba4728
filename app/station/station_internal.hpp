#pragma once
// Inside the station engine: the per-vehicle state and the pose path. Not part of the API.
#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station_engine.hpp"
#include "core/crtp/localization.hpp"
#include "radio/console_client.hpp"
#include "radio/crtp_router.hpp"
#include "radio/log_client.hpp"
#include "radio/memory_client.hpp"
#include "radio/mocap_forwarder.hpp"
#include "radio/trajectory_upload.hpp"
#include "radio/udp_connection.hpp"

namespace ns::station {

inline double toSeconds(Nanos t) {
    return std::chrono::duration<double>(t).count();
}

std::string joinNames(const std::vector<std::string>& v);

// --- pose path
// ------------------------------------------------------------------------------------

// Mocap frames to the vehicles: radio vehicles through the forwarder (packed-pose broadcasts by
// the scheduler), UDP vehicles as unicast external poses. Thread-safe (runs on the mocap thread).
class PoseSink {
public:
    struct UdpTarget {
        int32_t body = 0;
        ns::Quat q_bm = ns::Quat::Identity();
        ns::radio::CrtpConnection* connection = nullptr;
    };

    explicit PoseSink(ns::radio::SwarmRadio* radio)
        : forwarder_(radio ? ns::radio::MocapForwarder::sinkFor(*radio)
                           : ns::radio::MocapForwarder::Sink(
                                 [](std::span<const ns::radio::MocapPose>) {})) {}

    ns::radio::MocapForwarder& forwarder() { return forwarder_; }
    void addUdp(const UdpTarget& t) { udp_.push_back(t); }

    void forward(const MocapFrame& frame);

private:
    ns::radio::MocapForwarder forwarder_;
    std::vector<UdpTarget> udp_;
    std::vector<ns::radio::MocapBody> bodies_;  // the mocap thread's scratch
};

// --- per-vehicle state ---------------------------------------------------------------------------

// One roster entry as the engine flies it (named apart from the firmware's and the simulator's
// Vehicle types).
struct StationVehicle {
    std::size_t index = 0;
    VehicleSpec spec;
    uint8_t packed_id = 0;
    bool is_radio = false;
    ns::radio::SwarmRadio::VehicleRef ref;
    std::unique_ptr<ns::radio::UdpConnection> udp;
    ns::radio::CrtpConnection* connection = nullptr;
    std::unique_ptr<ns::radio::CrtpClientRouter> router;
    std::unique_ptr<ns::radio::ParamClient> params;
    std::unique_ptr<ns::radio::LogClient> logs;
    std::unique_ptr<ns::radio::ConsoleClient> console;
    // Trajectory uploads (station_trajectory.cpp): the memory client and the uploader that
    // defines and starts what it wrote.
    std::unique_ptr<ns::radio::MemoryClient> memory;
    std::unique_ptr<ns::radio::TrajectoryUploader> uploader;

    ConnectProgress progress;
    ns::radio::LinkState link = ns::radio::LinkState::Disconnected;
    bool was_connected = false;
    int pending_writes = 0;
    std::vector<ns::radio::LogConfigId> log_configs;

    PilotModeState pilot;  // the mode and its timing (pilot_mode.hpp)
    Trajectory plan;       // what is streamed while flying
    ns::Vec3 takeoff_goal = ns::Vec3::Zero();
    float ground_z_m = 0.0f;  // where it took off from
    float yaw_rad = 0.0f;
    PlannedPoint last_setpoint;
    bool streaming = false;
    uint64_t setpoints_sent = 0;

    VehicleClockMap clock;
    uint64_t last_vehicle_time_ms = 0;
    struct Sample {
        double value = 0.0;
        double station_s = 0.0;  // when it was sampled, on the station clock
    };
    std::map<std::string, Sample> latest;  // status telemetry, newest value per variable
    double fresh_after_s = 0.0;  // samples older than this say nothing about now (link came back)
    double lost_at_s = 0.0;      // when the link was lost in the air
    double back_at_s = 0.0;      // when it came back
    std::optional<double> reboot_sent_s;  // reboot() queued its packets then (station clock)
    std::optional<double> pose_failsafe_s;  // "EVT: pose lost" came then, until it is down

    // The newest value, if it was sampled after `fresh_after_s` and at most `max_age_s` ago.
    std::optional<double> value(const std::string& name, double now_s,
                                double max_age_s = 1.0) const {
        auto it = latest.find(name);
        if (it == latest.end() || it->second.station_s < fresh_after_s ||
            now_s - it->second.station_s > max_age_s) {
            return std::nullopt;
        }
        return it->second.value;
    }
    // Age of the freshest status sample taken since `fresh_after_s`; none if there is none.
    std::optional<double> reportAge_s(double now_s) const {
        std::optional<double> newest;
        for (const auto& [name, s] : latest) {
            if (s.station_s >= fresh_after_s && (!newest || s.station_s > *newest)) {
                newest = s.station_s;
            }
        }
        if (!newest) {
            return std::nullopt;
        }
        return std::max(0.0, now_s - *newest);
    }
    std::optional<ns::FlightState> flightState(double now_s) const {
        const auto s = value("fsm.state", now_s);
        if (!s || *s < 0.0 || *s > 6.0) {
            return std::nullopt;
        }
        return static_cast<ns::FlightState>(static_cast<int>(*s + 0.5));
    }
};

}  // namespace ns::station
