// nanoswarm-sim with controller plugins: scenario --controller plugin:PATH, --controller-config,
// clear one-line errors with their exit statuses, and compare's table and JSON.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "plugin_test_paths.hpp"
#include "sim_cli.hpp"

namespace {

using simcli::Result;
using simcli::sim;
using simcli::slurp;

int count(const std::string& s, const std::string& what) {
    int n = 0;
    for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) {
        ++n;
    }
    return n;
}

std::string lastLine(std::string s) {
    while (!s.empty() && s.back() == '\n') {
        s.pop_back();
    }
    return s.substr(s.rfind('\n') + 1);
}

const std::string kPlugin = std::string("plugin:") + NS_PLUGIN_NANOSWARM_PATH;

}  // namespace

TEST(PluginCli, ScenarioWithThePluginReportsTheSameMetrics) {
    const Result builtin = sim("scenario hover --seed 2");
    const Result plugin = sim("scenario hover --seed 2 --controller " + kPlugin);
    ASSERT_EQ(builtin.status, 0) << builtin.err;
    ASSERT_EQ(plugin.status, 0) << plugin.err;
    const std::string json = lastLine(plugin.out);
    EXPECT_NE(json.find("\"controller\":\"" + kPlugin + "\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"failure\":null"), std::string::npos) << json;
    // Same numbers, field by field (the wall-clock realtime factor aside).
    const auto field = [](const std::string& j, const std::string& key) {
        const auto p = j.find("\"" + key + "\":");
        return p == std::string::npos ? std::string("?") : j.substr(p, j.find(',', p) - p);
    };
    for (const char* key : {"rmse_m", "rmse_raw_m", "max_err_m", "max_tilt_deg", "landing_delay_s",
                            "final_z_m", "false_landings"}) {
        EXPECT_EQ(field(json, key), field(lastLine(builtin.out), key)) << key;
    }
}

TEST(PluginCli, ConfigReachesThePluginAndCsvHasItsTelemetry) {
    const std::string csv = ::testing::TempDir() + "nanoswarm_plugin_cli.csv";
    const Result r = sim("scenario hover --controller " + kPlugin +
                         " --controller-config 'kp_z=4 kd_z=4' --csv '" + csv + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream f(csv);
    std::string header;
    std::getline(f, header);
    EXPECT_NE(header.find("stateEstimate.x"), std::string::npos);
    EXPECT_NE(header.find(",plugin.thrust_N,"), std::string::npos) << header;
    EXPECT_NE(header.find(",plugin.int_z,"), std::string::npos) << header;
    std::string row;
    std::getline(f, row);
    EXPECT_EQ(count(row, ","), count(header, ","));

    const Result bad = sim("scenario hover --controller " + kPlugin + " --controller-config kpp=1");
    EXPECT_EQ(bad.status, 1);
    EXPECT_EQ(count(bad.err, "\n"), 1) << bad.err;
    EXPECT_NE(bad.err.find("create failed: unknown key 'kpp'"), std::string::npos) << bad.err;
}

TEST(PluginCli, LoadErrorsAreOneLine) {
    const Result missing = sim("scenario hover --controller plugin:/no/such/plugin.so");
    EXPECT_EQ(missing.status, 1);
    EXPECT_EQ(count(missing.err, "\n"), 1) << missing.err;
    EXPECT_NE(missing.err.find("/no/such/plugin.so"), std::string::npos) << missing.err;
    EXPECT_TRUE(missing.out.empty());

    const Result abi =
        sim(std::string("scenario hover --controller plugin:") + NS_PLUGIN_TEST_ABI_PATH);
    EXPECT_EQ(abi.status, 1);
    EXPECT_EQ(count(abi.err, "\n"), 1) << abi.err;
    EXPECT_NE(abi.err.find("ABI version"), std::string::npos) << abi.err;

    // Bad command lines are usage errors (exit 2).
    for (const char* args :
         {"scenario hover --controller plugin:", "scenario hover --controller-config kp_xy=1",
          "scenario hover --controller", "compare", "compare --controllers",
          "compare --controllers nanoswarm,mellinger", "compare --controllers nanoswarm --seeds 0",
          "compare --controllers nanoswarm --bogus"}) {
        const Result r = sim(args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.err;
        EXPECT_EQ(count(r.err, "\n"), 1) << args << ": " << r.err;
    }
}

TEST(PluginCli, NanPluginExitsNonZeroWithTheFailureInTheJson) {
    const Result r = sim(std::string("scenario hover --controller plugin:") +
                         NS_PLUGIN_TEST_NAN_PATH + " --controller-config fail_after_s=0.5");
    EXPECT_EQ(r.status, 3) << r.err;
    // One line says what failed. The step-budget warning is wall-clock time and comes on a
    // loaded machine only, so it is not counted.
    EXPECT_EQ(count(r.err, "\n") - count(r.err, "warning: "), 1) << r.err;
    EXPECT_NE(r.err.find("returned NaN"), std::string::npos) << r.err;
    const std::string json = lastLine(r.out);
    ASSERT_FALSE(json.empty());
    EXPECT_EQ(json.front(), '{');
    EXPECT_NE(json.find("\"failure\":\"plugin '"), std::string::npos) << json;
    EXPECT_NE(json.find("NaN in motor_thrust_N[2]"), std::string::npos) << json;
    EXPECT_NE(json.find("\"emergency_stops\":1"), std::string::npos) << json;
}

TEST(PluginCli, CompareHasARowPerControllerAndScenario) {
    const Result r = sim("compare --controllers nanoswarm,euler-pid," + kPlugin + " --seeds 1");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* sc : {"hover", "step", "manual", "landing", "collision", "upset"}) {
        EXPECT_EQ(count(r.out, std::string("| ") + sc + " | nanoswarm | 1 |"), 1) << sc;
        EXPECT_EQ(count(r.out, std::string("| ") + sc + " | euler-pid | 1 |"), 1) << sc;
        EXPECT_EQ(
            count(r.out, std::string("| ") + sc + " | plugin:libns_plugin_nanoswarm.so | 1 |"), 1)
            << sc;
    }
    EXPECT_EQ(r.out.rfind("| scenario | controller |", 0), 0u);  // the header first
    EXPECT_EQ(count(r.out, "\n| "), 18);                         // then one row per pair
    const std::string json = lastLine(r.out);
    ASSERT_EQ(json.front(), '{');
    EXPECT_NE(json.find("\"controllers\":[\"nanoswarm\",\"euler-pid\",\"" + kPlugin + "\"]"),
              std::string::npos)
        << json.substr(0, 300);
    EXPECT_EQ(count(json, "\"scenario\":"), 18);
    EXPECT_EQ(count(json, "\"controller\":\"" + kPlugin + "\""), 6);
    // The plugin row of each scenario repeats the built-in nanoswarm row (realtime aside).
    std::istringstream lines(r.out);
    std::string ns_row;
    for (std::string line; std::getline(lines, line);) {
        if (line.find(" | nanoswarm | ") != std::string::npos) {
            ns_row = line.substr(0, line.rfind(" | "));
        } else if (line.find(" | plugin:") != std::string::npos) {
            std::string p = line.substr(0, line.rfind(" | "));
            p.replace(p.find("plugin:libns_plugin_nanoswarm.so"),
                      std::string("plugin:libns_plugin_nanoswarm.so").size(), "nanoswarm");
            EXPECT_EQ(p, ns_row);
        }
    }
}

TEST(PluginCli, CompareReportsAFailedPluginRunAndExitsNonZero) {
    const Result r = sim(std::string("compare --controllers nanoswarm,plugin:") +
                         NS_PLUGIN_TEST_NAN_PATH + " --seeds 1 --controller-config fail_after_s=2");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.out.find("Failed runs"), std::string::npos);
    EXPECT_NE(r.out.find("returned NaN"), std::string::npos);
    EXPECT_EQ(count(lastLine(r.out), "\"failure\":\"plugin '"), 6);  // every scenario flies 2 s

    const Result abi = sim(std::string("compare --controllers nanoswarm,plugin:") +
                           NS_PLUGIN_TEST_ABI_PATH + " --seeds 1");
    EXPECT_EQ(abi.status, 1);
    EXPECT_TRUE(abi.out.empty()) << "a plugin that cannot load stops compare before any run";
    EXPECT_NE(abi.err.find("ABI version"), std::string::npos);
}
