// Vehicle-side safety closed loop in the simulator (the no-self-take-off rule and the hostile-input
// checks, docs/security.md): a landed vehicle starts its motors only on an explicit take-off; the
// high-level take-off climbs to the height in the duration without a detour; absurd setpoints and
// weaponised gains are refused in flight. Packet-level versions:
// tests/firmware/services_safety_test.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "serve_test_util.hpp"

namespace ns::sim {
namespace {

using test::Rig;

crtp::Packet takeoff2(float h, float d) {
    crtp::HlTakeoffLand2 t;
    t.height_m = h;
    t.duration_s = d;
    t.use_current_yaw = true;
    return crtp::encodeHlTakeoff2(t);
}

crtp::Packet land2(float h, float d) {
    crtp::HlTakeoffLand2 t;
    t.height_m = h;
    t.duration_s = d;
    t.use_current_yaw = true;
    return crtp::encodeHlLand2(t);
}

bool down(const SimVehicleSnapshot& s) {
    return (s.state == FlightState::Landed || s.state == FlightState::Idle ||
            s.state == FlightState::Emergency) &&
           !s.motors_on;
}

void flyAndLand(Rig& rig) {
    rig.engine.post(0, takeoff2(1.0f, 2.0f));
    rig.run(3.5);
    ASSERT_GT(rig.engine.snapshot(0).position_m.z(), 0.8);
    rig.engine.post(0, land2(0.0f, 2.0f));
    ASSERT_GT(rig.until([&] { return down(rig.engine.snapshot(0)); }, 12.0), 0.0);
}

// Old firmware: the second session's zero RPYT found the attitude reference of the first one,
// re-seeded mid-air at the end of the take-off climb, and lifted the vehicle to ~0.35-0.6 m
// until the watchdog landed it.
TEST(ServeGroundSafety, ZeroRpytAfterALandingKeepsTheVehicleDown) {
    for (double delay : {0.1, 1.0, 4.5, 6.0, 8.0, 30.0}) {
        Rig rig(test::lockstepConfig(1, true));
        rig.run(1.5);
        flyAndLand(rig);
        rig.engine.post(0, crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 0}));  // close_link
        rig.run(1.0);
        // The next session hands the priority back to the high-level commander, as a client
        // must after low-level setpoints (stock latch), and flies again.
        rig.engine.post(0, crtp::encodeNotifySetpointStop());
        flyAndLand(rig);
        rig.run(delay);
        rig.engine.post(0, crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 0}));
        double max_z = 0.0;
        bool motors = false;
        rig.each_tick = [&](double) {
            const SimVehicleSnapshot s = rig.engine.snapshot(0);
            max_z = std::max(max_z, s.position_m.z());
            motors = motors || s.motors_on;
        };
        rig.run(5.0);
        EXPECT_LT(max_z, 0.05) << "delay " << delay;
        EXPECT_FALSE(motors) << "delay " << delay;
    }
}

// Old firmware: takeoff(0.3, 2) peaked at 0.505 m; takeoff(1.0, 2.0) was at 0.62 m after 2 s.
TEST(ServeGroundSafety, HighLevelTakeoffReachesTheHeightWithoutDetour) {
    for (const auto& [h, T] : {std::pair{0.3f, 2.0f}, std::pair{1.0f, 2.0f}}) {
        Rig rig(test::lockstepConfig(1, true));
        rig.run(1.5);
        const double z0 = rig.engine.snapshot(0).position_m.z();
        rig.engine.post(0, takeoff2(h, T));
        double peak = 0.0;
        rig.each_tick = [&](double) {
            peak = std::max(peak, rig.engine.snapshot(0).position_m.z());
        };
        rig.run(T);
        const double at_T = rig.engine.snapshot(0).position_m.z();
        rig.run(2.0);
        const double settled = rig.engine.snapshot(0).position_m.z();
        std::printf("takeoff(%.1f, %.1f): z0 %.3f, at T %.3f, peak %.3f, settled %.3f\n", h, T, z0,
                    at_T, peak, settled);
        EXPECT_LE(peak, h + 0.02) << h;
        EXPECT_NEAR(settled, h, 0.02) << h;
        EXPECT_GT(at_T, h - 0.08) << h;  // the position loop's lag only
    }
}

void writeFloatParam(Rig& rig, const char* group, const char* name, float value) {
    const int id =
        rig.with(0, [&](SimVehicle& v) { return v.router().paramTable().find(group, name); });
    ASSERT_GE(id, 0);
    crtp::ParamValue pv;
    pv.size = 4;
    std::memcpy(pv.bytes.data(), &value, 4);
    rig.engine.post(0, *crtp::encodeParamWrite(static_cast<std::uint16_t>(id), pv));
}

// Old firmware: upside down on the floor 10 s later.
TEST(ServeGroundSafety, ZeroAttitudeGainsMidHoverAreRefused) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.5);
    rig.engine.post(0, takeoff2(0.8f, 2.0f));
    rig.run(4.0);
    writeFloatParam(rig, "attCtl", "kpX", 0.0f);
    writeFloatParam(rig, "attCtl", "kdX", 0.0f);
    rig.run(10.0);
    const SimVehicleSnapshot s = rig.engine.snapshot(0);
    EXPECT_EQ(s.state, FlightState::Flying);
    EXPECT_NEAR(s.position_m.z(), 0.8, 0.05);
    const Vec3d up = s.q_bv * Vec3d::UnitZ();
    EXPECT_GT(up.z(), 0.99);
}

// Old firmware: a z = 1e6 m stream for 3 s climbed the vehicle to 38 m.
TEST(ServeGroundSafety, AbsurdSetpointStreamIsRefused) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.5);
    rig.engine.post(0, takeoff2(0.5f, 2.0f));
    rig.run(3.0);
    double max_z = 0.0;
    rig.each_tick = [&](double t) {
        if (static_cast<long>(t * 1000.0 + 0.5) % 10 == 0) {
            rig.engine.post(0, crtp::encodePositionSetpoint({0.0f, 0.0f, 1e6f, 0.0f}));
        }
        max_z = std::max(max_z, rig.engine.snapshot(0).position_m.z());
    };
    rig.run(3.0);
    rig.each_tick = nullptr;
    EXPECT_LT(max_z, 0.6);
}

}  // namespace
}  // namespace ns::sim
