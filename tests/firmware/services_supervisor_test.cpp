// Supervisor (port 9) and the emergency-stop paths: state bits, arming, the latching e-stop from
// port 9, port 6 and stabilizer.stop, and the e-stop keep-alive watchdog's 1000 ms.
#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;
namespace sb = crtp::supervisor_bits;

PoseMeasurement levelPose(float x = 0.0f, float y = 0.0f, float z = 0.02f) {
    PoseMeasurement p;
    p.position_m = Vec3(x, y, z);
    return p;
}

std::uint16_t queryBits(RouterFixture& f) {
    const auto reply =
        f.exchange(crtp::encodeSupervisorQuery(crtp::SupervisorQuery::StateBitfield));
    EXPECT_TRUE(reply);
    const auto d = crtp::decodeSupervisorQueryReply(*reply);
    EXPECT_TRUE(d);
    return d->value;
}

TEST(ServicesSupervisor, BitsFollowPoseArmingAndLock) {
    RouterFixture f;
    f.tick(10);
    std::uint16_t b = queryBits(f);
    EXPECT_TRUE(b & sb::kIsArmed);  // auto-arm, like a stock Crazyflie 2.1
    EXPECT_TRUE(b & sb::kAutoArm);
    EXPECT_TRUE(b & sb::kCanBeArmed);
    EXPECT_FALSE(b & sb::kCanFly);  // no pose yet
    f.tickWithPose(100, levelPose());
    b = queryBits(f);
    EXPECT_TRUE(b & sb::kCanFly);
    EXPECT_FALSE(b & sb::kIsFlying);
    // Single-flag query agrees with the bitfield.
    const auto one = crtp::decodeSupervisorQueryReply(
        *f.exchange(crtp::encodeSupervisorQuery(crtp::SupervisorQuery::CanFly)));
    ASSERT_TRUE(one);
    EXPECT_EQ(one->value, 1);
    // The log variable carries the same bits.
    f.tick();
    EXPECT_EQ(f.router.serviceLog().supervisor_info, queryBits(f));

    const auto disarm =
        crtp::decodeSupervisorCommandReply(*f.exchange(crtp::encodeSupervisorArm(false)));
    ASSERT_TRUE(disarm);
    EXPECT_TRUE(disarm->success);
    EXPECT_FALSE(disarm->state);
    f.tickWithPose(20, levelPose());
    b = queryBits(f);
    EXPECT_FALSE(b & sb::kIsArmed);
    EXPECT_FALSE(b & sb::kCanFly);
    f.exchange(crtp::encodeSupervisorArm(true));
    f.tickWithPose(20, levelPose());
    EXPECT_TRUE(queryBits(f) & sb::kCanFly);
}

TEST(ServicesSupervisor, EmergencyStopLatchesAndRefusesArmingAndTakeoff) {
    RouterFixture f;
    f.tickWithPose(100, levelPose());
    f.send(crtp::encodeSupervisorEmergencyStop());
    EXPECT_TRUE(f.take(crtp::Port::Supervisor).empty());  // never answered
    f.tickWithPose(20, levelPose());
    const std::uint16_t b = queryBits(f);
    EXPECT_TRUE(b & sb::kIsLocked);
    EXPECT_FALSE(b & sb::kCanFly);
    EXPECT_FALSE(b & sb::kCanBeArmed);
    EXPECT_EQ(f.vehicle.state(), FlightState::Emergency);
    const auto arm =
        crtp::decodeSupervisorCommandReply(*f.exchange(crtp::encodeSupervisorArm(true)));
    ASSERT_TRUE(arm);
    EXPECT_FALSE(arm->success);
    // High-level take-off is refused with EBUSY.
    crtp::HlTakeoffLand2 t;
    t.height_m = 0.5f;
    t.duration_s = 2.0f;
    const auto hl = crtp::decodeHlReply(*f.exchange(crtp::encodeHlTakeoff2(t)));
    ASSERT_TRUE(hl);
    EXPECT_EQ(hl->result, 16);
}

TEST(ServicesSupervisor, LegacyEmergencyStopOnPort6AndTheParamAlsoLock) {
    {
        RouterFixture f;
        f.tick(5);
        f.send(crtp::encodeLocEmergencyStop());
        f.tick();
        EXPECT_TRUE(f.router.supervisor().locked());
    }
    {
        RouterFixture f;
        f.tick(5);
        f.router.serviceParams().stab_stop = 1;
        f.tick();
        EXPECT_TRUE(f.router.supervisor().locked());
        EXPECT_EQ(f.vehicle.state(), FlightState::Emergency);
    }
}

TEST(ServicesSupervisor, EstopWatchdogFiresAfter1000msWithoutKeepAlive) {
    for (const bool legacy : {false, true}) {
        RouterFixture f;
        f.tick(10);
        EXPECT_FALSE(f.router.supervisor().estopWatchdogArmed());  // disarmed at boot
        f.tick(3000);
        EXPECT_FALSE(f.router.supervisor().locked());
        const crtp::Packet keep =
            legacy ? crtp::encodeLocEmergencyStopWatchdog() : crtp::encodeSupervisorWatchdog();
        // Keep-alives every 900 ms keep it quiet.
        for (int i = 0; i < 5; ++i) {
            f.send(keep);
            f.tick(900);
            EXPECT_FALSE(f.router.supervisor().locked()) << i;
        }
        f.send(keep);
        const std::uint32_t last = f.router.nowMs();
        while (!f.router.supervisor().locked() && f.router.nowMs() < last + 2000) {
            f.tick();
        }
        EXPECT_TRUE(f.router.supervisor().locked());
        const std::uint32_t fired = f.router.nowMs() - last;
        EXPECT_GE(fired, 1000u);
        EXPECT_LE(fired, 1002u);
    }
}

}  // namespace
}  // namespace ns::fw
