// bitcraze crazyflie-firmware's out-of-tree controller hooks (src/modules/interface/controller/
// controller.h with CONFIG_CONTROLLER_OOT), implemented with the nanoswarm flight stack.
//
// The only file of this tree that includes bitcraze headers: it is compiled inside their Kbuild
// build (firmware/cf2/bitcraze/build_oot.cmake stages it), never in ours. Everything it does is
// unit conversion between their structs and ns::cf2::OotController (nanoswarm_oot.hpp):
//   sensors: gyro deg/s → rad/s, accelerometer g → m/s² (specific force, +g on z at rest);
//   state:   attitudeQuaternion (x, y, z, w: body → world), position m, velocity m/s — the
//            Crazyflie's frames are the paper's (world z up, body x forward, y left, z up);
//   setpoint: flown when x, y and z are in absolute position mode (high-level commander,
//            position setpoints); yaw absolute (deg) or integrated from a yaw rate (deg/s);
//   output:  per-motor thrusts as controlModeForce normalised forces (thrust / THRUST_MAX),
//            M1..M4 in bitcraze's order, which is eq. 14's.
// Anything else (manual thrust setpoints, stop, supervisor lock) gives zero forces, and the
// controller re-engages from the current state the next time a position setpoint arrives.
#include <cmath>
#include <cstdint>
#include <new>

#include "firmware/cf2/bitcraze/nanoswarm_oot.hpp"

extern "C" {
#include "controller.h"
#include "platform_defaults.h"
}

namespace {

constexpr float kDegToRad = 0.0174532925f;
constexpr float kStandardGravity_m_s2 = 9.81f;
constexpr float kTick_s = 0.001f;  // the stabilizer loop runs at RATE_MAIN_LOOP = 1 kHz

// No static constructors run in the stock firmware: the controller lives in zeroed storage and
// is constructed in controllerOutOfTreeInit().
alignas(ns::cf2::OotController) unsigned char g_storage[sizeof(ns::cf2::OotController)];
ns::cf2::OotController* g_controller = nullptr;
float g_yaw_rad = 0.0f;  // yaw setpoint while it is given as a rate
bool g_engaged = false;

float yawOf(const ns::Quat& q) {
    return std::atan2(2.0f * (q.w() * q.z() + q.x() * q.y()),
                      1.0f - 2.0f * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace

extern "C" void controllerOutOfTreeInit(void) {
    if (g_controller == nullptr) {
        g_controller = ::new (g_storage) ns::cf2::OotController();
    }
    ns::cf2::OotPlatform platform;
    platform.mass_kg = CF_MASS;
    platform.arm_m = ARM_LENGTH;
    platform.motor_max_N = THRUST_MAX;
    platform.torque_ratio_m = THRUST2TORQUE;
    g_controller->init(platform);
    g_engaged = false;
}

extern "C" bool controllerOutOfTreeTest(void) {
    return g_controller != nullptr;
}

extern "C" void controllerOutOfTree(control_t* control, const setpoint_t* setpoint,
                                    const sensorData_t* sensors, const state_t* state,
                                    const stabilizerStep_t stabilizerStep) {
    ns::cf2::OotInput in;
    in.tick = stabilizerStep;
    in.position_mode =
        setpoint->mode.x == modeAbs && setpoint->mode.y == modeAbs && setpoint->mode.z == modeAbs;
    in.q_bi = ns::Quat(state->attitudeQuaternion.w, state->attitudeQuaternion.x,
                       state->attitudeQuaternion.y, state->attitudeQuaternion.z);
    in.position_m = ns::Vec3(state->position.x, state->position.y, state->position.z);
    in.velocity_m_s = ns::Vec3(state->velocity.x, state->velocity.y, state->velocity.z);
    in.gyro_rad_s = kDegToRad * ns::Vec3(sensors->gyro.x, sensors->gyro.y, sensors->gyro.z);
    in.accel_m_s2 =
        kStandardGravity_m_s2 * ns::Vec3(sensors->acc.x, sensors->acc.y, sensors->acc.z);
    in.setpoint_m = ns::Vec3(setpoint->position.x, setpoint->position.y, setpoint->position.z);

    if (!in.position_mode) {
        g_engaged = false;
    } else if (!g_engaged) {
        g_yaw_rad = yawOf(in.q_bi);
        g_engaged = true;
    }
    if (setpoint->mode.yaw == modeAbs) {
        g_yaw_rad = kDegToRad * setpoint->attitude.yaw;
    } else if (setpoint->mode.yaw == modeVelocity) {
        g_yaw_rad += kDegToRad * setpoint->attitudeRate.yaw * kTick_s;
    }
    in.setpoint_yaw_rad = g_yaw_rad;

    const ns::cf2::OotOutput& out =
        g_controller != nullptr ? g_controller->update(in) : ns::cf2::OotOutput{};
    control->controlMode = controlModeForce;
    for (int i = 0; i < STABILIZER_NR_OF_MOTORS; ++i) {
        control->normalizedForces[i] = out.motors_on ? out.motor_thrust_N[i] / THRUST_MAX : 0.0f;
    }
}
