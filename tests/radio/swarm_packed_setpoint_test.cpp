// SwarmScheduler with pack_setpoints: setpoints that fit go out three per broadcast and reach
// exactly their vehicle with their own values; ones that do not fit (yaw, speed, other types)
// stay unicast; telemetry still comes back through polls.
#include <gtest/gtest.h>

#include <cmath>

#include "core/crtp/setpoint_generic.hpp"
#include "radio/swarm_scheduler.hpp"
#include "swarm_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;
using fake::SwarmRig;

namespace {

SwarmSchedulerConfig packed() {
    SwarmSchedulerConfig c;
    c.pack_setpoints = true;
    return c;
}

}  // namespace

TEST(SwarmPackedSetpoints, ThreePerBroadcastEachVehicleGetsItsOwn) {
    SwarmRig rig(7, SwarmRig::crazyradio2(), packed());
    for (auto& v : rig.vehicles) {
        v->telemetry_period = 100ms;
    }
    rig.run(300ms, rig.standardLoad());
    const auto s0 = rig.scheduler->stats();
    const auto t0 = rig.now();
    std::vector<std::size_t> sp0;
    for (auto& v : rig.vehicles) {
        sp0.push_back(v->setpointCount());
    }
    rig.run(1000ms, rig.standardLoad());
    const double seconds = std::chrono::duration<double>(rig.now() - t0).count();
    const auto s1 = rig.scheduler->stats();
    // 7 vehicles at 50 Hz: 3 + 3 + 1 per 20 ms = 150 packets/s.
    const double packets = (s1.packed_setpoint_packets - s0.packed_setpoint_packets) / seconds;
    EXPECT_NEAR(packets, 150.0, 8.0);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        auto& v = *rig.vehicles[i];
        const double rate = (v.setpointCount() - sp0[i]) / seconds;
        EXPECT_GE(rate, 0.97 * 50) << i;
        EXPECT_LE(rate, 1.03 * 50) << i;
        std::lock_guard lock(v.mutex());
        ASSERT_FALSE(v.packed_setpoints.empty());
        EXPECT_NEAR(v.packed_setpoints.back().position_m[0], 0.1f * static_cast<float>(i), 0.001f);
        EXPECT_NEAR(v.packed_setpoints.back().position_m[2], 1.0f, 0.001f);
        const auto st = rig.scheduler->vehicleStats(i);
        EXPECT_EQ(st.setpoints_packed, st.setpoints_sent);
        EXPECT_EQ(rig.scheduler->state(i), LinkState::Connected);
        // Telemetry (10 Hz) still drains through polls.
        EXPECT_GE(rig.scheduler->link(i).stats().packets_received, 9u) << i;
    }
}

TEST(SwarmPackedSetpoints, SetpointsThatDoNotFitStayUnicast) {
    SwarmRig rig(2, SwarmRig::crazyradio2(), packed());
    rig.run(200ms);
    // Yawed position setpoint, a fast full state and a velocity setpoint: none can be packed.
    rig.scheduler->submitSetpoint(0, ns::crtp::encodePositionSetpoint({0.0f, 0.0f, 1.0f, 30.0f}));
    rig.run(5ms);
    ns::crtp::FullState fast;
    fast.velocity_m_s = {3.0f, 0.0f, 0.0f};
    rig.scheduler->submitSetpoint(1, *ns::crtp::encodeFullState(fast));
    rig.run(5ms);
    rig.scheduler->submitSetpoint(0, ns::crtp::encodeVelocityWorld({0.1f, 0.0f, 0.0f, 0.0f}));
    rig.run(5ms);
    // A slow full state with yaw 0 is packed.
    ns::crtp::FullState slow;
    slow.position_m = {0.5f, 0.0f, 1.0f};
    slow.velocity_m_s = {0.4f, 0.0f, 0.0f};
    rig.scheduler->submitSetpoint(1, *ns::crtp::encodeFullState(slow));
    rig.run(5ms);
    EXPECT_EQ(rig.scheduler->vehicleStats(0).setpoints_packed, 0u);
    EXPECT_EQ(rig.scheduler->vehicleStats(0).setpoints_sent, 2u);
    EXPECT_EQ(rig.scheduler->vehicleStats(1).setpoints_packed, 1u);
    EXPECT_EQ(rig.scheduler->vehicleStats(1).setpoints_sent, 2u);
    std::lock_guard lock(rig.vehicles[1]->mutex());
    ASSERT_EQ(rig.vehicles[1]->packed_setpoints.size(), 1u);
    EXPECT_NEAR(rig.vehicles[1]->packed_setpoints[0].velocity_m_s[0], 0.4f, 0.011f);
    EXPECT_EQ(rig.vehicles[1]->setpoints.size(), 2u);  // the unicast one and the packed one
}

// A setpoint that could not go out in time (dongle unplugged) is dropped, not sent late, packed
// or unicast alike.
TEST(SwarmScheduler, SetpointsHeldThroughAnOutageAreDroppedNotSentLate) {
    for (const bool pack : {false, true}) {
        SwarmSchedulerConfig c;
        c.pack_setpoints = pack;
        SwarmRig rig(2, SwarmRig::crazyradio2(), c);
        rig.run(200ms);
        ASSERT_EQ(rig.scheduler->state(0), LinkState::Connected);
        rig.dongle->setUnplugged(true);
        rig.run(20ms);
        rig.submitSetpoints();
        rig.run(300ms);
        rig.dongle->setUnplugged(false);
        for (int ms = 0; ms < 1000 && rig.scheduler->state(0) != LinkState::Connected; ms += 10) {
            rig.run(10ms);
        }
        ASSERT_EQ(rig.scheduler->state(0), LinkState::Connected) << pack;
        rig.run(100ms);
        for (std::size_t i = 0; i < 2; ++i) {
            EXPECT_EQ(rig.vehicles[i]->setpointCount(), 0u) << pack << " " << i;
            EXPECT_EQ(rig.scheduler->vehicleStats(i).setpoints_stale, 1u) << pack << " " << i;
        }
        // A fresh one goes out again.
        rig.submitSetpoints();
        rig.run(20ms);
        for (std::size_t i = 0; i < 2; ++i) {
            EXPECT_EQ(rig.vehicles[i]->setpointCount(), 1u) << pack << " " << i;
        }
    }
}
