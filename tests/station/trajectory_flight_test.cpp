// A generated figure-8 uploaded over the emulated radio to a simulated vehicle of `serve` (the
// real flight stack on the simulator's own pose), started with START_TRAJECTORY_2 and flown:
// the whole ground path of docs/trajectories.md, generator, checks, memory client and upload.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "app/sim/serve_engine.hpp"
#include "app/station/trajectory_check.hpp"
#include "app/station/trajectory_generator.hpp"
#include "core/crtp/hl_commander.hpp"
#include "radio/emulated_dongle.hpp"
#include "radio/memory_client.hpp"
#include "radio/swarm_scheduler.hpp"
#include "radio/trajectory_upload.hpp"

using namespace std::chrono_literals;

namespace {

struct FlightRig {
    FlightRig() {
        ns::sim::ServeConfig c;
        c.vehicles = 1;
        c.udp_base_port = 0;
        c.natnet.enabled = false;
        c.onboard_pose = true;
        c.seed = 3;
        c.air = air;
        serve = std::make_unique<ns::sim::ServeEngine>(c);
        ns::radio::EmulatedDongleConfig dc;
        dc.model = ns::radio::DongleModel::Crazyradio2;
        dongle = std::make_unique<ns::radio::EmulatedDongle>(air, dc);
        scheduler = std::make_unique<ns::radio::SwarmScheduler>(*dongle);
        scheduler->addVehicle(serve->radioUri(0));
        ns::radio::MemoryClientConfig mc;
        mc.clock = [this] { return dongle->now(); };
        memory = std::make_unique<ns::radio::MemoryClient>(scheduler->link(0), mc);
        uploader = std::make_unique<ns::radio::TrajectoryUploader>(
            scheduler->link(0), *memory, ns::radio::RequestOptions{}, mc.clock);
        router = std::make_unique<ns::radio::CrtpClientRouter>(scheduler->link(0));
        router->add(*memory);
        router->add(*uploader);
    }
    void step() {
        serve->step(1);
        next += 1ms;
        scheduler->runUntil(next);
        router->tick();
    }
    template <class Pred>
    bool runUntil(Pred done, std::chrono::milliseconds budget) {
        for (auto end = next + budget; next < end; step()) {
            if (done()) {
                return true;
            }
        }
        return done();
    }
    void run(std::chrono::milliseconds d) {
        runUntil([] { return false; }, d);
    }

    std::shared_ptr<ns::radio::EmulatedAir> air = std::make_shared<ns::radio::EmulatedAir>();
    std::unique_ptr<ns::sim::ServeEngine> serve;
    std::unique_ptr<ns::radio::EmulatedDongle> dongle;
    std::unique_ptr<ns::radio::SwarmScheduler> scheduler;
    std::unique_ptr<ns::radio::MemoryClient> memory;
    std::unique_ptr<ns::radio::TrajectoryUploader> uploader;
    std::unique_ptr<ns::radio::CrtpClientRouter> router;
    std::chrono::nanoseconds next{0};
};

using Track = std::vector<std::pair<double, Eigen::Vector3d>>;  // time, position − start

// RMS distance of the track from the trajectory evaluated `shift_s` later than it flew.
double rmseShifted(const Track& track, const ns::station::PolyTrajectory& t, double shift_s) {
    double sum_sq = 0.0;
    int n = 0;
    for (const auto& [time, p] : track) {
        const double at = time + shift_s;
        if (at >= 0.0 && at <= t.duration_s()) {
            sum_sq += (p - t.sample(at).p.cast<double>()).squaredNorm();
            ++n;
        }
    }
    return n > 0 ? std::sqrt(sum_sq / n) : 0.0;
}

}  // namespace

TEST(TrajectoryFlight, AGeneratedFigure8IsUploadedAndFlown) {
    FlightRig rig;
    const ns::station::GeneratedTrajectory g = ns::station::generateFigure8({});
    ASSERT_TRUE(g.trajectory) << g.error;
    const ns::station::PolyTrajectory& eight = *g.trajectory;

    rig.run(1500ms);
    const Eigen::Vector3d ground = rig.serve->snapshot(0).position_m;
    // Checked where it will fly: 0.5 m above the vehicle's ground position.
    const ns::Vec3 hover = (ground + Eigen::Vector3d(0, 0, 0.5)).cast<float>();
    ns::station::TrajectoryLimits limits;
    limits.volume_min_m = hover + ns::Vec3(-1.5f, -1.0f, -0.4f);
    limits.volume_max_m = hover + ns::Vec3(1.5f, 1.0f, 0.4f);
    ASSERT_TRUE(ns::station::checkTrajectoryLimits(eight, {{"cf1", hover, 0.0}}, limits).empty());

    std::optional<ns::radio::TrajectoryUploadResult> uploaded;
    ASSERT_EQ(rig.uploader->upload({eight.pieces, 1, 0}, {}, [&](const auto& r) { uploaded = r; }),
              ns::radio::TrajectoryUploadStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return uploaded.has_value(); }, 10000ms));
    ASSERT_TRUE(uploaded->ok()) << uploaded->message;

    ns::crtp::HlTakeoffLand2 takeoff;
    takeoff.height_m = hover.z();
    takeoff.duration_s = 2.0f;
    takeoff.use_current_yaw = true;
    ASSERT_TRUE(rig.scheduler->link(0).send(ns::crtp::encodeHlTakeoff2(takeoff)));
    rig.run(4000ms);
    const Eigen::Vector3d start = rig.serve->snapshot(0).position_m;
    ASSERT_NEAR(start.z(), hover.z(), 0.05);

    std::optional<ns::radio::TrajectoryUploadResult> started;
    ns::crtp::HlStartTrajectory how;
    how.trajectory_id = 1;
    how.relative_position = true;
    ASSERT_EQ(rig.uploader->start(how, [&](const auto& r) { started = r; }),
              ns::radio::TrajectoryUploadStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return started.has_value(); }, 1000ms));
    ASSERT_TRUE(started->ok()) << started->message;

    // Track it: the vehicle's true position against the trajectory shifted to the start point.
    const double t0 = std::chrono::duration<double>(rig.next).count();
    Track track;
    while (std::chrono::duration<double>(rig.next).count() - t0 < eight.duration_s()) {
        rig.run(10ms);
        track.push_back({std::chrono::duration<double>(rig.next).count() - t0,
                         rig.serve->snapshot(0).position_m - start});
    }
    // The ground's part is that the vehicle flies this 8: its size, and how closely it follows.
    // How tightly the flight stack tracks it is the simulator's figure8 scenario's business;
    // measured here (seed 3): rmse 0.011 m, no lag (it was 0.115 m, best 0.048 m compared 0.2 s
    // late, while the feed-forward lead braked against the motion; docs/results.md).
    Eigen::Vector3d lo = track.front().second, hi = lo;
    for (const auto& [t, p] : track) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    EXPECT_NEAR(hi.x() - lo.x(), 2.0, 0.2);
    EXPECT_NEAR(hi.y() - lo.y(), 1.0, 0.15);
    EXPECT_NEAR(hi.z() - lo.z(), 0.0, 0.1);
    double best = rmseShifted(track, eight, 0.0), lag = 0.0;
    for (double shift = -0.5; shift <= 0.01; shift += 0.05) {
        if (const double r = rmseShifted(track, eight, shift); r < best) {
            best = r;
            lag = -shift;
        }
    }
    std::printf("figure-8 over the radio: rmse %.4f m, %.4f m compared %.2f s late\n",
                rmseShifted(track, eight, 0.0), best, lag);
    EXPECT_LT(rmseShifted(track, eight, 0.0), 0.03);
    EXPECT_LT(lag, 0.06);
    rig.run(1500ms);
    EXPECT_LT((rig.serve->snapshot(0).position_m - start).norm(), 0.1) << "back at the start";
}
