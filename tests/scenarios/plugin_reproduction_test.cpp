// The example plugin wraps the nanoswarm controller through the C ABI: flown through the plugin
// interface, every scenario must give the built-in controller's metrics (same seed, within 1e-6),
// and its config string must reach it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/sim/plugin_library.hpp"
#include "app/sim/scenario.hpp"
#include "plugin_test_paths.hpp"

using namespace ns;
using namespace ns::sim;

namespace {

ScenarioMetrics fly(const std::string& name, std::uint64_t seed, const std::string& plugin = "",
                    const std::string& config = "") {
    ScenarioOptions o;
    o.name = name;
    o.seed = seed;
    o.plugin_path = plugin;
    o.plugin_config = config;
    return runScenario(o).metrics;
}

void expectSameMetrics(const ScenarioMetrics& a, const ScenarioMetrics& b) {
    constexpr double kTol = 1e-6;
    EXPECT_NEAR(a.duration_s, b.duration_s, kTol);
    EXPECT_NEAR(a.rmse_m, b.rmse_m, kTol);
    EXPECT_NEAR(a.rmse_raw_m, b.rmse_raw_m, kTol);
    EXPECT_NEAR(a.max_err_m, b.max_err_m, kTol);
    EXPECT_NEAR(a.mean_xy_offset_m, b.mean_xy_offset_m, kTol);
    EXPECT_NEAR(a.overshoot_pct, b.overshoot_pct, kTol);
    EXPECT_NEAR(a.max_tilt_deg, b.max_tilt_deg, kTol);
    EXPECT_EQ(a.landing_detected, b.landing_detected);
    ASSERT_EQ(a.landing_delay_s.has_value(), b.landing_delay_s.has_value());
    if (a.landing_delay_s) {
        EXPECT_NEAR(*a.landing_delay_s, *b.landing_delay_s, kTol);
    }
    EXPECT_EQ(a.false_landings, b.false_landings);
    EXPECT_EQ(a.collisions_injected, b.collisions_injected);
    EXPECT_EQ(a.collisions_detected, b.collisions_detected);
    EXPECT_EQ(a.collisions_detected_late, b.collisions_detected_late);
    EXPECT_NEAR(a.collision_delay_max_s, b.collision_delay_max_s, kTol);
    EXPECT_EQ(a.false_collisions, b.false_collisions);
    EXPECT_EQ(a.collision_direction_errors, b.collision_direction_errors);
    EXPECT_EQ(a.recovered, b.recovered);
    EXPECT_NEAR(a.upset_min_z_m, b.upset_min_z_m, kTol);
    EXPECT_NEAR(a.final_z_m, b.final_z_m, kTol);
    EXPECT_EQ(a.pose_lost_events, b.pose_lost_events);
    EXPECT_EQ(a.emergency_stops, b.emergency_stops);
    EXPECT_TRUE(b.failure.empty()) << b.failure;
}

struct Case {
    const char* scenario;
    std::uint64_t seed;
};

class Reproduces : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Reproduces, TheBuiltInNanoswarmMetrics) {
    const Case c = GetParam();
    const ScenarioMetrics builtin = fly(c.scenario, c.seed);
    const ScenarioMetrics plugin = fly(c.scenario, c.seed, NS_PLUGIN_NANOSWARM_PATH);
    EXPECT_EQ(plugin.controller, std::string("plugin:") + NS_PLUGIN_NANOSWARM_PATH);
    expectSameMetrics(builtin, plugin);
    // Not trivially equal: the scenario flew and measured something.
    if (std::string(c.scenario) != "upset") {
        EXPECT_GT(plugin.rmse_m, 0.0);
    }
    EXPECT_TRUE(plugin.landing_detected);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Reproduces,
                         ::testing::Values(Case{"hover", 1}, Case{"hover", 2}, Case{"step", 1},
                                           Case{"step", 3}, Case{"manual", 1}, Case{"landing", 1},
                                           Case{"collision", 1}, Case{"upset", 1}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                             return std::string(i.param.scenario) + "_seed" +
                                    std::to_string(i.param.seed);
                         });

TEST(PluginConfig, ReachesThePlugin) {
    const ScenarioMetrics builtin = fly("step", 1);
    // The nanoswarm preset's value, spelled both ways: nothing changes.
    expectSameMetrics(builtin, fly("step", 1, NS_PLUGIN_NANOSWARM_PATH, "kp_xy=6"));
    expectSameMetrics(builtin, fly("step", 1, NS_PLUGIN_NANOSWARM_PATH, " posCtl.kpX=6\tkp_z=9 "));
    // A much softer horizontal position loop lags the filtered reference through the steps.
    const ScenarioMetrics soft = fly("step", 1, NS_PLUGIN_NANOSWARM_PATH, "kp_xy=1.5 kd_xy=2.5");
    EXPECT_TRUE(soft.failure.empty()) << soft.failure;
    EXPECT_GT(soft.rmse_m, 2.0 * builtin.rmse_m);
    EXPECT_GT(soft.max_err_m, builtin.max_err_m);
}

TEST(PluginConfig, BadConfigFailsCreateWithTheReason) {
    try {
        fly("hover", 1, NS_PLUGIN_NANOSWARM_PATH, "kp_xy=6 kpp=3");
        FAIL() << "expected a PluginError";
    } catch (const PluginError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("create failed"), std::string::npos) << msg;
        EXPECT_NE(msg.find("unknown key 'kpp'"), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_THROW(fly("hover", 1, NS_PLUGIN_NANOSWARM_PATH, "kp_xy=fast"), PluginError);
    EXPECT_THROW(fly("hover", 1, NS_PLUGIN_NANOSWARM_PATH, "kp_xy=-1"), PluginError);
    EXPECT_THROW(fly("hover", 1, NS_PLUGIN_NANOSWARM_PATH, "kp_xy"), PluginError);
}
