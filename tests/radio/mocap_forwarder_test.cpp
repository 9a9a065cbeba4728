#include "radio/mocap_forwarder.hpp"

#include <gtest/gtest.h>

#include "core/crtp/quat_compress.hpp"
#include "swarm_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;

TEST(MocapForwarder, AppliesTheMarkerCalibrationAndMapsBodiesToVehicles) {
    std::vector<MocapPose> got;
    MocapForwarder fwd([&](std::span<const MocapPose> f) { got.assign(f.begin(), f.end()); });
    // Marker frame yawed 30° and tilted 5° relative to the body.
    const ns::Quat q_bm = ns::Quat(Eigen::AngleAxisf(0.5236f, ns::Vec3::UnitZ())) *
                          ns::Quat(Eigen::AngleAxisf(0.0873f, ns::Vec3::UnitX()));
    fwd.assign({7, 0x03, q_bm, true});
    fwd.assign({9, 0x04, ns::Quat::Identity(), false});
    // The body sits level with yaw 90°: the mocap sees the marker at q_mv = q_bv * q_bm^-1.
    const ns::Quat q_bv(Eigen::AngleAxisf(1.5708f, ns::Vec3::UnitZ()));
    std::vector<MocapBody> bodies{
        {7, ns::Vec3(1, 2, 3), q_bv * q_bm.conjugate(), true},
        {9, ns::Vec3(4, 5, 6), ns::Quat::Identity(), true},
        {11, ns::Vec3(0, 0, 0), ns::Quat::Identity(), true},  // nobody flies body 11
        {9, ns::Vec3(4, 5, 6), ns::Quat::Identity(), false},  // lost in this frame
    };
    EXPECT_EQ(fwd.forward(bodies), 2u);
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].id, 0x03);
    EXPECT_FLOAT_EQ(got[0].x_m, 1.0f);
    const ns::Quat out = ns::crtp::toQuat(got[0].q);
    EXPECT_NEAR(out.angularDistance(q_bv), 0.0f, 1e-4f);  // the body's attitude, not the marker's
    EXPECT_EQ(got[1].id, 0x04);
    EXPECT_FALSE(got[1].has_orientation);
    const auto s = fwd.stats();
    EXPECT_EQ(s.unassigned, 1u);
    EXPECT_EQ(s.untracked, 1u);
    EXPECT_EQ(s.poses, 2u);
}

TEST(MocapForwarder, FeedsTheSchedulerSoVehiclesReceiveCalibratedPoses) {
    fake::SwarmRig rig(2);
    rig.run(200ms);
    MocapForwarder fwd(MocapForwarder::sinkFor(*rig.scheduler));
    const ns::Quat q_bm(Eigen::AngleAxisf(0.3f, ns::Vec3::UnitY()));
    fwd.assign({100, rig.vehicles[0]->mocapId(), q_bm, true});
    fwd.assign({101, rig.vehicles[1]->mocapId(), ns::Quat::Identity(), true});
    const ns::Quat q_bv(Eigen::AngleAxisf(-0.7f, ns::Vec3::UnitZ()));
    std::vector<MocapBody> bodies{{100, ns::Vec3(0.5f, 0, 1), q_bv * q_bm.conjugate(), true},
                                  {101, ns::Vec3(-0.5f, 0, 1), q_bv, true}};
    fwd.forward(bodies);
    rig.run(5ms);
    for (auto& v : rig.vehicles) {
        std::lock_guard lock(v->mutex());
        ASSERT_EQ(v->poses.size(), 1u);
        EXPECT_NEAR(ns::crtp::toQuat(v->poses[0].pose.q).angularDistance(q_bv), 0.0f, 0.01f);
    }
}
