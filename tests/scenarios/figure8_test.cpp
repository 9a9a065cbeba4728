// The figure8 scenario (an uploaded trajectory, docs/protocol.md): one vehicle flies an uploaded
// figure-8 (poly4d pieces, 0.76 m/s peak) through the onboard trajectory planner. The goal is
// rmse_m ≤ 0.01 m, measured by the scenario over seeds 1–5 (docs/results.md: 0.0107–0.0112 m);
// this test bounds seed 1 at twice that, so a lag of the trajectory's feed-forward (it was 0.107 m
// when the lead braked against the motion) fails it.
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
    EXPECT_LT(m.rmse_m, 0.02);
    EXPECT_LT(m.max_err_m, 0.04);
    EXPECT_LT(m.final_z_m, 0.1);  // landed at the end
    EXPECT_NE(r.json.find("\"scenario\":\"figure8\""), std::string::npos);
}

}  // namespace
}  // namespace ns::sim
