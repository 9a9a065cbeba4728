#pragma once
// `nanoswarm-sim compare`: every scenario for each of a list of controllers (built-in or
// plugins) over seeds 1..N, as one markdown table (means over seeds, worst seed in the "max"
// columns, the paper's published numbers beside them) and one JSON object. `suite` is compare
// with paper, nanoswarm and euler-pid.
#include <string>
#include <vector>

#include "app/sim/metrics.hpp"
#include "firmware/params.hpp"

namespace ns::sim {

struct ControllerChoice {
    std::string spec;  // as given: "nanoswarm", "plugin:./libx.so"
    fw::ControllerKind kind = fw::ControllerKind::Nanoswarm;  // the firmware preset
    std::string plugin_path;                                  // empty: built-in
    std::string label() const;  // table column: the spec, a plugin by its file name
};

// "nanoswarm" | "paper" | "euler-pid" | "plugin:PATH". Throws std::invalid_argument.
ControllerChoice parseControllerChoice(const std::string& text);
// Comma-separated list of the above; no empty items, no duplicates.
std::vector<ControllerChoice> parseControllerList(const std::string& text);

struct CompareOptions {
    std::vector<ControllerChoice> controllers;
    int seeds = 3;                         // seeds 1..N
    std::vector<std::string> assignments;  // --set, applied to every run
    std::vector<std::string> scenarios;    // empty: all
    std::string plugin_config;             // --controller-config, given to every plugin
};

struct CompareResult {
    std::vector<ScenarioMetrics> runs;
    std::string markdown;  // the table, then one line per failed run (if any)
    std::string json;      // one line: {"seeds", "controllers", "runs": [...], "world": {...}}
    int failures = 0;      // runs whose controller failed or that could not complete
};

// Plugins are loaded and created once before any run, so a plugin that cannot load fails the
// whole comparison at once with its PluginError (and nothing is printed).
CompareResult runCompare(const CompareOptions& options);

}  // namespace ns::sim
