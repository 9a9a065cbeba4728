#include "app/sim/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "app/sim/plugin_controller.hpp"
#include "app/sim/scenario.hpp"

namespace ns::sim {
namespace {

struct Agg {
    double sum = 0.0, max = 0.0;
    int n = 0;
    void add(double v) {
        sum += v;
        max = n == 0 ? v : std::max(max, v);
        ++n;
    }
    double mean() const { return n ? sum / n : 0.0; }
};

std::string fmt(const char* f, double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// The paper's figures 14, 16 and 20 (error against the raw reference).
const char* paperRmse(const std::string& scenario) {
    if (scenario == "hover")
        return "0.129";
    if (scenario == "step")
        return "0.263";
    if (scenario == "manual")
        return "0.327";
    return "—";
}

// Loads and creates each plugin once: a broken plugin should stop the comparison before it
// starts, not fill every row with the same error.
void preflight(const CompareOptions& o) {
    for (const ControllerChoice& c : o.controllers) {
        if (c.plugin_path.empty()) {
            continue;
        }
        fw::FlightParams nominal = fw::defaultFlightParams();
        fw::applyControllerPreset(nominal, c.kind);
        PluginController probe(PluginLibrary::open(c.plugin_path), o.plugin_config, nominal);
    }
}

}  // namespace

std::string ControllerChoice::label() const {
    if (plugin_path.empty()) {
        return spec;
    }
    const auto slash = plugin_path.find_last_of('/');
    return "plugin:" + (slash == std::string::npos ? plugin_path : plugin_path.substr(slash + 1));
}

ControllerChoice parseControllerChoice(const std::string& text) {
    ControllerChoice c;
    c.spec = text;
    if (parsePluginSpec(text, c.plugin_path)) {
        if (c.plugin_path.empty()) {
            throw std::invalid_argument("controller 'plugin:' needs a path: plugin:PATH.so");
        }
        return c;
    }
    if (!fw::parseControllerName(text.c_str(), c.kind)) {
        throw std::invalid_argument("unknown controller '" + text +
                                    "' (nanoswarm, paper, euler-pid or plugin:PATH.so)");
    }
    return c;
}

std::vector<ControllerChoice> parseControllerList(const std::string& text) {
    std::vector<ControllerChoice> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma - start);
        if (item.empty()) {
            throw std::invalid_argument("empty controller in list '" + text + "'");
        }
        for (const ControllerChoice& c : out) {
            if (c.spec == item) {
                throw std::invalid_argument("controller '" + item + "' listed twice");
            }
        }
        out.push_back(parseControllerChoice(item));
        if (comma == std::string::npos) {
            break;
        }
        start = comma + 1;
    }
    return out;
}

namespace {

// One row of the comparison table: a scenario and a controller over all seeds.
struct CompareRow {
    Agg rmse, raw, maxe, xy, over, tilt, delay, rt, cdel;
    int seeds = 0, landed = 0, false_land = 0, inj = 0, det = 0, false_coll = 0, rec = 0, rec_n = 0;

    void add(const ScenarioMetrics& m) {
        ++seeds;
        rmse.add(m.rmse_m);
        raw.add(m.rmse_raw_m);
        maxe.add(m.max_err_m);
        xy.add(m.mean_xy_offset_m);
        over.add(m.overshoot_pct);
        tilt.add(m.max_tilt_deg);
        rt.add(m.realtime_factor);
        if (m.landing_detected) {
            ++landed;
            delay.add(m.landing_delay_s.value_or(0.0));
        }
        false_land += m.false_landings;
        inj += m.collisions_injected;
        det += m.collisions_detected;
        false_coll += m.false_collisions;
        if (m.collisions_injected > 0) {
            cdel.add(m.collision_delay_max_s);
        }
        if (m.recovered) {
            ++rec_n;
            rec += *m.recovered ? 1 : 0;
        }
    }

    std::string markdown(const std::string& sc, const std::string& label) const {
        const bool tracking = sc != "upset";
        std::ostringstream md;
        md << "| " << sc << " | " << label << " | " << seeds << " | "
           << (tracking ? fmt("%.4f", rmse.mean()) : "—") << " | "
           << (tracking ? fmt("%.3f", raw.mean()) : "—") << " (" << paperRmse(sc) << ") | "
           << (tracking ? fmt("%.3f", maxe.mean()) : "—") << " | "
           << (tracking ? fmt("%.3f", xy.mean()) : "—") << " | "
           << (sc == "step" ? fmt("%.1f", over.max) : "—") << " | " << fmt("%.1f", tilt.max)
           << " | " << landed << "/" << seeds << (landed ? " (" + fmt("%.2f", delay.max) + ")" : "")
           << " | " << false_land << " | "
           << (inj ? std::to_string(det) + "/" + std::to_string(inj) : "—") << " | "
           << (inj ? fmt("%.3f", cdel.max) : "—") << " | " << false_coll << " | "
           << (rec_n ? std::to_string(rec) + "/" + std::to_string(rec_n) : "—") << " | "
           << fmt("%.0f", rt.mean()) << " |\n";
        return md.str();
    }
};

// One seed's run, its metrics and its JSON object; a failure is counted and listed.
struct SeedRun {
    ScenarioMetrics metrics;
    std::string json;
    std::string world_json;
    std::optional<std::string> failure;
};

SeedRun runSeed(const CompareOptions& o, const std::string& sc, const ControllerChoice& ctl,
                int seed) {
    ScenarioOptions so;
    so.name = sc;
    so.seed = static_cast<std::uint64_t>(seed);
    so.controller = ctl.kind;
    so.plugin_path = ctl.plugin_path;
    so.plugin_config = o.plugin_config;
    so.assignments = o.assignments;
    SeedRun run;
    try {
        const ScenarioResult r = runScenario(so);
        run.metrics = r.metrics;
        run.json = metricsJson(run.metrics, "", "{}");
        run.world_json = worldParamsJson(r.world);
        if (!run.metrics.failure.empty()) {
            run.failure = run.metrics.failure;
        }
    } catch (const std::runtime_error& e) {
        // A controller that cannot even take off still gets a row.
        run.metrics.scenario = sc;
        run.metrics.seed = so.seed;
        run.metrics.controller = ctl.spec;
        run.metrics.failure = e.what();
        run.json = "{\"scenario\":" + jsonString(sc) + ",\"seed\":" + std::to_string(seed) +
                   ",\"controller\":" + jsonString(ctl.spec) +
                   ",\"error\":" + jsonString(e.what()) + "}";
        run.failure = e.what();
    }
    return run;
}

std::string markdownHeader() {
    return "| scenario | controller | seeds | rmse_m | rmse_raw_m (paper) | max_err_m | "
           "xy offset m | overshoot % | max tilt ° | landing (delay s) | false land | "
           "collisions in 50 ms | delay max s | false coll | recovered | realtime × |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

}  // namespace

CompareResult runCompare(const CompareOptions& o) {
    if (o.controllers.empty()) {
        throw std::invalid_argument("compare needs at least one controller");
    }
    preflight(o);
    CompareResult res;
    const std::vector<std::string> scenarios = o.scenarios.empty() ? scenarioNames() : o.scenarios;
    std::ostringstream md, js, failed;
    md << markdownHeader();
    std::string world_json;
    js << "{\"seeds\":" << o.seeds << ",\"controllers\":[";
    for (std::size_t i = 0; i < o.controllers.size(); ++i) {
        js << (i ? "," : "") << jsonString(o.controllers[i].spec);
    }
    js << "],\"runs\":[";
    bool first_json = true;
    for (const std::string& sc : scenarios) {
        for (const ControllerChoice& ctl : o.controllers) {
            CompareRow row;
            for (int s = 1; s <= o.seeds; ++s) {
                SeedRun run = runSeed(o, sc, ctl, s);
                if (world_json.empty()) {
                    world_json = run.world_json;
                }
                if (run.failure) {
                    ++res.failures;
                    failed << "- " << sc << " / " << ctl.label() << " / seed " << s << ": "
                           << *run.failure << '\n';
                }
                js << (first_json ? "" : ",") << run.json;
                first_json = false;
                row.add(run.metrics);
                res.runs.push_back(std::move(run.metrics));
            }
            md << row.markdown(sc, ctl.label());
        }
    }
    js << "],\"world\":" << (world_json.empty() ? "null" : world_json) << '}';
    if (res.failures > 0) {
        md << "\nFailed runs (their metrics cover the flight up to the failure):\n" << failed.str();
    }
    res.markdown = md.str();
    res.json = js.str();
    return res;
}

}  // namespace ns::sim
