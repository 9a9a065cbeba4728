#pragma once
// Lockstep of the simulated world and the real flight stack: one 1 kHz tick at a time,
// single-threaded, deterministic per seed. Poses reach the vehicle through the world's mocap
// queue (latency, loss) and setpoints through its lossy uplink; the ground station streams its
// current setpoint at 100 Hz. Commands (take-off, land) go straight to the vehicle: on the real
// link they are acknowledged and retried, so they arrive.
#include <array>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/sim/metrics.hpp"
#include "app/sim/plugin_controller.hpp"
#include "app/sim/world.hpp"
#include "firmware/hal.hpp"
#include "firmware/params.hpp"
#include "firmware/vehicle.hpp"

namespace ns::sim {

class SimHal final : public fw::Hal {
public:
    void setMotorThrusts(const std::array<float, 4>& thrust_N) override { cmd = thrust_N; }
    std::array<float, 4> cmd{};
};

// A detector event as the harness saw it, in simulation time.
struct LandingRecord {
    double time_s;
    bool after_contact;  // the world had reported a contact since the reference mark
    std::optional<double> first_contact_s;
};

class Harness {
public:
    static constexpr double kTick_s = 0.001;

    Harness(const WorldParams& world_params, const fw::FlightParams& flight_params,
            std::uint64_t seed);

    // One 1 kHz tick: motors → world → IMU, poses, setpoints → vehicle.
    void step();
    void run(double duration_s);
    double time_s() const { return world_.time_s(); }

    // Ground station: the setpoint it streams at 100 Hz (nullopt: streams nothing).
    void stream(const std::optional<Setpoint>& sp) { gs_ = sp; }
    const std::optional<Setpoint>& streamed() const { return gs_; }
    // The last mocap pose delivered to the vehicle and how many so far (a recorder logs each).
    const PoseMeasurement& lastPose() const { return last_pose_; }
    std::uint64_t posesDelivered() const { return poses_; }
    std::uint64_t ticks() const { return tick_; }

    World& world() { return world_; }
    const World& world() const { return world_; }
    fw::Vehicle& vehicle() { return *vehicle_; }
    const fw::Vehicle& vehicle() const { return *vehicle_; }
    // A controller plugin replaces the vehicle's control laws from the next tick on (attach it
    // before the first tick so it sees the whole flight). Its telemetry joins the CSV columns.
    void attachPlugin(std::unique_ptr<PluginController> plugin);
    PluginController* plugin() { return plugin_.get(); }
    const fw::TelemetryFrame& tel() const { return vehicle_->telemetry(); }

    // Events, collected every tick from the telemetry counters.
    const std::vector<CollisionEventRecord>& collisions() const { return collisions_; }
    const std::vector<LandingRecord>& landings() const { return landings_; }
    int poseLostEvents() const { return pose_lost_; }
    int emergencyStops() const { return estops_; }

    // Full time series: every `every_ticks` ticks, time, all telemetry variables and truth.
    void openCsv(const std::string& path, int every_ticks);

private:
    void collectEvents();
    void writeCsvRow();

    World world_;
    SimHal hal_;
    std::unique_ptr<PluginController> plugin_;  // outlives the vehicle that points at it
    std::unique_ptr<fw::Vehicle> vehicle_;
    std::optional<Setpoint> gs_;
    std::uint64_t tick_ = 0;
    PoseMeasurement last_pose_;
    std::uint64_t poses_ = 0;

    float seen_coll_ = 0.0f, seen_land_ = 0.0f, seen_lost_ = 0.0f, seen_estop_ = 0.0f;
    std::vector<CollisionEventRecord> collisions_;
    std::vector<LandingRecord> landings_;
    int pose_lost_ = 0;
    int estops_ = 0;

    std::ofstream csv_;
    int csv_every_ = 0;
    std::vector<double> plugin_values_;
};

}  // namespace ns::sim
