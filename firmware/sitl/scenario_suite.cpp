#include "firmware/sitl/scenario_suite.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace ns::sitl {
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

}  // namespace

SuiteResult runSuite(const SuiteOptions& o) {
    SuiteResult res;
    const std::vector<std::string> scenarios = o.scenarios.empty() ? scenarioNames() : o.scenarios;
    const fw::ControllerKind kinds[] = {fw::ControllerKind::Paper, fw::ControllerKind::Nanoswarm,
                                        fw::ControllerKind::EulerPid};
    std::ostringstream md, js;
    md << "| scenario | controller | seeds | rmse_m | rmse_raw_m (paper) | max_err_m | "
          "xy offset m | overshoot % | max tilt ° | landing (delay s) | false land | "
          "collisions in 50 ms | delay max s | false coll | recovered | realtime × |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::string world_json;
    js << "{\"seeds\":" << o.seeds << ",\"runs\":[";
    bool first_json = true;
    for (const std::string& sc : scenarios) {
        for (fw::ControllerKind k : kinds) {
            Agg rmse, raw, maxe, xy, over, tilt, delay, rt, cdel;
            int seeds = 0, landed = 0, false_land = 0, inj = 0, det = 0, false_coll = 0, rec = 0,
                rec_n = 0;
            for (int s = 1; s <= o.seeds; ++s) {
                ScenarioOptions so;
                so.name = sc;
                so.seed = static_cast<std::uint64_t>(s);
                so.controller = k;
                so.assignments = o.assignments;
                ScenarioMetrics m;
                std::string json;
                try {
                    const ScenarioResult r = runScenario(so);
                    m = r.metrics;
                    json = metricsJson(m, "", "{}");
                    if (world_json.empty()) {
                        world_json = worldParamsJson(r.world);
                    }
                } catch (const std::runtime_error& e) {
                    // A controller that cannot even take off still gets a row.
                    m.scenario = sc;
                    m.seed = so.seed;
                    m.controller = fw::controllerName(k);
                    json = "{\"scenario\":\"" + sc + "\",\"seed\":" + std::to_string(s) +
                           ",\"controller\":\"" + m.controller + "\",\"error\":\"" + e.what() +
                           "\"}";
                }
                res.runs.push_back(m);
                js << (first_json ? "" : ",") << json;
                first_json = false;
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
            const bool tracking = sc != "upset";
            md << "| " << sc << " | " << fw::controllerName(k) << " | " << seeds << " | "
               << (tracking ? fmt("%.4f", rmse.mean()) : "—") << " | "
               << (tracking ? fmt("%.3f", raw.mean()) : "—") << " (" << paperRmse(sc) << ") | "
               << (tracking ? fmt("%.3f", maxe.mean()) : "—") << " | "
               << (tracking ? fmt("%.3f", xy.mean()) : "—") << " | "
               << (sc == "step" ? fmt("%.1f", over.max) : "—") << " | " << fmt("%.1f", tilt.max)
               << " | " << landed << "/" << seeds
               << (landed ? " (" + fmt("%.2f", delay.max) + ")" : "") << " | " << false_land
               << " | " << (inj ? std::to_string(det) + "/" + std::to_string(inj) : "—") << " | "
               << (inj ? fmt("%.3f", cdel.max) : "—") << " | " << false_coll << " | "
               << (rec_n ? std::to_string(rec) + "/" + std::to_string(rec_n) : "—") << " | "
               << fmt("%.0f", rt.mean()) << " |\n";
        }
    }
    js << "],\"world\":" << (world_json.empty() ? "null" : world_json) << '}';
    res.markdown = md.str();
    res.json = js.str();
    return res;
}

}  // namespace ns::sitl
