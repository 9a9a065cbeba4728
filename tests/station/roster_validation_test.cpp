// A roster refuses what it does not understand (docs/security.md): unknown keys name the line and
// the closest known key, names are checked, the size is capped, duplicates and aliases of one
// endpoint are reported at the duplicate's line, and a file without vehicles is refused. These
// cases use only parseRoster / saveRoster, so they also run against the loader before the fix
// (where each of them failed: the typo flew on defaults, the 100 000-character name loaded, ...).
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/station/roster.hpp"

using namespace ns::station;

namespace {

std::optional<RosterError> errorOf(const std::string& text) {
    try {
        parseRoster(text, "swarm.yaml");
    } catch (const RosterError& e) {
        return e;
    }
    return std::nullopt;
}

bool mentions(const RosterError& e, const std::string& what) {
    return std::string(e.what()).find(what) != std::string::npos;
}

// A Crazyswarm2 file with one vehicle named `name` (quoted, so any bytes go through).
std::string v2WithName(const std::string& name) {
    return "robots:\n  \"" + name +
           "\":\n    uri: radio://0/80/2M/E7E7E7E701\n    initial_position: [0, 0, 0]\n";
}

// `n` Crazyswarm2 entries on distinct UDP ports and rigid bodies.
std::string v2Swarm(int n) {
    std::string text = "robots:\n";
    for (int i = 0; i < n; ++i) {
        text += "  cf" + std::to_string(i) +
                ": {uri: \"udp://127.0.0.1:" + std::to_string(20000 + i) +
                "\", initial_position: [0, 0, 0], mocap_id: " + std::to_string(i) + "}\n";
    }
    return text;
}

}  // namespace

TEST(RosterValidation, AnUnknownKeyNamesItsLineAndTheClosestKnownKey) {
    const auto e = errorOf(R"(crazyflies:
  - id: 1
    channel: 80
    initialPosition: [0, 0, 0]
  - id: 2
    initialPosition: [1, 0, 0]
    chanel: 90
)");
    ASSERT_TRUE(e) << "a misspelt channel flew on channel 80";
    EXPECT_EQ(e->line(), 7);
    EXPECT_EQ(e->field(), "crazyflies[1].chanel");
    EXPECT_TRUE(mentions(*e, "swarm.yaml:7:")) << e->what();
    EXPECT_TRUE(mentions(*e, "unknown key 'chanel' (did you mean 'channel'?)")) << e->what();

    const auto m = errorOf(R"(robots:
  cf1:
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0, 0, 0]
    nominal_mas: 0.030
)");
    ASSERT_TRUE(m) << "a misspelt mass flew on the default 34 g";
    EXPECT_EQ(m->line(), 5);
    EXPECT_TRUE(mentions(*m, "did you mean 'nominal_mass'?")) << m->what();

    // Nothing close: the known keys are listed instead of a guess.
    const auto far = errorOf(
        "robots:\n  cf1:\n    uri: radio://0/80/2M/E7E7E7E701\n"
        "    initial_position: [0, 0, 0]\n    propellers: 4\n");
    ASSERT_TRUE(far);
    EXPECT_EQ(far->line(), 5);
    EXPECT_TRUE(mentions(*far, "known: uri, initial_position")) << far->what();
    EXPECT_FALSE(mentions(*far, "did you mean")) << far->what();

    // The top level and the marker map are checked alike.
    const auto top = errorOf("robot:\n  cf1: {uri: radio://0/80/2M/E7E7E7E701}\n");
    ASSERT_TRUE(top);
    EXPECT_EQ(top->line(), 1);
    EXPECT_TRUE(mentions(*top, "did you mean 'robots'?")) << top->what();
    const auto marker = errorOf(
        "crazyflies:\n  - id: 1\n    initialPosition: [0, 0, 0]\n"
        "    markerCalibration: {roll: 0.01, yaww: 0.2}\n");
    ASSERT_TRUE(marker);
    EXPECT_EQ(marker->line(), 4);
    EXPECT_TRUE(mentions(*marker, "did you mean 'yaw'?")) << marker->what();
}

TEST(RosterValidation, CrazyswarmsOwnKeysStillLoad) {
    // Crazyswarm2's example crazyflies.yaml, shortened: keys the station does not use are
    // Crazyswarm's, not typos.
    EXPECT_NO_THROW(parseRoster(R"(fileversion: 3
robots:
  cf231:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E7E7
    initial_position: [0.0, 0.0, 0.0]
    type: cf21
    firmware_params:
      kalman: {pNAcc_xy: 1.0}
    firmware_logging: {enabled: true}
    reference_frame: "odom_cf231"
robot_types:
  cf21:
    motion_capture: {tracking: "librigidbodytracker", marker: default_single_marker}
    big_quad: false
all:
  firmware_params:
    stabilizer: {estimator: 2, controller: 2}
  reference_frame: "world"
  broadcasts: {num_repeats: 15}
)"));
    EXPECT_NO_THROW(parseRoster(R"(crazyflies:
  - id: 1
    channel: 80
    initialPosition: [0, 0, 0]
    type: default
    firmwareParams: {stabilizer: {controller: 2}}
)"));
}

TEST(RosterValidation, AKeyGivenTwiceOrInTwoSpellingsIsRefused) {
    // yaml-cpp keeps both entries and a lookup returns the first: the second was ignored.
    const auto twice = errorOf(
        "crazyflies:\n  - id: 1\n    channel: 80\n    initialPosition: [0, 0, 0]\n"
        "    channel: 90\n");
    ASSERT_TRUE(twice);
    EXPECT_EQ(twice->line(), 5);
    EXPECT_TRUE(mentions(*twice, "given twice (first on line 3)")) << twice->what();
    const auto spellings = errorOf(
        "robots:\n  cf1:\n    uri: radio://0/80/2M/E7E7E7E701\n"
        "    initial_position: [0, 0, 0]\n    mass: 0.03\n    nominal_mass: 0.04\n");
    ASSERT_TRUE(spellings);
    EXPECT_EQ(spellings->line(), 6);
    EXPECT_TRUE(mentions(*spellings, "also given as 'mass'")) << spellings->what();
    const auto both = errorOf(
        "crazyflies:\n  - {id: 1, initialPosition: [0, 0, 0]}\n"
        "robots:\n  cf2: {uri: radio://0/80/2M/E7E7E7E702, initial_position: [0, 0, 0]}\n");
    ASSERT_TRUE(both) << "a file with both layouts silently dropped 'robots'";
    EXPECT_EQ(both->line(), 4);
}

TEST(RosterValidation, NamesHaveALengthAndACharacterSet) {
    const auto empty = errorOf(v2WithName(""));
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->line(), 2);
    EXPECT_TRUE(mentions(*empty, "needs a name")) << empty->what();
    const auto v1_empty =
        errorOf("crazyflies:\n  - {id: 1, name: \"\", initialPosition: [0, 0, 0]}\n");
    ASSERT_TRUE(v1_empty);
    EXPECT_EQ(v1_empty->line(), 2);

    // The 100 000-character name made a 524 557 px wide window; the error stays one short line.
    const auto huge = errorOf("crazyflies:\n  - id: 1\n    name: " + std::string(100000, 'a') +
                              "\n    initialPosition: [0, 0, 0]\n");
    ASSERT_TRUE(huge);
    EXPECT_TRUE(mentions(*huge, "100000 characters long (at most 32)")) << huge->what();
    EXPECT_EQ(huge->line(), 3);
    EXPECT_LT(std::string(huge->what()).size(), 300u);

    const auto control = errorOf(v2WithName("cf\\x07bell"));  // YAML escape: a BEL byte
    ASSERT_TRUE(control);
    EXPECT_TRUE(mentions(*control, "\\x07")) << control->what();
    EXPECT_EQ(std::string(control->what()).find('\a'), std::string::npos);
    EXPECT_TRUE(errorOf(v2WithName("left wing")));
    EXPECT_TRUE(errorOf(v2WithName("-cf1")));
    EXPECT_TRUE(errorOf(v2WithName("cf\\u00e9")));  // non-ASCII
    EXPECT_TRUE(errorOf(v2WithName(std::string(33, 'x'))));

    // Crazyswarm and ROS 2 style names, up to 32 characters, load.
    for (const std::string& ok :
         {std::string("cf1"), std::string("cf_231"), std::string("wing-2.left"),
          std::string("_spare"), std::string(32, 'x')}) {
        EXPECT_FALSE(errorOf(v2WithName(ok))) << ok;
    }
}

TEST(RosterValidation, ARosterHoldsAtMost250Vehicles) {
    EXPECT_EQ(parseRoster(v2Swarm(250)).vehicles.size(), 250u);
    const auto e = errorOf(v2Swarm(251));
    ASSERT_TRUE(e) << "251 vehicles were accepted (1 000 made 1 005 threads)";
    EXPECT_EQ(e->line(), 252);  // the 251st entry
    EXPECT_TRUE(mentions(*e, "at most 250")) << e->what();
    // A file too big to be a roster is refused before YAML parses it.
    const std::string big = "robots: {}\n# " + std::string(5u << 20, 'x') + "\n";
    const auto t0 = std::chrono::steady_clock::now();
    const auto b = errorOf(big);
    const double took_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(b);
    EXPECT_TRUE(mentions(*b, "MiB")) << b->what();
    EXPECT_LT(took_s, 0.5);
    // Deep nesting is refused by yaml-cpp at 2000 levels; the message says so.
    const auto deep = errorOf("robots: " + std::string(100000, '['));
    ASSERT_TRUE(deep);
    EXPECT_TRUE(mentions(*deep, "nested more than 2000 levels")) << deep->what();
}

TEST(RosterValidation, ADuplicateIsReportedAtTheDuplicatesLine) {
    const auto name = errorOf(R"(crazyflies:
  - id: 1
    name: wing
    initialPosition: [0, 0, 0]
  - id: 2
    name: wing
    initialPosition: [1, 0, 0]
)");
    ASSERT_TRUE(name);
    EXPECT_EQ(name->line(), 5) << name->what();  // was 2, the first entry's line
    const auto key = errorOf(R"(robots:
  cf1: {uri: "radio://0/80/2M/E7E7E7E701", initial_position: [0, 0, 0]}
  cf2: {uri: "radio://0/80/2M/E7E7E7E702", initial_position: [0, 0, 0]}
  cf1: {uri: "radio://0/80/2M/E7E7E7E703", initial_position: [0, 0, 0]}
)");
    ASSERT_TRUE(key);
    EXPECT_EQ(key->line(), 4) << key->what();
    const auto uri = errorOf(R"(robots:
  a: {uri: "udp://127.0.0.1:19850", initial_position: [0, 0, 0], mocap_id: 1}
  b: {uri: "udp://127.0.0.1:19851", initial_position: [0, 0, 0], mocap_id: 2}
  c: {uri: "udp://127.0.0.1:19850", initial_position: [0, 0, 0], mocap_id: 3}
)");
    ASSERT_TRUE(uri);
    EXPECT_EQ(uri->line(), 4) << uri->what();
    EXPECT_EQ(uri->field(), "c.uri");
}

TEST(RosterValidation, AliasesOfOneEndpointAreOneVehicle) {
    const auto pair = [](const std::string& a, const std::string& b) {
        return "robots:\n  first: {uri: \"" + a +
               "\", initial_position: [0, 0, 0], mocap_id: 1, enabled: false}\n"
               "  second: {uri: \"" +
               b + "\", initial_position: [1, 0, 0], mocap_id: 2, enabled: false}\n";
    };
    for (const char* alias :
         {"udp://localhost:19850", "udp://LocalHost.:19850", "udp://127.1:19850",
          "udp://2130706433:19850", "udp://[::1]:19850", "udp://[::ffff:127.0.0.1]:19850",
          "udp://127.0.0.2:19850", "udp://0.0.0.0:19850"}) {
        const auto e = errorOf(pair("udp://127.0.0.1:19850", alias));
        ASSERT_TRUE(e) << alias << " was taken as a second vehicle";
        EXPECT_EQ(e->line(), 3) << alias;
        EXPECT_TRUE(mentions(*e, "same vehicle as first's")) << e->what();
    }
    // Radio: channel, data rate and address make the vehicle; the dongle and flags do not.
    for (const char* alias : {"radio://1/80/2M/E7E7E7E701", "radio://0/80/2M/E7E7E7E701?safelink=0",
                              "radio://*/80/2M/E7E7E7E701", "radio://0/80/2M/e7e7e7e701"}) {
        const auto e = errorOf(pair("radio://0/80/2M/E7E7E7E701", alias));
        ASSERT_TRUE(e) << alias << " was taken as a second vehicle";
        EXPECT_EQ(e->line(), 3) << alias;
    }
    // Other ports, hosts, rates or channels are other vehicles.
    for (const char* other :
         {"udp://127.0.0.1:19851", "udp://10.0.0.5:19850", "radio://0/80/250K/E7E7E7E701",
          "radio://0/81/2M/E7E7E7E701", "radio://0/80/2M/E7E7E7E702"}) {
        const std::string base = std::string(other).rfind("udp", 0) == 0
                                     ? "udp://127.0.0.1:19850"
                                     : "radio://0/80/2M/E7E7E7E701";
        EXPECT_FALSE(errorOf(pair(base, other))) << other;
    }
}

TEST(RosterValidation, AFileWithoutVehiclesIsRefused) {
    for (const char* text : {"crazyflies: []\n", "crazyflies:\n", "robots: {}\n", "robots:\n",
                             "fileversion: 3\nrobots:\n"}) {
        const auto e = errorOf(text);
        ASSERT_TRUE(e) << text;
        EXPECT_TRUE(mentions(*e, "lists no vehicles")) << e->what();
    }
    const auto path = std::filesystem::temp_directory_path() /
                      ("ns_roster_empty_" + std::to_string(::getpid()) + ".yaml");
    EXPECT_THROW(saveRoster(Roster{}, path), RosterError);
    EXPECT_FALSE(std::filesystem::exists(path));
}

// Found by tests/fuzz/fuzz_roster.cpp: a `type` with bytes that are not UTF-8 loaded, but saved
// (yaml-cpp writes them as U+FFFD, three bytes each) it no longer loaded. Text must be UTF-8.
TEST(RosterValidation, TextThatIsNotUtf8IsRefused) {
    const std::string roster = "crazyflies:\n  - id: 1\n    initialPosition: [0, 0, 0]\n"
                               "    type: \"def\xff\xfeult\"\n";
    const auto bad = errorOf(roster);
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->line(), 4);
    EXPECT_TRUE(mentions(*bad, "not valid UTF-8")) << bad->what();
    EXPECT_TRUE(mentions(*errorOf("crazyflies:\n  - id: 1\n    initialPosition: [0, 0, 0]\n"
                                  "    type: \"\xc0\xafx\"\n"),  // an overlong '/'
                         "not valid UTF-8"));
    EXPECT_FALSE(errorOf("crazyflies:\n  - id: 1\n    initialPosition: [0, 0, 0]\n"
                         "    type: \"d\xc3\xa9" "faut \xe2\x9c\x93\"\n"));  // é and ✓ load
}
