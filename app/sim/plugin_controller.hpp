#pragma once
// A loaded controller plugin as the Vehicle's external controller: converts the firmware's
// float structs to the plugin ABI's doubles and back, and turns anything the plugin does wrong
// at run time (a failed step, NaN or infinite output, an unknown output mode, an exception)
// into a failed step with a one-line reason, so the Vehicle stops the motors instead of the
// simulator crashing.
//
// It also times every step against pluginLimits() (plugin_library.hpp): slower steps than the
// budget are counted (stepStats(), in the run's JSON), and a step over the limit, or too large a
// share of slow steps, is a failed step. Telemetry counts and names are validated at creation.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/sim/plugin_library.hpp"
#include "firmware/external_controller.hpp"
#include "firmware/params.hpp"

namespace ns::sim {

// The nominal constants a plugin is created with: the firmware's parameters, not the world's.
ns_vehicle_constants vehicleConstants(const fw::FlightParams& params);

// How long the plugin's steps took (wall time).
struct PluginStepStats {
    std::uint64_t steps = 0;
    std::uint64_t slow_steps = 0;  // over PluginLimits::step_budget_s
    double worst_step_s = 0.0;
    std::uint64_t worst_tick = 0;
};

// At most this many telemetry values; names at most kMaxTelemetryNameLength characters.
inline constexpr std::size_t kMaxTelemetryCount = 256;
inline constexpr std::size_t kMaxTelemetryNameLength = 64;

class PluginController final : public fw::ExternalController {
public:
    // Calls the plugin's create(); throws PluginError with its message if that fails, or if its
    // telemetry count or names are not acceptable (count over kMaxTelemetryCount; a name empty,
    // NULL, too long, duplicated or with characters other than A-Z a-z 0-9 _ .).
    PluginController(std::shared_ptr<const PluginLibrary> library, const std::string& config,
                     const fw::FlightParams& nominal);
    ~PluginController() override;
    PluginController(const PluginController&) = delete;
    PluginController& operator=(const PluginController&) = delete;

    bool step(const fw::ExternalControllerInput& in, fw::ExternalControllerOutput& out) override;

    // Empty until a step failed; then why (the first failure).
    const std::string& failure() const { return failure_; }
    const PluginLibrary& library() const { return *lib_; }
    const PluginStepStats& stepStats() const { return stats_; }

    // Named telemetry (empty if the plugin exports none).
    const std::vector<std::string>& telemetryNames() const { return names_; }
    void telemetryValues(std::vector<double>& values) const;

private:
    bool fail(const fw::ExternalControllerInput& in, const std::string& what);
    void readTelemetryNames();
    // Accounts one step's time; false (with failure_) when it breaks the limits.
    bool timeStep(const fw::ExternalControllerInput& in, double step_s);
    bool checkOutput(const fw::ExternalControllerInput& in, const ns_plugin_output& o,
                     fw::ExternalControllerOutput& out);

    std::shared_ptr<const PluginLibrary> lib_;
    void* instance_ = nullptr;
    std::vector<std::string> names_;
    std::string failure_;
    PluginStepStats stats_;
};

}  // namespace ns::sim
