// The high-level commander closed loop in the simulator: take-off, go-to and land with group
// masks, trajectories generated onboard and flown by the real flight stack.
#include <cmath>

#include "serve_test_util.hpp"

namespace ns::sim {
namespace {

using test::Rig;

crtp::Packet takeoff2(std::uint8_t mask, float h, float d) {
    crtp::HlTakeoffLand2 t;
    t.group_mask = mask;
    t.height_m = h;
    t.duration_s = d;
    t.use_current_yaw = true;
    return crtp::encodeHlTakeoff2(t);
}

crtp::Packet land2(std::uint8_t mask, float h, float d) {
    crtp::HlTakeoffLand2 t;
    t.group_mask = mask;
    t.height_m = h;
    t.duration_s = d;
    t.use_current_yaw = true;
    return crtp::encodeHlLand2(t);
}

crtp::Packet goTo2(std::uint8_t mask, bool relative, const Vec3& p, float d) {
    crtp::HlGoTo g;
    g.group_mask = mask;
    g.relative = relative;
    g.x_m = p.x();
    g.y_m = p.y();
    g.z_m = p.z();
    g.duration_s = d;
    return crtp::encodeHlGoTo2(g);
}

TEST(ServeHighLevel, GroupMaskedTakeoffGoToAndLand) {
    Rig rig(test::lockstepConfig(2, true));
    // Vehicle 0 in group 1, vehicle 1 in group 2 (the deprecated command, as Crazyswarm does).
    rig.engine.post(0, crtp::encodeHlSetGroupMask({0x01}));
    rig.engine.post(1, crtp::encodeHlSetGroupMask({0x02}));
    rig.run(1.5);
    const Vec3d start0 = rig.engine.snapshot(0).position_m;
    const Vec3d start1 = rig.engine.snapshot(1).position_m;

    // Take off group 1 only, broadcast (as a swarm station would), repeated like Crazyswarm.
    for (int k = 0; k < 3; ++k) {
        rig.broadcast(takeoff2(0x01, 0.5f, 2.5f));
        rig.run(0.001);
    }
    rig.run(4.0);
    SimVehicleSnapshot s0 = rig.engine.snapshot(0);
    const SimVehicleSnapshot s1 = rig.engine.snapshot(1);
    EXPECT_EQ(s0.state, FlightState::Flying);
    EXPECT_NEAR(s0.position_m.z(), 0.5, 0.05);
    EXPECT_NEAR(s0.position_m.x(), start0.x(), 0.05);
    EXPECT_EQ(s1.state, FlightState::Idle);
    EXPECT_NEAR(s1.position_m.z(), start1.z(), 0.01);
    const auto replies = rig.replies(0, crtp::Port::SetpointHl);
    ASSERT_FALSE(replies.empty());
    for (const auto& r : replies) {
        EXPECT_EQ(crtp::decodeHlReply(r)->result, 0);
    }
    EXPECT_TRUE(s0.supervisor_bits & crtp::supervisor_bits::kHlControlActive);

    // Go-to for everyone (mask 0): the grounded vehicle refuses, the flying one moves.
    rig.broadcast(goTo2(0, true, Vec3(0.5f, -0.25f, 0.3f), 2.0f));
    rig.run(0.01);
    const auto refused = rig.replies(1, crtp::Port::SetpointHl);
    ASSERT_FALSE(refused.empty());
    EXPECT_NE(crtp::decodeHlReply(refused.back())->result, 0);
    double max_speed = 0.0;
    rig.each_tick = [&](double) {
        rig.engine.withVehicle(0, [&](SimVehicle& v) {
            max_speed = std::max(max_speed, v.world().truth().velocity_v_m_s.norm());
        });
    };
    rig.run(3.0);
    s0 = rig.engine.snapshot(0);
    const Vec3d goal(start0.x() + 0.5, start0.y() - 0.25, 0.8);
    EXPECT_LT((s0.position_m - goal).norm(), 0.05) << s0.position_m.transpose();
    // The 7th-order segment peaks at 35/16 · d / T ≈ 0.71 m/s; the vehicle follows it.
    EXPECT_LT(max_speed, 0.9);
    EXPECT_GT(max_speed, 0.5);

    // Land group 1; then it rests within 5 cm of where it was told to be.
    double min_vz = 0.0;
    rig.each_tick = [&](double) {
        rig.engine.withVehicle(0, [&](SimVehicle& v) {
            min_vz = std::min(min_vz, v.world().truth().velocity_v_m_s.z());
        });
    };
    rig.broadcast(land2(0x01, 0.0f, 2.0f));
    const double landed = rig.until(
        [&] {
            const SimVehicleSnapshot s = rig.engine.snapshot(0);
            return s.state == FlightState::Landed && !s.motors_on;
        },
        8.0);
    ASSERT_GT(landed, 0.0);
    s0 = rig.engine.snapshot(0);
    EXPECT_LT(std::hypot(s0.position_m.x() - goal.x(), s0.position_m.y() - goal.y()), 0.05);
    EXPECT_TRUE(s0.in_contact);
    EXPECT_GT(min_vz, -0.9);  // a controlled descent, not a drop
    EXPECT_EQ(rig.engine.snapshot(1).state, FlightState::Idle);
}

TEST(ServeHighLevel, TakeoffWithVelocityAndStop) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.5);
    crtp::HlTakeoffLandVelocity t;
    t.height_m = 0.3f;
    t.height_is_relative = true;
    t.use_current_yaw = true;
    t.velocity_m_s = 0.0f;  // hlCommander.vtoff
    rig.engine.post(0, crtp::encodeHlTakeoffWithVelocity(t));
    rig.run(4.0);
    SimVehicleSnapshot s = rig.engine.snapshot(0);
    const double rest_z = 0.0 + 0.3;  // relative to where it stood (rest height ~ a few mm)
    EXPECT_NEAR(s.position_m.z(), rest_z, 0.06);
    // STOP: motors off at once (a Crazyflie's stop), but not a lock: it can fly again.
    rig.engine.post(0, crtp::encodeHlStop({0}));
    rig.run(0.05);
    s = rig.engine.snapshot(0);
    EXPECT_FALSE(s.motors_on);
    EXPECT_FALSE(s.supervisor_bits & crtp::supervisor_bits::kIsLocked);
    EXPECT_TRUE(s.supervisor_bits & crtp::supervisor_bits::kHlControlDisabled);
    rig.run(2.0);
    rig.engine.post(0, crtp::encodeHlTakeoff2({0, 0.4f, 0.0f, true, 2.0f}));
    rig.run(3.5);
    s = rig.engine.snapshot(0);
    EXPECT_EQ(s.state, FlightState::Flying);
    EXPECT_NEAR(s.position_m.z(), 0.4, 0.06);
}

}  // namespace
}  // namespace ns::sim
