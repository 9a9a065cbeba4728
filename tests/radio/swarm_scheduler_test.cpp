#include "radio/swarm_scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "radio/param_client.hpp"
#include "swarm_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;
using fake::SwarmRig;

namespace {

std::size_t countSince(const std::vector<fake::Nanos>& times, fake::Nanos t0) {
    return static_cast<std::size_t>(
        std::count_if(times.begin(), times.end(), [&](fake::Nanos t) { return t >= t0; }));
}

}  // namespace

TEST(SwarmScheduler, EveryVehicleGetsItsSetpointsAndPosesAtRate) {
    SwarmRig rig(8);
    rig.run(300ms, rig.standardLoad());  // connect
    const auto t0 = rig.now();
    std::vector<std::size_t> sp0, pose0;
    for (auto& v : rig.vehicles) {
        sp0.push_back(v->setpointCount());
        pose0.push_back(v->poseCount());
    }
    rig.run(2000ms, rig.standardLoad());
    const double seconds = std::chrono::duration<double>(rig.now() - t0).count();
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        const double sp_rate = (rig.vehicles[i]->setpointCount() - sp0[i]) / seconds;
        const double pose_rate = (rig.vehicles[i]->poseCount() - pose0[i]) / seconds;
        EXPECT_GE(sp_rate, 0.97 * 50) << "vehicle " << i;
        EXPECT_LE(sp_rate, 1.03 * 50) << "vehicle " << i;  // no duplicates (Safelink)
        EXPECT_GE(pose_rate, 0.97 * 100) << "vehicle " << i;
        EXPECT_EQ(rig.scheduler->state(i), LinkState::Connected);
    }
}

TEST(SwarmScheduler, PosesArePackedTwoPerBroadcastAndDecodeToTheSubmittedPose) {
    SwarmRig rig(6, SwarmRig::crazyradioPA());
    rig.run(100ms);
    const auto before = rig.scheduler->stats();
    std::vector<MocapPose> frame;
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        MocapPose p;
        p.id = rig.vehicles[i]->mocapId();
        p.x_m = 0.5f + static_cast<float>(i);
        p.y_m = -1.25f;
        p.z_m = 0.333f;
        p.q = ns::crtp::fromQuat(ns::Quat(Eigen::AngleAxisf(0.3f, ns::Vec3::UnitZ())));
        frame.push_back(p);
    }
    rig.scheduler->submitPoses(frame);
    rig.run(5ms);
    const auto after = rig.scheduler->stats();
    EXPECT_EQ(after.pose_packets_sent - before.pose_packets_sent, 3u);  // 6 vehicles, 2 per packet
    // On the PA the three equal-size packets need two USB transfers (a pair + one).
    EXPECT_EQ(after.broadcast_usb_transfers - before.broadcast_usb_transfers, 2u);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        std::lock_guard lock(rig.vehicles[i]->mutex());
        ASSERT_EQ(rig.vehicles[i]->poses.size(), 1u);
        const auto& got = rig.vehicles[i]->poses[0].pose;
        EXPECT_NEAR(got.x_m, frame[i].x_m, 0.001);
        EXPECT_NEAR(got.y_m, -1.25, 0.001);
        EXPECT_NEAR(got.z_m, 0.333, 0.001);
        EXPECT_NEAR(std::abs(got.q.z), std::abs(frame[i].q.z), 0.003);
    }
}

TEST(SwarmScheduler, PosesWithoutOrientationGoAsPackedPositionsFourPerPacket) {
    SwarmRig rig(8);
    rig.run(100ms);
    std::vector<MocapPose> frame;
    for (auto& v : rig.vehicles) {
        MocapPose p;
        p.id = v->mocapId();
        p.z_m = 2.0f;
        p.has_orientation = false;
        frame.push_back(p);
    }
    const auto before = rig.scheduler->stats();
    rig.scheduler->submitPoses(frame);
    rig.run(5ms);
    EXPECT_EQ(rig.scheduler->stats().pose_packets_sent - before.pose_packets_sent, 2u);
    for (auto& v : rig.vehicles) {
        ASSERT_EQ(v->poseCount(), 1u);
    }
}

TEST(SwarmScheduler, NewFrameSupersedesUnsentPosesAndOtherBodiesAreNotSent) {
    SwarmRig rig(4);
    rig.run(100ms);
    std::vector<MocapPose> frame(5);
    for (int i = 0; i < 4; ++i) {
        frame[i].id = rig.vehicles[i]->mocapId();
    }
    frame[4].id = 0x77;  // a mocap body that is none of ours
    const auto before = rig.scheduler->stats();
    rig.scheduler->submitPoses(frame);
    rig.scheduler->submitPoses(frame);  // before anything went out
    rig.run(5ms);
    const auto after = rig.scheduler->stats();
    EXPECT_EQ(after.pose_packets_superseded - before.pose_packets_superseded, 2u);
    EXPECT_EQ(after.pose_packets_sent - before.pose_packets_sent, 2u);
}

TEST(SwarmScheduler, SaturatedChannelSharesUnicastFairly) {
    // Setpoints for 12 vehicles every millisecond: far more than one dongle can send, so the
    // share each vehicle gets is what the schedule decides.
    SwarmRig rig(12, SwarmRig::crazyradioPA());
    rig.run(200ms);
    std::vector<std::size_t> base;
    for (auto& v : rig.vehicles) {
        base.push_back(v->setpointCount());
    }
    rig.run(1000ms, [&](int64_t) { rig.submitSetpoints(); });
    std::vector<std::size_t> got;
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        got.push_back(rig.vehicles[i]->setpointCount() - base[i]);
    }
    const auto [mn, mx] = std::minmax_element(got.begin(), got.end());
    EXPECT_GT(*mn, 20u);
    EXPECT_LE(*mx - *mn, 2u) << "round-robin gives every vehicle the same number of slots";
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        EXPECT_GT(rig.scheduler->vehicleStats(i).setpoints_superseded, 0u);
    }
}

TEST(SwarmScheduler, RequestsStillProgressUnderSetpointSaturation) {
    SwarmRig rig(6, SwarmRig::crazyradioPA());
    for (auto& v : rig.vehicles) {
        v->services = std::make_unique<fake::FakeServices>(fake::standardVehicle());
    }
    rig.run(200ms);
    ParamClientConfig pc;
    pc.clock = [&] { return rig.now(); };
    ParamClient client(rig.scheduler->link(3), pc);
    CrtpClientRouter router(rig.scheduler->link(3));
    router.add(client);
    std::optional<TocFetcher::Result> toc;
    client.fetchToc({}, [&](const TocFetcher::Result& r) { toc = r; });
    rig.after_slice = [&] { router.tick(); };
    rig.run(3000ms, [&](int64_t) { rig.submitSetpoints(); });
    const auto st = client.requestStats();
    const auto vs = rig.scheduler->vehicleStats(3);
    ASSERT_TRUE(toc.has_value()) << st.sent << " " << st.answered << " " << st.resent << " "
                                 << vs.request_transfers << " " << vs.setpoints_sent << " "
                                 << vs.link.packets_received << " " << toString(vs.state);
    EXPECT_TRUE(toc->ok) << toc->error;
}

TEST(SwarmScheduler, EmergencyStopGoesAheadOfAFullScheduleAndIsRepeated) {
    SwarmSchedulerConfig sc;
    sc.emergency_repeats = 4;
    SwarmRig rig(10, SwarmRig::crazyradioPA(), sc);
    for (auto& v : rig.vehicles) {
        v->services = std::make_unique<fake::FakeServices>(fake::standardVehicle());
    }
    rig.run(300ms, rig.standardLoad());
    // Load the queues: setpoints for everyone and a burst of requests.
    rig.submitSetpoints();
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        for (int k = 0; k < 10; ++k) {
            rig.scheduler->sendRequest(i, ns::crtp::encodeParamReadRequest(0));
        }
    }
    const auto t_stop = rig.now();
    rig.scheduler->emergencyStopAll();
    rig.run(40ms);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        auto& v = *rig.vehicles[i];
        std::lock_guard lock(v.mutex());
        EXPECT_EQ(v.estop_broadcast_supervisor, 4) << i;
        EXPECT_EQ(v.estop_broadcast_legacy, 4) << i;
        EXPECT_EQ(v.estop_unicast, 1) << i;
        ASSERT_FALSE(v.estop_times.empty());
        // The first copy is the very next thing on air: within the control transfers of one
        // switch to broadcast plus one packet.
        EXPECT_LT(v.estop_times.front() - t_stop, 4ms) << i;
        // ...and every vehicle also has its acknowledged unicast e-stop before any setpoint
        // submitted earlier got to it.
        const auto first_setpoint_after =
            std::find_if(v.setpoint_times.begin(), v.setpoint_times.end(),
                         [&](fake::Nanos t) { return t > t_stop; });
        if (first_setpoint_after != v.setpoint_times.end()) {
            EXPECT_GT(*first_setpoint_after, v.estop_times.back()) << i;
        }
    }
}

TEST(SwarmScheduler, BroadcastCommandsAreRepeatedAndSpaced) {
    SwarmSchedulerConfig sc;
    sc.command_repeats = 5;
    sc.repeat_spacing = 2ms;
    SwarmRig rig(5, SwarmRig::crazyradio2(), sc);
    rig.run(200ms, rig.standardLoad());
    ASSERT_TRUE(rig.scheduler->takeoffAll(1.0f, 2.0f));
    ASSERT_TRUE(rig.scheduler->landAll(0.0f, 2.0f, 0x02));
    rig.run(100ms, rig.standardLoad());
    for (auto& v : rig.vehicles) {
        std::lock_guard lock(v->mutex());
        std::vector<fake::Nanos> takeoffs, lands;
        for (const auto& [t, c] : v->hl_commands) {
            (c == ns::crtp::HlCommand::Takeoff2 ? takeoffs : lands).push_back(t);
        }
        EXPECT_EQ(takeoffs.size(), 5u);
        EXPECT_EQ(lands.size(), 5u);
        // Copies of one command never back to back: at least the spacing, interleaved.
        std::vector<fake::Nanos> all;
        for (const auto& [t, c] : v->hl_commands) {
            all.push_back(t);
        }
        for (std::size_t k = 1; k < all.size(); ++k) {
            EXPECT_GE(all[k] - all[k - 1], 2ms);
        }
    }
    // Setpoints and poses kept flowing meanwhile.
    const auto since = rig.now() - 100ms;  // not under a vehicle lock: the dongle locks first
    for (auto& v : rig.vehicles) {
        std::lock_guard lock(v->mutex());
        EXPECT_GE(countSince(v->setpoint_times, since), 4u);
    }
}

TEST(SwarmScheduler, BroadcastsDoNotCostControlTransfersOnACrazyradio2) {
    // Broadcast settings share ARC/ARD/power with the unicast ones, so inline mode switches
    // between them for free.
    SwarmRig rig(6, SwarmRig::crazyradio2());
    rig.run(300ms, rig.standardLoad());
    const auto before = rig.dongle->stats();
    rig.run(500ms, rig.standardLoad());
    EXPECT_EQ(rig.dongle->stats().control_transfers, before.control_transfers);
}

TEST(SwarmScheduler, RejectsAVehicleOnAnotherChannel) {
    SwarmRig rig(2);
    EXPECT_THROW(rig.scheduler->addVehicle(fake::vehicleUri(5, 90)), std::invalid_argument);
    EXPECT_THROW(rig.scheduler->addVehicle("radiobroadcast://0/80/2M"), std::invalid_argument);
    EXPECT_EQ(rig.scheduler->vehicleCount(), 2u);
    EXPECT_EQ(rig.scheduler->findByMocapId(0x02), std::optional<std::size_t>(1));
}

TEST(SwarmRadio, SplitsASwarmByChannelOneDonglePerChannel) {
    auto air = std::make_shared<EmulatedAir>();
    EmulatedDongleConfig c;
    c.model = DongleModel::Crazyradio2;
    c.serial = "A";
    auto d1 = std::make_shared<EmulatedDongle>(air, c);
    c.serial = "B";
    auto d2 = std::make_shared<EmulatedDongle>(air, c);
    SwarmRadio swarm({d1, d2});
    std::vector<std::unique_ptr<fake::RadioVehicle>> vehicles;
    std::vector<SwarmRadio::VehicleRef> refs;
    for (int i = 0; i < 6; ++i) {
        const int ch = i % 2 == 0 ? 80 : 90;
        vehicles.push_back(std::make_unique<fake::RadioVehicle>(air, fake::vehicleAddress(i),
                                                                static_cast<uint8_t>(ch)));
        refs.push_back(swarm.addVehicle(fake::vehicleUri(i, ch)));
    }
    EXPECT_NE(refs[0].scheduler, refs[1].scheduler);
    EXPECT_EQ(refs[0].scheduler, refs[2].scheduler);
    EXPECT_THROW(swarm.addVehicle(fake::vehicleUri(7, 100)), std::runtime_error);
    // Virtual time: both dongles pumped to the same instants.
    for (int ms = 0; ms < 1000; ++ms) {
        const auto t = std::chrono::milliseconds(ms + 1);
        if (ms % 10 == 0) {
            std::vector<MocapPose> frame;
            for (auto& v : vehicles) {
                MocapPose p;
                p.id = v->mocapId();
                frame.push_back(p);
            }
            swarm.submitPoses(frame);
        }
        if (ms % 20 == 0) {
            for (auto& r : refs) {
                swarm.submitSetpoint(r, ns::crtp::encodePositionSetpoint({0, 0, 1, 0}));
            }
        }
        swarm.runUntil(t);
    }
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
        EXPECT_GE(vehicles[i]->poseCount(), 95u) << i;
        EXPECT_GE(vehicles[i]->setpointCount(), 45u) << i;
        EXPECT_EQ(swarm.state(refs[i]), LinkState::Connected);
    }
}

TEST(SwarmRadio, WorkerThreadsServeTheSwarmInRealTime) {
    auto air = std::make_shared<EmulatedAir>();
    EmulatedDongleConfig c;
    c.model = DongleModel::Crazyradio2;
    c.real_time = true;
    auto d = std::make_shared<EmulatedDongle>(air, c);
    SwarmRadio swarm({d});
    std::vector<std::unique_ptr<fake::RadioVehicle>> vehicles;
    std::vector<SwarmRadio::VehicleRef> refs;
    for (int i = 0; i < 3; ++i) {
        vehicles.push_back(std::make_unique<fake::RadioVehicle>(air, fake::vehicleAddress(i)));
        refs.push_back(swarm.addVehicle(fake::vehicleUri(i)));
    }
    swarm.start();
    EXPECT_TRUE(swarm.running());
    for (int k = 0; k < 30; ++k) {
        for (auto& r : refs) {
            swarm.submitSetpoint(r, ns::crtp::encodePositionSetpoint({0, 0, 1, 0}));
        }
        std::this_thread::sleep_for(10ms);
    }
    swarm.stop();
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
        EXPECT_GE(vehicles[i]->setpointCount(), 25u) << i;
        EXPECT_EQ(swarm.state(refs[i]), LinkState::Connected);
    }
}
