#pragma once
// What the main window needs from a swarm: a status snapshot it polls from the GUI thread, and
// commands that only queue work (radio work runs on the backend's own threads, so a dead link
// can never stall the window). SimBackend drives the built-in simulated swarm; a Station-based
// backend takes its place once app/station has its engine on a thread.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/math/types.hpp"
#include "widgets/swarm_table/vehicle_status.hpp"

namespace nsui {

struct VehicleView {
    ns::widgets::VehicleStatus status;  // id = 1-based vehicle number
    bool has_setpoint = false;
    ns::Vec3 setpoint_m = ns::Vec3::Zero();
};

struct SwarmSnapshot {
    double time_s = 0.0;
    std::vector<VehicleView> vehicles;
    double mocap_rate_hz = 0.0;  // frames forwarded to the radio over the last second
};

struct CommandResult {
    bool ok = true;
    std::string message;  // operator-facing; on failure says which vehicles and why
    static CommandResult fail(std::string why) { return {false, std::move(why)}; }
};

enum class FormationKind : uint8_t { Grid, Circle };

class SwarmBackend {
public:
    virtual ~SwarmBackend() = default;

    // Thread-safe, cheap (the GUI polls it at 20 Hz).
    virtual SwarmSnapshot snapshot() const = 0;
    virtual std::string description() const = 0;  // "simulated swarm, 4 vehicles"

    // Vehicle ids as in the snapshot; an empty list means every vehicle. Commands never block
    // on the radio.
    virtual CommandResult connect(const std::vector<int>& ids) = 0;
    virtual CommandResult takeoff(const std::vector<int>& ids, float height_m) = 0;
    virtual CommandResult land(const std::vector<int>& ids) = 0;
    virtual CommandResult goTo(int id, const ns::Vec3& target_m) = 0;
    virtual CommandResult formation(const std::vector<int>& ids, FormationKind kind,
                                    float height_m) = 0;
    virtual CommandResult emergencyStop(const std::vector<int>& ids) = 0;

    // When the first e-stop packet since `armEstopProbe()` was handed to the radio (steady
    // clock), if the backend can see that; used to measure key → packet latency.
    virtual void armEstopProbe() {}
    virtual std::optional<std::chrono::steady_clock::time_point> estopSeen() const {
        return std::nullopt;
    }
};

}  // namespace nsui
