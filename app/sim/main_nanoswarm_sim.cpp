// nanoswarm-sim: the flight stack flying a simulated Crazyflie through the paper's tests.
//
//   nanoswarm-sim scenario NAME [--seed N] [--controller nanoswarm|paper|euler-pid|plugin:PATH.so]
//                               [--controller-config "k=v ..."] [--set key=value]... [--csv FILE]
//                               [--record FILE.nslog [--force]]
//   nanoswarm-sim suite [--seeds N] [--set key=value]...
//   nanoswarm-sim compare --controllers A,B,... [--seeds N] [--controller-config "k=v ..."]
//                         [--set key=value]...
//   nanoswarm-sim params
//   nanoswarm-sim serve [--vehicles N] [--udp-base-port P] ...   (app/sim/serve_engine.hpp)
//
// Bad input: one line on stderr, exit status 2. A plugin that cannot be loaded or created: one
// line, exit status 1. A controller that failed in flight (NaN, ...): the JSON is still printed,
// the failure goes to stderr in one line, exit status 3.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/sim/compare.hpp"
#include "app/sim/scenario.hpp"
#include "app/sim/scenario_suite.hpp"
#include "app/sim/serve_engine.hpp"
#ifdef NANOSWARM_HAVE_RECORDER
#include "app/sim/main_scenario_record.hpp"
#endif

namespace {

struct UsageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

const char* kUsage =
    "usage: nanoswarm-sim scenario NAME [--seed N] "
    "[--controller nanoswarm|paper|euler-pid|plugin:PATH.so] [--controller-config \"k=v ...\"] "
    "[--set key=value]... [--csv FILE] [--record FILE.nslog [--force]]\n"
    "       nanoswarm-sim suite [--seeds N] [--set key=value]...\n"
    "       nanoswarm-sim compare --controllers A,B,... [--seeds N] "
    "[--controller-config \"k=v ...\"] [--set key=value]...\n"
    "       nanoswarm-sim params\n"
    "       nanoswarm-sim serve [--vehicles N] [--udp-base-port P] [--bind ADDR] [--help]\n"
    "scenarios: hover step manual landing collision upset figure8\n";

// More seeds than this is a typo: suite runs 18 flights per seed (about 0.5 s) and prints every
// run in its JSON line, so 1 000 seeds is minutes and megabytes; 2^31 wrapped to a negative int
// and printed a table of zeros.
constexpr std::uint64_t kMaxSeeds = 1000;

// The whole of `text` as a decimal number within [min, max]: digits only — no sign, no spaces,
// no "0x" (strtoull took " 5", "+5" and "-1" = 2^64 - 1), and no value past max.
std::uint64_t parseCount(const std::string& opt, const std::string& text, std::uint64_t min,
                         std::uint64_t max) {
    const std::string range = std::to_string(min) + ".." + std::to_string(max);
    std::uint64_t v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);
    if (text.empty() || text[0] < '0' || text[0] > '9' || ec == std::errc::invalid_argument ||
        ptr != end) {
        throw UsageError(opt + " wants a whole number " + range + ", got '" + text + "'");
    }
    if (ec == std::errc::result_out_of_range || v < min || v > max) {
        throw UsageError(opt + " must be within " + range + ", got '" + text + "'");
    }
    return v;
}

// An option given twice: the later value used to win silently. --set may repeat.
void once(std::set<std::string>& seen, const std::string& option) {
    if (option.rfind("--", 0) == 0 && option != "--set" && !seen.insert(option).second) {
        throw UsageError(option + " is given twice; give it once");
    }
}

std::string needValue(const std::vector<std::string>& args, std::size_t& i) {
    if (i + 1 >= args.size()) {
        throw UsageError("option " + args[i] + " needs a value");
    }
    return args[++i];
}

// `scenario NAME ...`: the options, and what --record asks for.
struct ScenarioCommand {
    ns::sim::ScenarioOptions options;
    std::string record_path;
    bool force_record = false;  // --force: --record may replace a file that is not a log
};

ScenarioCommand parseScenarioCommand(const std::vector<std::string>& args) {
    ScenarioCommand c;
    ns::sim::ScenarioOptions& o = c.options;
    if (args.size() < 2) {
        throw UsageError("scenario needs a NAME");
    }
    o.name = args[1];
    if (!ns::sim::isScenarioName(o.name)) {
        throw UsageError("unknown scenario '" + o.name + "'");
    }
    bool has_config = false;
    std::set<std::string> seen;
    for (std::size_t i = 2; i < args.size(); ++i) {
        const std::string& a = args[i];
        once(seen, a);
        if (a == "--seed") {
            o.seed = parseCount(a, needValue(args, i), 0, UINT64_MAX);
        } else if (a == "--controller") {
            const ns::sim::ControllerChoice choice =
                ns::sim::parseControllerChoice(needValue(args, i));
            o.controller = choice.kind;
            o.plugin_path = choice.plugin_path;
        } else if (a == "--controller-config") {
            o.plugin_config = needValue(args, i);
            has_config = true;
        } else if (a == "--set") {
            o.assignments.push_back(needValue(args, i));
        } else if (a == "--csv") {
            o.csv_path = needValue(args, i);
        } else if (a == "--record") {
            c.record_path = needValue(args, i);
        } else if (a == "--force") {
            c.force_record = true;
        } else {
            throw UsageError("unknown option '" + a + "'");
        }
    }
    if (has_config && o.plugin_path.empty()) {
        throw UsageError("--controller-config needs --controller plugin:PATH.so");
    }
    if (c.force_record && c.record_path.empty()) {
        throw UsageError("--force needs --record FILE.nslog");
    }
    return c;
}

int reportScenario(const ns::sim::ScenarioResult& r) {
    std::cout << r.json << std::endl;
    if (r.metrics.plugin_slow_steps > 0) {
        std::fprintf(stderr,
                     "nanoswarm-sim: warning: %llu plugin step(s) over the %.3f ms budget, "
                     "worst %.3f ms\n",
                     static_cast<unsigned long long>(r.metrics.plugin_slow_steps),
                     r.metrics.plugin_step_budget_s * 1e3, r.metrics.plugin_worst_step_s * 1e3);
    }
    if (!r.metrics.failure.empty()) {
        std::fprintf(stderr, "nanoswarm-sim: %s\n", r.metrics.failure.c_str());
        return 3;
    }
    return 0;
}

int scenarioCommand(const std::vector<std::string>& args) {
    ScenarioCommand c = parseScenarioCommand(args);
#ifdef NANOSWARM_HAVE_RECORDER
    // The flight log (docs/log-format.md): the program links the recorder, ns_sim does not.
    // FILE is replaced only once the scenario has started (main_scenario_record.hpp).
    std::unique_ptr<ns::sim::ScenarioRecorder> recorder;
    if (!c.record_path.empty()) {
        recorder =
            std::make_unique<ns::sim::ScenarioRecorder>(c.record_path, c.options, c.force_record);
        c.options.observer = [&recorder](const ns::sim::Harness& h) { recorder->onTick(h); };
    }
#else
    if (!c.record_path.empty()) {
        throw UsageError("--record: this nanoswarm-sim was built without the recorder");
    }
#endif
    const ns::sim::ScenarioResult r = ns::sim::runScenario(c.options);
#ifdef NANOSWARM_HAVE_RECORDER
    if (recorder) {
        recorder->finish(r);
    }
#endif
    return reportScenario(r);
}

int suiteCommand(const std::vector<std::string>& args) {
    ns::sim::SuiteOptions o;
    std::set<std::string> seen;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        once(seen, a);
        if (a == "--seeds") {
            o.seeds = static_cast<int>(parseCount(a, needValue(args, i), 1, kMaxSeeds));
        } else if (a == "--set") {
            o.assignments.push_back(needValue(args, i));
        } else {
            throw UsageError("unknown option '" + a + "'");
        }
    }
    const ns::sim::SuiteResult r = ns::sim::runSuite(o);
    std::cout << r.markdown << '\n' << r.json << std::endl;
    return 0;
}

ns::sim::CompareOptions parseCompareCommand(const std::vector<std::string>& args) {
    ns::sim::CompareOptions o;
    bool has_controllers = false;
    std::set<std::string> seen;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        once(seen, a);
        if (a == "--controllers") {
            o.controllers = ns::sim::parseControllerList(needValue(args, i));
            has_controllers = true;
        } else if (a == "--seeds") {
            o.seeds = static_cast<int>(parseCount(a, needValue(args, i), 1, kMaxSeeds));
        } else if (a == "--controller-config") {
            o.plugin_config = needValue(args, i);
        } else if (a == "--set") {
            o.assignments.push_back(needValue(args, i));
        } else {
            throw UsageError("unknown option '" + a + "'");
        }
    }
    if (!has_controllers) {
        throw UsageError("compare needs --controllers A,B,...");
    }
    if (seen.count("--controller-config") != 0 &&
        std::none_of(o.controllers.begin(), o.controllers.end(),
                     [](const ns::sim::ControllerChoice& c) { return !c.plugin_path.empty(); })) {
        // Only plugins read it: without one it was ignored.
        throw UsageError("--controller-config needs a plugin:PATH.so in --controllers");
    }
    return o;
}

int compareCommand(const std::vector<std::string>& args) {
    const ns::sim::CompareResult r = ns::sim::runCompare(parseCompareCommand(args));
    std::cout << r.markdown << '\n' << r.json << std::endl;
    if (r.failures > 0) {
        std::fprintf(stderr, "nanoswarm-sim: %d run(s) failed (listed under the table)\n",
                     r.failures);
        return 3;
    }
    return 0;
}

int run(const std::vector<std::string>& args) {
    if (args.empty()) {
        throw UsageError("missing command: scenario, suite or params (see --help)");
    }
    const std::string& cmd = args[0];
    if (cmd == "--help" || cmd == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (cmd == "params") {
        if (args.size() > 1) {
            throw UsageError("params takes no arguments");
        }
        std::fputs(ns::sim::paramsListing().c_str(), stdout);
        return 0;
    }
    if (cmd == "serve") {
        return ns::sim::serveMain(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (cmd == "scenario") {
        return scenarioCommand(args);
    }
    if (cmd == "suite") {
        return suiteCommand(args);
    }
    if (cmd == "compare") {
        return compareCommand(args);
    }
    throw UsageError("unknown command '" + cmd + "'");
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return run(args);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "nanoswarm-sim: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nanoswarm-sim: error: %s\n", e.what());
        return 1;
    }
}
