// The bitcraze out-of-tree controller's C++ core (firmware/cf2/bitcraze/nanoswarm_oot.hpp) flying
// the host simulator, fed the way the stock firmware feeds it: a state estimate (here the
// simulator's noise-free mocap-frame truth, standing in for the Kalman filter), the raw IMU and a
// position-mode setpoint, at the stabilizer's 1 kHz.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "app/sim/world.hpp"
#include "firmware/cf2/bitcraze/nanoswarm_oot.hpp"

namespace {

using ns::Vec3;
using ns::cf2::OotController;
using ns::cf2::OotInput;
using ns::cf2::OotOutput;

class OotFlight {
public:
    OotFlight() {
        ns::cf2::OotPlatform platform;
        platform.motor_max_N = 0.14f;  // the simulated motors' limit
        controller.init(platform);
    }

    // Runs `seconds` of 1 kHz stabilizer steps towards `setpoint`; position_mode false sends the
    // stock firmware's idle setpoint.
    void fly(double seconds, const Vec3& setpoint, bool position_mode = true, float yaw = 0.0f) {
        const int steps = static_cast<int>(seconds * 1000.0 + 0.5);
        for (int i = 0; i < steps; ++i) {
            const ns::ImuSample imu = world.sampleImu();
            const ns::sim::TruthState t = world.truth();
            OotInput in;
            in.tick = ++tick;
            in.position_mode = position_mode;
            in.setpoint_m = setpoint;
            in.setpoint_yaw_rad = yaw;
            in.position_m = t.position_v_m.cast<float>();
            in.velocity_m_s = t.velocity_v_m_s.cast<float>();
            in.q_bi = t.q_bv.cast<float>();
            in.gyro_rad_s = imu.gyro_rad_s;
            in.accel_m_s2 = imu.accel_m_s2;
            const OotOutput& out = controller.update(in);
            last = out;
            world.setMotorThrusts(out.motors_on ? out.motor_thrust_N
                                                : std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f});
            world.advance(0.001);
            max_tilt_deg = std::max(max_tilt_deg, ns::sim::tiltDeg(world.truth().q_bg));
        }
    }

    Vec3 position() const { return world.truth().position_v_m.cast<float>(); }

    ns::sim::World world{ns::sim::WorldParams{}, 7};
    OotController controller;
    OotOutput last;
    std::uint32_t tick = 0;
    double max_tilt_deg = 0.0;
};

TEST(OotController, MotorsOffBeforeInitAndWithoutPositionSetpoint) {
    OotController uninitialised;
    OotInput in;
    in.position_mode = true;
    EXPECT_FALSE(uninitialised.update(in).motors_on);

    OotFlight f;
    f.world.placeOnSurface(0.0, 0.0);
    f.fly(0.5, Vec3(0.0f, 0.0f, 0.5f), /*position_mode=*/false);
    EXPECT_FALSE(f.last.motors_on);
    EXPECT_FALSE(f.controller.active());
    EXPECT_NEAR(f.position().z(), f.world.restingHeight_m(), 1e-3);
}

TEST(OotController, TakesOffFromTheFloorAndHovers) {
    OotFlight f;
    f.world.placeOnSurface(0.0, 0.0);
    const Vec3 target(0.0f, 0.0f, 0.5f);
    f.fly(5.0, target);
    EXPECT_TRUE(f.last.motors_on);
    EXPECT_LT((f.position() - target).norm(), 0.05f);
    EXPECT_LT(f.max_tilt_deg, 10.0);
    for (float t : f.last.motor_thrust_N) {
        EXPECT_GT(t, 0.0f);
        EXPECT_LT(t, 0.14f);
    }
}

TEST(OotController, PositionAndYawStepConverge) {
    OotFlight f;
    f.world.resetState(ns::sim::Vec3d(0.0, 0.0, 1.0), ns::sim::Quatd::Identity());
    f.world.resetMotors(0.033 * 9.81 / 4.0);
    f.fly(1.0, Vec3(0.0f, 0.0f, 1.0f));
    const Vec3 target(0.3f, -0.2f, 1.2f);
    f.fly(4.0, target, true, 0.5f);
    EXPECT_LT((f.position() - target).norm(), 0.05f);
    const ns::Quat q = f.world.truth().q_bv.cast<float>();
    const float yaw = std::atan2(2.0f * (q.w() * q.z() + q.x() * q.y()),
                                 1.0f - 2.0f * (q.y() * q.y() + q.z() * q.z()));
    EXPECT_NEAR(yaw, 0.5f, 0.05f);
}

TEST(OotController, DroppingThePositionSetpointCutsTheMotorsAndReengagesFromTheState) {
    OotFlight f;
    f.world.resetState(ns::sim::Vec3d(0.0, 0.0, 1.0), ns::sim::Quatd::Identity());
    f.world.resetMotors(0.033 * 9.81 / 4.0);
    f.fly(1.0, Vec3(0.0f, 0.0f, 1.0f));
    ASSERT_TRUE(f.last.motors_on);
    f.fly(0.002, Vec3(0.0f, 0.0f, 1.0f), /*position_mode=*/false);
    EXPECT_FALSE(f.last.motors_on);
    EXPECT_FALSE(f.controller.active());
    // Re-engaged mid-fall: the setpoint filter starts at the current position, so the first
    // desired position is where the vehicle is, not the old setpoint.
    f.fly(0.2, Vec3(0.0f, 0.0f, 1.0f), /*position_mode=*/false);
    const Vec3 here = f.position();
    f.fly(0.01, Vec3(0.0f, 0.0f, 1.0f));
    EXPECT_TRUE(f.controller.active());
    EXPECT_LT((f.controller.lastPosition().p_d - here).norm(), 0.05f);
    f.fly(4.0, Vec3(0.0f, 0.0f, 1.0f));
    EXPECT_LT((f.position() - Vec3(0.0f, 0.0f, 1.0f)).norm(), 0.05f);
}

}  // namespace
