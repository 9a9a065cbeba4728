// Rigid body, motors, torques, drag and bumps of the simulated Crazyflie.
#include <gtest/gtest.h>

#include <cmath>

#include "app/sim/world.hpp"

namespace ns::sim {
namespace {

constexpr double kPi = 3.141592653589793;

// A world without sensor imperfections, so only the dynamics are under test.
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

std::array<float, 4> all(double t) {
    const float f = static_cast<float>(t);
    return {f, f, f, f};
}

TEST(WorldDynamics, FreeFallAcceleratesAtG) {
    const WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(0, 0, 20), Quatd::Identity());
    run(w, 1.0);
    const TruthState s = w.truth();
    const double g = p.world.gravity_m_s2;
    EXPECT_NEAR(s.velocity_m_s.z(), -g * 1.0, 1e-9);
    EXPECT_NEAR(s.accel_m_s2.z(), -g, 1e-12);
    // Semi-implicit Euler is O(h) in position: ½ g t h = 2.5 mm at 0.5 ms.
    EXPECT_NEAR(s.position_m.z(), 20.0 - 0.5 * g, 0.003);
    EXPECT_NEAR(s.position_m.head<2>().norm(), 0.0, 1e-12);
    EXPECT_FALSE(s.in_contact);
}

TEST(WorldDynamics, HoverThrustHoldsStill) {
    const WorldParams p = quietParams();
    World w(p, 1);
    const double hover = p.vehicle.mass_kg * p.world.gravity_m_s2 / 4.0;
    w.resetMotors(hover);
    w.resetState(Vec3d(0.3, -0.2, 1.0), Quatd(Eigen::AngleAxisd(0.7, Vec3d::UnitZ())));
    for (int i = 0; i < 5000; ++i) {
        w.setMotorThrusts(all(hover));
        w.advance(0.001);
    }
    const TruthState s = w.truth();
    // Only the float rounding of the command remains (about 1e-8 of the weight).
    EXPECT_LT((s.position_m - Vec3d(0.3, -0.2, 1.0)).norm(), 1e-4);
    EXPECT_LT(s.velocity_m_s.norm(), 1e-4);
    EXPECT_LT(s.omega_body_rad_s.norm(), 1e-9);
    EXPECT_NEAR(tiltDeg(s.q_bg), 0.0, 1e-6);
}

TEST(WorldDynamics, MotorLagUsesTauUpRisingAndTauDownFalling) {
    WorldParams p = quietParams();
    p.motor.tau_up_s = 0.05;
    p.motor.tau_down_s = 0.08;  // well apart so the two cannot be confused
    World w(p, 1);
    w.resetState(Vec3d(0, 0, 50), Quatd::Identity());
    w.resetMotors(0.0);
    w.setMotorThrusts(all(0.1));
    run(w, p.motor.tau_up_s);
    EXPECT_NEAR(w.truth().motor_thrust_N[0], 0.1 * (1.0 - std::exp(-1.0)), 1e-9);

    w.resetMotors(0.1);
    w.setMotorThrusts(all(0.0));
    run(w, p.motor.tau_up_s);
    // Falling for τ_up must not have reached 1/e yet: it uses the slower τ_down.
    EXPECT_GT(w.truth().motor_thrust_N[1], 0.1 * std::exp(-1.0) + 0.005);
    run(w, p.motor.tau_down_s - p.motor.tau_up_s);
    EXPECT_NEAR(w.truth().motor_thrust_N[1], 0.1 * std::exp(-1.0), 1e-9);
}

TEST(WorldDynamics, MotorThrustIsLimited) {
    WorldParams p = quietParams();
    p.motor.min_thrust_N = 0.01;
    World w(p, 1);
    w.resetState(Vec3d(0, 0, 50), Quatd::Identity());
    w.setMotorThrusts({1.0f, -1.0f, std::nanf(""), 0.05f});
    run(w, 1.5);
    const auto t = w.truth().motor_thrust_N;
    EXPECT_NEAR(t[0], p.motor.max_thrust_N, 1e-6);
    EXPECT_NEAR(t[1], p.motor.min_thrust_N, 1e-6);
    EXPECT_NEAR(t[2], p.motor.min_thrust_N, 1e-6);
    EXPECT_NEAR(t[3], 0.05, 1e-6);
}

// Starts at hover with the given per-motor offsets and returns ω after 2 ms (motors pre-set, so
// there is no lag transient).
Vec3d rateAfterOffsets(const std::array<double, 4>& delta) {
    const WorldParams p = quietParams();
    World w(p, 1);
    const double hover = p.vehicle.mass_kg * p.world.gravity_m_s2 / 4.0;
    std::array<double, 4> t{};
    std::array<float, 4> cmd{};
    for (int i = 0; i < 4; ++i) {
        t[i] = hover + delta[i];
        cmd[i] = static_cast<float>(t[i]);
    }
    w.resetState(Vec3d(0, 0, 1), Quatd::Identity());
    w.resetMotors(t);
    w.setMotorThrusts(cmd);
    run(w, 0.002);
    return w.truth().omega_body_rad_s;
}

TEST(WorldDynamics, RaisingLeftMotorsRollsPositiveAboutX) {
    const WorldParams p;
    const double d = 0.005;
    const Vec3d w = rateAfterOffsets({0, 0, d, d});  // M3 + M4 are the left (+y) pair
    const double expected =
        2.0 * d * p.vehicle.arm_m / std::sqrt(2.0) / p.vehicle.inertia_x_kgm2 * 0.002;
    EXPECT_NEAR(w.x(), expected, 0.01 * expected);
    EXPECT_NEAR(w.y(), 0.0, 0.01 * expected);
    // M3 and M4 spin opposite ways, so their yaw torques cancel.
    EXPECT_NEAR(w.z(), 0.0, 0.01 * expected);
}

TEST(WorldDynamics, RaisingRearMotorsPitchesNoseDown) {
    const WorldParams p;
    const double d = 0.005;
    const Vec3d w = rateAfterOffsets({0, d, d, 0});  // M2 + M3 are the rear pair
    const double expected =
        2.0 * d * p.vehicle.arm_m / std::sqrt(2.0) / p.vehicle.inertia_y_kgm2 * 0.002;
    // +y rotation turns body x towards −z: the nose goes down.
    EXPECT_NEAR(w.y(), expected, 0.01 * expected);
    EXPECT_NEAR(w.x(), 0.0, 0.01 * expected);
}

TEST(WorldDynamics, YawReactionOfM1AndM3IsNegative) {
    const WorldParams p;
    const double d = 0.005;
    // More thrust on M1 + M3, less on M2 + M4: same total, pure yaw torque k(−T1 + T2 − T3 + T4).
    const Vec3d w = rateAfterOffsets({d, -d, d, -d});
    const double expected = -4.0 * d * p.vehicle.torque_ratio_m / p.vehicle.inertia_z_kgm2 * 0.002;
    EXPECT_LT(w.z(), 0.0);
    EXPECT_NEAR(w.z(), expected, 0.01 * std::abs(expected));
    EXPECT_NEAR(w.x(), 0.0, 1e-3 * std::abs(expected));
    EXPECT_NEAR(w.y(), 0.0, 1e-3 * std::abs(expected));
}

TEST(WorldDynamics, TorqueFreeTumbleConservesAngularMomentumAndEnergy) {
    // With unequal inertias the body rates change (gyroscopic term) but the world-frame
    // angular momentum and the kinetic energy must not.
    const WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(0, 0, 1000), Quatd::Identity(), Vec3d::Zero(), Vec3d(3.0, 0.2, 8.0));
    const Vec3d J(p.vehicle.inertia_x_kgm2, p.vehicle.inertia_y_kgm2, p.vehicle.inertia_z_kgm2);
    auto momentum = [&](const TruthState& s) {
        return Vec3d(s.q_bg * J.cwiseProduct(s.omega_body_rad_s));
    };
    auto energy = [&](const TruthState& s) {
        return 0.5 * s.omega_body_rad_s.dot(J.cwiseProduct(s.omega_body_rad_s));
    };
    const TruthState s0 = w.truth();
    run(w, 2.0);
    const TruthState s1 = w.truth();
    EXPECT_GT((s1.omega_body_rad_s - s0.omega_body_rad_s).norm(), 0.05);  // rates do move
    EXPECT_LT((momentum(s1) - momentum(s0)).norm(), 2e-3 * momentum(s0).norm());
    EXPECT_NEAR(energy(s1), energy(s0), 2e-3 * energy(s0));
}

TEST(WorldDynamics, RotorDragOpposesMotionProportionallyToRotorSpeed) {
    const WorldParams p = quietParams();
    World w(p, 1);
    const double hover = p.vehicle.mass_kg * p.world.gravity_m_s2 / 4.0;
    w.resetMotors(hover);
    w.setMotorThrusts(all(hover));
    w.resetState(Vec3d(0, 0, 5), Quatd::Identity(), Vec3d(1.0, -0.5, 0.0));
    w.advance(0.001);
    const double sum_omega = 4.0 * std::sqrt(hover / p.motor.kf);
    const Vec3d a = w.truth().accel_m_s2;
    EXPECT_NEAR(a.x(), -p.drag.kd_xy * sum_omega * 1.0 / p.vehicle.mass_kg, 1e-3);
    EXPECT_NEAR(a.y(), p.drag.kd_xy * sum_omega * 0.5 / p.vehicle.mass_kg, 1e-3);

    // Motors off: no rotor drag at all.
    World off(p, 1);
    off.resetMotors(0.0);
    off.resetState(Vec3d(0, 0, 5), Quatd::Identity(), Vec3d(1.0, 0.0, 0.0));
    off.advance(0.001);
    EXPECT_NEAR(off.truth().velocity_m_s.x(), 1.0, 1e-12);
}

TEST(WorldDynamics, BumpImpartsItsImpulse) {
    const WorldParams p = quietParams();
    for (BumpShape shape : {BumpShape::HalfSine, BumpShape::Rectangle}) {
        World w(p, 1);
        w.resetMotors(0.0);
        w.resetState(Vec3d(0, 0, 100), Quatd::Identity());
        const Vec3d force(0.2, -0.1, 0.3);
        // Start and length off the substep grid: the impulse must still be exact.
        w.addBump(0.10025, 0.0371, force, shape);
        run(w, 0.3);
        const Bump& b = w.bumps().front();
        const double factor = shape == BumpShape::HalfSine ? 2.0 / kPi : 1.0;
        const Vec3d expected_dv = force * factor * 0.0371 / p.vehicle.mass_kg;
        EXPECT_LT((b.impulse_N_s() - force * factor * 0.0371).norm(), 1e-15);
        const Vec3d dv = w.truth().velocity_m_s - Vec3d(0, 0, -p.world.gravity_m_s2 * 0.3);
        EXPECT_LT((dv - expected_dv).norm(), 1e-9 * expected_dv.norm() + 1e-12)
            << "shape " << static_cast<int>(shape);
    }
}

TEST(WorldDynamics, BumpsAreFeltByTheAccelerometerOnlyWhileActive) {
    const WorldParams p = quietParams();
    World w(p, 1);
    w.resetMotors(0.0);
    w.resetState(Vec3d(0, 0, 100), Quatd::Identity());
    w.addBump(0.05, 0.02, Vec3d(0.17, 0, 0), BumpShape::Rectangle);
    w.addBump(0.01, 0.02, Vec3d(0, 0.1, 0), BumpShape::Rectangle);  // added out of order
    run(w, 0.015);
    EXPECT_NEAR(w.sampleImu().accel_m_s2.y(), 0.1 / p.vehicle.mass_kg, 1e-3);
    run(w, 0.045);
    EXPECT_NEAR(w.sampleImu().accel_m_s2.x(), 0.17 / p.vehicle.mass_kg, 1e-3);
    run(w, 0.05);
    EXPECT_NEAR(w.sampleImu().accel_m_s2.norm(), 0.0, 1e-4);  // free fall again
}

TEST(WorldDynamics, MassMismatchChangesTheHoverBalance) {
    // The world's true mass sets the weight: thrust for 0.033 kg sinks a 0.034 kg vehicle.
    WorldParams p = quietParams();
    p.drag.kd_z = 0.0;  // rotor drag would brake the descent
    World w(p, 1);
    const double nominal_hover = 0.033 * p.world.gravity_m_s2 / 4.0;
    w.resetMotors(nominal_hover);
    w.setMotorThrusts(all(nominal_hover));
    w.resetState(Vec3d(0, 0, 2), Quatd::Identity());
    run(w, 0.5);
    const double expected_a = 4.0 * nominal_hover / p.vehicle.mass_kg - p.world.gravity_m_s2;
    EXPECT_LT(expected_a, 0.0);
    EXPECT_NEAR(w.truth().velocity_m_s.z(), expected_a * 0.5, 1e-6);
}

}  // namespace
}  // namespace ns::sim
