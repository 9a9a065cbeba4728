#include "firmware/vehicle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace ns;
using namespace ns::fw;

namespace {

class RecordingHal final : public Hal {
public:
    void setMotorThrusts(const std::array<float, 4>& thrust_N) override {
        last = thrust_N;
        ++writes;
    }
    void onEvent(VehicleEvent e) override { events.push_back(e); }
    bool saw(VehicleEvent e) const {
        return std::find(events.begin(), events.end(), e) != events.end();
    }
    float total() const { return last[0] + last[1] + last[2] + last[3]; }
    std::array<float, 4> last{};
    long writes = 0;
    std::vector<VehicleEvent> events;
};

// A vehicle that can only move vertically and stays level: enough to close the loop around the
// stack's scheduling, state machine and failsafe without the full simulator. The motors lag
// like the real ones, the floor holds the vehicle up.
struct VerticalPlant {
    double mass = 0.034;
    double z = 0.0, vz = 0.0;
    double thrust = 0.0;
    double support = 0.0;
    double external = 0.0;  // an extra vertical force (a push from below), N

    void step(double dt, const std::array<float, 4>& cmd) {
        const double target = double(cmd[0]) + cmd[1] + cmd[2] + cmd[3];
        thrust += (1.0 - std::exp(-dt / 0.05)) * (target - thrust);
        double a = (thrust + external) / mass - 9.81;
        support = 0.0;
        if (z <= 0.0 && a <= 0.0) {
            support = mass * 9.81 - thrust;
            a = 0.0;
            vz = 0.0;
            z = 0.0;
        }
        vz += a * dt;
        z += vz * dt;
        if (z < 0.0) {
            // Touch-down: the floor stops the vehicle within this step, and the accelerometer
            // feels that as a short, hard push.
            support += mass * -vz / dt;
            z = 0.0;
            vz = 0.0;
        }
    }
    ImuSample imu() const {
        ImuSample s;
        s.accel_m_s2 = Vec3(0.0f, 0.0f, static_cast<float>((thrust + support + external) / mass));
        return s;
    }
    PoseMeasurement pose() const {
        PoseMeasurement p;
        p.position_m = Vec3(0.0f, 0.0f, static_cast<float>(z));
        return p;
    }
};

struct Rig {
    RecordingHal hal;
    Vehicle vehicle{hal};
    VerticalPlant plant;
    bool poses = true;
    long tick = 0;

    void run(double seconds) {
        const long n = std::lround(seconds * 1000.0);
        for (long i = 0; i < n; ++i) {
            plant.step(0.001, hal.last);
            if (poses && tick % 10 == 0) {
                vehicle.onExternalPose(plant.pose());
            }
            vehicle.tick(plant.imu());
            ++tick;
        }
    }
    void takeoffAndHover() {
        run(1.0);
        ASSERT_TRUE(vehicle.takeoff());
        run(5.0);
        ASSERT_EQ(vehicle.state(), FlightState::Flying);
        ASSERT_NEAR(plant.z, 0.6, 0.05);
    }
};

}  // namespace

TEST(Vehicle, LoopRatesAre1kHz500Hz100Hz) {
    RecordingHal hal;
    Vehicle v(hal);
    ImuSample still;
    still.accel_m_s2 = Vec3(0.0f, 0.0f, kGravity_m_s2);
    const long writes0 = hal.writes;
    for (int i = 0; i < 1000; ++i) {
        v.tick(still);
    }
    EXPECT_EQ(v.ticks(), 1000u);
    EXPECT_EQ(v.attitudeUpdates(), 500u);
    EXPECT_EQ(v.positionUpdates(), 100u);
    // The motors are written once per attitude step, even on the ground (with zeros).
    EXPECT_EQ(hal.writes - writes0, 500);
    EXPECT_FLOAT_EQ(v.time_s(), 1.0f);
}

TEST(Vehicle, RefusesToTakeOffWithoutAPose) {
    Rig r;
    r.poses = false;
    r.run(1.0);
    EXPECT_FALSE(r.vehicle.takeoff());
    r.run(1.0);
    EXPECT_EQ(r.vehicle.state(), FlightState::Idle);
    EXPECT_EQ(r.hal.total(), 0.0f);
}

TEST(Vehicle, TakesOffToTheDefaultHeightAndHolds) {
    Rig r;
    r.takeoffAndHover();
    r.run(3.0);
    EXPECT_NEAR(r.plant.z, 0.6, 0.01);
    EXPECT_NEAR(r.vehicle.telemetry().des_z, 0.6f, 0.01f);
}

TEST(Vehicle, PoseTimeoutLevelsOutDescendsAndStopsTheMotors) {
    Rig r;
    r.takeoffAndHover();
    r.poses = false;
    r.run(0.15);
    EXPECT_FALSE(r.vehicle.failsafeActive()) << "the timeout is 0.2 s";
    r.run(0.1);
    EXPECT_TRUE(r.vehicle.failsafeActive());
    EXPECT_TRUE(r.hal.saw(VehicleEvent::PoseLost));
    EXPECT_EQ(r.vehicle.telemetry().ev_pose_lost, 1.0f);
    // Level, and descending: it must not keep flying blind at the last setpoint.
    EXPECT_EQ(r.vehicle.telemetry().attd_roll, 0.0f);
    EXPECT_EQ(r.vehicle.telemetry().attd_pitch, 0.0f);
    const double z0 = r.plant.z;
    r.run(0.5);
    EXPECT_LT(r.plant.z, z0 - 0.1);
    EXPECT_LT(r.plant.vz, -0.2);
    EXPECT_GT(r.plant.vz, -1.0) << "a controlled descent, not a fall";
    // Down on the floor the motors stop, before the failsafe's time limit.
    r.run(3.0);
    EXPECT_EQ(r.plant.z, 0.0);
    EXPECT_TRUE(r.hal.saw(VehicleEvent::FailsafeMotorsOff));
    EXPECT_EQ(r.hal.total(), 0.0f);
    r.run(1.0);
    EXPECT_EQ(r.hal.total(), 0.0f);
    EXPECT_FALSE(r.vehicle.takeoff()) << "needs a reset after a failsafe landing";
}

TEST(Vehicle, EmergencyStopCutsTheMotorsAtOnce) {
    Rig r;
    r.takeoffAndHover();
    ASSERT_GT(r.hal.total(), 0.2f);
    r.vehicle.emergencyStop();
    EXPECT_EQ(r.hal.total(), 0.0f) << "no waiting for the next tick";
    EXPECT_EQ(r.vehicle.state(), FlightState::Emergency);
    EXPECT_TRUE(r.hal.saw(VehicleEvent::EmergencyStop));
    for (int i = 0; i < 200; ++i) {
        r.run(0.001);
        ASSERT_EQ(r.hal.total(), 0.0f);
    }
    EXPECT_FALSE(r.vehicle.takeoff());
    r.run(2.0);  // fallen to the floor
    r.vehicle.reset();
    r.run(1.0);
    EXPECT_EQ(r.vehicle.state(), FlightState::Idle);
    EXPECT_TRUE(r.vehicle.takeoff());
}

TEST(Vehicle, EveryControllerHovers) {
    for (ControllerKind k :
         {ControllerKind::Nanoswarm, ControllerKind::Paper, ControllerKind::EulerPid}) {
        Rig r;
        r.vehicle.selectController(k);
        r.takeoffAndHover();
        EXPECT_EQ(r.vehicle.controller(), k);
        EXPECT_EQ(r.vehicle.telemetry().controller, static_cast<float>(k));
    }
}

TEST(Vehicle, APushFromBelowWhileLandingIsNotALanding) {
    Rig r;
    r.takeoffAndHover();
    ASSERT_TRUE(r.vehicle.land());
    r.run(0.5);  // descending, still ~0.4 m up
    ASSERT_EQ(r.vehicle.state(), FlightState::Landing);
    ASSERT_GT(r.plant.z, 0.3);
    const double z_before = r.plant.z;
    r.plant.external = 0.2;  // 60 ms push from below, like a hand
    r.run(0.06);
    r.plant.external = 0.0;
    double z_min = r.plant.z;
    for (int i = 0; i < 300; ++i) {
        r.run(0.001);
        z_min = std::min(z_min, r.plant.z);
        ASSERT_EQ(r.vehicle.state(), FlightState::Landing) << "landed in mid-air";
    }
    // The landing probe may drop the thrust for a moment; the descent goes on, barely faster.
    EXPECT_GT(z_min, z_before - 0.4 * 0.36 - 0.06);
    EXPECT_EQ(r.vehicle.telemetry().ev_land, 0.0f);
    r.run(3.0);
    EXPECT_EQ(r.plant.z, 0.0);
    EXPECT_EQ(r.vehicle.state(), FlightState::Landed) << "and the real touch-down is detected";
    EXPECT_EQ(r.vehicle.telemetry().ev_land, 1.0f);
}
