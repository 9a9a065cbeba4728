// The calibration wizard's procedure against the simulator in lockstep (the real firmware):
// injected marker misalignments (2° about a horizontal axis and a yaw part, different per vehicle
// and per case) and the mocap frame's 0.5° tilt are recovered within 0.1° in total, the stated
// confidence is honest (the error within 3σ, σ itself small); the station applies them; hover
// afterwards meets the closed-loop goal (RMSE ≤ 0.02 m) and is compared with hover without.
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

// One simulated set-up: per vehicle the marker's tilt axis (azimuth, the tilt is 2°) and yaw.
struct CalibrationCase {
    uint64_t seed;
    double axis_deg[2];
    double yaw_deg[2];
    double frame_axis_deg;
};

const CalibrationCase kCases[] = {
    {3, {120.0, -35.0}, {1.0, -1.5}, 30.0},
    {7, {45.0, 200.0}, {-2.0, 1.8}, 150.0},
    {11, {-100.0, 10.0}, {0.8, -1.2}, 260.0},
};

rig::Options calibrationRig(const CalibrationCase& c = kCases[0]) {
    rig::Options o;
    o.vehicles = 2;
    o.spacing_m = 0.6;
    o.seed = c.seed;
    // NS_CALIBRATION_SEED=N runs every case on another seed (the figures in docs/calibration.md
    // over many seeds were taken so).
    if (const char* e = std::getenv("NS_CALIBRATION_SEED")) {
        o.seed = std::strtoull(e, nullptr, 10);
    }
    o.serve = [c](ns::sim::ServeConfig& sc) {
        sc.world.mocap.frame_tilt_deg = 0.5;
        sc.world.mocap.frame_tilt_axis_deg = c.frame_axis_deg;
        sc.vehicle_world = [c](int i, ns::sim::WorldParams& w) {
            w.marker.misalign_deg = 2.0;
            w.marker.misalign_axis_deg = c.axis_deg[i % 2];
            w.marker.misalign_yaw_deg = c.yaw_deg[i % 2];
        };
    };
    return o;
}

bool connectAll(rig::ServeRig& r) {
    return r.station->connect().ok &&
           r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 30s) &&
           r.runUntil([&] { return r.all([](auto& s) { return s.has_pose && !s.mocap_lost; }); },
                      2s);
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

// Runs the procedure to its result; nullopt (and a failure) if it does not get there.
std::optional<ns::station::CalibrationReport> runProcedure(
    rig::ServeRig& r, ns::station::CalibrationProcedure& proc,
    std::set<ns::station::CalibrationStage>* seen) {
    if (!proc.start().ok) {
        ADD_FAILURE() << "start refused";
        return std::nullopt;
    }
    // The true tilt of the first vehicle during the motion: what the rocking achieves.
    double tilt_ss = 0.0, tilt_max = 0.0;
    int tilt_n = 0;
    r.after_tick = [&] {
        proc.tick();
        if (proc.progress().stage == ns::station::CalibrationStage::Motion) {
            Eigen::Quaterniond q_bg;
            r.serve->withVehicle(0,
                                 [&](ns::sim::SimVehicle& sv) { q_bg = sv.world().truth().q_bg; });
            const double tilt =
                std::acos(std::min(1.0, (q_bg * Eigen::Vector3d::UnitZ()).z())) * 180.0 / M_PI;
            tilt_ss += tilt * tilt;
            tilt_max = std::max(tilt_max, tilt);
            ++tilt_n;
            // The rocking is a manoeuvre, not a bump: no collision reaction, no landing.
            for (const auto& st : r.status()) {
                if (st.flight_state) {
                    EXPECT_NE(*st.flight_state, ns::FlightState::CollisionReaction) << st.name;
                    EXPECT_NE(*st.flight_state, ns::FlightState::Landed) << st.name;
                }
            }
        }
        if (seen) {
            seen->insert(proc.progress().stage);
        }
    };
    const bool ended =
        r.runUntil([&] { return proc.report().has_value() || proc.finished(); }, 120s);
    r.after_tick = nullptr;
    std::printf("motion: tilt %.1f deg rms, %.1f deg max (cf1)\n",
                std::sqrt(tilt_ss / std::max(1, tilt_n)), tilt_max);
    if (!ended || !proc.report()) {
        ADD_FAILURE() << ns::station::toString(proc.progress().stage) << ": "
                      << proc.progress().error << r.describe();
        return std::nullopt;
    }
    return proc.report();
}

// The bounds every case must meet, with the figures printed (docs/calibration.md quotes them).
void expectAccurate(rig::ServeRig& r, const ns::station::CalibrationReport& rep, const char* name) {
    ASSERT_EQ(rep.vehicles.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const auto& v = rep.vehicles[i];
        Eigen::Quaterniond truth;
        r.serve->withVehicle(
            i, [&](ns::sim::SimVehicle& sv) { truth = sv.world().trueMarkerCalibration(); });
        const double err = angleDeg(v.q_bm.cast<double>(), truth);
        const Eigen::AngleAxisd e(truth.conjugate() * v.q_bm.cast<double>());
        const Eigen::Vector3d ev = e.axis() * e.angle() * 180.0 / M_PI;
        const double z_err =
            std::acos(std::min(1.0, (truth * Eigen::Vector3d::UnitZ())
                                        .dot(v.q_bm.cast<double>() * Eigen::Vector3d::UnitZ()))) *
            180.0 / M_PI;
        std::printf(
            "%s %s: q_bm %.2f deg (true %.2f), error %.3f deg (body x %.3f y %.3f z %.3f; z axis "
            "%.3f), 1-sigma %.3f deg (r %.3f p %.3f y %.3f; CRB %.3f, robust %.3f), error/sigma "
            "%.2f, residual %.3f deg, lag %.1f +- %.2f ms, %d frames (%d dropped), gravity check "
            "%.2f deg\n",
            name, v.vehicle.c_str(), v.angle_deg, angleDeg(truth, Eigen::Quaterniond::Identity()),
            err, ev.x(), ev.y(), ev.z(), z_err, v.confidence_deg, v.sigma_roll_deg,
            v.sigma_pitch_deg, v.sigma_yaw_deg, v.crb_sigma_deg, v.robust_sigma_deg,
            err / v.confidence_deg, v.residual_deg, v.lag_ms, v.lag_sigma_ms, v.pairs, v.rejected,
            v.gravity_disagreement_deg);
        EXPECT_TRUE(v.valid) << v.problem;
        EXPECT_LE(err, 0.1) << name << " " << v.vehicle;
        // Honest: the real error within 3σ, and σ itself small enough to mean something.
        EXPECT_LE(err, 3.0 * v.confidence_deg) << name << " " << v.vehicle;
        EXPECT_LE(v.confidence_deg, 0.06) << name << " " << v.vehicle;
    }
    Eigen::Quaterniond q_vg;
    r.serve->withVehicle(0, [&](ns::sim::SimVehicle& sv) { q_vg = sv.world().trueFrameTilt(); });
    const double frame_err = angleDeg(rep.frame.q_correction.cast<double>(), q_vg);
    std::printf(
        "%s frame: tilt %.3f deg (true 0.5), error %.3f deg, 1-sigma %.4f deg, observability "
        "%.2f, residual %.3f deg\n",
        name, rep.frame.tilt_deg, frame_err, rep.frame.confidence_deg, rep.frame.observability,
        rep.frame.residual_deg);
    EXPECT_TRUE(rep.frame.valid) << rep.frame.problem;
    EXPECT_LT(frame_err, 0.1) << name;
    EXPECT_GT(rep.frame.observability, 0.8) << name;
}

}  // namespace

TEST(Calibration, RecoversMarkerMisalignmentsAndFrameTiltWithinATenthOfADegree) {
    const auto wall0 = std::chrono::steady_clock::now();
    rig::ServeRig r(calibrationRig());
    ASSERT_TRUE(connectAll(r)) << r.describe();

    ns::station::CalibrationOptions opt;
    rig::TempDir dir;
    opt.frame_correction_path = (dir.path / "alignment.yaml").string();
    ns::station::CalibrationProcedure proc(*r.station, opt);
    std::set<ns::station::CalibrationStage> stages;
    const double sim0 = r.seconds();
    const auto report = runProcedure(r, proc, &stages);
    ASSERT_TRUE(report);
    std::printf("case 0: procedure %.1f s simulated in %.2f s wall\n", r.seconds() - sim0,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    EXPECT_LE(r.seconds() - sim0, 60.0);
    for (auto s :
         {ns::station::CalibrationStage::StillBefore, ns::station::CalibrationStage::Motion,
          ns::station::CalibrationStage::Landing, ns::station::CalibrationStage::StillAfter}) {
        EXPECT_TRUE(stages.count(s)) << ns::station::toString(s);
    }
    const ns::station::CalibrationReport rep = *report;
    expectAccurate(r, rep, "case 0");
    Eigen::Quaterniond q_vg;
    r.serve->withVehicle(0, [&](ns::sim::SimVehicle& sv) { q_vg = sv.world().trueFrameTilt(); });

    // Accept: the station applies q_bm and the correction; the vehicle's own q_bm is zeroed.
    std::optional<ns::station::CommandResult> applied;
    ASSERT_TRUE(proc.accept([&](ns::station::CommandResult c) { applied = c; }).ok);
    ASSERT_TRUE(r.runUntil([&] { return applied.has_value(); }, 3s));
    EXPECT_TRUE(applied->ok) << applied->message;
    EXPECT_EQ(proc.progress().stage, ns::station::CalibrationStage::Done);
    const auto roster = r.station->currentRoster();
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_TRUE(roster.vehicles[i].has_marker_calibration);
        EXPECT_TRUE(roster.vehicles[i].q_bm.isApprox(rep.vehicles[i].q_bm));
    }
    EXPECT_TRUE(r.station->frameCorrection().isApprox(rep.frame.q_correction));
    const auto saved = ns::station::loadFrameCorrection(opt.frame_correction_path);
    ASSERT_TRUE(saved.has_value());
    EXPECT_LT(angleDeg(saved->cast<double>(), q_vg), 0.1);
    std::optional<ns::radio::ParamResult> yaw;
    ASSERT_TRUE(r.station->readParam("cf1", "calib.qbmYaw", [&](auto& p) { yaw = p; }).ok);
    ASSERT_TRUE(r.runUntil([&] { return yaw.has_value(); }, 2s));
    ASSERT_TRUE(yaw->value.has_value());
    EXPECT_EQ(yaw->value->toDouble(), 0.0);
    // The setpoint filter the motion sharpened is back at the paper's Λ = 5.
    std::optional<ns::radio::ParamResult> lambda;
    ASSERT_TRUE(r.station->readParam("cf2", "posFilt.lamSp", [&](auto& p) { lambda = p; }).ok);
    ASSERT_TRUE(r.runUntil([&] { return lambda.has_value(); }, 2s));
    ASSERT_TRUE(lambda->value.has_value());
    EXPECT_DOUBLE_EQ(lambda->value->toDouble(), 5.0);

    // The station's body attitude is now the true one (gravity frame), up to one frame's noise.
    r.run(500ms);
    for (std::size_t i = 0; i < 2; ++i) {
        Eigen::Quaterniond q_bg;
        r.serve->withVehicle(i, [&](ns::sim::SimVehicle& sv) { q_bg = sv.world().truth().q_bg; });
        const double att = angleDeg(r.status()[i].q_bv.cast<double>(), q_bg);
        std::printf("cf%zu: station's attitude %.3f deg from the truth (gravity frame)\n", i + 1,
                    att);
        // One frame's 0.1° mocap noise per axis (0.17° as a vector) and the calibration's error.
        EXPECT_LT(att, 0.45);
    }
}

// The other cases: other seeds (IMU biases, noise), tilt axes, yaw parts and frame tilt axes.
class CalibrationCases : public ::testing::TestWithParam<int> {};

TEST_P(CalibrationCases, RecoverWithinATenthOfADegreeWithAnHonestConfidence) {
    const int k = GetParam();
    rig::ServeRig r(calibrationRig(kCases[k]));
    ASSERT_TRUE(connectAll(r)) << r.describe();
    ns::station::CalibrationProcedure proc(*r.station, {});
    const auto report = runProcedure(r, proc, nullptr);
    ASSERT_TRUE(report);
    const std::string name = "case " + std::to_string(k);
    expectAccurate(r, *report, name.c_str());
}

INSTANTIATE_TEST_SUITE_P(Calibration, CalibrationCases, ::testing::Values(1, 2));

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
        ns::station::CalibrationProcedure proc(*r.station, {});
        ASSERT_TRUE(proc.start().ok);
        r.after_tick = [&] { proc.tick(); };
        ASSERT_TRUE(r.runUntil([&] { return proc.report().has_value() || proc.finished(); }, 120s));
        ASSERT_TRUE(proc.report()) << proc.progress().error;
        std::optional<ns::station::CommandResult> applied;
        ASSERT_TRUE(proc.accept([&](ns::station::CommandResult c) { applied = c; }).ok);
        ASSERT_TRUE(r.runUntil([&] { return applied.has_value(); }, 3s));
        ASSERT_TRUE(applied->ok) << applied->message;
        r.after_tick = nullptr;
        r.run(1s);
        with = hoverRmse(r, r.station->frameCorrection().cast<double>(), 8s);
    }
    std::printf("hover RMSE: %.4f m without calibration, %.4f m with\n", without, with);
    EXPECT_LE(with, 0.02);
    if (without > 0.02) {
        EXPECT_LT(with, without);
    }
}

TEST(Calibration, CancelDuringTheMotionLandsAndRestoresTheSetpointFilter) {
    rig::ServeRig r(calibrationRig());
    ASSERT_TRUE(connectAll(r)) << r.describe();
    ns::station::CalibrationProcedure proc(*r.station, {});
    ASSERT_TRUE(proc.start().ok);
    r.after_tick = [&] { proc.tick(); };
    ASSERT_TRUE(r.runUntil(
        [&] { return proc.progress().stage == ns::station::CalibrationStage::Motion; }, 30s));
    r.run(5s);  // rocking, with the sharper filter
    ASSERT_EQ(proc.progress().stage, ns::station::CalibrationStage::Motion);
    proc.cancel();
    EXPECT_EQ(proc.progress().stage, ns::station::CalibrationStage::Cancelled);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& s) { return s.mode == ns::station::PilotMode::Grounded; }); },
        15s))
        << r.describe();
    for (const char* n : {"cf1", "cf2"}) {
        std::optional<ns::radio::ParamResult> lambda;
        ASSERT_TRUE(r.station->readParam(n, "posFilt.lamSp", [&](auto& p) { lambda = p; }).ok);
        ASSERT_TRUE(r.runUntil([&] { return lambda.has_value(); }, 2s));
        ASSERT_TRUE(lambda->value.has_value());
        EXPECT_DOUBLE_EQ(lambda->value->toDouble(), 5.0) << n;
    }
}

TEST(Calibration, CalibrationMotionIsCheckedLikeAGoTo) {
    rig::Options o;
    o.vehicles = 2;
    o.spacing_m = 0.6;
    rig::ServeRig r(o);
    std::string why;
    ASSERT_TRUE(r.connectAndTakeOff(0.8f, &why)) << why;
    const auto s = r.status();
    auto path = [&](std::size_t i, const ns::Vec3& offset, const ns::Vec3& to, double T) {
        ns::station::PlannedPoint from = s[i].setpoint;
        from.p += offset;
        ns::station::Trajectory tr(0.0);
        tr.append(ns::station::QuinticSegment::plan(from, from.p + to, from.yaw_rad, T));
        return ns::station::PlannedPath{s[i].name, tr};
    };
    auto refused = [&](std::vector<ns::station::PlannedPath> p, const char* why) {
        const auto res = r.station->flyCalibrationMotion(p);
        EXPECT_FALSE(res.ok) << why;
        EXPECT_NE(res.message.find("calibration motion refused"), std::string::npos) << res.message;
        EXPECT_NE(res.message.find(why), std::string::npos) << res.message;
    };
    const ns::Vec3 none = ns::Vec3::Zero();
    // Not from where it hovers; far too brisk (0.5 m in 0.3 s: 32 m/s²); below the floor
    // height; into the other vehicle; unknown; empty.
    refused({path(0, ns::Vec3(0.1f, 0, 0), none, 1.0)}, "cf1: the path does not start where");
    refused({path(0, none, ns::Vec3(0.5f, 0, 0), 0.3)}, "cf1: the path leaves the flight bounds");
    refused({path(0, none, ns::Vec3(0, 0, -0.7f), 3.0)}, "cf1: the path leaves the flight bounds");
    refused({path(0, none, ns::Vec3(0.6f, 0, 0), 3.0)}, "cf1 and cf2 would come within");
    refused({{"cf9", ns::station::Trajectory(0.0)}}, "cf9: no such enabled vehicle");
    refused({{"cf1", ns::station::Trajectory(0.0)}}, "cf1: two paths, or an empty one");
    for (const auto& st : r.status()) {
        EXPECT_EQ(st.mode, ns::station::PilotMode::Hovering) << "a refusal changes nothing";
    }
    // Both, 0.1 m along y in 0.6 s (1.6 m/s² peak): flown, then hovering again.
    ASSERT_TRUE(r.station
                    ->flyCalibrationMotion({path(0, none, ns::Vec3(0, 0.1f, 0), 0.6),
                                            path(1, none, ns::Vec3(0, 0.1f, 0), 0.6)})
                    .ok);
    r.run(100ms);  // status() is as of the last tick
    EXPECT_EQ(r.status()[0].mode, ns::station::PilotMode::Moving);
    ASSERT_TRUE(r.runUntil(
        [&] { return r.all([](auto& v) { return v.mode == ns::station::PilotMode::Hovering; }); },
        3s));
    EXPECT_NEAR(r.status()[0].setpoint.p.y(), s[0].setpoint.p.y() + 0.1f, 1e-3f);
}

TEST(Calibration, RefusesVehiclesThatAreNotReady) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    {
        ns::station::CalibrationProcedure proc(*r.station, {});
        const auto res = proc.start();
        EXPECT_FALSE(res.ok);
        EXPECT_NE(res.message.find("cf1"), std::string::npos) << res.message;
    }
    ns::station::CalibrationOptions none;
    none.marker = none.frame = false;
    ns::station::CalibrationProcedure proc(*r.station, none);
    EXPECT_FALSE(proc.start().ok);
    EXPECT_FALSE(proc.accept().ok);  // nothing to accept before a result
}

TEST(Calibration, FrameCorrectionFileRoundTripsAndRejectsGarbage) {
    rig::TempDir dir;
    const auto p = dir.path / "a.yaml";
    EXPECT_FALSE(ns::station::loadFrameCorrection(p).has_value());
    const ns::Quat q(Eigen::AngleAxisf(0.01f, ns::Vec3(0.3f, 0.9f, 0.0f).normalized()));
    ns::station::saveFrameCorrection(p, q);
    const auto back = ns::station::loadFrameCorrection(p);
    ASSERT_TRUE(back.has_value());
    EXPECT_TRUE(back->isApprox(q, 1e-6f));
    for (const char* bad : {"frame_correction: [1, 0, 0]\n", "frame_correction: [2, 0, 0, 0]\n",
                            "frame_correction: [a, 0, 0, 0]\n", "{{{{\n", "- 1\n"}) {
        std::ofstream(p) << bad;
        EXPECT_THROW(ns::station::loadFrameCorrection(p), std::runtime_error) << bad;
    }
    EXPECT_EQ(ns::station::frameCorrectionPathFor("/x/crazyflies.yaml"),
              std::filesystem::path("/x/crazyflies.mocap-alignment.yaml"));
}
