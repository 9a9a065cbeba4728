#include "core/flight/state_machine.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ns {
namespace {

constexpr float kDt = 0.01f;

// Runs the state machine with a vehicle that follows its setpoint exactly (enough to exercise the
// logic), and collects the events.
struct Harness {
    FlightStateMachine sm;
    FlightInputs in;
    std::vector<FlightEvent> events;

    Harness() { in.position_m = Vec3(1.0f, -2.0f, 0.0f); }

    void step(int n = 1, bool follow = true) {
        for (int i = 0; i < n; ++i) {
            const Setpoint& sp = sm.step(kDt, in);
            if (follow && sm.motorsEnabled()) {
                in.position_m = sp.position_m;
            }
            FlightEvent e;
            while (sm.popEvent(e)) {
                events.push_back(e);
            }
            in.collision = CollisionEvent{};
        }
    }
    void stepSeconds(float s, bool follow = true) {
        step(static_cast<int>(s / kDt + 0.5f), follow);
    }
    int count(FlightEventType t) const {
        int n = 0;
        for (const auto& e : events) {
            n += e.type == t ? 1 : 0;
        }
        return n;
    }
    void takeoffAndFly() {
        EXPECT_TRUE(sm.command(FlightCommand::Takeoff));
        stepSeconds(2.0f);
        ASSERT_EQ(sm.state(), FlightState::Flying);
    }
    void bump(const Vec3& dir) {
        in.collision.detected = true;
        in.collision.direction = dir.normalized();
        in.collision.magnitude_N = 0.03f;
        step();
    }
};

TEST(FlightStateMachine, IdleHoldsMotorsOffAndTracksThePosition) {
    Harness h;
    h.step(10);
    EXPECT_EQ(h.sm.state(), FlightState::Idle);
    EXPECT_FALSE(h.sm.motorsEnabled());
    EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(h.in.position_m));
    EXPECT_FALSE(h.sm.command(FlightCommand::Land));
    h.in.landing_detected = true;  // sitting on the ground: f̂_e points up
    h.bump(Vec3::UnitX());
    EXPECT_EQ(h.sm.state(), FlightState::Idle);
    EXPECT_TRUE(h.events.empty());
}

TEST(FlightStateMachine, TakeoffRampsFromWhereItWasCommanded) {
    Harness h;
    h.in.yaw_rad = 0.7f;
    ASSERT_TRUE(h.sm.command(FlightCommand::Takeoff));
    EXPECT_FALSE(h.sm.motorsEnabled());  // takes effect at the next step
    h.step();
    EXPECT_EQ(h.sm.state(), FlightState::TakingOff);
    EXPECT_TRUE(h.sm.motorsEnabled());
    ASSERT_EQ(h.count(FlightEventType::TakeoffStarted), 1);
    EXPECT_TRUE(h.sm.takeoffOrigin().isApprox(Vec3(1.0f, -2.0f, 0.0f)));

    const float speed = h.sm.config.takeoff_speed_m_s;
    h.stepSeconds(0.5f);
    const Setpoint sp = h.sm.setpoint();
    EXPECT_NEAR(sp.position_m.z(), speed * 0.51f, 1e-3f);
    EXPECT_NEAR(sp.velocity_m_s.z(), speed, 1e-6f);
    EXPECT_FLOAT_EQ(sp.position_m.x(), 1.0f);
    EXPECT_FLOAT_EQ(sp.position_m.y(), -2.0f);
    EXPECT_FLOAT_EQ(sp.yaw_rad, 0.7f);
    EXPECT_FALSE(h.sm.command(FlightCommand::Takeoff));
}

TEST(FlightStateMachine, TakingOffBecomesFlyingAtTakeoffHeight) {
    Harness h;
    h.in.position_m.z() = 0.5f;  // on a box
    h.sm.command(FlightCommand::Takeoff);
    const float t_expected = h.sm.config.takeoff_height_m / h.sm.config.takeoff_speed_m_s;
    float t_flying = -1.0f;
    for (int k = 0; k < 300 && t_flying < 0.0f; ++k) {
        h.step();
        if (h.sm.state() == FlightState::Flying) {
            t_flying = h.sm.time_s();
        }
    }
    EXPECT_NEAR(t_flying, t_expected + kDt, 2.0f * kDt);
    EXPECT_NEAR(h.sm.setpoint().position_m.z(), 0.5f + 0.6f, 1e-5f);
    EXPECT_EQ(h.count(FlightEventType::TakeoffComplete), 1);
    EXPECT_FLOAT_EQ(h.sm.setpoint().velocity_m_s.z(), 0.0f);
}

TEST(FlightStateMachine, FlyingHoldsUntilAFreshSetpointThenFollowsIt) {
    Harness h;
    Setpoint stale;
    stale.position_m = Vec3(5.0f, 5.0f, 0.0f);
    h.sm.setSetpoint(stale);  // streamed before take-off: must not be flown to
    h.takeoffAndFly();
    h.step(10);
    EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(Vec3(1.0f, -2.0f, 0.6f)));

    Setpoint sp;
    sp.position_m = Vec3(0.5f, 0.2f, 1.0f);
    sp.velocity_m_s = Vec3(0.1f, 0.0f, 0.0f);
    sp.accel_m_s2 = Vec3(0.0f, 0.2f, 0.0f);
    sp.yaw_rad = 0.3f;
    sp.yaw_rate_rad_s = 0.1f;
    h.sm.setSetpoint(sp);
    h.step();
    const Setpoint& out = h.sm.setpoint();
    EXPECT_TRUE(out.position_m.isApprox(sp.position_m));
    EXPECT_TRUE(out.velocity_m_s.isApprox(sp.velocity_m_s));
    EXPECT_TRUE(out.accel_m_s2.isApprox(sp.accel_m_s2));
    EXPECT_FLOAT_EQ(out.yaw_rad, 0.3f);
    EXPECT_FLOAT_EQ(out.yaw_rate_rad_s, 0.1f);
}

TEST(FlightStateMachine, CollisionAddsOffsetAlongDirectionForThreeSeconds) {
    Harness h;
    h.takeoffAndFly();
    const Vec3 hover = h.sm.setpoint().position_m;
    const Vec3 dir = Vec3(-1.0f, 1.0f, 0.0f).normalized();
    h.bump(dir);
    ASSERT_EQ(h.sm.state(), FlightState::CollisionReaction);
    EXPECT_TRUE(h.sm.motorsEnabled());
    EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(hover + 0.2f * dir, 1e-5f));
    ASSERT_EQ(h.count(FlightEventType::CollisionDetected), 1);
    EXPECT_TRUE(h.events.back().direction.isApprox(dir));
    EXPECT_FLOAT_EQ(h.events.back().value, 0.03f);

    h.stepSeconds(2.9f);
    EXPECT_EQ(h.sm.state(), FlightState::CollisionReaction);
    h.stepSeconds(0.2f);
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    EXPECT_EQ(h.count(FlightEventType::CollisionReactionEnded), 1);
    EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(hover, 1e-5f));
    EXPECT_TRUE(h.sm.collisionOffset().isZero());
}

TEST(FlightStateMachine, SecondBumpRestartsTheReaction) {
    Harness h;
    h.takeoffAndFly();
    const Vec3 hover = h.sm.setpoint().position_m;
    h.bump(Vec3::UnitX());
    h.stepSeconds(2.0f);
    h.bump(Vec3::UnitY());
    EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(hover + Vec3(0.0f, 0.2f, 0.0f), 1e-5f));
    h.stepSeconds(2.0f);  // 4 s after the first bump, 2 s after the second
    EXPECT_EQ(h.sm.state(), FlightState::CollisionReaction);
    h.stepSeconds(1.1f);
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    EXPECT_EQ(h.count(FlightEventType::CollisionDetected), 2);
}

TEST(FlightStateMachine, DownwardBumpNearTheFloorKeepsMinimumHeight) {
    Harness h;
    h.sm.config.takeoff_height_m = 0.15f;
    h.takeoffAndFly();
    h.bump(-Vec3::UnitZ());
    EXPECT_NEAR(h.sm.setpoint().position_m.z(), 0.1f, 1e-5f);
}

TEST(FlightStateMachine, CollisionsIgnoredOutsideFlightAndDuringGrace) {
    Harness h;
    h.sm.command(FlightCommand::Takeoff);
    h.step();
    h.bump(Vec3::UnitZ());  // lift-off transient
    EXPECT_EQ(h.sm.state(), FlightState::TakingOff);
    h.stepSeconds(1.25f);
    ASSERT_EQ(h.sm.state(), FlightState::Flying);
    h.bump(Vec3::UnitZ());  // within collision_grace_s of becoming airborne
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    h.stepSeconds(0.5f);
    h.sm.command(FlightCommand::Land);
    h.step();
    h.bump(Vec3::UnitX());  // touch-down transient
    EXPECT_EQ(h.sm.state(), FlightState::Landing);
    EXPECT_EQ(h.count(FlightEventType::CollisionDetected), 0);
}

TEST(FlightStateMachine, LandDescendsFromTheCurrentSetpoint) {
    Harness h;
    h.takeoffAndFly();
    Setpoint sp;
    sp.position_m = Vec3(0.3f, 0.4f, 1.0f);
    sp.yaw_rad = -0.5f;
    h.sm.setSetpoint(sp);
    h.step();
    ASSERT_TRUE(h.sm.command(FlightCommand::Land));
    h.step();
    ASSERT_EQ(h.sm.state(), FlightState::Landing);
    EXPECT_EQ(h.count(FlightEventType::LandingStarted), 1);
    h.stepSeconds(1.0f);
    const float v = h.sm.config.land_speed_m_s;
    EXPECT_NEAR(h.sm.setpoint().position_m.z(), 1.0f - v * 1.01f, 1e-3f);
    EXPECT_FLOAT_EQ(h.sm.setpoint().position_m.x(), 0.3f);
    EXPECT_FLOAT_EQ(h.sm.setpoint().position_m.y(), 0.4f);
    EXPECT_FLOAT_EQ(h.sm.setpoint().velocity_m_s.z(), -v);
    EXPECT_FLOAT_EQ(h.sm.setpoint().yaw_rad, -0.5f);
    EXPECT_TRUE(h.sm.motorsEnabled());
    sp.position_m.z() = 2.0f;  // the ground station no longer drives the setpoint
    h.sm.setSetpoint(sp);
    h.step();
    EXPECT_LT(h.sm.setpoint().position_m.z(), 1.0f);
}

TEST(FlightStateMachine, LandingDetectedStopsTheMotors) {
    Harness h;
    h.takeoffAndFly();
    h.sm.command(FlightCommand::Land);
    h.stepSeconds(1.0f);
    h.in.landing_detected = true;
    h.step();
    EXPECT_EQ(h.sm.state(), FlightState::Landed);
    EXPECT_FALSE(h.sm.motorsEnabled());
    ASSERT_EQ(h.count(FlightEventType::LandingDetected), 1);
    EXPECT_EQ(h.events.back().state, FlightState::Landed);
    h.stepSeconds(1.0f);
    EXPECT_EQ(h.sm.state(), FlightState::Landed);  // stays
}

TEST(FlightStateMachine, NoFalseLandingAtTakeoff) {
    // The vehicle sits on the ground with f̂_e pointing up and the detector firing throughout
    // take-off (the observer needs time to forget the ground force).
    Harness h;
    h.in.landing_detected = true;
    h.sm.command(FlightCommand::Takeoff);
    h.stepSeconds(1.0f);
    EXPECT_EQ(h.sm.state(), FlightState::TakingOff);
    h.stepSeconds(0.4f);
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    h.in.landing_detected = false;
    h.stepSeconds(2.0f);
    EXPECT_EQ(h.count(FlightEventType::LandingDetected), 0);
}

TEST(FlightStateMachine, LandRightAfterTakeoffWaitsForTheGrace) {
    Harness h;
    h.in.landing_detected = true;
    h.sm.command(FlightCommand::Takeoff);
    h.stepSeconds(0.2f);
    h.sm.command(FlightCommand::Land);
    h.stepSeconds(0.5f);
    EXPECT_EQ(h.sm.state(), FlightState::Landing);  // 0.7 s < landing_grace_s
    h.stepSeconds(0.4f);
    EXPECT_EQ(h.sm.state(), FlightState::Landed);
}

TEST(FlightStateMachine, LandingInFlightNeedsHoldAndSupport) {
    Harness h;
    h.takeoffAndFly();
    h.stepSeconds(1.0f);  // past the in-flight grace
    // A 0.2 s blip (an upward push) is not a landing.
    h.in.landing_detected = true;
    h.stepSeconds(0.2f);
    h.in.landing_detected = false;
    h.step();
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    // Detected while sagging below the setpoint: a thrust error, not a support.
    h.in.landing_detected = true;
    h.in.position_m.z() = h.sm.setpoint().position_m.z() - 0.1f;
    h.stepSeconds(1.0f, false);
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    // Set down on something (held at or above the setpoint) for long enough: landed.
    h.in.position_m.z() = h.sm.setpoint().position_m.z() + 0.05f;
    h.stepSeconds(0.25f, false);
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    h.stepSeconds(0.1f, false);
    EXPECT_EQ(h.sm.state(), FlightState::Landed);
    EXPECT_FALSE(h.sm.motorsEnabled());
}

TEST(FlightStateMachine, LandingInFlightCanBeDisabled) {
    Harness h;
    h.sm.config.landing_in_flight = false;
    h.takeoffAndFly();
    h.stepSeconds(1.0f);
    h.in.landing_detected = true;
    h.stepSeconds(2.0f);
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
}

TEST(FlightStateMachine, LandingTimesOutAtTheFloor) {
    Harness h;
    h.sm.config.land_timeout_s = 1.0f;
    h.takeoffAndFly();
    h.sm.command(FlightCommand::Land);
    // 0.6 m + 0.3 m below zero at 0.4 m/s = 2.25 s to the floor, then the timeout.
    h.stepSeconds(3.0f);
    EXPECT_EQ(h.sm.state(), FlightState::Landing);
    EXPECT_FLOAT_EQ(h.sm.setpoint().position_m.z(), h.sm.config.land_floor_z_m);
    EXPECT_FLOAT_EQ(h.sm.setpoint().velocity_m_s.z(), 0.0f);
    h.stepSeconds(0.4f);
    EXPECT_EQ(h.sm.state(), FlightState::Landed);
    EXPECT_EQ(h.count(FlightEventType::LandingTimeout), 1);
}

TEST(FlightStateMachine, LandDuringTakeoffDescendsFromTheRamp) {
    Harness h;
    h.sm.command(FlightCommand::Takeoff);
    h.stepSeconds(0.6f);
    const float z = h.sm.setpoint().position_m.z();
    ASSERT_TRUE(h.sm.command(FlightCommand::Land));
    h.step();
    EXPECT_EQ(h.sm.state(), FlightState::Landing);
    EXPECT_LT(h.sm.setpoint().position_m.z(), z);
    EXPECT_GT(h.sm.setpoint().position_m.z(), z - 0.01f);
}

TEST(FlightStateMachine, LandDuringCollisionReaction) {
    Harness h;
    h.takeoffAndFly();
    h.bump(Vec3::UnitX());
    const Vec3 p = h.sm.setpoint().position_m;
    h.sm.command(FlightCommand::Land);
    h.step();
    EXPECT_EQ(h.sm.state(), FlightState::Landing);
    EXPECT_NEAR(h.sm.setpoint().position_m.x(), p.x(), 1e-6f);  // no jump back
}

TEST(FlightStateMachine, EmergencyFromEveryStateStopsMotorsUntilReset) {
    const FlightState targets[] = {FlightState::Idle,    FlightState::TakingOff,
                                   FlightState::Flying,  FlightState::CollisionReaction,
                                   FlightState::Landing, FlightState::Landed};
    for (FlightState target : targets) {
        Harness h;
        if (target != FlightState::Idle) {
            h.sm.command(FlightCommand::Takeoff);
            h.step(target == FlightState::TakingOff ? 5 : 200);
        }
        if (target == FlightState::CollisionReaction) {
            h.stepSeconds(1.0f);
            h.bump(Vec3::UnitY());
        }
        if (target == FlightState::Landing || target == FlightState::Landed) {
            h.sm.command(FlightCommand::Land);
            h.step(20);
        }
        if (target == FlightState::Landed) {
            h.in.landing_detected = true;
            h.step();
            h.in.landing_detected = false;
        }
        ASSERT_EQ(h.sm.state(), target) << flightStateName(target);
        ASSERT_TRUE(h.sm.command(FlightCommand::EmergencyStop));
        EXPECT_EQ(h.sm.state(), FlightState::Emergency);  // at once, not at the next step
        EXPECT_FALSE(h.sm.motorsEnabled());
        EXPECT_FALSE(h.sm.command(FlightCommand::Takeoff));
        EXPECT_FALSE(h.sm.command(FlightCommand::Land));
        h.bump(Vec3::UnitX());
        h.stepSeconds(5.0f);
        EXPECT_EQ(h.sm.state(), FlightState::Emergency);
        EXPECT_EQ(h.count(FlightEventType::EmergencyStop), 1);
        ASSERT_TRUE(h.sm.command(FlightCommand::Reset));
        h.step();
        EXPECT_EQ(h.sm.state(), FlightState::Idle);
        EXPECT_EQ(h.count(FlightEventType::Reset), 1);
    }
}

TEST(FlightStateMachine, EmergencyOverridesAPendingTakeoff) {
    Harness h;
    h.sm.command(FlightCommand::Takeoff);
    h.sm.command(FlightCommand::EmergencyStop);
    h.step(10);
    EXPECT_EQ(h.sm.state(), FlightState::Emergency);
}

TEST(FlightStateMachine, TakeoffAgainAfterLanding) {
    Harness h;
    h.takeoffAndFly();
    Setpoint sp;
    sp.position_m = Vec3(3.0f, 3.0f, 0.6f);
    h.sm.setSetpoint(sp);
    h.stepSeconds(0.5f);
    h.sm.command(FlightCommand::Land);
    h.stepSeconds(1.0f);
    h.in.landing_detected = true;
    h.step();
    ASSERT_EQ(h.sm.state(), FlightState::Landed);
    h.in.landing_detected = true;  // still on the ground
    h.in.position_m = Vec3(3.0f, 3.0f, 0.0f);
    ASSERT_TRUE(h.sm.command(FlightCommand::Takeoff));
    h.step();
    EXPECT_EQ(h.sm.state(), FlightState::TakingOff);
    EXPECT_TRUE(h.sm.takeoffOrigin().isApprox(Vec3(3.0f, 3.0f, 0.0f)));
    h.stepSeconds(1.5f);
    EXPECT_EQ(h.sm.state(), FlightState::Flying);
    // The old ground-station setpoint predates this take-off: hover over the new origin.
    EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(Vec3(3.0f, 3.0f, 0.6f)));
}

TEST(FlightStateMachine, SetpointTimeoutHoversOrLands) {
    for (SetpointTimeoutAction action :
         {SetpointTimeoutAction::Hover, SetpointTimeoutAction::Land}) {
        Harness h;
        h.sm.config.setpoint_timeout_s = 0.5f;
        h.sm.config.setpoint_timeout_action = action;
        h.takeoffAndFly();
        Setpoint sp;
        sp.position_m = Vec3(0.0f, 0.0f, 1.0f);
        sp.velocity_m_s = Vec3(1.0f, 0.0f, 0.0f);
        h.sm.setSetpoint(sp);
        h.stepSeconds(0.4f);
        EXPECT_EQ(h.count(FlightEventType::SetpointTimeout), 0);
        h.stepSeconds(0.2f);
        EXPECT_EQ(h.count(FlightEventType::SetpointTimeout), 1);
        if (action == SetpointTimeoutAction::Hover) {
            EXPECT_EQ(h.sm.state(), FlightState::Flying);
            EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(sp.position_m));
            EXPECT_TRUE(h.sm.setpoint().velocity_m_s.isZero());  // no stale feed-forward
            h.sm.setSetpoint(sp);                                // the link comes back
            h.step();
            EXPECT_TRUE(h.sm.setpoint().velocity_m_s.isApprox(sp.velocity_m_s));
        } else {
            EXPECT_EQ(h.sm.state(), FlightState::Landing);
        }
    }
}

TEST(FlightStateMachine, SetpointTimeoutDisabledByDefault) {
    Harness h;
    h.takeoffAndFly();
    Setpoint sp;
    sp.position_m = Vec3(0.0f, 0.0f, 1.0f);
    h.sm.setSetpoint(sp);
    h.stepSeconds(10.0f);
    EXPECT_EQ(h.count(FlightEventType::SetpointTimeout), 0);
    EXPECT_TRUE(h.sm.setpoint().position_m.isApprox(sp.position_m));
}

TEST(FlightStateMachine, EventQueueKeepsTheNewest) {
    FlightStateMachine sm;
    for (int i = 0; i < FlightStateMachine::kEventCapacity + 3; ++i) {
        sm.command(FlightCommand::EmergencyStop);
    }
    EXPECT_EQ(sm.pendingEvents(), FlightStateMachine::kEventCapacity);
    EXPECT_EQ(sm.droppedEvents(), 3);
    FlightEvent e;
    int n = 0;
    while (sm.popEvent(e)) {
        EXPECT_EQ(e.type, FlightEventType::EmergencyStop);
        ++n;
    }
    EXPECT_EQ(n, FlightStateMachine::kEventCapacity);
}

TEST(FlightStateMachine, NamesForLogs) {
    EXPECT_STREQ(flightStateName(FlightState::CollisionReaction), "CollisionReaction");
    EXPECT_STREQ(flightEventName(FlightEventType::LandingDetected), "LANDING_DETECTED");
    EXPECT_STREQ(flightEventName(FlightEventType::CollisionDetected), "COLLISION_DETECTED");
}

}  // namespace
}  // namespace ns
