// Vehicle-side safety at packet level (the no-self-take-off rule and the hostile-input checks,
// docs/security.md): the take-off rule (no motors without an explicit take-off), the high-level
// take-off profile, the flight volume and its refusals, the pose plausibility gate, and parameters
// that refuse unsafe writes in flight. Each case below failed on the firmware before these rules
// (noted per test). Closed-loop versions of the take-off cases fly in
// tests/sim/serve_ground_safety_test.cpp.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "crtp_test_fixture.hpp"
#include "safety_property.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;
using test::groundPose;
using test::hlResult;

crtp::Packet takeoff(float h, float d) {
    crtp::HlTakeoffLand2 t;
    t.height_m = h;
    t.duration_s = d;
    t.use_current_yaw = true;
    return crtp::encodeHlTakeoff2(t);
}

crtp::Packet land(float h, float d) {
    crtp::HlTakeoffLand2 t;
    t.height_m = h;
    t.duration_s = d;
    t.use_current_yaw = true;
    return crtp::encodeHlLand2(t);
}

crtp::Packet goTo(bool relative, const Vec3& p, float d) {
    crtp::HlGoTo g;
    g.relative = relative;
    g.x_m = p.x();
    g.y_m = p.y();
    g.z_m = p.z();
    g.duration_s = d;
    return crtp::encodeHlGoTo2(g);
}

crtp::Packet zeroRpyt() {
    return crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 0});  // what cflib's close_link() sends
}

bool grounded(FlightState s) {
    return s == FlightState::Idle || s == FlightState::Landed || s == FlightState::Emergency;
}

bool motorsOff(const Vehicle& v) {
    for (float m : v.motorCommands()) {
        if (m != 0.0f) {
            return false;
        }
    }
    return true;
}

std::string consoleText(RouterFixture& f) {
    std::string text;
    for (const crtp::Packet& p : f.take(crtp::Port::Console)) {
        text.append(reinterpret_cast<const char*>(p.data.data()), p.size);
    }
    return text;
}

// Ticks until the vehicle is down again (or the time runs out).
void tickUntilGrounded(RouterFixture& f, int max_ms) {
    for (int i = 0; i < max_ms && !grounded(f.vehicle.state()); ++i) {
        f.tickWithPose(1, groundPose());
    }
}

// One high-level flight: take off, hover, land; returns once the vehicle is down.
void hlFlight(RouterFixture& f) {
    ASSERT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), 0);
    f.tickWithPose(3000, groundPose());
    ASSERT_FALSE(grounded(f.vehicle.state()));
    ASSERT_EQ(hlResult(f, land(0.0f, 2.0f)), 0);
    tickUntilGrounded(f, 12000);
    ASSERT_TRUE(grounded(f.vehicle.state()));
}

// --- the take-off rule -------------------------------------------------------------------------

// Old firmware: the attitude reference of an earlier session (cflib's close_link RPYT) survived
// the high-level flight, was re-seeded in the air at the end of the take-off climb, and the next
// single zero RPYT on the ground found it above ground + 0.1 m: auto-take-off.
TEST(ServicesSafety, OneZeroRpytAfterALandingNeverStartsTheMotors) {
    for (int delay_ms : {100, 1000, 4500, 6000, 8000, 30000}) {
        RouterFixture f;
        f.tickWithPose(300, groundPose());
        // A first session that ended with close_link, as a cflib script does.
        hlFlight(f);
        f.send(zeroRpyt());
        f.tickWithPose(1000, groundPose());
        // The second session hands the priority back to the high-level commander (as a client
        // must after low-level setpoints, stock latch), flies, lands, then the zero RPYT after
        // `delay_ms`.
        f.send(crtp::encodeNotifySetpointStop());
        hlFlight(f);
        f.tickWithPose(delay_ms, groundPose());
        f.send(zeroRpyt());
        for (int i = 0; i < 4000; ++i) {
            f.tickWithPose(1, groundPose());
            ASSERT_TRUE(grounded(f.vehicle.state())) << "delay " << delay_ms << " ms, tick " << i;
            ASSERT_TRUE(motorsOff(f.vehicle)) << "delay " << delay_ms << " ms";
        }
    }
}

// Old firmware: the first position setpoint above ground + 0.1 m started the take-off.
TEST(ServicesSafety, StaleSetpointBurstAfterAReconnectStaysDown) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    hlFlight(f);
    f.tickWithPose(2000, groundPose());
    // The link's backlog: 20 old position setpoints at once, then 20 more within 20 ms.
    for (int i = 0; i < 20; ++i) {
        f.send(crtp::encodePositionSetpoint({0.0f, 0.0f, 0.5f, 0.0f}));
    }
    for (int i = 0; i < 20; ++i) {
        f.send(crtp::encodePositionSetpoint({0.0f, 0.0f, 0.5f, 0.0f}));
        f.tickWithPose(1, groundPose());
    }
    for (int i = 0; i < 3000; ++i) {
        f.tickWithPose(1, groundPose());
        ASSERT_TRUE(grounded(f.vehicle.state())) << i;
        ASSERT_TRUE(motorsOff(f.vehicle));
    }
}

TEST(ServicesSafety, GenuineStreamsStillTakeOff) {
    const crtp::Packet streams[] = {
        crtp::encodePositionSetpoint({0.0f, 0.0f, 0.5f, 0.0f}),
        crtp::encodeHover({0.0f, 0.0f, 0.0f, 0.4f}),
        crtp::encodeZDistance({0.0f, 0.0f, 0.0f, 0.4f}),
        crtp::encodeVelocityWorld({0.0f, 0.0f, 0.3f, 0.0f}),
    };
    for (const crtp::Packet& p : streams) {
        RouterFixture f;
        f.tickWithPose(300, groundPose());
        hlFlight(f);  // also after a landing
        f.stream(p, 150, groundPose(), 10);
        EXPECT_TRUE(grounded(f.vehicle.state())) << "150 ms is not yet a stream";
        f.stream(p, 100, groundPose(), 10);
        EXPECT_EQ(f.vehicle.state(), FlightState::TakingOff);
    }
}

TEST(ServicesSafety, ThrustBelowHoverNeverStartsTheMotors) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    const FlightParams& fp = f.vehicle.params();
    const float hover = fp.vehicle.mass_kg * kGravity_m_s2 / (4.0f * fp.allocation.motor_max_N);
    const auto below = static_cast<std::uint16_t>(0.95f * hover * 65535.0f);
    f.send(zeroRpyt());  // unlock the thrust
    f.stream(crtp::encodeRpyt({0.0f, 0.0f, 0.0f, below}), 3000, groundPose(), 10);
    EXPECT_TRUE(grounded(f.vehicle.state()));
    EXPECT_TRUE(motorsOff(f.vehicle));
}

// --- high-level take-off ----------------------------------------------------------------------

// Old firmware: the onboard climb went to fsm.tkoffH (0.6 m) first — takeoff(0.3, 2) asked the
// vehicle for 0.6 m and came back down.
TEST(ServicesSafety, HighLevelTakeoffClimbsToTheHeightInTheDurationWithoutDetour) {
    for (const auto& [h, T] : {std::pair{0.3f, 2.0f}, std::pair{1.0f, 2.0f}}) {
        RouterFixture f;
        f.tickWithPose(300, groundPose());
        ASSERT_EQ(hlResult(f, takeoff(h, T)), 0);
        float peak = 0.0f;
        float at_T = 0.0f;
        const int T_ms = static_cast<int>(T * 1000.0f);
        for (int i = 0; i < T_ms + 1500; ++i) {
            f.tickWithPose(1, groundPose());
            peak = std::fmax(peak, f.vehicle.telemetry().sp_z);
            if (i == T_ms + 20) {
                at_T = f.vehicle.telemetry().sp_z;
            }
        }
        EXPECT_LE(peak, h + 0.005f) << h;
        EXPECT_NEAR(at_T, h, 0.005f) << h;
        EXPECT_EQ(f.vehicle.state(), FlightState::Flying);
        EXPECT_EQ(f.router.commander().hlState(), HlState::Hovering);
    }
}

TEST(ServicesSafety, RefusedTakeoffSaysWhyOnTheConsole) {
    RouterFixture f;
    f.tick(300);
    f.take(crtp::Port::Console);
    EXPECT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), Commander::kErrBusy);
    f.tick(5);
    EXPECT_NE(consoleText(f).find("SUP: take-off refused: no pose"), std::string::npos);
    f.tickWithPose(300, groundPose());
    f.router.supervisor().emergencyStop(StopReason::Command);
    f.tick(5);
    f.take(crtp::Port::Console);
    EXPECT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), Commander::kErrBusy);
    f.tick(5);
    EXPECT_NE(consoleText(f).find("SUP: take-off refused: locked"), std::string::npos);
}

// --- the flight volume --------------------------------------------------------------------------

TEST(ServicesSafety, TheFlightVolumeIsOnTheBootConsole) {
    RouterFixture f;
    f.tick(5);
    EXPECT_NE(
        consoleText(f).find("SAFE: volume x -10.0..10.0 y -10.0..10.0 z -0.5..3.0 m, max 3.0 m/s"),
        std::string::npos);
}

// Old firmware: answered 0 and climbed.
TEST(ServicesSafety, GoalsOutsideTheVolumeAreRefusedWithEinval) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    EXPECT_EQ(hlResult(f, takeoff(1e6f, 2.0f)), Commander::kErrInval);
    EXPECT_EQ(hlResult(f, takeoff(1.0f, 0.05f)), Commander::kErrInval);  // 22 m/s
    EXPECT_TRUE(grounded(f.vehicle.state()));
    ASSERT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), 0);
    f.tickWithPose(2500, groundPose());
    f.take(crtp::Port::Console);
    EXPECT_EQ(hlResult(f, goTo(false, Vec3(0.0f, 0.0f, 1e6f), 2.0f)), Commander::kErrInval);
    EXPECT_EQ(hlResult(f, goTo(true, Vec3(0.0f, 0.0f, 2.9f), 3.0f)), Commander::kErrInval);
    EXPECT_EQ(hlResult(f, goTo(false, Vec3(11.0f, 0.0f, 1.0f), 10.0f)), Commander::kErrInval);
    EXPECT_EQ(hlResult(f, goTo(false, Vec3(3.0f, 0.0f, 1.0f), 0.5f)), Commander::kErrInval);
    f.tick(5);
    const std::string text = consoleText(f);
    EXPECT_NE(text.find("CMD: go-to refused: outside the flight volume (z"), std::string::npos)
        << text;
    EXPECT_EQ(hlResult(f, goTo(false, Vec3(0.5f, 0.0f, 1.0f), 2.0f)), 0);
}

// Old firmware: the vehicle took z = 1e6 as its setpoint (and climbed to 38 m).
TEST(ServicesSafety, SetpointsOutsideTheVolumeAreRefusedNotClamped) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    ASSERT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), 0);
    f.tickWithPose(2500, groundPose());
    f.take(crtp::Port::Console);
    const std::uint32_t before = f.router.commander().refusedSetpoints();
    for (int i = 0; i < 300; ++i) {
        f.send(crtp::encodePositionSetpoint({0.0f, 0.0f, 1e6f, 0.0f}));
        f.tickWithPose(10, groundPose());
        ASSERT_LT(f.vehicle.telemetry().sp_z, 3.0f);
    }
    EXPECT_EQ(f.router.commander().refusedSetpoints(), before + 300);
    EXPECT_NE(consoleText(f).find("CMD: setpoint refused: outside the flight volume"),
              std::string::npos);
    // Nothing it would obey came: the high-level commander still flies it, at its height.
    EXPECT_EQ(f.router.commander().source(), CommandSource::HighLevel);
    EXPECT_NEAR(f.vehicle.telemetry().sp_z, 0.5f, 0.01f);
}

// --- the pose gate ----------------------------------------------------------------------------

void sendExtPosition(RouterFixture& f, float x, float y, float z) {
    f.send(crtp::encodeExtPosition({x, y, z}));
}

// Old firmware: stateEstimate latched at NaN for good, can-fly stayed on and a take-off was
// accepted.
TEST(ServicesSafety, HugePoseBurstIsRefusedAndGoodPosesKeepTheEstimate) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    for (int i = 0; i < 25; ++i) {
        const float big = 1e37f * static_cast<float>(1 + i);
        sendExtPosition(f, big, -big, big);
        f.tickWithPose(1, groundPose());
    }
    for (int i = 0; i < 100; ++i) {
        f.tickWithPose(1, groundPose());
        const Vec3 p = f.vehicle.positionEstimate();
        ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
    }
    EXPECT_NEAR(f.vehicle.positionEstimate().z(), 0.02f, 0.01f);
    EXPECT_GE(f.vehicle.rejectedPoses(), 25u);
    EXPECT_TRUE(f.router.supervisor().canFly());
}

TEST(ServicesSafety, OnlyImplausiblePosesClearCanFlyAndRefuseTakeoff) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    ASSERT_TRUE(f.router.supervisor().canFly());
    for (int i = 0; i < 500; ++i) {
        if (i % 10 == 0) {
            sendExtPosition(f, 1e30f, 0.0f, 1e30f);
        }
        f.tick();
    }
    EXPECT_FALSE(f.router.supervisor().canFly());
    f.take(crtp::Port::Console);
    EXPECT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), Commander::kErrBusy);
    f.tick(5);
    EXPECT_NE(consoleText(f).find("take-off refused: poses implausible"), std::string::npos);
    // Good poses again: the estimator recovers.
    f.tickWithPose(300, groundPose());
    EXPECT_TRUE(f.router.supervisor().canFly());
}

TEST(ServicesSafety, ImplausiblePosesInFlightEnterThePoseFailsafe) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    ASSERT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), 0);
    f.tickWithPose(2500, groundPose());
    ASSERT_FALSE(f.vehicle.failsafeActive());
    // A pose 4 m away, 10 ms after a good one: no vehicle flies that. Then only such poses.
    for (int i = 0; i < 400 && !f.vehicle.failsafeActive(); ++i) {
        if (i % 10 == 0) {
            sendExtPosition(f, 4.0f, 0.0f, 0.5f);
        }
        f.tick();
    }
    EXPECT_TRUE(f.vehicle.failsafeActive());
    const Vec3 p = f.vehicle.positionEstimate();
    EXPECT_LT(std::fabs(p.x()), 0.1f);  // the estimate never believed the jump
}

// --- property: random and adversarial packet sequences ----------------------------------------

TEST(ServicesSafety, PropertyEstimateFiniteInsideTheVolumeAndCanFlyOnlyWhenValid) {
    int airborne = 0, can_fly = 0, cannot_fly = 0;
    std::uint32_t rejected = 0;
    for (std::uint32_t seed = 1; seed <= 12; ++seed) {
        RouterFixture f;
        test::SafetyFuzzer fuzz(seed);
        for (int step = 0; step < 4000; ++step) {
            fuzz.step(f.router);
            f.tick();
            airborne += grounded(f.vehicle.state()) ? 0 : 1;
            (f.router.supervisor().canFly() ? can_fly : cannot_fly) += 1;
            const char* violation = test::safetyViolation(f.router);
            ASSERT_EQ(violation, nullptr)
                << "seed " << seed << " step " << step << ": " << (violation ? violation : "");
        }
        rejected += f.vehicle.rejectedPoses();
    }
    // The sequences reach every side of the property: flight, can-fly on and off, bad poses.
    std::printf("property: %d airborne ticks, can-fly %d / %d, %u poses refused\n", airborne,
                can_fly, cannot_fly, rejected);
    EXPECT_GT(airborne, 1000);
    EXPECT_GT(can_fly, 1000);
    EXPECT_GT(cannot_fly, 1000);
    EXPECT_GT(rejected, 100u);
}

TEST(ServicesSafety, PropertyHoldsWithRandomParameterWritesToo) {
    for (std::uint32_t seed = 101; seed <= 106; ++seed) {
        RouterFixture f;
        test::SafetyFuzzer fuzz(seed, true);
        for (int step = 0; step < 4000; ++step) {
            fuzz.step(f.router);
            f.tick();
            const char* violation = test::safetyViolation(f.router, true);
            ASSERT_EQ(violation, nullptr)
                << "seed " << seed << " step " << step << ": " << (violation ? violation : "");
        }
    }
}

// --- parameters in flight ---------------------------------------------------------------------

int paramId(RouterFixture& f, const char* group, const char* name) {
    return f.router.paramTable().find(group, name);
}

float paramValue(RouterFixture& f, int id) {
    const crtp::ParamValue v = f.router.paramTable().read(static_cast<std::uint16_t>(id));
    const std::uint8_t type = f.router.paramTable().entry(static_cast<std::uint16_t>(id)).type;
    return crtp::paramValueToFloat(type, v).value_or(NAN);
}

void writeParam(RouterFixture& f, int id, float value) {
    const auto uid = static_cast<std::uint16_t>(id);
    const std::uint8_t type = f.router.paramTable().entry(uid).type;
    const auto v = crtp::paramValueFromFloat(type, value);
    ASSERT_TRUE(v);
    f.send(*crtp::encodeParamWrite(uid, *v));
}

// Old firmware: accepted (the limits included 0) and the vehicle flipped.
TEST(ServicesSafety, ZeroAttitudeGainsAreRefusedAndBandsHoldInFlight) {
    RouterFixture f;
    const int kp = paramId(f, "attCtl", "kpX");
    const int kd = paramId(f, "attCtl", "kdX");
    const int mass = paramId(f, "veh", "mass");
    ASSERT_GE(kp, 0);
    const float kp0 = paramValue(f, kp), kd0 = paramValue(f, kd);
    writeParam(f, kp, 0.0f);
    writeParam(f, kd, 0.0f);
    EXPECT_EQ(paramValue(f, kp), kp0);  // on the ground too: below the limit
    EXPECT_EQ(paramValue(f, kd), kd0);
    f.tickWithPose(300, groundPose());
    ASSERT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), 0);
    f.tickWithPose(2500, groundPose());
    f.take(crtp::Port::Console);
    f.take(crtp::Port::Param);
    writeParam(f, kp, 0.4f * kp0);  // outside ×0.5..×2
    const auto replies = f.take(crtp::Port::Param, 2);
    ASSERT_EQ(replies.size(), 1u);  // answered, with the value kept
    const auto echoed = crtp::decodeParamWriteReply(replies[0]);
    ASSERT_TRUE(echoed);
    EXPECT_EQ(crtp::paramValueToFloat(
                  f.router.paramTable().entry(static_cast<std::uint16_t>(kp)).type, echoed->value),
              kp0);
    EXPECT_EQ(paramValue(f, kp), kp0);
    writeParam(f, kp, 1.5f * kp0);  // inside the band
    EXPECT_EQ(paramValue(f, kp), 1.5f * kp0);
    const float m0 = paramValue(f, mass);
    writeParam(f, mass, 0.05f);  // ground only
    EXPECT_EQ(paramValue(f, mass), m0);
    f.tick(5);
    const std::string text = consoleText(f);
    EXPECT_NE(text.find("PARAM: attCtl.kpX refused in flight: band"), std::string::npos) << text;
    EXPECT_NE(text.find("PARAM: veh.mass refused in flight: ground only"), std::string::npos);
}

// Old firmware: random writes to every id changed 25 flight-critical parameters.
TEST(ServicesSafety, RandomWritesInFlightChangeNoFlightCriticalParameter) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    ASSERT_EQ(hlResult(f, takeoff(0.5f, 2.0f)), 0);
    f.tickWithPose(2500, groundPose());
    const FlightParams before = f.vehicle.params();
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> scale(-3.0f, 3.0f);
    const int stop_id = paramId(f, "stabilizer", "stop");
    for (int round = 0; round < 20; ++round) {
        for (std::size_t id = 0; id < paramCount(); ++id) {
            const float v = getParam(before, paramAt(id));
            writeParam(f, static_cast<int>(id), round % 2 ? v * scale(rng) : scale(rng) * 100.0f);
        }
    }
    ASSERT_GE(stop_id, 0);
    for (std::size_t id = 0; id < paramCount(); ++id) {
        const ParamDescriptor& d = paramAt(id);
        const float now = getParam(f.vehicle.params(), d);
        const float was = getParam(before, d);
        const FlightWriteRule rule = flightWriteRule(d);
        if (rule.kind == FlightWrite::GroundOnly) {
            EXPECT_EQ(now, was) << d.group << "." << d.name;
        } else if (rule.kind == FlightWrite::Banded) {
            EXPECT_GE(now, rule.lo * was - 1e-6f) << d.group << "." << d.name;
            EXPECT_LE(now, rule.hi * was + 1e-6f) << d.group << "." << d.name;
        }
    }
    EXPECT_FALSE(grounded(f.vehicle.state()));
}

}  // namespace
}  // namespace ns::fw
