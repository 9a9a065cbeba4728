// A simulated vehicle rebooted through its nRF (RESET_INIT, RESET to the firmware, as cflib's
// power switch sends them) boots its flight stack again: an e-stop lock is gone, the world (where
// it stands) stays.
#include <gtest/gtest.h>

#include "core/crtp/supervisor.hpp"
#include "radio/air/emulated_air.hpp"
#include "serve_test_util.hpp"

namespace ns::sim {
namespace {

void onAir(ServeEngine& e, std::initializer_list<uint8_t> bytes) {
    ns::radio::AirPacket p;
    for (uint8_t b : bytes) {
        p.bytes[p.size++] = b;
    }
    ns::radio::AirInfo info;
    info.channel = e.channel(0);
    info.address = e.radioAddress(0);
    for (const auto& l : e.air()->listeners(info.channel, info.data_rate, info.address)) {
        if (!l.broadcast_pipe) {
            l.peer->onAirPacket(p, info);
        }
    }
}

TEST(ServeReboot, TheNrfResetClearsTheEStopLockAndBootsTheFlightStackAgain) {
    ServeConfig c = test::lockstepConfig(1, true);
    c.radio = true;
    ServeEngine e(c);
    e.post(0, ns::crtp::encodeSupervisorEmergencyStop());
    e.step(20);
    ASSERT_NE(e.snapshot(0).supervisor_bits & ns::crtp::supervisor_bits::kIsLocked, 0);
    std::uint64_t boots = 0;
    e.withVehicle(0, [&](SimVehicle& v) { boots = v.boots(); });

    onAir(e, {0xFF, 0xFE, 0xFF});
    onAir(e, {0xFF, 0xFE, 0xF0, 0x01});
    e.step(20);
    e.withVehicle(0, [&](SimVehicle& v) { EXPECT_EQ(v.boots(), boots + 1); });
    EXPECT_EQ(e.snapshot(0).supervisor_bits & ns::crtp::supervisor_bits::kIsLocked, 0);
    EXPECT_EQ(e.snapshot(0).state, FlightState::Idle);
}

TEST(ServeReboot, AResetWithoutResetInitLeavesTheLock) {
    ServeConfig c = test::lockstepConfig(1, true);
    c.radio = true;
    ServeEngine e(c);
    e.post(0, ns::crtp::encodeSupervisorEmergencyStop());
    e.step(20);
    onAir(e, {0xFF, 0xFE, 0xF0, 0x01});
    e.step(20);
    EXPECT_NE(e.snapshot(0).supervisor_bits & ns::crtp::supervisor_bits::kIsLocked, 0);
}

}  // namespace
}  // namespace ns::sim
