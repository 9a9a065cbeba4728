#pragma once
// A loaded controller plugin as the Vehicle's external controller: converts the firmware's
// float structs to the plugin ABI's doubles and back, and turns anything the plugin does wrong
// at run time (a failed step, NaN or infinite output, an unknown output mode, an exception)
// into a failed step with a one-line reason, so the Vehicle stops the motors instead of the
// simulator crashing.
#include <memory>
#include <string>
#include <vector>

#include "firmware/external_controller.hpp"
#include "firmware/params.hpp"
#include "firmware/sitl/plugin_library.hpp"

namespace ns::sitl {

// The nominal constants a plugin is created with: the firmware's parameters, not the world's.
ns_vehicle_constants vehicleConstants(const fw::FlightParams& params);

class PluginController final : public fw::ExternalController {
public:
    // Calls the plugin's create(); throws PluginError with its message if that fails.
    PluginController(std::shared_ptr<const PluginLibrary> library, const std::string& config,
                     const fw::FlightParams& nominal);
    ~PluginController() override;
    PluginController(const PluginController&) = delete;
    PluginController& operator=(const PluginController&) = delete;

    bool step(const fw::ExternalControllerInput& in, fw::ExternalControllerOutput& out) override;

    // Empty until a step failed; then why (the first failure).
    const std::string& failure() const { return failure_; }
    const PluginLibrary& library() const { return *lib_; }

    // Named telemetry (empty if the plugin exports none).
    const std::vector<std::string>& telemetryNames() const { return names_; }
    void telemetryValues(std::vector<double>& values) const;

private:
    bool fail(const fw::ExternalControllerInput& in, const std::string& what);

    std::shared_ptr<const PluginLibrary> lib_;
    void* instance_ = nullptr;
    std::vector<std::string> names_;
    std::string failure_;
};

}  // namespace ns::sitl
