// Nanoswarm packed setpoints (port 7 ch 2) on the vehicle: only the item with our id counts, it
// takes the vehicle like a position setpoint (take-off included), and malformed packets are
// rejected without effect.
#include "core/crtp/packed_setpoint.hpp"
#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;
using test::groundPose;

crtp::Packet packedFor(std::initializer_list<crtp::PackedSetpoint> items) {
    const std::vector<crtp::PackedSetpoint> v(items);
    return *crtp::encodePackedSetpoints(v);
}

crtp::PackedSetpoint item(std::uint8_t id, float z) {
    crtp::PackedSetpoint s;
    s.id = id;
    s.position_m = {0.0f, 0.0f, z};
    return s;
}

TEST(ServicesPackedSetpoint, OnlyOurItemCountsAndItTakesOff) {
    RouterFixture f;  // address ...05: id 5
    f.tickWithPose(300, groundPose());
    const std::uint32_t rejected = f.router.rejected();
    // Two other vehicles' items: a valid packet, nothing for us.
    f.send(packedFor({item(4, 0.8f), item(6, 0.8f)}), true);
    f.tickWithPose(20, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::Idle);
    EXPECT_EQ(f.router.commander().source(), CommandSource::None);
    // Ours in the middle of three, streamed (one packet is no take-off: the stream rule).
    f.stream(packedFor({item(4, 0.8f), item(5, 0.8f), item(6, 0.8f)}), 260, groundPose(), 20,
             true);
    EXPECT_EQ(f.vehicle.state(), FlightState::TakingOff);
    EXPECT_EQ(f.router.commander().source(), CommandSource::Crtp);
    EXPECT_EQ(f.router.rejected(), rejected);
}

TEST(ServicesPackedSetpoint, MalformedPacketsAreRejectedWithoutEffect) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    const std::uint32_t before = f.router.rejected();
    crtp::Packet cut = packedFor({item(5, 0.8f), item(6, 0.8f)});
    cut.size = 15;  // half an item
    f.send(cut, true);
    crtp::Packet dup = packedFor({item(5, 0.8f), item(6, 0.8f)});
    dup.data[10] = 5;  // the same id twice: ambiguous
    f.send(dup, true);
    crtp::Packet step = packedFor({item(5, 0.8f)});
    step.data[7] = 0x80;  // velocity step -128 is never encoded
    f.send(step, true);
    crtp::Packet huge = packedFor({item(5, 0.8f)});
    huge.size = 25;  // not a whole number of items
    f.send(huge, true);
    EXPECT_EQ(f.router.rejected(), before + 4);
    f.tickWithPose(20, groundPose());
    EXPECT_EQ(f.vehicle.state(), FlightState::Idle);
    EXPECT_EQ(f.router.commander().source(), CommandSource::None);
}

}  // namespace
}  // namespace ns::fw
