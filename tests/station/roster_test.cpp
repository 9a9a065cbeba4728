#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/station/roster.hpp"
#include "core/math/quaternion.hpp"

using namespace ns::station;

TEST(Roster, ReadsCrazyswarmV1Files) {
    const Roster r = parseRoster(R"(
crazyflies:
  - id: 1
    channel: 80
    initialPosition: [0.0, 0.5, 0.0]
    type: default
  - id: 10
    channel: 90
    initialPosition: [1.0, -0.5, 0.02]
    mocapId: 42
    mass: 0.031
    markerCalibration: {roll: 0.02, yaw: 1.5}
)",
                                 "crazyflies.yaml");
    ASSERT_EQ(r.vehicles.size(), 2u);
    const VehicleSpec& a = r.vehicles[0];
    EXPECT_EQ(a.name, "cf1");
    EXPECT_EQ(a.uri, "radio://0/80/2M/E7E7E7E701");
    EXPECT_EQ(a.mocap_id, 1);
    EXPECT_FLOAT_EQ(a.initial_position_m.y(), 0.5f);
    EXPECT_FALSE(a.has_marker_calibration);
    EXPECT_FALSE(a.has_mass);
    EXPECT_FLOAT_EQ(a.mass_kg, kDefaultMass_kg);
    const VehicleSpec& b = r.vehicles[1];
    EXPECT_EQ(b.uri, "radio://0/90/2M/E7E7E7E70A");  // Crazyswarm: id in hex
    EXPECT_EQ(b.mocap_id, 42);
    EXPECT_TRUE(b.has_mass);
    EXPECT_FLOAT_EQ(b.mass_kg, 0.031f);
    ASSERT_TRUE(b.has_marker_calibration);
    const ns::Vec3 rpy = ns::quatToEuler(b.q_bm);
    EXPECT_NEAR(rpy.x(), 0.02f, 1e-5f);
    EXPECT_NEAR(rpy.y(), 0.0f, 1e-5f);
    EXPECT_NEAR(rpy.z(), 1.5f, 1e-5f);
}

TEST(Roster, ReadsCrazyswarm2Files) {
    const Roster r = parseRoster(R"(
robots:
  cf231:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E7E7
    initial_position: [0, 0, 0]
    type: cf21
  sim2:
    enabled: false
    uri: udp://127.0.0.1:19851
    initial_position: [0.5, 0, 0]
    mocap_id: 2
    marker_calibration: [1, 0, 0, 0]
robot_types:
  cf21:
    motion_capture: {enabled: true}
)");
    ASSERT_EQ(r.vehicles.size(), 2u);
    EXPECT_EQ(r.vehicles[0].name, "cf231");
    EXPECT_EQ(r.vehicles[0].mocap_id, 0xE7);  // default: the low address byte
    EXPECT_TRUE(r.vehicles[0].enabled);
    EXPECT_FALSE(r.vehicles[1].enabled);
    EXPECT_EQ(r.vehicles[1].mocap_id, 2);
    EXPECT_TRUE(r.vehicles[1].has_marker_calibration);
    ASSERT_EQ(r.enabled().size(), 1u);
    EXPECT_EQ(r.find("sim2")->uri, "udp://127.0.0.1:19851");
}

namespace {

RosterError errorOf(const std::string& text) {
    try {
        parseRoster(text, "swarm.yaml");
    } catch (const RosterError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return RosterError("", -1, "");
}

}  // namespace

TEST(Roster, ErrorsNameTheLineAndTheField) {
    {
        const RosterError e = errorOf(
            "crazyflies:\n  - id: 1\n    channel: 80\n"
            "    initialPosition: [0, 0]\n");
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.field(), "crazyflies[0].initialPosition");
        EXPECT_NE(std::string(e.what()).find("swarm.yaml:4"), std::string::npos) << e.what();
    }
    {
        const RosterError e = errorOf(
            "crazyflies:\n  - id: 1\n    initialPosition: [0, 0, 0]\n"
            "  - id: 2\n    channel: abc\n    initialPosition: [1, 0, 0]\n");
        EXPECT_EQ(e.line(), 5);
        EXPECT_EQ(e.field(), "crazyflies[1].channel");
    }
    {
        const RosterError e = errorOf(
            "robots:\n  cf1:\n    uri: radio://0/80/2M/E7E7E7E701\n"
            "    initial_position: [0, 0, 0]\n    mass: 3\n");
        EXPECT_EQ(e.line(), 5);
        EXPECT_EQ(e.field(), "robots.cf1.mass");
    }
    {
        const RosterError e = errorOf(
            "robots:\n  cf1:\n    uri: radio://0/126/2M/E7E7E7E701\n"
            "    initial_position: [0, 0, 0]\n");
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.field(), "robots.cf1.uri");
        EXPECT_NE(std::string(e.what()).find("126"), std::string::npos) << e.what();
    }
    {
        const RosterError e = errorOf("robots:\n  cf1:\n    initial_position: [0, 0, 0]\n");
        EXPECT_EQ(e.field(), "robots.cf1.uri");
        EXPECT_EQ(e.line(), 2);
    }
    {
        const RosterError e = errorOf(
            "crazyflies:\n  - id: 1\n    initialPosition: [0, 0, 0]\n"
            "    markerCalibration: {roll: 0.9}\n");
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.field(), "crazyflies[0].markerCalibration");
    }
    {  // YAML syntax error
        const RosterError e = errorOf("crazyflies:\n  - id: 1\n    initialPosition: [0, 0, 0\n");
        EXPECT_GT(e.line(), 0);
    }
    {
        const RosterError e = errorOf("vehicles: []\n");
        EXPECT_NE(std::string(e.what()).find("crazyflies"), std::string::npos);
    }
}

TEST(Roster, ClashesAreRefusedWithTheEntryNamed) {
    // Same channel, same low address byte: the packed-pose ids would collide.
    const RosterError e = errorOf(R"(robots:
  a:
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0, 0, 0]
  b:
    uri: radio://0/80/2M/1111111101
    initial_position: [1, 0, 0]
    mocap_id: 7
)");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("low address byte"), std::string::npos) << e.what();
    const RosterError m = errorOf(R"(crazyflies:
  - id: 1
    initialPosition: [0, 0, 0]
  - id: 2
    mocapId: 1
    initialPosition: [1, 0, 0]
)");
    EXPECT_EQ(m.line(), 4);
    EXPECT_NE(std::string(m.what()).find("cf1"), std::string::npos) << m.what();
    // Different channels may reuse a low byte.
    EXPECT_NO_THROW(parseRoster(R"(robots:
  a: {uri: "radio://0/80/2M/E7E7E7E701", initial_position: [0, 0, 0], mocap_id: 1}
  b: {uri: "radio://0/90/2M/E7E7E7E801", initial_position: [1, 0, 0], mocap_id: 2}
)"));
}

TEST(Roster, LoadsFromDiskAndReportsAMissingFile) {
    const auto dir = std::filesystem::temp_directory_path() / "ns_roster_test";
    std::filesystem::create_directories(dir);
    const auto path = dir / "crazyflies.yaml";
    {
        std::ofstream f(path);
        f << "crazyflies:\n  - id: 3\n    channel: 100\n    initialPosition: [1, 2, 0]\n";
    }
    const Roster r = loadRoster(path);
    ASSERT_EQ(r.vehicles.size(), 1u);
    EXPECT_EQ(r.vehicles[0].uri, "radio://0/100/2M/E7E7E7E703");
    EXPECT_THROW(loadRoster(dir / "missing.yaml"), RosterError);
    std::filesystem::remove_all(dir);
}
