// Localization (port 6): external position / pose, packed positions and poses addressed by the
// low address byte, the 32-bit compressed quaternion reaching the estimator, peers.
#include <cmath>

#include "core/math/quaternion.hpp"
#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;

crtp::Packet packedPoses(std::vector<crtp::PackedPose> items) {
    return *crtp::encodePackedPoses(items);
}

crtp::PackedPose item(std::uint8_t id, const Vec3& p, const Quat& q) {
    crtp::PackedPose it;
    it.id = id;
    it.x_m = p.x();
    it.y_m = p.y();
    it.z_m = p.z();
    it.q = crtp::fromQuat(q);
    return it;
}

TEST(ServicesLocalization, PackedPoseForOwnIdUpdatesTheEstimator) {
    RouterFixture f(0xE7E7E7E709ull);
    ASSERT_EQ(f.router.ownId(), 9);
    const Quat q = eulerToQuat(0.0f, 0.0f, 0.6f);  // yaw 34°
    const Vec3 p(1.25f, -0.5f, 0.03f);
    for (int i = 0; i < 100; ++i) {
        if (i % 10 == 0) {
            // Another vehicle's pose first, ours second, in one broadcast packet.
            f.send(packedPoses({item(4, Vec3(3.0f, 3.0f, 1.0f), Quat::Identity()), item(9, p, q)}),
                   true);
        }
        f.tick();
    }
    EXPECT_EQ(f.router.localization().posesDelivered(), 10u);
    const TelemetryFrame& t = f.vehicle.telemetry();
    EXPECT_NEAR(t.pose_x, p.x(), 0.001f);
    EXPECT_NEAR(t.pose_y, p.y(), 0.001f);
    EXPECT_NEAR(t.pose_z, p.z(), 0.001f);
    // The estimate follows the decompressed quaternion (compression error < 0.005 rad).
    const float yaw = quatToEuler(f.vehicle.attitudeEstimate()).z();
    EXPECT_NEAR(yaw, 0.6f, 0.01f);
    EXPECT_NEAR(f.vehicle.positionEstimate().x(), p.x(), 0.01f);
    // The other id went to the peer table.
    bool found = false;
    for (const auto& peer : f.router.localization().peers()) {
        if (peer.valid && peer.id == 4) {
            found = true;
            EXPECT_NEAR(peer.position_m.x(), 3.0f, 0.001f);
        }
    }
    EXPECT_TRUE(found);
    EXPECT_NEAR(f.router.serviceLog().loc_qz, q.z(), 0.003f);
}

TEST(ServicesLocalization, PackedPosesForOtherIdsDoNotMoveThisVehicle) {
    RouterFixture f(0xE7E7E7E701ull);
    for (int i = 0; i < 50; ++i) {
        f.send(packedPoses({item(2, Vec3(1, 1, 1), Quat::Identity())}), true);
        f.tick();
    }
    EXPECT_EQ(f.router.localization().posesDelivered(), 0u);
    EXPECT_FALSE(f.router.supervisor().poseFresh());
}

TEST(ServicesLocalization, ExternalPositionPoseAndPackedPositions) {
    RouterFixture f(0xE7E7E7E703ull);
    f.send(crtp::encodeExtPosition({0.5f, 0.25f, 1.0f}));
    f.tick();
    EXPECT_NEAR(f.vehicle.telemetry().pose_x, 0.5f, 1e-6f);
    crtp::ExtPose pose;
    pose.x_m = -1.0f;
    pose.z_m = 0.5f;
    pose.q = crtp::fromQuat(eulerToQuat(0.0f, 0.0f, -0.3f));
    // The poses jump by metres: accepted only after the pose timeout, as a re-acquisition
    // (a jump within it is refused as implausible; services_safety_test.cpp).
    f.tick(250);
    f.send(crtp::encodeExtPose(pose));
    f.tick();
    EXPECT_NEAR(f.vehicle.telemetry().pose_x, -1.0f, 1e-6f);
    EXPECT_NEAR(f.router.serviceLog().loc_qw, std::cos(0.15f), 1e-5f);
    crtp::PackedPosition a{3, 2.0f, 2.5f, 0.75f}, b{7, 9.0f, 9.0f, 9.0f};
    const crtp::PackedPosition items[] = {b, a};
    f.tick(250);
    f.send(*crtp::encodePackedPositions(items), true);
    f.tick();
    EXPECT_NEAR(f.vehicle.telemetry().pose_y, 2.5f, 0.001f);
    EXPECT_EQ(f.router.localization().posesDelivered(), 3u);
}

TEST(ServicesLocalization, UnsupportedTypesAndBadLengthsAreRejected) {
    RouterFixture f;
    const std::uint32_t before = f.router.rejected();
    crtp::Packet lpp;
    crtp::Writer(lpp, crtp::Port::Localization, 1, crtp::kLinkBitsHost).u8(2).u8(1).u8(0);
    f.send(lpp);
    crtp::Packet shortPose = crtp::encodeExtPose({});
    shortPose.size = 20;
    f.send(shortPose);
    crtp::Packet oddPacked =
        *crtp::encodePackedPositions(std::vector<crtp::PackedPosition>{{1, 0, 0, 0}});
    oddPacked.size = 6;
    f.send(oddPacked);
    EXPECT_EQ(f.router.rejected(), before + 3);
    EXPECT_EQ(f.router.localization().posesDelivered(), 0u);
    EXPECT_TRUE(f.take(crtp::Port::Localization).empty());
}

}  // namespace
}  // namespace ns::fw
