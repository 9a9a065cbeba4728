// nanoswarm-sim: the flight stack flying a simulated Crazyflie through the paper's tests.
//
//   nanoswarm-sim scenario NAME [--seed N] [--controller nanoswarm|paper|euler-pid]
//                               [--set key=value]... [--csv FILE]
//   nanoswarm-sim suite [--seeds N] [--set key=value]...
//   nanoswarm-sim params
//
// Bad input: one line on stderr, exit status 2.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/sitl/scenario.hpp"
#include "firmware/sitl/scenario_suite.hpp"

namespace {

struct UsageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

const char* kUsage =
    "usage: nanoswarm-sim scenario NAME [--seed N] [--controller nanoswarm|paper|euler-pid] "
    "[--set key=value]... [--csv FILE]\n"
    "       nanoswarm-sim suite [--seeds N] [--set key=value]...\n"
    "       nanoswarm-sim params\n"
    "scenarios: hover step manual landing collision upset\n";

std::uint64_t parseCount(const std::string& opt, const std::string& text, std::uint64_t min) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno != 0 ||
        v < min) {
        throw UsageError("bad value '" + text + "' for " + opt);
    }
    return v;
}

std::string needValue(const std::vector<std::string>& args, std::size_t& i) {
    if (i + 1 >= args.size()) {
        throw UsageError("option " + args[i] + " needs a value");
    }
    return args[++i];
}

int run(const std::vector<std::string>& args) {
    if (args.empty()) {
        throw UsageError("missing command: scenario, suite or params (see --help)");
    }
    if (args[0] == "--help" || args[0] == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    const std::string& cmd = args[0];
    if (cmd == "params") {
        if (args.size() > 1) {
            throw UsageError("params takes no arguments");
        }
        std::fputs(ns::sitl::paramsListing().c_str(), stdout);
        return 0;
    }
    if (cmd == "scenario") {
        ns::sitl::ScenarioOptions o;
        if (args.size() < 2) {
            throw UsageError("scenario needs a NAME");
        }
        o.name = args[1];
        if (!ns::sitl::isScenarioName(o.name)) {
            throw UsageError("unknown scenario '" + o.name + "'");
        }
        for (std::size_t i = 2; i < args.size(); ++i) {
            const std::string& a = args[i];
            if (a == "--seed") {
                o.seed = parseCount(a, needValue(args, i), 0);
            } else if (a == "--controller") {
                const std::string c = needValue(args, i);
                if (!ns::fw::parseControllerName(c.c_str(), o.controller)) {
                    throw UsageError("unknown controller '" + c + "'");
                }
            } else if (a == "--set") {
                o.assignments.push_back(needValue(args, i));
            } else if (a == "--csv") {
                o.csv_path = needValue(args, i);
            } else {
                throw UsageError("unknown option '" + a + "'");
            }
        }
        const ns::sitl::ScenarioResult r = ns::sitl::runScenario(o);
        std::cout << r.json << std::endl;
        return 0;
    }
    if (cmd == "suite") {
        ns::sitl::SuiteOptions o;
        for (std::size_t i = 1; i < args.size(); ++i) {
            const std::string& a = args[i];
            if (a == "--seeds") {
                o.seeds = static_cast<int>(parseCount(a, needValue(args, i), 1));
            } else if (a == "--set") {
                o.assignments.push_back(needValue(args, i));
            } else {
                throw UsageError("unknown option '" + a + "'");
            }
        }
        const ns::sitl::SuiteResult r = ns::sitl::runSuite(o);
        std::cout << r.markdown << '\n' << r.json << std::endl;
        return 0;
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
