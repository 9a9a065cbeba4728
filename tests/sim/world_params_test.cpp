#include "app/sim/world_params.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "app/sim/world.hpp"

namespace ns::sim {
namespace {

std::string messageOf(WorldParams& p, const std::string& assignment) {
    try {
        applyWorldAssignment(p, assignment);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(WorldParams, DefaultsAreTheIssuesWorld) {
    const WorldParams p;
    EXPECT_DOUBLE_EQ(p.vehicle.mass_kg, 0.034);
    EXPECT_DOUBLE_EQ(p.vehicle.inertia_x_kgm2, 16.571710e-6);
    EXPECT_DOUBLE_EQ(p.vehicle.inertia_z_kgm2, 29.261652e-6);
    EXPECT_DOUBLE_EQ(p.motor.tau_up_s, 0.05);
    EXPECT_DOUBLE_EQ(p.motor.tau_down_s, 0.06);
    EXPECT_DOUBLE_EQ(p.mocap.rate_hz, 100.0);
    EXPECT_DOUBLE_EQ(p.mocap.noise_m, 0.0005);
    EXPECT_DOUBLE_EQ(p.link.loss, 0.02);
    EXPECT_DOUBLE_EQ(p.mocap.frame_tilt_deg, 0.5);
    EXPECT_DOUBLE_EQ(p.marker.misalign_deg, 2.0);
    EXPECT_LE(p.sim.dt_s, 0.001);  // at least 1 kHz
    EXPECT_NO_THROW(validateWorldParams(p));
}

TEST(WorldParams, EveryKeyIsUniqueDocumentedAndRoundTrips) {
    std::set<std::string> keys;
    WorldParams p;
    for (const auto& spec : worldParamSpecs()) {
        EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
        EXPECT_GT(std::string(spec.unit).size(), 0u) << spec.key;
        EXPECT_GT(std::string(spec.description).size(), 0u) << spec.key;
        const std::string before = getWorldParam(p, spec.key);
        setWorldParam(p, spec.key, before);
        EXPECT_EQ(getWorldParam(p, spec.key), before) << spec.key;
        EXPECT_NE(worldParamsJson(p).find(std::string("\"") + spec.key + "\""), std::string::npos);
        EXPECT_NE(worldParamsHelp().find(spec.key), std::string::npos);
    }
    for (const char* required : {"vehicle.mass_kg", "motor.tau_up_s", "motor.tau_down_s",
                                 "mocap.latency_s", "mocap.noise_m", "mocap.rate_hz", "link.loss",
                                 "mocap.frame_tilt_deg", "marker.misalign_deg", "imu.gyro_noise",
                                 "imu.accel_bias", "world.box_enabled", "sim.dt_s"}) {
        EXPECT_TRUE(keys.count(required)) << required;
    }
}

TEST(WorldParams, SetChangesTheField) {
    WorldParams p;
    applyWorldAssignment(p, "vehicle.mass_kg=0.031");
    EXPECT_DOUBLE_EQ(p.vehicle.mass_kg, 0.031);
    applyWorldAssignment(p, "world.box_enabled=true");
    EXPECT_TRUE(p.world.box_enabled);
    applyWorldAssignment(p, "world.box_enabled=0");
    EXPECT_FALSE(p.world.box_enabled);
    applyWorldAssignment(p, "mocap.latency_s=2.5e-2");
    EXPECT_DOUBLE_EQ(p.mocap.latency_s, 0.025);
    EXPECT_EQ(getWorldParam(p, "mocap.latency_s"), "0.025");
}

TEST(WorldParams, BadInputThrowsOneLineInvalidArgument) {
    for (const char* bad : {"no.such_key=1", "vehicle.mass_kg", "vehicle.mass_kg=",
                            "vehicle.mass_kg=abc", "vehicle.mass_kg=0.03x", "vehicle.mass_kg=nan",
                            "vehicle.mass_kg=inf", "vehicle.mass_kg=-1", "link.loss=1.5",
                            "sim.dt_s=0.01", "mocap.rate_hz=0", "world.box_enabled=maybe", "=3"}) {
        WorldParams p;
        const WorldParams before = p;
        EXPECT_THROW(applyWorldAssignment(p, bad), std::invalid_argument) << bad;
        const std::string msg = messageOf(p, bad);
        EXPECT_FALSE(msg.empty()) << bad;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << bad;
        EXPECT_EQ(worldParamsJson(p), worldParamsJson(before)) << "bad value was stored: " << bad;
    }
}

TEST(WorldParams, TrySetSeparatesUnknownKeysFromBadValues) {
    WorldParams p;
    EXPECT_FALSE(trySetWorldParam(p, "position.kp_x", "3"));
    EXPECT_TRUE(trySetWorldParam(p, "link.loss", "0.1"));
    EXPECT_THROW(trySetWorldParam(p, "link.loss", "lots"), std::invalid_argument);
}

TEST(WorldParams, CrossFieldChecksRejectInconsistentWorlds) {
    WorldParams p;
    p.motor.min_thrust_N = 0.2;
    EXPECT_THROW(validateWorldParams(p), std::invalid_argument);
    EXPECT_THROW(World(p, 1), std::invalid_argument);
    WorldParams q;
    q.vehicle.mass_kg = -0.03;  // bypassing the registry still gets caught
    EXPECT_THROW(World(q, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ns::sim
