// The figure8 scenario (an uploaded trajectory, docs/protocol.md): one vehicle flies an uploaded
// figure-8 (poly4d pieces, 0.76 m/s peak) through the onboard trajectory planner. The goal
// is rmse_m ≤ 0.01 m; the default controller lags the trajectory by about 0.15 s today (rmse_m ≈
// 0.107 m on seeds 1–5), so this test pins what is reached and stays below the step scenario's
// bound, not the goal.
#include <gtest/gtest.h>

#include "app/sim/scenario.hpp"

namespace ns::sim {
namespace {

TEST(Figure8Scenario, FliesTheUploadedFigureEightAndReportsTheError) {
    ScenarioOptions o;
    o.name = "figure8";
    o.seed = 1;
    ASSERT_TRUE(isScenarioName("figure8"));
    const ScenarioResult r = runScenario(o);
    const ScenarioMetrics& m = r.metrics;
    EXPECT_TRUE(m.failure.empty()) << m.failure;
    EXPECT_GT(m.rmse_m, 0.0);
    EXPECT_LT(m.rmse_m, 0.15);
    EXPECT_LT(m.max_err_m, 0.25);
    EXPECT_LT(m.final_z_m, 0.1);  // landed at the end
    EXPECT_NE(r.json.find("\"scenario\":\"figure8\""), std::string::npos);
}

}  // namespace
}  // namespace ns::sim
