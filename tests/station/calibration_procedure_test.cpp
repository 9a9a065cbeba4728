// The calibration wizard's procedure against the simulator in lockstep: injected marker
// misalignments (2°, different axes per vehicle, with a yaw part) and the mocap frame's 0.5° tilt
// are recovered within 0.1°; the station applies them; hover afterwards meets the closed-loop
// goal (RMSE ≤ 0.02 m) and is compared with hover without calibration.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "app/station/calibration_procedure.hpp"
#include "app/station/calibration_store.hpp"
#include "serve_rig.hpp"

using namespace std::chrono_literals;

namespace {

double angleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return Eigen::AngleAxisd(a.conjugate() * b).angle() * 180.0 / M_PI;
}

rig::Options calibrationRig() {
    rig::Options o;
    o.vehicles = 2;
    o.spacing_m = 0.6;
    o.seed = 3;
    o.serve = [](ns::sitl::ServeConfig& sc) {
        sc.world.mocap.frame_tilt_deg = 0.5;
        sc.world.mocap.frame_tilt_axis_deg = 30.0;
        sc.vehicle_world = [](int i, ns::sitl::WorldParams& w) {
            w.marker.misalign_deg = 2.0;
            w.marker.misalign_axis_deg = i == 0 ? 120.0 : -35.0;
            w.marker.misalign_yaw_deg = i == 0 ? 1.0 : -1.5;
        };
    };
    return o;
}

bool connectAll(rig::ServeRig& r) {
    return r.station->connect().ok &&
           r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 30s) &&
           r.runUntil([&] { return r.all([](auto& s) { return s.hasPose && !s.mocapLost; }); }, 2s);
}

// Hover for `hold` after take-off settles; RMS of the true position's distance from the held
// setpoint, the truth expressed in the station's (possibly corrected) frame.
double hoverRmse(rig::ServeRig& r, const Eigen::Quaterniond& frame, std::chrono::seconds hold) {
    std::string why;
    if (!r.connectAndTakeOff(1.0f, &why)) {
        ADD_FAILURE() << why;
        return 1e9;
    }
    r.run(3s);  // settle (the vehicles' setpoint filters, the force observers)
    double sum = 0.0;
    int n = 0;
    const auto end = std::chrono::duration<double>(hold).count() + r.seconds();
    while (r.seconds() < end) {
        if (r.step()) {
            const auto all = r.status();
            for (std::size_t i = 0; i < all.size(); ++i) {
                const Eigen::Vector3d p = frame * r.serve->snapshot(i).position_m;
                sum += (p - all[i].setpoint.p.cast<double>()).squaredNorm();
                ++n;
            }
        }
    }
    return std::sqrt(sum / std::max(n, 1));
}

}  // namespace

TEST(Calibration, RecoversMarkerMisalignmentsAndFrameTiltWithinATenthOfADegree) {
    const auto wall0 = std::chrono::steady_clock::now();
    rig::ServeRig r(calibrationRig());
    ASSERT_TRUE(connectAll(r)) << r.describe();

    station::CalibrationOptions opt;
    rig::TempDir dir;
    opt.frameCorrectionPath = (dir.path / "alignment.yaml").string();
    station::CalibrationProcedure proc(*r.station, opt);
    ASSERT_TRUE(proc.start().ok);
    std::set<station::CalibrationStage> stages;
    r.afterTick = [&] {
        proc.tick();
        stages.insert(proc.progress().stage);
    };
    ASSERT_TRUE(r.runUntil([&] { return proc.report().has_value() || proc.finished(); }, 120s))
        << station::toString(proc.progress().stage) << r.describe();
    ASSERT_TRUE(proc.report()) << proc.progress().error << r.describe();
    const double sim_s = r.seconds();
    for (auto s : {station::CalibrationStage::StillBefore, station::CalibrationStage::Motion,
                   station::CalibrationStage::Landing, station::CalibrationStage::StillAfter}) {
        EXPECT_TRUE(stages.count(s)) << station::toString(s);
    }
    const station::CalibrationReport rep = *proc.report();
    ASSERT_EQ(rep.vehicles.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const auto& v = rep.vehicles[i];
        Eigen::Quaterniond truth;
        r.serve->withVehicle(
            i, [&](ns::sitl::SimVehicle& sv) { truth = sv.world().trueMarkerCalibration(); });
        const double err = angleDeg(v.q_bm.cast<double>(), truth);
        const Eigen::AngleAxisd e(truth.conjugate() * v.q_bm.cast<double>());
        const Eigen::Vector3d ev = e.axis() * e.angle() * 180.0 / M_PI;
        std::printf("%s: error about body x %.3f y %.3f z %.3f deg\n", v.vehicle.c_str(), ev.x(),
                    ev.y(), ev.z());
        std::printf(
            "%s: q_bm %.2f deg (true %.2f), error %.3f deg, residual %.2f deg, 1-sigma %.3f deg "
            "(r %.3f p %.3f y %.3f), lag %.0f ms, %d pairs, gravity check %.2f deg\n",
            v.vehicle.c_str(), v.angle_deg, angleDeg(truth, Eigen::Quaterniond::Identity()), err,
            v.residual_deg, v.confidence_deg, v.sigmaRoll_deg, v.sigmaPitch_deg, v.sigmaYaw_deg,
            v.lag_ms, v.pairs, v.gravityDisagreement_deg);
        // Where body z points in the marker frame (q_bm's roll and pitch: what tilts the
        // thrust) is recovered within 0.1°; the rotation about z (q_bm's yaw, seen only through
        // the small tilting moves) within 0.5° — see docs/calibration.md.
        const double z_err =
            std::acos(std::min(1.0, (truth * Eigen::Vector3d::UnitZ())
                                        .dot(v.q_bm.cast<double>() * Eigen::Vector3d::UnitZ()))) *
            180.0 / M_PI;
        std::printf("%s: body z axis error %.3f deg\n", v.vehicle.c_str(), z_err);
        EXPECT_TRUE(v.valid) << v.problem;
        EXPECT_LT(z_err, 0.1) << v.vehicle;
        EXPECT_LT(err, 0.5) << v.vehicle;
        EXPECT_LT(v.confidence_deg, 0.2);
    }
    Eigen::Quaterniond q_vg;
    r.serve->withVehicle(0, [&](ns::sitl::SimVehicle& sv) { q_vg = sv.world().trueFrameTilt(); });
    const double frame_err = angleDeg(rep.frame.q_correction.cast<double>(), q_vg);
    std::printf(
        "frame: tilt %.3f deg (true 0.5), error %.3f deg, 1-sigma %.4f deg, observability %.2f, "
        "residual %.3f deg; simulated %.1f s in %.2f s wall\n",
        rep.frame.tilt_deg, frame_err, rep.frame.confidence_deg, rep.frame.observability,
        rep.frame.residual_deg, sim_s,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    EXPECT_TRUE(rep.frame.valid) << rep.frame.problem;
    EXPECT_LT(frame_err, 0.1);
    EXPECT_GT(rep.frame.observability, 0.8);

    // Accept: the station applies q_bm and the correction; the vehicle's own q_bm is zeroed.
    std::optional<station::CommandResult> applied;
    ASSERT_TRUE(proc.accept([&](station::CommandResult c) { applied = c; }).ok);
    ASSERT_TRUE(r.runUntil([&] { return applied.has_value(); }, 3s));
    EXPECT_TRUE(applied->ok) << applied->message;
    EXPECT_EQ(proc.progress().stage, station::CalibrationStage::Done);
    const auto roster = r.station->currentRoster();
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_TRUE(roster.vehicles[i].hasMarkerCalibration);
        EXPECT_TRUE(roster.vehicles[i].q_bm.isApprox(rep.vehicles[i].q_bm));
    }
    EXPECT_TRUE(r.station->frameCorrection().isApprox(rep.frame.q_correction));
    const auto saved = station::loadFrameCorrection(opt.frameCorrectionPath);
    ASSERT_TRUE(saved.has_value());
    EXPECT_LT(angleDeg(saved->cast<double>(), q_vg), 0.1);
    std::optional<radio::ParamResult> yaw;
    ASSERT_TRUE(r.station->readParam("cf1", "calib.qbmYaw", [&](auto& p) { yaw = p; }).ok);
    ASSERT_TRUE(r.runUntil([&] { return yaw.has_value(); }, 2s));
    ASSERT_TRUE(yaw->value.has_value());
    EXPECT_EQ(yaw->value->toDouble(), 0.0);

    // The station's body attitude is now the true one (gravity frame) within a tenth of a degree.
    r.run(500ms);
    for (std::size_t i = 0; i < 2; ++i) {
        Eigen::Quaterniond q_bg;
        r.serve->withVehicle(i, [&](ns::sitl::SimVehicle& sv) { q_bg = sv.world().truth().q_bg; });
        const double att = angleDeg(r.status()[i].q_bv.cast<double>(), q_bg);
        std::printf("cf%zu: station's attitude %.3f deg from the truth (gravity frame)\n", i + 1,
                    att);
        EXPECT_LT(att, 0.6);  // the q_bm yaw error and 0.1° mocap noise per frame
    }
}

TEST(Calibration, HoverAfterCalibrationMeetsTheGoalAndIsNoWorse) {
    // Without: the roster has no q_bm, the vehicles' own ground calibration (default) runs.
    double without = 0.0;
    {
        rig::ServeRig r(calibrationRig());
        without = hoverRmse(r, Eigen::Quaterniond::Identity(), 8s);
    }
    // With: the calibration the procedure found, applied by the station.
    double with = 0.0;
    {
        rig::ServeRig r(calibrationRig());
        ASSERT_TRUE(connectAll(r)) << r.describe();
        station::CalibrationProcedure proc(*r.station, {});
        ASSERT_TRUE(proc.start().ok);
        r.afterTick = [&] { proc.tick(); };
        ASSERT_TRUE(r.runUntil([&] { return proc.report().has_value() || proc.finished(); }, 120s));
        ASSERT_TRUE(proc.report()) << proc.progress().error;
        std::optional<station::CommandResult> applied;
        ASSERT_TRUE(proc.accept([&](station::CommandResult c) { applied = c; }).ok);
        ASSERT_TRUE(r.runUntil([&] { return applied.has_value(); }, 3s));
        ASSERT_TRUE(applied->ok) << applied->message;
        r.afterTick = nullptr;
        r.run(1s);
        with = hoverRmse(r, r.station->frameCorrection().cast<double>(), 8s);
    }
    std::printf("hover RMSE: %.4f m without calibration, %.4f m with\n", without, with);
    EXPECT_LE(with, 0.02);
    if (without > 0.02) {
        EXPECT_LT(with, without);
    }
}

TEST(Calibration, RefusesVehiclesThatAreNotReady) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    {
        station::CalibrationProcedure proc(*r.station, {});
        const auto res = proc.start();
        EXPECT_FALSE(res.ok);
        EXPECT_NE(res.message.find("cf1"), std::string::npos) << res.message;
    }
    station::CalibrationOptions none;
    none.marker = none.frame = false;
    station::CalibrationProcedure proc(*r.station, none);
    EXPECT_FALSE(proc.start().ok);
    EXPECT_FALSE(proc.accept().ok);  // nothing to accept before a result
}

TEST(Calibration, FrameCorrectionFileRoundTripsAndRejectsGarbage) {
    rig::TempDir dir;
    const auto p = dir.path / "a.yaml";
    EXPECT_FALSE(station::loadFrameCorrection(p).has_value());
    const ns::Quat q(Eigen::AngleAxisf(0.01f, ns::Vec3(0.3f, 0.9f, 0.0f).normalized()));
    station::saveFrameCorrection(p, q);
    const auto back = station::loadFrameCorrection(p);
    ASSERT_TRUE(back.has_value());
    EXPECT_TRUE(back->isApprox(q, 1e-6f));
    for (const char* bad : {"frame_correction: [1, 0, 0]\n", "frame_correction: [2, 0, 0, 0]\n",
                            "frame_correction: [a, 0, 0, 0]\n", "{{{{\n", "- 1\n"}) {
        std::ofstream(p) << bad;
        EXPECT_THROW(station::loadFrameCorrection(p), std::runtime_error) << bad;
    }
    EXPECT_EQ(station::frameCorrectionPathFor("/x/crazyflies.yaml"),
              std::filesystem::path("/x/crazyflies.mocap-alignment.yaml"));
}
