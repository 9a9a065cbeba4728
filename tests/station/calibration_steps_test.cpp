// CalibrationProcedure's start() and tick() steps against the simulator in lockstep, the
// branches the full runs of calibration_procedure_test.cpp do not reach: each refusal's reason,
// a vehicle stopped mid-run, and the overall progress as the stages' weighted sum.
#include <gtest/gtest.h>

#include <chrono>

#include "app/station/calibration_procedure.hpp"
#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::CalibrationStage;

namespace {

rig::Options oneVehicle() {
    rig::Options o;
    o.vehicles = 1;
    return o;
}

bool connectAll(rig::ServeRig& r) {
    return r.station->connect().ok &&
           r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 30s) &&
           r.runUntil([&] { return r.all([](auto& s) { return s.has_pose && !s.mocap_lost; }); },
                      2s);
}

}  // namespace

TEST(CalibrationSteps, StartRefusalsSayWhy) {
    rig::ServeRig r(oneVehicle());
    ASSERT_TRUE(connectAll(r)) << r.describe();
    {
        ns::station::CalibrationOptions o;
        o.vehicles = {"nobody"};
        ns::station::CalibrationProcedure proc(*r.station, o);
        EXPECT_EQ(proc.start().message, "calibration: no enabled vehicle nobody");
        EXPECT_EQ(proc.progress().stage, CalibrationStage::Idle);  // a refusal changes nothing
    }
    ns::station::CalibrationProcedure proc(*r.station, {});
    ASSERT_TRUE(proc.start().ok);
    EXPECT_EQ(proc.progress().stage, CalibrationStage::StartingTelemetry);
    EXPECT_EQ(proc.start().message, "calibration: already started");
    proc.cancel();
    EXPECT_EQ(proc.progress().stage, CalibrationStage::Cancelled);
}

TEST(CalibrationSteps, AVehicleInTheAirIsRefused) {
    rig::ServeRig r(oneVehicle());
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(0.5f, &why)) << why;
    ns::station::CalibrationProcedure proc(*r.station, {});
    const auto res = proc.start();
    EXPECT_FALSE(res.ok);
    EXPECT_EQ(res.message.rfind("calibration: cf1 must be on the ground (it is ", 0), 0u)
        << res.message;
}

TEST(CalibrationSteps, ProgressIsTheStagesWeightedSumAndAStopFailsTheRun) {
    rig::ServeRig r(oneVehicle());
    ASSERT_TRUE(connectAll(r)) << r.describe();
    ns::station::CalibrationProcedure proc(*r.station, {});
    ASSERT_TRUE(proc.start().ok);
    r.after_tick = [&] { proc.tick(); };
    ASSERT_TRUE(
        r.runUntil([&] { return proc.progress().stage == CalibrationStage::StillBefore; }, 30s));
    r.run(1s);  // a third into the 3 s still phase
    const auto p = proc.progress();
    ASSERT_EQ(p.stage, CalibrationStage::StillBefore);
    EXPECT_GT(p.stage_fraction, 0.2);
    EXPECT_LT(p.stage_fraction, 0.5);
    // StartingTelemetry complete (0.02) and StillBefore by its fraction (0.15 in full).
    EXPECT_NEAR(p.overall, 0.02 + 0.15 * p.stage_fraction, 1e-9);
    EXPECT_GT(p.imu_samples, 0u);
    EXPECT_GT(p.mocap_frames, 0u);

    ASSERT_TRUE(r.station->emergencyStop({"cf1"}).ok);
    ASSERT_TRUE(r.runUntil([&] { return proc.finished(); }, 5s));
    const auto f = proc.progress();
    EXPECT_EQ(f.stage, CalibrationStage::Failed);
    EXPECT_EQ(f.error.rfind("cf1: ", 0), 0u) << f.error;
    EXPECT_FALSE(proc.report().has_value());
}
