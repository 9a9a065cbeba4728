// The Vehicle's external-controller hook (firmware/external_controller.hpp), the pipeline the
// plugins fly through: called every tick with the estimator's state and the state machine's
// setpoint, its output reaches the motors (through the allocation or clamped), the detectors
// keep working on the thrust it commands, and a non-finite output stops the motors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/control/allocation.hpp"
#include "firmware/external_controller.hpp"
#include "firmware/hal.hpp"
#include "firmware/vehicle.hpp"

using namespace ns;
using namespace ns::fw;

namespace {

class Recorder final : public ExternalController {
public:
    bool step(const ExternalControllerInput& in, ExternalControllerOutput& out) override {
        ++calls;
        last = in;
        if (in.loops_reset) {
            ++resets;
        }
        out = reply;
        return ok;
    }
    int calls = 0;
    int resets = 0;
    bool ok = true;
    ExternalControllerInput last{};
    ExternalControllerOutput reply{};
};

// A vehicle at rest on the ground with a pose, ready to take off.
struct Bench {
    NullHal hal;
    Vehicle v{hal};
    Recorder ctl;
    Bench() {
        v.setExternalController(&ctl);
        PoseMeasurement pose;
        pose.position_m = Vec3(0.1f, -0.2f, 0.0f);
        ImuSample imu;
        imu.accel_m_s2 = Vec3(0.0f, 0.0f, kGravity_m_s2);
        for (int i = 0; i < 500; ++i) {
            if (i % 10 == 0) {
                v.onExternalPose(pose);
            }
            v.tick(imu);
        }
    }
    void ticks(int n, const ImuSample& imu = restingImu()) {
        for (int i = 0; i < n; ++i) {
            if (v.ticks() % 10 == 0) {
                PoseMeasurement pose;
                pose.position_m = Vec3(0.1f, -0.2f, 0.0f);
                v.onExternalPose(pose);
            }
            v.tick(imu);
        }
    }
    static ImuSample restingImu() {
        ImuSample imu;
        imu.accel_m_s2 = Vec3(0.0f, 0.0f, kGravity_m_s2);
        return imu;
    }
};

}  // namespace

TEST(ExternalControllerHook, CalledEveryTickWithTheEstimate) {
    Bench b;
    EXPECT_EQ(b.ctl.calls, 500);
    EXPECT_EQ(b.ctl.resets, 1);  // the first tick
    EXPECT_EQ(b.ctl.last.tick, 500u);
    EXPECT_TRUE(b.ctl.last.position_tick);
    EXPECT_EQ(b.ctl.last.state, FlightState::Idle);
    EXPECT_FALSE(b.ctl.last.motors_enabled);
    EXPECT_TRUE(b.ctl.last.pose_valid);
    EXPECT_NEAR(b.ctl.last.position_m.x(), 0.1f, 1e-4f);
    EXPECT_NEAR(b.ctl.last.position_m.y(), -0.2f, 1e-4f);
    EXPECT_NEAR(b.ctl.last.imu_raw.accel_m_s2.z(), kGravity_m_s2, 1e-6f);
    EXPECT_NEAR(b.ctl.last.mass_kg, b.v.params().vehicle.mass_kg, 1e-6f);
    // On the ground with no thrust the force observer sees the floor's support (eq. 23).
    EXPECT_GT(b.ctl.last.external_force_raw_N.z(), 0.25f);
    b.ticks(1);
    EXPECT_FALSE(b.ctl.last.position_tick);
    // Motors off: whatever it says is not applied.
    b.ctl.reply.thrust_N = 0.3f;
    b.ticks(20);
    for (float m : b.hal.last) {
        EXPECT_EQ(m, 0.0f);
    }
}

TEST(ExternalControllerHook, TakeoffResetsTheLoopsAndTheOutputIsAllocated) {
    Bench b;
    b.ctl.reply.mode = ExternalOutputMode::ThrustTorque;
    b.ctl.reply.thrust_N = 0.3f;
    b.ctl.reply.torque_Nm = Vec3(0.0f, 0.0f, 1e-4f);
    ASSERT_TRUE(b.v.takeoff());
    const int resets = b.ctl.resets;
    b.ticks(10);
    EXPECT_EQ(b.ctl.resets, resets + 1);
    EXPECT_EQ(b.ctl.last.state, FlightState::TakingOff);
    EXPECT_TRUE(b.ctl.last.motors_enabled);
    // Take-off ramp: the setpoint starts at the take-off point.
    EXPECT_NEAR(b.ctl.last.setpoint.position_m.x(), 0.1f, 1e-3f);
    const AllocationResult want = allocate(b.v.params().allocation, Vec3(0, 0, 1e-4f), 0.3f);
    for (int i = 0; i < 4; ++i) {
        EXPECT_FLOAT_EQ(b.hal.last[i], want.thrust_N[i]);
    }
    EXPECT_FLOAT_EQ(b.v.telemetry().thrust_N, want.thrust_achieved_N);

    b.ctl.reply.mode = ExternalOutputMode::MotorThrusts;
    b.ctl.reply.motor_thrust_N = {0.05f, 0.5f, -0.1f, 0.07f};
    b.ticks(1);
    const float max = b.v.params().allocation.motor_max_N;
    EXPECT_FLOAT_EQ(b.hal.last[0], 0.05f);
    EXPECT_FLOAT_EQ(b.hal.last[1], max);  // clamped
    EXPECT_FLOAT_EQ(b.hal.last[2], 0.0f);
    EXPECT_FLOAT_EQ(b.hal.last[3], 0.07f);
}

TEST(ExternalControllerHook, ForceObserverSeesTheCommandedThrust) {
    // Resting on the floor, a commanded hover thrust that the (fake) IMU does not feel must show
    // up in f_e as a force pulling down: the observer is fed the plugin's thrust.
    Bench b;
    const float before = b.ctl.last.external_force_raw_N.z();
    b.ctl.reply.thrust_N = 0.3f;
    ASSERT_TRUE(b.v.takeoff());
    b.ticks(300);
    EXPECT_LT(b.ctl.last.external_force_raw_N.z(), before - 0.2f);
    EXPECT_GT(b.ctl.last.motor_thrust_model_N[0], 0.05f);
}

TEST(ExternalControllerHook, NonFiniteOutputOrFailureStopsTheMotors) {
    for (int variant = 0; variant < 3; ++variant) {
        Bench b;
        b.ctl.reply.thrust_N = 0.3f;
        ASSERT_TRUE(b.v.takeoff());
        b.ticks(50);
        ASSERT_GT(b.hal.last[0], 0.0f);
        if (variant == 0) {
            b.ctl.reply.thrust_N = std::numeric_limits<float>::quiet_NaN();
        } else if (variant == 1) {
            b.ctl.reply.mode = ExternalOutputMode::MotorThrusts;
            b.ctl.reply.motor_thrust_N[3] = std::numeric_limits<float>::infinity();
        } else {
            b.ctl.ok = false;
        }
        const int calls = b.ctl.calls;
        b.ticks(1);
        EXPECT_TRUE(b.v.externalControllerFailed()) << variant;
        EXPECT_EQ(b.v.state(), FlightState::Emergency) << variant;
        for (float m : b.hal.last) {
            EXPECT_EQ(m, 0.0f) << variant;
        }
        b.ticks(20);
        EXPECT_EQ(b.ctl.calls, calls + 1) << "not stepped again after the failure";
        for (float m : b.hal.last) {
            EXPECT_EQ(m, 0.0f) << variant;
        }
        // reset() clears it; the controller flies again.
        b.v.reset();
        EXPECT_FALSE(b.v.externalControllerFailed());
        b.ctl.ok = true;
        b.ticks(1);
        EXPECT_EQ(b.ctl.calls, calls + 2);
    }
}
