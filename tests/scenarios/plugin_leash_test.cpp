// The leash on controller plugins (docs/plugins.md, "The leash"), through the real nanoswarm-sim
// and the misbehaving test plugin (examples/plugins/test/misbehaving_plugin.cpp): slow steps are
// reported and, past a limit, fail the run; a step that never returns is stopped by the
// watchdog; a plugin that exits or aborts is named and never passes for a finished run; bad
// telemetry counts and names are refused.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "sim_cli.hpp"

#ifndef NS_PLUGIN_TEST_MISBEHAVE_PATH
#error "the plugin path comes from examples/plugins/CMakeLists.txt"
#endif

namespace {

struct SimRun {
    int status = -1;  // exit status, or -1 when the process died of a signal
    int signal = 0;   // the signal, if it did
    std::string out, err;
    double wall_s = 0.0;
};

// `env` goes before the program ("NAME=value ..."); the shell caps virtual memory at 2 GB so a
// plugin that makes the simulator allocate without bound fails instead of swamping the machine.
SimRun hover(const std::string& config, const std::string& env = "") {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string base =
        ::testing::TempDir() + "nanoswarm_leash_" + test->test_suite_name() + "_" + test->name();
    const std::string cmd =
        "ulimit -v 2000000; " + env +
        " exec '" NANOSWARM_SIM_PATH
        "' scenario hover --seed 1 --controller plugin:" NS_PLUGIN_TEST_MISBEHAVE_PATH
        " --controller-config '" +
        config + "' >'" + base + ".out' 2>'" + base + ".err'";
    const auto t0 = std::chrono::steady_clock::now();
    const int raw = std::system(cmd.c_str());
    SimRun r;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (WIFEXITED(raw)) {
        r.status = WEXITSTATUS(raw);
        // The shell reports a child killed by a signal as 128 + the signal.
        if (r.status > 128) {
            r.signal = r.status - 128;
            r.status = -1;
        }
    } else if (WIFSIGNALED(raw)) {
        r.signal = WTERMSIG(raw);
    }
    r.out = simcli::slurp(base + ".out");
    r.err = simcli::slurp(base + ".err");
    return r;
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// The number after "KEY": in the JSON line, or -1.
double jsonNumber(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\":");
    return at == std::string::npos ? -1.0
                                   : std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

}  // namespace

TEST(PluginLeash, WellBehavedRunReportsItsStepTimes) {
    const SimRun r = hover("");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GT(jsonNumber(r.out, "plugin_steps"), 30000.0) << r.out;
    EXPECT_GE(jsonNumber(r.out, "plugin_worst_step_ms"), 0.0) << r.out;
    EXPECT_EQ(jsonNumber(r.out, "plugin_step_budget_ms"), 1.0) << r.out;
}

TEST(PluginLeash, SlowStepsAreCountedWithTheWorstTime) {
    const SimRun r = hover("slow_ms=100 slow_steps=3");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GE(jsonNumber(r.out, "plugin_slow_steps"), 3.0) << r.out;
    EXPECT_GE(jsonNumber(r.out, "plugin_worst_step_ms"), 100.0) << r.out;
    EXPECT_TRUE(has(r.err, "plugin step(s) over the 1.000 ms budget, worst 1")) << r.err;
}

TEST(PluginLeash, OneStepOverTheLimitFailsTheRun) {
    const SimRun r = hover("slow_ms=300 slow_steps=1", "NANOSWARM_PLUGIN_STEP_LIMIT_MS=200");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(has(r.err, "took 0.3")) << r.err;
    EXPECT_TRUE(has(r.err, "over the limit of 0.200 s")) << r.err;
    EXPECT_TRUE(has(r.out, "\"failure\":\"plugin '")) << r.out;
}

TEST(PluginLeash, OneStepOverTheDefaultSecondFailsTheRun) {
    const SimRun r = hover("slow_ms=1100 slow_steps=1");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(has(r.err, "over the limit of 1.000 s")) << r.err;
}

TEST(PluginLeash, TooManySlowStepsFailTheRun) {
    const SimRun r = hover("slow_ms=2 slow_steps=100000");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(has(r.err, "was slower than the 1.000 ms budget in")) << r.err;
    EXPECT_TRUE(has(r.err, "more than 10 %")) << r.err;
    // It stopped soon after the share was passed (about 112 slow steps after tick 1000).
    EXPECT_LT(r.wall_s, 5.0);
}

TEST(PluginLeash, StepThatNeverReturnsIsStoppedByTheWatchdog) {
    const SimRun r = hover("hang_at_tick=1500", "NANOSWARM_PLUGIN_WATCHDOG_S=1");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(has(r.err, "during ns_plugin_step at tick 1500")) << r.err;
    EXPECT_TRUE(has(r.err, "has not returned after 1.0 s")) << r.err;
    EXPECT_LT(r.wall_s, 5.0);
}

TEST(PluginLeash, ExitZeroInCreateIsAFailure) {
    const SimRun r = hover("exit_in=create exit_status=0");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(has(r.err, "ended the process (exit or quick_exit) during ns_plugin_create"))
        << r.err;
    EXPECT_TRUE(has(r.err, NS_PLUGIN_TEST_MISBEHAVE_PATH)) << r.err;
}

TEST(PluginLeash, ExitInStepIsAFailure) {
    const SimRun r = hover("exit_in=step exit_status=0");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(has(r.err, "during ns_plugin_step at tick 1000")) << r.err;
}

TEST(PluginLeash, QuickExitInStepIsAFailure) {
    const SimRun r = hover("quick_exit_in=step");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(has(r.err, "ended the process (exit or quick_exit) during ns_plugin_step"))
        << r.err;
}

TEST(PluginLeash, AbortInStepIsNamed) {
    const SimRun r = hover("abort_in=step");
    EXPECT_EQ(r.signal, SIGABRT) << r.status << ' ' << r.err;
    EXPECT_TRUE(has(r.err, "crashed (SIGABRT, abort()) during ns_plugin_step at tick 1000"))
        << r.err;
}

TEST(PluginLeash, HugeTelemetryCountIsRefused) {
    const SimRun r = hover("telemetry_count=100000000");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(has(r.err, "ns_plugin_telemetry_count returned 100000000, more than the 256"))
        << r.err;
    EXPECT_LT(r.wall_s, 5.0);
}

TEST(PluginLeash, BadTelemetryNamesAreRefused) {
    struct Case {
        const char* how;
        const char* says;
    };
    for (const Case& c : {Case{"dup", "name 1 'a' repeats name 0"},
                          Case{"empty", "name 1 is empty"}, Case{"null", "name 1 is NULL"},
                          Case{"bad", "has the character 0x2c (allowed: A-Z a-z 0-9 _ .)"},
                          Case{"long", "name 1 is longer than 64 characters"}}) {
        const SimRun r = hover(std::string("telemetry_names=") + c.how);
        EXPECT_EQ(r.status, 1) << c.how << ": " << r.err;
        EXPECT_TRUE(has(r.err, c.says)) << c.how << ": " << r.err;
        EXPECT_TRUE(has(r.err, "telemetry: ")) << c.how << ": " << r.err;
    }
}
