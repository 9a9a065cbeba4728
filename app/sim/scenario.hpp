#pragma once
// The paper's flight tests (section 4) as deterministic closed-loop scenarios: the real flight
// stack (firmware/vehicle) flying the simulated Crazyflie (app/sim/world).
//
//   hover      take off to 0.6 m, hold 30 s, land; metrics over the hold
//   step       take off, four 1 m steps forming a square, each held 5 s; metrics from the first
//              step to the end of the last hold
//   manual     a fixed, seeded stick script through core/pilot/manual_pilot (≤ 1.5 m/s, 30 s)
//   landing    fly over the 0.5 m box and land on it
//   collision  hover at 1 m and take ≥ 10 bumps of varied direction and strength
//   upset      released at 2 m with 150° roll and some spin; recovered = upright (tilt < 10°)
//              and holding altitude before it falls below 0.5 m
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/sim/metrics.hpp"
#include "app/sim/world_params.hpp"
#include "firmware/params.hpp"

namespace ns::sim {

class Harness;

struct ScenarioOptions {
    std::string name;
    std::uint64_t seed = 1;
    fw::ControllerKind controller = fw::ControllerKind::Nanoswarm;
    // Non-empty: a controller plugin (include/nanoswarm/controller_plugin.h) flies instead of the
    // built-in laws; `controller` then only picks the preset of the firmware parts around it.
    std::string plugin_path;
    std::string plugin_config;             // passed to the plugin's create()
    std::vector<std::string> assignments;  // "key=value": world keys, then firmware param names
    std::string csv_path;                  // empty: no CSV
    int csv_every_ticks = 5;               // 200 Hz rows
    // Called after every 1 kHz tick (e.g. nanoswarm-sim's --record wires a flight log here, so
    // the sim library itself stays free of the recorder).
    std::function<void(const Harness&)> observer;
};

struct ScenarioResult {
    ScenarioMetrics metrics;
    WorldParams world;
    fw::FlightParams flight;
    std::string json;  // one line
};

const std::vector<std::string>& scenarioNames();
bool isScenarioName(const std::string& name);

// Applies one "key=value" to the world parameters or, if the key is not a world key, to the
// firmware parameter table. Throws std::invalid_argument with a one-line message on an unknown
// key, an unparsable value or a value outside the limits.
void applyAssignment(WorldParams& world, fw::FlightParams& flight, const std::string& assignment);

// Runs one scenario. Throws std::invalid_argument on bad options, PluginError if the plugin
// cannot be loaded or created. A plugin that fails in flight (a failed step, NaN or inf) does not
// throw: the motors stop, the scenario ends there and metrics.failure says why.
ScenarioResult runScenario(const ScenarioOptions& options);

// `nanoswarm-sim params`: every world and firmware parameter with its default.
std::string paramsListing();

}  // namespace ns::sim
