// nanoswarm-sim's command line: bad input gets one line on stderr and exit status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_cli.hpp"

namespace {

using simcli::Result;
using simcli::sim;
using simcli::slurp;

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) {
        n += c == '\n';
    }
    return n;
}

void expectUsageError(const std::string& args, const std::string& mentions) {
    const Result r = sim(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
}

}  // namespace

TEST(Cli, BadInputExitsWithStatus2AndOneLine) {
    expectUsageError("scenario nosuch", "nosuch");
    expectUsageError("scenario", "NAME");
    expectUsageError("scenario hover --set no.such.key=1", "no.such.key");
    expectUsageError("scenario hover --set vehicle.mass_kg=heavy", "heavy");
    expectUsageError("scenario hover --set vehicle.mass_kg=-1", "vehicle.mass_kg");
    expectUsageError("scenario hover --set posCtl.kpX=1e9", "posCtl.kpX");
    expectUsageError("scenario hover --set posCtl.kpX", "key=value");
    expectUsageError("scenario hover --frobnicate", "--frobnicate");
    expectUsageError("scenario hover --seed", "--seed");
    expectUsageError("scenario hover --seed -3", "-3");
    expectUsageError("scenario hover --controller mellinger", "mellinger");
    expectUsageError("suite --seeds 0", "--seeds");
    expectUsageError("fly", "fly");
    expectUsageError("", "missing command");
}

TEST(Cli, ScenarioPrintsOneJsonObjectLast) {
    const Result r =
        sim("scenario upset --seed 3 --controller nanoswarm --set mocap.noise_m=0.001");
    ASSERT_EQ(r.status, 0) << r.err;
    std::string body = r.out;
    while (!body.empty() && body.back() == '\n') {
        body.pop_back();
    }
    const std::string last = body.substr(body.rfind('\n') + 1);
    ASSERT_EQ(last.front(), '{');
    ASSERT_EQ(last.back(), '}');
    for (const char* key :
         {"\"scenario\":\"upset\"", "\"seed\":3", "\"controller\":\"nanoswarm\"", "\"rmse_m\"",
          "\"rmse_raw_m\"", "\"max_err_m\"", "\"overshoot_pct\"", "\"max_tilt_deg\"",
          "\"landing_detected\"", "\"landing_delay_s\"", "\"false_landings\"",
          "\"collisions_injected\"", "\"collisions_detected\"", "\"collision_delay_max_s\"",
          "\"false_collisions\"", "\"recovered\":true", "\"realtime_factor\"",
          "\"mocap.noise_m\": 0.001", "\"marker.misalign_deg\""}) {
        EXPECT_NE(last.find(key), std::string::npos) << key;
    }
}

TEST(Cli, ParamsListsWorldAndFirmwareParameters) {
    const Result r = sim("params");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* key : {"vehicle.mass_kg", "motor.tau_up_s", "mocap.latency_s", "link.loss",
                            "mocap.frame_tilt_deg", "marker.misalign_deg", "posCtl.kpX",
                            "attCtl.kdZ", "ctrl.type", "calib.qbmRoll", "land.thresh"}) {
        EXPECT_NE(r.out.find(key), std::string::npos) << key;
    }
}

TEST(Cli, CsvHasTelemetryAndTruthColumns) {
    const std::string path = ::testing::TempDir() + "nanoswarm_cli.csv";
    const Result r = sim("scenario upset --csv '" + path + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream f(path);
    std::string header;
    std::getline(f, header);
    EXPECT_NE(header.find("stateEstimate.x"), std::string::npos);
    EXPECT_NE(header.find("forceObs.rawZ"), std::string::npos);
    EXPECT_NE(header.find("truth.tilt_deg"), std::string::npos);
    int rows = 0;
    for (std::string line; std::getline(f, line);) {
        ++rows;
    }
    EXPECT_GT(rows, 1000);
}

TEST(Cli, IntegerOptionsAreWholeNumbersInRange) {
    // 2^31 wrapped to a negative int and 2^32 to 0: a table of zeros and exit status 0.
    expectUsageError("compare --controllers nanoswarm,paper --seeds 2147483648", "1..1000");
    expectUsageError("compare --controllers nanoswarm --seeds 4294967296", "4294967296");
    expectUsageError("suite --seeds 1001", "--seeds");
    expectUsageError("suite --seeds 18446744073709551616", "--seeds");  // past 2^64
    // strtoull skipped leading spaces and took a sign.
    expectUsageError("scenario hover --seed ' 5'", "' 5'");
    expectUsageError("scenario hover --seed '5 '", "'5 '");
    expectUsageError("scenario hover --seed +5", "+5");
    expectUsageError("scenario hover --seed -1", "-1");  // was 2^64 - 1
    expectUsageError("scenario hover --seed 0x10", "0x10");
    expectUsageError("scenario hover --seed ''", "--seed");
    expectUsageError("scenario hover --seed 18446744073709551616", "--seed");
}

TEST(Cli, AnOptionTwiceOrOneThatWouldBeIgnoredIsRefused) {
    // The later value used to win silently.
    expectUsageError("scenario hover --seed 1 --seed 2", "--seed is given twice");
    expectUsageError("scenario hover --controller paper --controller nanoswarm", "--controller");
    expectUsageError("suite --seeds 2 --seeds 3", "--seeds is given twice");
    expectUsageError("compare --controllers nanoswarm --controllers paper", "--controllers");
    // Only plugins read --controller-config: with none in the list it was ignored.
    expectUsageError("compare --controllers nanoswarm,paper --controller-config 'k=1'",
                     "needs a plugin");
}
