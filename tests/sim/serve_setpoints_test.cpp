// Low-level setpoints reach the vehicle and move it the way their definitions say: position,
// full state, velocity (world), hover (body velocity + height) and the attitude-type RPYT.
#include <cmath>

#include "core/math/quaternion.hpp"
#include "serve_test_util.hpp"

namespace ns::sim {
namespace {

using test::Rig;

crtp::Packet position(const Vec3d& p, float yaw_deg = 0.0f) {
    return crtp::encodePositionSetpoint(
        {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()), yaw_deg});
}

// Streams `make()` at 50 Hz for `seconds`.
template <class F>
void stream(Rig& rig, double seconds, F make) {
    for (int k = 0; k < static_cast<int>(seconds * 50.0); ++k) {
        rig.engine.post(0, make());
        rig.run(0.02);
    }
}

struct Flying {
    Rig rig{test::lockstepConfig(1, true)};
    Vec3d hover_at;
    Flying() {
        rig.run(1.0);
        const Vec3d start = rig.engine.snapshot(0).position_m;
        hover_at = Vec3d(start.x(), start.y(), 0.7);
        stream(rig, 4.0, [&] { return position(hover_at); });
        EXPECT_LT((rig.engine.snapshot(0).position_m - hover_at).norm(), 0.05);
    }
    Vec3d pos() { return rig.engine.snapshot(0).position_m; }
    double yaw() { return quatToEuler(rig.engine.snapshot(0).q_bv.cast<float>()).z(); }
};

TEST(ServeSetpoints, PositionWithYaw) {
    Flying f;
    const Vec3d goal = f.hover_at + Vec3d(0.4, -0.3, 0.2);
    stream(f.rig, 4.0, [&] { return position(goal, 45.0f); });
    EXPECT_LT((f.pos() - goal).norm(), 0.05);
    EXPECT_NEAR(f.yaw(), degToRad(45.0f), 0.05);
}

TEST(ServeSetpoints, FullStateTrajectoryIsTracked) {
    Flying f;
    // A circle at 0.5 rad/s, radius 0.3 m, streamed with its velocity and acceleration.
    const double r = 0.3, w = 0.5;
    const Vec3d centre = f.hover_at - Vec3d(r, 0.0, 0.0);
    double t = 0.0, max_radius_err = 0.0, max_err = 0.0;
    for (int k = 0; k < 600; ++k) {
        t += 0.02;
        crtp::FullState m;
        const double c = std::cos(w * t), s = std::sin(w * t);
        m.position_m = {static_cast<float>(centre.x() + r * c),
                        static_cast<float>(centre.y() + r * s), static_cast<float>(centre.z())};
        m.velocity_m_s = {static_cast<float>(-r * w * s), static_cast<float>(r * w * c), 0.0f};
        m.accel_m_s2 = {static_cast<float>(-r * w * w * c), static_cast<float>(-r * w * w * s),
                        0.0f};
        f.rig.engine.post(0, *crtp::encodeFullState(m));
        f.rig.run(0.02);
        if (k > 150) {
            const Vec3d want(m.position_m[0], m.position_m[1], m.position_m[2]);
            max_err = std::max(max_err, (f.pos() - want).norm());
            const Vec3d d = f.pos() - centre;
            max_radius_err = std::max(max_radius_err, std::fabs(std::hypot(d.x(), d.y()) - r));
            EXPECT_NEAR(d.z(), 0.0, 0.03);
        }
    }
    // On the circle; behind the streamed point by about the setpoint filter's lag (eq. 18,
    // Λ = 5: 3/Λ = 0.6 s at 0.15 m/s).
    EXPECT_LT(max_radius_err, 0.03);
    EXPECT_LT(max_err, 0.12);
}

TEST(ServeSetpoints, VelocityWorldIsIntegratedOnboard) {
    Flying f;
    const Vec3d before = f.pos();
    crtp::VelocityWorld v;
    v.vx_m_s = 0.3f;
    v.vz_m_s = -0.1f;
    stream(f.rig, 2.0, [&] { return crtp::encodeVelocityWorld(v); });
    v = {};
    stream(f.rig, 2.0, [&] { return crtp::encodeVelocityWorld(v); });
    const Vec3d moved = f.pos() - before;
    EXPECT_NEAR(moved.x(), 0.6, 0.08);
    EXPECT_NEAR(moved.z(), -0.2, 0.05);
    EXPECT_NEAR(moved.y(), 0.0, 0.05);
    // Stopped: it holds where the reference stopped.
    const Vec3d held = f.pos();
    stream(f.rig, 1.0, [&] { return crtp::encodeVelocityWorld(v); });
    EXPECT_LT((f.pos() - held).norm(), 0.03);
}

TEST(ServeSetpoints, HoverUsesBodyVelocityAndAbsoluteHeight) {
    Flying f;
    stream(f.rig, 3.0, [&] { return position(f.hover_at, 90.0f); });  // nose along +y
    const Vec3d before = f.pos();
    crtp::Hover h;
    h.vx_m_s = 0.25f;  // forward, i.e. +y in the world now
    h.z_m = 0.9f;
    stream(f.rig, 2.0, [&] { return crtp::encodeHover(h); });
    h.vx_m_s = 0.0f;
    stream(f.rig, 2.0, [&] { return crtp::encodeHover(h); });
    const Vec3d moved = f.pos() - before;
    EXPECT_NEAR(moved.y(), 0.5, 0.08);
    EXPECT_NEAR(moved.x(), 0.0, 0.06);
    EXPECT_NEAR(f.pos().z(), 0.9, 0.05);
}

TEST(ServeSetpoints, RpytPitchMovesForwardAndThrustHoldsHeight) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.0);
    rig.engine.post(0, crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 0}));  // unlock the thrust
    const Vec3d start = rig.engine.snapshot(0).position_m;
    const Vec3d hover_at(start.x(), start.y(), 0.7);
    stream(rig, 4.0, [&] { return position(hover_at); });
    const Vec3d before = rig.engine.snapshot(0).position_m;
    // Hover thrust of the nominal vehicle in RPYT units.
    float hover = 0.0f;
    rig.engine.withVehicle(0, [&](SimVehicle& v) {
        const fw::FlightParams& p = v.vehicle().params();
        hover = p.vehicle.mass_kg * kGravity_m_s2 / (4.0f * p.allocation.motor_max_N) * 65535.0f;
    });
    // cflib sends −pitch: a forward stick is a negative wire pitch.
    stream(rig, 2.0, [&] {
        return crtp::encodeRpyt({0.0f, -5.0f, 0.0f, static_cast<std::uint16_t>(hover)});
    });
    const Vec3d moved = rig.engine.snapshot(0).position_m - before;
    EXPECT_GT(moved.x(), 0.3);  // +x = forward at yaw 0
    EXPECT_LT(std::fabs(moved.y()), 0.05);
    EXPECT_LT(std::fabs(moved.z()), 0.1);
    // Roll right (positive roll) moves to −y.
    const Vec3d p1 = rig.engine.snapshot(0).position_m;
    stream(rig, 2.0, [&] {
        return crtp::encodeRpyt({5.0f, 0.0f, 0.0f, static_cast<std::uint16_t>(hover)});
    });
    EXPECT_LT((rig.engine.snapshot(0).position_m - p1).y(), -0.3);
    // Zero thrust in flight: motors off, as on a Crazyflie.
    rig.engine.post(0, crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 0}));
    rig.run(0.05);
    EXPECT_FALSE(rig.engine.snapshot(0).motors_on);
}

TEST(ServeSetpoints, RpytThrustTakesOffAndJoinsWhereTheClimbEnded) {
    Rig rig(test::lockstepConfig(1, true));
    rig.run(1.0);
    rig.engine.post(0, crtp::encodeRpyt({0.0f, 0.0f, 0.0f, 0}));  // unlock
    float hover = 0.0f;
    rig.engine.withVehicle(0, [&](SimVehicle& v) {
        const fw::FlightParams& p = v.vehicle().params();
        hover = p.vehicle.mass_kg * kGravity_m_s2 / (4.0f * p.allocation.motor_max_N) * 65535.0f;
    });
    // A little above hover thrust: the reference rises, the onboard take-off starts.
    // The vehicle lags the onboard climb; what must not happen is a sink back towards the
    // height where the reference triggered the take-off once the stream takes over.
    double max_z = 0.0, worst_sink = 0.0;
    bool climbed = false;
    rig.each_tick = [&](double) {
        const SimVehicleSnapshot s = rig.engine.snapshot(0);
        climbed = climbed || s.state == FlightState::Flying;
        max_z = std::max(max_z, s.position_m.z());
        if (climbed) {
            worst_sink = std::max(worst_sink, max_z - s.position_m.z());
        }
    };
    stream(rig, 3.0, [&] {
        return crtp::encodeRpyt({0.0f, 0.0f, 0.0f, static_cast<std::uint16_t>(hover * 1.05f)});
    });
    ASSERT_TRUE(climbed);
    // Then hover thrust: it stays up (no sink back to where the take-off was triggered).
    stream(rig, 2.0, [&] {
        return crtp::encodeRpyt({0.0f, 0.0f, 0.0f, static_cast<std::uint16_t>(hover)});
    });
    EXPECT_EQ(rig.engine.snapshot(0).state, FlightState::Flying);
    EXPECT_LT(worst_sink, 0.05);
    EXPECT_GT(rig.engine.snapshot(0).position_m.z(), 0.7);
}

TEST(ServeSetpoints, CurrentMeasurementFollowsTheMotorLoad) {
    Flying f;
    float flying_A = 0.0f, charge = 0.0f;
    f.rig.engine.withVehicle(0, [&](SimVehicle& v) {
        flying_A = v.router().serviceLog().curr_A;
        charge = v.router().serviceLog().curr_charge_mAh;
    });
    // Hover of a 34 g vehicle: about 2 A (0.5 A per motor) plus the idle draw.
    EXPECT_GT(flying_A, 1.6f);
    EXPECT_LT(flying_A, 2.8f);
    EXPECT_GT(charge, 1.0f);
    const float vbat = f.rig.engine.snapshot(0).vbat_V;
    EXPECT_GT(vbat, 3.5f);
    EXPECT_LT(vbat, 4.2f);
}

}  // namespace
}  // namespace ns::sim
