// The figure8 scenario (an uploaded trajectory, docs/protocol.md): one vehicle flies an uploaded
// figure-8 (poly4d pieces, 0.76 m/s peak) through the onboard trajectory planner. The goal is
// rmse_m ≤ 0.01 m, measured by the scenario over seeds 1–5 (docs/results.md: 0.0092–0.0097 m);
// this test bounds seed 1 at twice that, so a lag of the trajectory's feed-forward (it was 0.107 m
// when the lead braked against the motion) fails it.
#include <gtest/gtest.h>

#include <cmath>

#include "app/sim/scenario.hpp"
#include "app/sim/scenario_harness.hpp"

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

// The exact jerk of a tracked reference takes a lead of its own (posCtl.ffLeadTrk, the motors'
// time constant): with the filter path's short lead instead, the figure-8 tracks worse.
TEST(Figure8Scenario, TheTrackedLeadCoversTheMotorLag) {
    ScenarioOptions o;
    o.name = "figure8";
    o.seed = 1;
    const double with_lead_m = runScenario(o).metrics.rmse_m;
    o.assignments = {"posCtl.ffLeadTrk=0.02"};
    const double short_lead_m = runScenario(o).metrics.rmse_m;
    EXPECT_LT(with_lead_m, short_lead_m - 0.0008) << with_lead_m << " vs " << short_lead_m;
}

// What a client logs as stateEstimate.x/y/z is the estimate the position law uses, where the
// vehicle is. It was the pose filter's output without the lag compensation, 0.1 s behind: at the
// figure-8's 0.76 m/s, 0.057 m rms from the truth although the vehicle tracked to 0.01 m.
TEST(Figure8Scenario, TheLoggedEstimateIsWhereTheVehicleIs) {
    ScenarioOptions o;
    o.name = "figure8";
    o.seed = 1;
    double sum_m2 = 0.0;
    int moving = 0;
    o.observer = [&](const Harness& h) {
        const fw::TelemetryFrame& t = h.tel();
        const Vec3d truth = h.world().position_m();
        if (std::hypot(t.est_vx, t.est_vy) > 0.3) {
            sum_m2 += (Vec3d(t.est_x, t.est_y, t.est_z) - truth).squaredNorm();
            ++moving;
        }
    };
    runScenario(o);
    ASSERT_GT(moving, 1000);
    EXPECT_LT(std::sqrt(sum_m2 / moving), 0.015);  // 0.0066 m (frame tilt, marker offset)
}

}  // namespace
}  // namespace ns::sim
