#pragma once
// `nanoswarm-sim suite`: every scenario for every built-in controller over several seeds, as a
// markdown table (means over seeds; the paper's published numbers beside them) and one JSON
// object. It is `compare` (app/sim/compare.hpp) with paper, nanoswarm and euler-pid.
#include <string>
#include <vector>

#include "app/sim/scenario.hpp"

namespace ns::sim {

struct SuiteOptions {
    int seeds = 3;                         // seeds 1..N
    std::vector<std::string> assignments;  // applied to every run
    std::vector<std::string> scenarios;    // empty: all
};

struct SuiteResult {
    std::vector<ScenarioMetrics> runs;
    std::string markdown;
    std::string json;  // one line: {"seeds", "runs": [per-run metrics], "world": {...}}
};

SuiteResult runSuite(const SuiteOptions& options);

}  // namespace ns::sim
