#include "firmware/telemetry.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

using namespace ns::fw;

TEST(Telemetry, EveryPaperFigureTraceHasANamedVariable) {
    // Figures 13–26: attitude (Euler and quaternion, desired and actual), torque, d̂, f_i, f̂_e,
    // raw f_e, collision low/high-pass, desired (raw, filtered) and actual position, velocity,
    // motor thrusts, state and events; plus bitcraze's stateEstimate names.
    const char* required[] = {
        "stateEstimate.x",
        "stateEstimate.y",
        "stateEstimate.z",
        "stateEstimate.roll",
        "stateEstimate.pitch",
        "stateEstimate.yaw",
        "stateEstimate.vx",
        "stateEstimate.qw",
        "att.roll",
        "att.pitch",
        "attDes.roll",
        "attDes.pitch",
        "attDes.yaw",
        "attDes.qw",
        "attDes.qz",
        "attFilt.qx",
        "tau.x",
        "tau.y",
        "tau.z",
        "torqueObs.x",
        "torqueObs.y",
        "forceCtl.fiX",
        "forceCtl.fiZ",
        "forceObs.x",
        "forceObs.z",
        "forceObs.rawX",
        "forceObs.rawZ",
        "collision.lpX",
        "collision.hpZ",
        "collision.hpNorm",
        "setpoint.x",
        "setpoint.z",
        "ctrltarget.x",
        "ctrltarget.vz",
        "ctrltarget.az",
        "motor.f1",
        "motor.f4",
        "fsm.state",
        "event.landing",
        "event.collision",
        "event.collDirX",
        "event.estop",
        "event.poseLost",
        "ctrl.thrust",
    };
    for (const char* name : required) {
        EXPECT_NE(findLogVar(name), nullptr) << name;
    }
    EXPECT_EQ(findLogVar("stateEstimate.nope"), nullptr);
    EXPECT_EQ(findLogVar("stateEstimate"), nullptr);
}

TEST(Telemetry, NamesAreUniqueAndPointersDistinctFields) {
    std::set<std::string> names;
    std::set<const float*> fields;
    TelemetryFrame frame{};
    for (std::size_t i = 0; i < logVarCount(); ++i) {
        const LogVarDescriptor& d = logVar(i);
        EXPECT_TRUE(names.insert(std::string(d.group) + "." + d.name).second);
        EXPECT_LE(std::strlen(d.group) + std::strlen(d.name), 24u);
        EXPECT_GT(std::strlen(d.unit), 0u);
        EXPECT_TRUE(fields.insert(logVarPointer(frame, d)).second);
    }
    // A write through the struct is visible through the descriptor.
    frame.f_y = 0.125f;
    EXPECT_EQ(*logVarPointer(frame, *findLogVar("forceCtl.fY")), 0.125f);
    frame.est_z = -3.0f;
    EXPECT_EQ(*logVarPointer(frame, *findLogVar("stateEstimate.z")), -3.0f);
}
