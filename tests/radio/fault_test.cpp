// Link-level faults with the swarm scheduler on the emulated radio: a vehicle that disappears, a
// dongle that is unplugged, and a lossy, slow link.
#include <gtest/gtest.h>

#include <map>

#include "radio/param_client.hpp"
#include "radio/swarm_scheduler.hpp"
#include "swarm_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;
using fake::SwarmRig;

namespace {

struct Counts {
    std::vector<std::size_t> setpoints, poses;
};
Counts snapshot(const SwarmRig& rig) {
    Counts c;
    for (const auto& v : rig.vehicles) {
        c.setpoints.push_back(v->setpointCount());
        c.poses.push_back(v->poseCount());
    }
    return c;
}

}  // namespace

TEST(LinkFaults, ADeadVehicleDoesNotStallTheOthersAndComesBack) {
    SwarmRig rig(10);
    std::map<std::size_t, std::vector<LinkState>> changes;
    rig.scheduler->setStateHandler(
        [&](std::size_t v, LinkState s, const std::string&) { changes[v].push_back(s); });
    rig.run(500ms, rig.standardLoad());
    ASSERT_EQ(rig.scheduler->state(4), LinkState::Connected);
    rig.vehicles[4]->powerOff();
    const auto t_off = rig.now();
    const auto before = snapshot(rig);
    const auto failed_before = rig.scheduler->vehicleStats(4).failed_transfers;
    fake::Nanos lost_at{0};
    rig.after_slice = [&] {
        if (lost_at.count() == 0 && rig.scheduler->state(4) == LinkState::Lost) {
            lost_at = rig.now();
        }
    };
    rig.run(2000ms, rig.standardLoad());
    const double seconds = std::chrono::duration<double>(rig.now() - t_off).count();
    const auto after = snapshot(rig);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        if (i == 4) {
            continue;
        }
        EXPECT_GE((after.setpoints[i] - before.setpoints[i]) / seconds, 0.97 * 50) << i;
        EXPECT_GE((after.poses[i] - before.poses[i]) / seconds, 0.97 * 100) << i;
        EXPECT_EQ(rig.scheduler->state(i), LinkState::Connected) << i;
    }
    ASSERT_GT(lost_at.count(), 0);
    EXPECT_LT(lost_at - t_off, 800ms);  // silence limit 500 ms + one backoff probe
    ASSERT_FALSE(changes[4].empty());
    EXPECT_EQ(changes[4].back(), LinkState::Lost);
    // Backoff: the dead vehicle costs a few probes per second, not 50 setpoint attempts.
    const auto failed = rig.scheduler->vehicleStats(4).failed_transfers - failed_before;
    EXPECT_LE(failed, 40u);
    EXPECT_GE(failed, 10u);  // but it is still being probed

    // Powered on again (same address): reconnects and gets setpoints again.
    rig.vehicles[4] = std::make_unique<fake::RadioVehicle>(rig.air, fake::vehicleAddress(4));
    rig.run(400ms, rig.standardLoad());
    EXPECT_EQ(rig.scheduler->state(4), LinkState::Connected);
    const auto n = rig.vehicles[4]->setpointCount();
    rig.run(200ms, rig.standardLoad());
    EXPECT_GE(rig.vehicles[4]->setpointCount() - n, 9u);
}

TEST(LinkFaults, UnpluggedDongleMakesEveryVehicleLostPromptlyAndRecovers) {
    SwarmRig rig(6, SwarmRig::crazyradioPA());
    std::map<std::size_t, std::vector<LinkState>> changes;
    rig.scheduler->setStateHandler(
        [&](std::size_t v, LinkState s, const std::string&) { changes[v].push_back(s); });
    rig.run(300ms, rig.standardLoad());
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        ASSERT_EQ(rig.scheduler->state(i), LinkState::Connected);
    }
    rig.dongle->setUnplugged(true);
    rig.run(3ms, rig.standardLoad());
    EXPECT_TRUE(rig.scheduler->dongleLost());
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        EXPECT_EQ(rig.scheduler->state(i), LinkState::Lost) << i;
        EXPECT_EQ(rig.scheduler->link(i).state(), LinkState::Lost) << i;  // the link itself too
        ASSERT_FALSE(changes[i].empty());
        EXPECT_EQ(changes[i].back(), LinkState::Lost);
    }
    EXPECT_EQ(rig.scheduler->stats().dongle_losses, 1u);
    // While gone: inputs are accepted and nothing blocks.
    rig.run(500ms, rig.standardLoad());
    rig.scheduler->emergencyStopAll();
    rig.run(10ms);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        EXPECT_EQ(rig.scheduler->state(i), LinkState::Lost);
    }
    // Replugged: links redo their handshake and traffic flows again.
    rig.dongle->setUnplugged(false);
    const auto before = snapshot(rig);
    rig.run(600ms, rig.standardLoad());
    EXPECT_FALSE(rig.scheduler->dongleLost());
    const auto after = snapshot(rig);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        EXPECT_EQ(rig.scheduler->state(i), LinkState::Connected) << i;
        EXPECT_GE(after.setpoints[i] - before.setpoints[i], 20u) << i;
        EXPECT_GE(after.poses[i] - before.poses[i], 40u) << i;
        EXPECT_TRUE(rig.scheduler->link(i).safelinkActive());
    }
}

TEST(LinkFaults, TenPercentLossAndThirtyMillisecondsLatencyStillDeliverAtRate) {
    auto dc = SwarmRig::crazyradio2();
    dc.uplink_loss = 0.10;
    dc.downlink_loss = 0.10;
    dc.seed = 42;
    SwarmRig rig(8, dc);
    for (auto& v : rig.vehicles) {
        v->services = std::make_unique<fake::FakeServices>(fake::standardVehicle());
        v->service_latency = 30ms;
        v->telemetry_period = 100ms;
    }
    rig.run(500ms, rig.standardLoad());
    const auto before = snapshot(rig);
    std::vector<uint64_t> rx_before;
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        rx_before.push_back(rig.scheduler->link(i).stats().packets_received);
    }

    // A parameter write over the lossy, slow link, confirmed by the echo.
    ParamClientConfig pc;
    pc.clock = [&] { return rig.now(); };
    ParamClient client(rig.scheduler->link(2), pc);
    CrtpClientRouter router(rig.scheduler->link(2));
    router.add(client);
    rig.after_slice = [&] { router.tick(); };
    std::optional<TocFetcher::Result> toc;
    client.fetchToc({}, [&](const TocFetcher::Result& r) { toc = r; });
    std::optional<ParamResult> written;
    fake::Nanos write_sent{0}, write_done{0};
    const auto t0 = rig.now();
    rig.run(3000ms, [&](int64_t ms) {
        rig.standardLoad()(ms);
        if (toc && toc->ok && write_sent.count() == 0) {
            write_sent = rig.now();
            client.write("pid_rate.roll_kp", 123.0, [&](const ParamResult& r) {
                written = r;
                write_done = rig.now();
            });
        }
    });
    const double seconds = std::chrono::duration<double>(rig.now() - t0).count();
    const auto after = snapshot(rig);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        EXPECT_GE((after.setpoints[i] - before.setpoints[i]) / seconds, 0.95 * 50) << i;
        // Broadcasts are not retried: about 10 % of the poses are lost, as on air.
        EXPECT_GE((after.poses[i] - before.poses[i]) / seconds, 0.85 * 100) << i;
        EXPECT_EQ(rig.scheduler->state(i), LinkState::Connected) << i;
        // Telemetry (10 Hz) plus the service replies all come back in ack payloads.
        const double rx =
            (rig.scheduler->link(i).stats().packets_received - rx_before[i]) / seconds;
        EXPECT_GE(rx, 0.95 * 10) << i;
    }
    ASSERT_TRUE(toc.has_value());
    ASSERT_TRUE(toc->ok) << toc->error;
    ASSERT_TRUE(written.has_value());
    EXPECT_TRUE(written->ok()) << toString(written->status);
    EXPECT_GE(write_done - write_sent, 30ms);
    float on_vehicle;
    std::memcpy(&on_vehicle,
                rig.vehicles[2]->services->param("pid_rate.roll_kp")->value.bytes.data(), 4);
    EXPECT_FLOAT_EQ(on_vehicle, 123.0f);
    EXPECT_GT(rig.scheduler->link(0).stats().radio_retries, 0u);  // the loss was real
}
