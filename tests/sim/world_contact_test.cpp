// Floor and box contact: resting, bouncing, friction, landing on the box, lying upside down.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/sim/world.hpp"

namespace ns::sim {
namespace {

WorldParams quietParams() {
    WorldParams p;
    p.imu.gyro_noise = 0.0;
    p.imu.accel_noise = 0.0;
    p.imu.gyro_bias_rad_s = 0.0;
    p.imu.accel_bias = 0.0;
    p.imu.vibration_m_s2 = 0.0;
    return p;
}

void run(World& w, double seconds) {
    const int ticks = static_cast<int>(std::lround(seconds / 0.001));
    for (int i = 0; i < ticks; ++i) {
        w.advance(0.001);
    }
}

struct Stillness {
    double max_speed = 0.0;
    double max_rate = 0.0;
    double z_min = 1e9;
    double z_max = -1e9;
};

Stillness watch(World& w, double seconds) {
    Stillness s;
    const int ticks = static_cast<int>(std::lround(seconds / 0.001));
    for (int i = 0; i < ticks; ++i) {
        w.advance(0.001);
        const TruthState t = w.truth();
        s.max_speed = std::max(s.max_speed, t.velocity_m_s.norm());
        s.max_rate = std::max(s.max_rate, t.omega_body_rad_s.norm());
        s.z_min = std::min(s.z_min, t.position_m.z());
        s.z_max = std::max(s.z_max, t.position_m.z());
    }
    return s;
}

class WorldContactStep : public ::testing::TestWithParam<double> {};

// Every allowed physics step (sim.dt_s up to 1 ms) must give a stable, quiet landing.
TEST_P(WorldContactStep, DroppedVehicleComesToRestAndReadsPlusG) {
    WorldParams p = quietParams();
    p.sim.dt_s = GetParam();
    World w(p, 3);
    w.resetMotors(0.0);
    const double z0 = 0.5;
    w.resetState(Vec3d(0.2, 0.1, z0), Quatd(Eigen::AngleAxisd(0.05, Vec3d(1, 1, 0).normalized())));
    w.markContactReference();
    run(w, 3.0);
    const Stillness s = watch(w, 1.0);
    EXPECT_LT(s.max_speed, 1e-5);
    EXPECT_LT(s.max_rate, 1e-4);
    EXPECT_LT(s.z_max - s.z_min, 1e-7);  // no jitter
    const TruthState t = w.truth();
    EXPECT_TRUE(t.in_contact);
    EXPECT_EQ(t.surface, ContactSurface::Floor);
    EXPECT_NEAR(t.position_m.z(), w.restingHeight_m(), 1e-5);
    EXPECT_LT(tiltDeg(t.q_bg), 0.01);
    EXPECT_NEAR(t.contact_force_N.z(), p.vehicle.mass_kg * p.world.gravity_m_s2, 1e-5);

    const ImuSample imu = w.sampleImu();
    EXPECT_NEAR(imu.accel_m_s2.z(), p.world.gravity_m_s2, 1e-3);
    EXPECT_NEAR(imu.accel_m_s2.x(), 0.0, 1e-3);
    EXPECT_NEAR(imu.accel_m_s2.y(), 0.0, 1e-3);
    EXPECT_LT(imu.gyro_rad_s.norm(), 1e-4f);

    // First touchdown: the lowest foot falls z0 − 0.015 − (tilt) in √(2h/g).
    ASSERT_TRUE(t.first_contact_s.has_value());
    const double lowest_drop = z0 - w.restingHeight_m();
    EXPECT_NEAR(*t.first_contact_s, std::sqrt(2.0 * lowest_drop / p.world.gravity_m_s2), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Steps, WorldContactStep, ::testing::Values(0.00025, 0.0005, 0.001));

TEST(WorldContact, RestingPlacementDoesNotCountAsTouchdown) {
    World w(quietParams(), 1);
    w.markContactReference();
    run(w, 0.5);
    EXPECT_TRUE(w.truth().in_contact);
    EXPECT_FALSE(w.truth().first_contact_s.has_value());
    const Stillness s = watch(w, 0.5);
    EXPECT_LT(s.max_speed, 1e-5);
}

TEST(WorldContact, UndampedContactBouncesDampedOneBarely) {
    auto reboundHeight = [](double damping) {
        WorldParams p = quietParams();
        p.ground.damping_N_s_m = damping;
        World w(p, 1);
        w.resetMotors(0.0);
        w.resetState(Vec3d(0, 0, 0.3), Quatd::Identity());
        while (!w.truth().in_contact) {
            w.advance(0.001);
        }
        double peak = 0.0;
        for (int i = 0; i < 400; ++i) {
            w.advance(0.001);
            peak = std::max(peak, w.truth().position_m.z());
        }
        return peak - w.restingHeight_m();
    };
    EXPECT_GT(reboundHeight(0.0), 0.1);  // nearly elastic: most of 0.285 m comes back
    EXPECT_LT(reboundHeight(WorldParams{}.ground.damping_N_s_m), 0.01);  // default: nearly dead
}

TEST(WorldContact, FrictionStopsASlidingVehicle) {
    const WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    run(w, 0.2);  // settle on the feet
    const TruthState rest = w.truth();
    const double v0 = 1.0;
    w.resetState(rest.position_m, rest.q_bg, Vec3d(v0, 0, 0));
    run(w, 1.0);
    const TruthState t = w.truth();
    EXPECT_LT(t.velocity_m_s.norm(), 1e-3);
    const double expected = v0 * v0 / (2.0 * p.ground.friction * p.world.gravity_m_s2);
    EXPECT_NEAR(t.position_m.x() - rest.position_m.x(), expected, 0.2 * expected);
    EXPECT_LT(tiltDeg(t.q_bg), 5.0);  // it slid, it did not flip
}

TEST(WorldContact, RestsOnTheBoxTop) {
    WorldParams p = quietParams();
    p.world.box_enabled = true;
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(p.world.box_x_m + 0.05, p.world.box_y_m - 0.05, 1.0), Quatd::Identity());
    w.markContactReference();
    run(w, 3.0);
    const Stillness s = watch(w, 0.5);
    EXPECT_LT(s.max_speed, 1e-5);
    const TruthState t = w.truth();
    EXPECT_EQ(t.surface, ContactSurface::Box);
    EXPECT_NEAR(t.position_m.z(), p.world.box_height_m + w.restingHeight_m(), 1e-5);
    ASSERT_TRUE(t.first_contact_s.has_value());
    EXPECT_NEAR(
        *t.first_contact_s,
        std::sqrt(2.0 * (1.0 - p.world.box_height_m - w.restingHeight_m()) / p.world.gravity_m_s2),
        0.005);
    EXPECT_NEAR(w.sampleImu().accel_m_s2.z(), p.world.gravity_m_s2, 1e-3);
}

TEST(WorldContact, BoxIsOnlyThereWhenEnabled) {
    WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(p.world.box_x_m, p.world.box_y_m, 1.0), Quatd::Identity());
    run(w, 2.0);
    EXPECT_NEAR(w.truth().position_m.z(), w.restingHeight_m(), 1e-4);
    EXPECT_EQ(w.truth().surface, ContactSurface::Floor);
}

TEST(WorldContact, BoxSideStopsHorizontalFlight) {
    WorldParams p = quietParams();
    p.world.box_enabled = true;
    World w(p, 1);
    const double hover = p.vehicle.mass_kg * p.world.gravity_m_s2 / 4.0;
    w.resetMotors(hover);
    const double left_face = p.world.box_x_m - 0.5 * p.world.box_size_x_m;
    w.resetState(Vec3d(left_face - 0.3, p.world.box_y_m, 0.25), Quatd::Identity(),
                 Vec3d(1.0, 0, 0));
    double max_x = -1e9;
    for (int i = 0; i < 1000; ++i) {
        w.advance(0.001);
        max_x = std::max(max_x, w.truth().position_m.x());
    }
    EXPECT_LT(max_x, left_face);  // centre never enters the box
    EXPECT_LT(w.truth().velocity_m_s.x(), 0.2);
}

TEST(WorldContact, UpsideDownVehicleRestsOnItsBack) {
    const WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    const Quatd upside_down(Eigen::AngleAxisd(M_PI, Vec3d::UnitX()));
    w.resetState(Vec3d(0, 0, 0.3), upside_down, Vec3d::Zero(), Vec3d(0, 0, 3.0));
    run(w, 4.0);
    const Stillness s = watch(w, 0.5);
    EXPECT_LT(s.max_speed, 1e-5);
    EXPECT_LT(s.max_rate, 1e-3);
    const TruthState t = w.truth();
    EXPECT_GT(tiltDeg(t.q_bg), 179.0);
    EXPECT_GT(t.position_m.z(), 0.01);
    EXPECT_LT(t.position_m.z(), 0.02);
    // Support pushes along world +z, which is body −z now.
    EXPECT_NEAR(w.sampleImu().accel_m_s2.z(), -p.world.gravity_m_s2, 1e-3);
}

TEST(WorldContact, HardCrashDoesNotSinkIntoTheFloor) {
    const WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(0, 0, 0.2), Quatd::Identity(), Vec3d(0, 0, -6.0));
    double z_min = 1.0;
    for (int i = 0; i < 500; ++i) {
        w.advance(0.001);
        z_min = std::min(z_min, w.truth().position_m.z());
    }
    EXPECT_GT(z_min, 0.015 - 0.006);  // the feet sink by millimetres, not the body
    EXPECT_LT(w.truth().velocity_m_s.norm(), 0.05);
}

TEST(WorldContact, IdlingMotorsOnTheGroundDoNotJitter) {
    const WorldParams p = quietParams();
    World w(p, 1);
    const double idle = 0.3 * p.vehicle.mass_kg * p.world.gravity_m_s2 / 4.0;
    for (int i = 0; i < 1000; ++i) {
        w.setMotorThrusts({static_cast<float>(idle), static_cast<float>(idle),
                           static_cast<float>(idle), static_cast<float>(idle)});
        w.advance(0.001);
    }
    const Stillness s = watch(w, 1.0);
    EXPECT_LT(s.max_speed, 1e-5);
    EXPECT_LT(s.z_max - s.z_min, 1e-7);
}

TEST(WorldContact, ReleasedUpsideDownFromTwoMetresFallsAndLandsWithoutBlowingUp) {
    const WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(0, 0, 2.0), Quatd(Eigen::AngleAxisd(150.0 * M_PI / 180.0, Vec3d::UnitX())),
                 Vec3d::Zero(), Vec3d(2.0, -1.0, 4.0));
    run(w, 5.0);
    const TruthState t = w.truth();
    EXPECT_TRUE(t.position_m.allFinite());
    EXPECT_LT(t.velocity_m_s.norm(), 1e-3);
    EXPECT_GT(t.position_m.z(), 0.0);
    EXPECT_LT(t.position_m.z(), 0.05);
}

}  // namespace
}  // namespace ns::sim
