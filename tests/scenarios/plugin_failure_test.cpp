// A controller plugin that fails in flight (NaN or inf output, a failed step) never crashes the
// simulator: the vehicle's motors stop at once and the scenario reports the failure.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "app/sim/plugin_controller.hpp"
#include "app/sim/scenario.hpp"
#include "app/sim/scenario_harness.hpp"
#include "plugin_test_paths.hpp"

using namespace ns;
using namespace ns::sim;

namespace {

ScenarioResult flyBroken(const std::string& scenario, const std::string& config) {
    ScenarioOptions o;
    o.name = scenario;
    o.seed = 1;
    o.plugin_path = NS_PLUGIN_TEST_NAN_PATH;
    o.plugin_config = config;
    return runScenario(o);
}

}  // namespace

TEST(PluginFailure, NanOutputStopsTheMotorsInFlight) {
    Harness h(WorldParams{}, fw::defaultFlightParams(), 1);
    h.attachPlugin(std::make_unique<PluginController>(PluginLibrary::open(NS_PLUGIN_TEST_NAN_PATH),
                                                      "fail_after_s=1", fw::defaultFlightParams()));
    h.run(2.0);
    ASSERT_TRUE(h.vehicle().takeoff());
    while (h.vehicle().state() != FlightState::Flying && h.time_s() < 10.0) {
        h.step();
    }
    ASSERT_EQ(h.vehicle().state(), FlightState::Flying);
    // Flying on the plugin: motors carry the vehicle.
    h.run(0.5);
    EXPECT_FALSE(h.vehicle().externalControllerFailed());
    EXPECT_GT(h.world().truth().position_m.z(), 0.3);
    double sum = 0.0;
    for (float m : h.vehicle().motorCommands()) {
        sum += m;
    }
    EXPECT_GT(sum, 0.2);

    while (!h.vehicle().externalControllerFailed() && h.time_s() < 20.0) {
        h.step();
    }
    ASSERT_TRUE(h.vehicle().externalControllerFailed());
    const std::string why = h.plugin()->failure();
    EXPECT_NE(why.find("NaN in motor_thrust_N[2]"), std::string::npos) << why;
    EXPECT_NE(why.find(NS_PLUGIN_TEST_NAN_PATH), std::string::npos) << why;
    EXPECT_EQ(h.vehicle().state(), FlightState::Emergency);
    EXPECT_EQ(h.emergencyStops(), 1);
    for (float m : h.vehicle().motorCommands()) {
        EXPECT_EQ(m, 0.0f);
    }
    // The motors stay off (the plugin is not stepped again) and the vehicle falls.
    h.run(1.0);
    for (float m : h.vehicle().motorCommands()) {
        EXPECT_EQ(m, 0.0f);
    }
    for (double m : h.world().truth().motor_thrust_N) {
        EXPECT_LT(m, 1e-3);
    }
    EXPECT_LT(h.world().truth().position_m.z(), 0.1);
}

TEST(PluginFailure, ScenarioReportsNanWithoutThrowing) {
    ScenarioResult r;
    ASSERT_NO_THROW(r = flyBroken("hover", "fail_after_s=3"));
    EXPECT_NE(r.metrics.failure.find("returned NaN"), std::string::npos) << r.metrics.failure;
    EXPECT_EQ(r.metrics.emergency_stops, 1);
    // The run ended at the failure: take-off (~1 s), 2 s settling, 1 s of the 30 s window
    // (fail_after_s counts Flying time).
    EXPECT_LT(r.metrics.duration_s, 10.0);
    EXPECT_GT(r.metrics.duration_s, 4.0);
    EXPECT_NE(r.json.find("\"failure\":\"plugin '"), std::string::npos) << r.json;
}

TEST(PluginFailure, InfiniteTorqueAndFailedStepAreFailuresToo) {
    const ScenarioResult inf = flyBroken("step", "fail=1 fail_after_s=0.5");
    EXPECT_NE(inf.metrics.failure.find("inf in torque_Nm[1]"), std::string::npos)
        << inf.metrics.failure;
    const ScenarioResult step = flyBroken("collision", "fail=2 fail_after_s=0.5");
    EXPECT_NE(step.metrics.failure.find("step failed (returned -1)"), std::string::npos)
        << step.metrics.failure;
    EXPECT_NE(step.metrics.failure.find("integrator blew up"), std::string::npos)
        << step.metrics.failure;
}

TEST(PluginFailure, HealthyUntilItFailsIsTheBuiltInController) {
    // Before its failure the broken plugin is the nanoswarm wrapper: with the failure far
    // beyond the scenario's end, it flies the built-in numbers.
    const ScenarioResult late = flyBroken("hover", "fail_after_s=1000");
    EXPECT_TRUE(late.metrics.failure.empty()) << late.metrics.failure;
    ScenarioOptions o;
    o.name = "hover";
    o.seed = 1;
    const ScenarioMetrics builtin = runScenario(o).metrics;
    EXPECT_NEAR(late.metrics.rmse_m, builtin.rmse_m, 1e-9);
    EXPECT_TRUE(late.json.find("\"failure\":null") != std::string::npos);
}
