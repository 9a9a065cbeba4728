// Crazyswarm2's crazyflies.yaml as its server reads it (roster.hpp): robot_types and all
// resolved with all < robot_type < robot, the battery levels of a type, the keys the station
// does not use kept on save, and firmware_params written at connect.
#include <gtest/gtest.h>

#include <string>

#include "app/station/roster.hpp"
#include "serve_rig.hpp"

using namespace ns::station;

namespace {

// Written for this test in the layout of Crazyswarm2's crazyflie/config/crazyflies.yaml
// (fileversion 3): every section its server reads, with values that tell the levels apart.
const char* const kLab = R"(fileversion: 3
robots:
  cf1:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0.0, 0.0, 0.0]
    type: cf21
    firmware_params:
      posCtl:
        kpX: 7.5
    firmware_logging:
      enabled: true
      custom_topics:
        battery:
          frequency: 2
          vars: ["pm.vbat"]
  cf2:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E702
    initial_position: [0.5, 0.0, 0.0]
    type: heavy
    reference_frame: "cf2_odom"
  cf3:
    enabled: false
    uri: radio://0/80/2M/E7E7E7E703
    initial_position: [1.0, 0.0, 0.0]
    type: cf21
robot_types:
  cf21:
    motion_capture:
      tracking: "librigidbodytracker"
      marker: default_single_marker
      dynamics: default
    big_quad: false
    battery:
      voltage_warning: 3.8
      voltage_critical: 3.7
    firmware_params:
      posCtl:
        kpX: 6.0
        kpY: 6.5
  heavy:
    connection: crazyflie
    battery:
      voltage_warning: 3.75
      voltage_critical: 3.6
    reference_frame: "heavy_frame"
all:
  firmware_logging:
    enabled: false
  firmware_params:
    posCtl:
      kpX: 5.0
      kpZ: 8.0
    commander:
      enHighLevel: 1
    locSrv:
      extPosStdDev: 1e-3
  reference_frame: "world"
  broadcasts:
    num_repeats: 15
    delay_between_repeats_ms: 1
)";

struct Expected {
    const char* name;
    double value;
    const char* origin;
};

void expectParams(const VehicleSpec& v, std::initializer_list<Expected> want) {
    SCOPED_TRACE(v.name);
    ASSERT_EQ(v.firmware_params.size(), want.size());
    for (const Expected& e : want) {
        const FirmwareParamSetting* p = v.firmwareParam(e.name);
        ASSERT_NE(p, nullptr) << e.name;
        EXPECT_DOUBLE_EQ(p->value, e.value) << e.name;
        EXPECT_EQ(p->origin, e.origin) << e.name;
    }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

}  // namespace

TEST(RosterCrazyswarm2, FirmwareParamsMergeAllThenTypeThenRobot) {
    const Roster r = parseRoster(kLab, "crazyflies.yaml");
    ASSERT_EQ(r.vehicles.size(), 3u);
    expectParams(r.vehicles[0], {{"posCtl.kpX", 7.5, "robots.cf1"},
                                 {"posCtl.kpY", 6.5, "robot_types.cf21"},
                                 {"posCtl.kpZ", 8.0, "all"},
                                 {"commander.enHighLevel", 1.0, "all"},
                                 {"locSrv.extPosStdDev", 1e-3, "all"}});
    // A type without firmware_params leaves all's.
    expectParams(r.vehicles[1], {{"posCtl.kpX", 5.0, "all"},
                                 {"posCtl.kpZ", 8.0, "all"},
                                 {"commander.enHighLevel", 1.0, "all"},
                                 {"locSrv.extPosStdDev", 1e-3, "all"}});
    expectParams(r.vehicles[2], {{"posCtl.kpX", 6.0, "robot_types.cf21"},
                                 {"posCtl.kpY", 6.5, "robot_types.cf21"},
                                 {"posCtl.kpZ", 8.0, "all"},
                                 {"commander.enHighLevel", 1.0, "all"},
                                 {"locSrv.extPosStdDev", 1e-3, "all"}});
}

TEST(RosterCrazyswarm2, BatteryLevelsAndReferenceFrameComeFromTheType) {
    const Roster r = parseRoster(kLab);
    ASSERT_TRUE(r.vehicles[0].battery.has_value());
    EXPECT_EQ(*r.vehicles[0].battery, (BatteryThresholds{3.8f, 3.7f}));
    ASSERT_TRUE(r.vehicles[1].battery.has_value());
    EXPECT_EQ(*r.vehicles[1].battery, (BatteryThresholds{3.75f, 3.6f}));
    EXPECT_EQ(r.vehicles[0].reference_frame, "world");     // all
    EXPECT_EQ(r.vehicles[1].reference_frame, "cf2_odom");  // robot over type over all
    EXPECT_EQ(r.vehicles[2].reference_frame, "world");
    // Without robot_types nothing is required of `type`, and nothing is set.
    const Roster plain = parseRoster(R"(robots:
  a:
    uri: radio://0/80/2M/E7E7E7E70A
    initial_position: [0, 0, 0]
    type: anything
)");
    EXPECT_FALSE(plain.vehicles[0].battery.has_value());
    EXPECT_TRUE(plain.vehicles[0].firmware_params.empty());
}

TEST(RosterCrazyswarm2, ATypeNotInRobotTypesNamesItsLine) {
    const std::string bad = replaced(kLab, "type: heavy", "type: hevy");
    try {
        parseRoster(bad, "lab.yaml");
        FAIL() << "loaded a robot of an undefined type";
    } catch (const RosterError& e) {
        EXPECT_EQ(e.field(), "robots.cf2.type");
        EXPECT_EQ(e.line(), 21);
        EXPECT_NE(std::string(e.what()).find("cf21, heavy"), std::string::npos) << e.what();
    }
}

TEST(RosterCrazyswarm2, BadBatteryLevelsAreRefused) {
    EXPECT_THROW(parseRoster(replaced(kLab, "voltage_warning: 3.75", "voltage_warning: 3.5")),
                 RosterError);  // below critical
    EXPECT_THROW(parseRoster(replaced(kLab, "voltage_critical: 3.6", "voltage_critical: 3600")),
                 RosterError);  // mV, not V
    EXPECT_THROW(parseRoster(replaced(kLab, "kpZ: 8.0", "kpZ: fast")), RosterError);
}

TEST(RosterCrazyswarm2, SavingKeepsEverySectionAndKeyItDoesNotUse) {
    Roster r = parseRoster(kLab, "crazyflies.yaml");
    r.vehicles[1].initial_position_m.x() = 0.75f;  // what the roster editor changes
    r.vehicles[2].enabled = true;
    const std::string saved = rosterToYaml(r);
    for (const char* kept :
         {"fileversion: 3", "firmware_logging", "custom_topics", "pm.vbat", "robot_types",
          "librigidbodytracker", "big_quad", "broadcasts", "num_repeats: 15",
          "delay_between_repeats_ms", "cf2_odom", "heavy_frame", "extPosStdDev"}) {
        EXPECT_NE(saved.find(kept), std::string::npos) << kept << " lost:\n" << saved;
    }
    const Roster back = parseRoster(saved, "saved.yaml");
    ASSERT_EQ(back.vehicles.size(), 3u);
    EXPECT_EQ(back.vehicles[1].initial_position_m.x(), 0.75f);
    EXPECT_TRUE(back.vehicles[2].enabled);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(back.vehicles[i].firmware_params, r.vehicles[i].firmware_params);
        EXPECT_EQ(back.vehicles[i].battery, r.vehicles[i].battery);
        EXPECT_EQ(back.vehicles[i].mocap_id, r.vehicles[i].mocap_id);
    }
    // Unchanged, it comes back the same document.
    EXPECT_EQ(rosterToYaml(back), saved);
}

TEST(RosterCrazyswarm2, ARenamedOrChangedVehicleKeepsItsOwnKeys) {
    Roster r = parseRoster(kLab);
    r.vehicles[0].name = "alpha";  // renamed in the editor: the entry moves with it
    r.vehicles[0].uri = "radio://0/80/2M/E7E7E7E711";
    const Roster back = parseRoster(rosterToYaml(r));
    ASSERT_NE(back.find("alpha"), nullptr);
    EXPECT_EQ(back.find("cf1"), nullptr);
    const VehicleSpec& a = *back.find("alpha");
    ASSERT_NE(a.firmwareParam("posCtl.kpX"), nullptr);
    EXPECT_EQ(a.firmwareParam("posCtl.kpX")->origin, "robots.alpha");
    EXPECT_DOUBLE_EQ(a.firmwareParam("posCtl.kpX")->value, 7.5);
    // Its rigid body was the old address's low byte; the file now says so explicitly.
    EXPECT_EQ(a.mocap_id, 1);
}

TEST(RosterCrazyswarm2, SaveRefusesAnEditThatTheFileWouldNotLoad) {
    Roster r = parseRoster(kLab);
    r.vehicles[0].type = "cf99";  // not in robot_types
    const auto path =
        std::filesystem::temp_directory_path() / ("ns_cs2_" + std::to_string(::getpid()) + ".yaml");
    EXPECT_THROW(saveRoster(r, path), RosterError);
    EXPECT_FALSE(std::filesystem::exists(path));
}

// The connect writes the resolved firmware_params (ConnectSequence::configure) and reports the
// ones the vehicle cannot take, by vehicle, without failing the connect.
TEST(RosterCrazyswarm2, FirmwareParamsAreWrittenAtConnect) {
    rig::Options o;
    o.vehicles = 2;
    o.station = [](StationConfig& c) {
        c.roster.vehicles[0].firmware_params = {{"posCtl.kpX", 7.25, "robots.cf1"},
                                                {"kalman.pNAcc_xy", 1.0, "all"}};
        c.roster.vehicles[1].firmware_params = {{"posCtl.kpX", 5.5, "all"}};
    };
    rig::ServeRig r(o);
    ASSERT_TRUE(r.station->connect().ok);
    ASSERT_TRUE(r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); },
                           std::chrono::seconds(60)))
        << r.describe();
    for (const auto& [name, want] : {std::pair{"cf1", 7.25}, std::pair{"cf2", 5.5}}) {
        std::optional<ns::radio::ParamResult> kp;
        ASSERT_TRUE(r.station->readParam(name, "posCtl.kpX", [&](auto& p) { kp = p; }).ok);
        ASSERT_TRUE(r.runUntil([&] { return kp.has_value(); }, std::chrono::seconds(2)));
        ASSERT_TRUE(kp->value.has_value());
        EXPECT_FLOAT_EQ(static_cast<float>(kp->value->toDouble()), static_cast<float>(want))
            << name;
    }
    const auto status = r.station->status();
    ASSERT_EQ(status[0].connect.config_problems.size(), 1u);
    EXPECT_NE(status[0].connect.config_problems[0].find("kalman.pNAcc_xy (all)"), std::string::npos)
        << status[0].connect.config_problems[0];
    EXPECT_TRUE(status[1].connect.config_problems.empty());
}
