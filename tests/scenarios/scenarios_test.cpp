// Closed-loop tests: the real flight stack flies the simulated Crazyflie through the paper's
// tests, two seeds each, and the metrics must meet the targets.
#include <gtest/gtest.h>

#include <string>

#include "app/sim/scenario.hpp"

using namespace ns;
using namespace ns::sim;

namespace {

ScenarioMetrics fly(const std::string& name, std::uint64_t seed,
                    fw::ControllerKind controller = fw::ControllerKind::Nanoswarm,
                    std::vector<std::string> sets = {}) {
    ScenarioOptions o;
    o.name = name;
    o.seed = seed;
    o.controller = controller;
    o.assignments = std::move(sets);
    return runScenario(o).metrics;
}

class Seeds : public ::testing::TestWithParam<std::uint64_t> {};

}  // namespace

TEST_P(Seeds, HoverHoldsWithinTwoCentimetres) {
    const ScenarioMetrics m = fly("hover", GetParam());
    EXPECT_LE(m.rmse_m, 0.02);
    EXPECT_LE(m.max_err_m, 0.06);
    EXPECT_LE(m.mean_xy_offset_m, 0.01) << "the calibration and the integral remove the offset";
    EXPECT_EQ(m.false_collisions, 0);
    EXPECT_EQ(m.false_landings, 0);
    EXPECT_TRUE(m.landing_detected);
    EXPECT_LT(m.final_z_m, 0.05) << "landed on the floor at the end";
}

TEST_P(Seeds, StepSquareTracksTheFilteredReference) {
    const ScenarioMetrics m = fly("step", GetParam());
    EXPECT_LE(m.rmse_m, 0.03);
    EXPECT_LE(m.overshoot_pct, 10.0);
    // The raw 1 m steps cannot be followed instantly: the raw error is the reference lag.
    EXPECT_GT(m.rmse_raw_m, 0.1);
    EXPECT_EQ(m.false_collisions, 0) << "manoeuvres must not look like collisions";
    EXPECT_EQ(m.false_landings, 0);
}

TEST_P(Seeds, ManualFlightAtUpTo1p5MetresPerSecond) {
    const ScenarioMetrics m = fly("manual", GetParam());
    EXPECT_LE(m.rmse_m, 0.05);
    EXPECT_GT(m.rmse_raw_m, 0.15) << "the stick script really moved the setpoint";
    EXPECT_EQ(m.false_collisions, 0);
    EXPECT_EQ(m.false_landings, 0);
}

TEST_P(Seeds, LandsOnTheBoxAndDetectsItQuickly) {
    const ScenarioMetrics m = fly("landing", GetParam());
    EXPECT_TRUE(m.landing_detected);
    ASSERT_TRUE(m.landing_delay_s.has_value());
    EXPECT_GE(*m.landing_delay_s, 0.0);
    EXPECT_LE(*m.landing_delay_s, 0.3);
    EXPECT_EQ(m.false_landings, 0) << "never before contact";
    EXPECT_GT(m.final_z_m, 0.45) << "on the 0.5 m box, not the floor";
    EXPECT_LT(m.final_z_m, 0.6);
}

TEST_P(Seeds, DetectsBumpsFromEveryDirectionWithin50ms) {
    const ScenarioMetrics m = fly("collision", GetParam());
    EXPECT_GE(m.collisions_injected, 10);
    EXPECT_GE(m.collisions_detected, 0.95 * m.collisions_injected);
    EXPECT_LE(m.collision_delay_max_s, 0.05);
    EXPECT_EQ(m.false_collisions, 0);
    EXPECT_EQ(m.collision_direction_errors, 0);
}

TEST_P(Seeds, RecoversFromAnUpsetAboveHalfAMetre) {
    const ScenarioMetrics m = fly("upset", GetParam());
    ASSERT_TRUE(m.recovered.has_value());
    EXPECT_TRUE(*m.recovered);
    EXPECT_GT(m.upset_min_z_m, 0.5);
    EXPECT_GT(m.max_tilt_deg, 140.0) << "it really was upside down";
}

INSTANTIATE_TEST_SUITE_P(TwoSeeds, Seeds, ::testing::Values(1u, 2u));

// The paper's explanation of its x–y offset (section 4): frame tilt and marker misalignment
// bias the attitude, the force observer cannot see it, and the PD loop settles off target.
TEST(PaperAnalysis, FrameTiltAndMarkerMisalignmentCauseTheOffset) {
    const ScenarioMetrics paper = fly("hover", 1, fw::ControllerKind::Paper);
    EXPECT_GT(paper.mean_xy_offset_m, 0.05);
    EXPECT_GT(paper.rmse_m, 0.05);
    const ScenarioMetrics aligned = fly("hover", 1, fw::ControllerKind::Paper,
                                        {"mocap.frame_tilt_deg=0", "marker.misalign_deg=0"});
    EXPECT_LT(aligned.mean_xy_offset_m, 0.3 * paper.mean_xy_offset_m);
    const ScenarioMetrics ns = fly("hover", 1);
    EXPECT_LT(ns.mean_xy_offset_m, 0.1 * paper.mean_xy_offset_m);
}

TEST(ScenarioRunner, DeterministicPerSeed) {
    ScenarioOptions o;
    o.name = "collision";
    o.seed = 7;
    ScenarioResult a = runScenario(o);
    ScenarioResult b = runScenario(o);
    a.metrics.realtime_factor = b.metrics.realtime_factor = 0.0;
    EXPECT_EQ(a.metrics.rmse_m, b.metrics.rmse_m);
    EXPECT_EQ(a.metrics.max_err_m, b.metrics.max_err_m);
    EXPECT_EQ(a.metrics.collisions_detected, b.metrics.collisions_detected);
    EXPECT_EQ(a.metrics.collision_delay_max_s, b.metrics.collision_delay_max_s);
    o.seed = 8;
    const ScenarioResult c = runScenario(o);
    EXPECT_NE(a.metrics.rmse_m, c.metrics.rmse_m);
}

TEST(ScenarioRunner, SetReachesWorldAndFirmware) {
    WorldParams w;
    fw::FlightParams f = fw::defaultFlightParams();
    applyAssignment(w, f, "vehicle.mass_kg=0.036");
    applyAssignment(w, f, "posCtl.kiZ=1.5");
    applyAssignment(w, f, "ahrs.snapFirst=false");
    EXPECT_EQ(w.vehicle.mass_kg, 0.036);
    EXPECT_EQ(f.position.ki.z(), 1.5f);
    EXPECT_FALSE(f.ahrs.snap_to_first_mocap);
    EXPECT_THROW(applyAssignment(w, f, "vehicle.mass=1"), std::invalid_argument);
    EXPECT_THROW(applyAssignment(w, f, "posCtl.kiZ=abc"), std::invalid_argument);
    EXPECT_THROW(applyAssignment(w, f, "posCtl.kiZ=-1"), std::invalid_argument);
    EXPECT_THROW(applyAssignment(w, f, "mocap.latency_s=-0.1"), std::invalid_argument);
    EXPECT_THROW(applyAssignment(w, f, "novalue"), std::invalid_argument);
}

TEST(ScenarioRunner, PaperRowsStillRunWhenTheControllerCannotFly) {
    // The printed controller diverges in the step test in this simulator (docs/results.md);
    // the runner must still return metrics rather than hang or throw.
    const ScenarioMetrics m = fly("step", 1, fw::ControllerKind::Paper);
    EXPECT_GT(m.rmse_m, 0.03);
    EXPECT_GT(m.duration_s, 20.0);
}
