// Commander services on the ground (packet level; flight is tested closed loop in
// tests/sim/serve_*): setpoint priorities, the RPYT thrust lock, high-level group masks and
// replies, and rejection of malformed setpoints.
#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;
using test::groundPose;
using test::hlResult;

crtp::HlTakeoffLand2 takeoff(std::uint8_t mask, float h = 0.5f) {
    crtp::HlTakeoffLand2 t;
    t.group_mask = mask;
    t.height_m = h;
    t.duration_s = 2.0f;
    t.use_current_yaw = true;
    return t;
}

TEST(ServicesCommander, HighLevelTakeoffStartsTheOnboardTakeoffInTheGroupOnly) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    f.router.serviceParams().hl_groupmask = 0b0010;
    // Not our group: answered with 0, nothing happens.
    EXPECT_EQ(hlResult(f, crtp::encodeHlTakeoff2(takeoff(0b0100))), 0);
    f.tickWithPose(20, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::Idle);
    EXPECT_EQ(f.router.commander().hlState(), HlState::Idle);
    // Our group (mask shares a bit).
    EXPECT_EQ(hlResult(f, crtp::encodeHlTakeoff2(takeoff(0b0110))), 0);
    f.tickWithPose(20, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::TakingOff);
    EXPECT_EQ(f.router.commander().source(), CommandSource::HighLevel);
    EXPECT_EQ(f.router.commander().hlState(), HlState::TakeoffWait);
    // The broadcast repeats of the same take-off are harmless.
    EXPECT_EQ(hlResult(f, crtp::encodeHlTakeoff2(takeoff(0))), 0);
    EXPECT_EQ(f.router.commander().hlState(), HlState::TakeoffWait);
}

TEST(ServicesCommander, GroupMaskCommandSetsTheParamAndPushesIt) {
    RouterFixture f;
    f.tick(20);
    f.take(crtp::Port::Param);
    EXPECT_EQ(hlResult(f, crtp::encodeHlSetGroupMask({0x05})), 0);
    EXPECT_EQ(f.router.serviceParams().hl_groupmask, 0x05);
    f.tick(20);
    EXPECT_FALSE(f.take(crtp::Port::Param, 3).empty());  // value-updated push
}

TEST(ServicesCommander, TakeoffWithoutPoseIsRefusedWithEbusy) {
    RouterFixture f;
    f.tick(300);
    EXPECT_EQ(hlResult(f, crtp::encodeHlTakeoff2(takeoff(0))), 16);
    EXPECT_EQ(f.vehicle.state(), FlightState::Idle);
}

TEST(ServicesCommander, GoToOnTheGroundAndTrajectoriesAreRefused) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    crtp::HlGoTo g;
    g.x_m = 1.0f;
    g.duration_s = 2.0f;
    EXPECT_EQ(hlResult(f, crtp::encodeHlGoTo2(g)), Commander::kErrNotIdle);
    crtp::HlStartTrajectory s;
    s.trajectory_id = 1;
    EXPECT_EQ(hlResult(f, crtp::encodeHlStartTrajectory2(s)), 8);  // id 1 not defined
    EXPECT_EQ(hlResult(f, crtp::encodeHlDefineTrajectory({})), 0);
    s.trajectory_id = 0;  // defined now, but a trajectory never lifts a vehicle off
    EXPECT_EQ(hlResult(f, crtp::encodeHlStartTrajectory2(s)), Commander::kErrNotIdle);
    // Stop on the ground: fine, planner disabled.
    EXPECT_EQ(hlResult(f, crtp::encodeHlStop({0})), 0);
    EXPECT_EQ(f.router.commander().hlState(), HlState::Stopped);
}

TEST(ServicesCommander, LowLevelSetpointTakesPriorityUntilNotifyStop) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    ASSERT_EQ(hlResult(f, crtp::encodeHlTakeoff2(takeoff(0))), 0);
    f.tickWithPose(20, groundPose());
    ASSERT_EQ(f.vehicle.state(), FlightState::TakingOff);
    ASSERT_EQ(f.router.commander().source(), CommandSource::HighLevel);
    f.send(crtp::encodePositionSetpoint({0.0f, 0.0f, 0.6f, 0.0f}));
    EXPECT_EQ(f.router.commander().source(), CommandSource::Crtp);
    EXPECT_EQ(f.router.commander().hlState(), HlState::Idle);  // the planner was stopped
    f.send(crtp::encodeNotifySetpointStop());
    // Relaxed: the next high-level command takes over again.
    crtp::HlTakeoffLand2 land = takeoff(0, 0.0f);
    EXPECT_EQ(hlResult(f, crtp::encodeHlLand2(land)), 0);
    EXPECT_EQ(f.router.commander().source(), CommandSource::HighLevel);
}

TEST(ServicesCommander, RpytThrustIsLockedUntilAZeroThrustPacket) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    EXPECT_TRUE(f.router.commander().thrustLocked());
    // Full thrust first: locked, treated as zero — no take-off.
    for (int i = 0; i < 200; ++i) {
        f.send(crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 50000}));
        f.tickWithPose(1, groundPose());
    }
    EXPECT_EQ(f.vehicle.state(), FlightState::Idle);
    f.send(crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 0}));
    EXPECT_FALSE(f.router.commander().thrustLocked());
    for (int i = 0; i < 300 && f.vehicle.state() == FlightState::Idle; ++i) {
        f.send(crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 50000}));
        f.tickWithPose(1, groundPose());
    }
    // Above hover thrust the reference rises: the onboard take-off starts.
    EXPECT_EQ(f.vehicle.state(), FlightState::TakingOff);
}

TEST(ServicesCommander, PositionSetpointStreamAboveTheGroundStartsTheTakeoff) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    f.stream(crtp::encodePositionSetpoint({0.0f, 0.0f, 0.05f, 0.0f}), 400, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::Idle);  // 3 cm: not a take-off
    f.stream(crtp::encodePositionSetpoint({0.0f, 0.0f, 0.8f, 0.0f}), 260, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::TakingOff);
    f.send(crtp::encodeStopSetpoint());
    f.tickWithPose(2, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::Emergency);  // stop = motors off
    EXPECT_FALSE(f.router.supervisor().locked());          // ... but not a lock
    // And a stream takes it off again.
    f.stream(crtp::encodePositionSetpoint({0.0f, 0.0f, 0.8f, 0.0f}), 260, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::TakingOff);
}

TEST(ServicesCommander, MalformedSetpointsAreRejectedWithoutEffect) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    const std::uint32_t before = f.router.rejected();
    crtp::Packet p = crtp::encodePositionSetpoint({0.0f, 0.0f, 1.0f, 0.0f});
    p.size = 12;  // truncated
    f.send(p);
    crtp::Packet nan = crtp::encodePositionSetpoint({0.0f, 0.0f, 1.0f, 0.0f});
    nan.data[9] = 0xFF;
    nan.data[10] = 0xFF;
    nan.data[11] = 0xFF;
    nan.data[12] = 0xFF;  // z = NaN
    f.send(nan);
    crtp::Packet unknown;
    crtp::Writer(unknown, crtp::Port::SetpointGeneric, 0, crtp::kLinkBitsHost).u8(42);
    f.send(unknown);
    crtp::Packet rpyt = crtp::encodeRpyt({1, 2, 3, 1000});
    rpyt.size = 15;  // too long
    f.send(rpyt);
    crtp::Packet hl = crtp::encodeHlTakeoff2(takeoff(0));
    hl.size = 13;
    f.send(hl);
    EXPECT_EQ(f.router.rejected(), before + 5);
    f.tickWithPose(20, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::Idle);
    EXPECT_EQ(f.router.commander().source(), CommandSource::None);
    EXPECT_TRUE(f.take(crtp::Port::SetpointHl).empty());
}

}  // namespace
}  // namespace ns::fw
