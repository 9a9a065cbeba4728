// rosterToYaml / saveRoster: what the roster editor writes reads back as the same roster, and a
// roster that would not load is never written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/station/roster.hpp"
#include "core/math/quaternion.hpp"

using namespace ns::station;

namespace {

Roster sample() {
    Roster r;
    VehicleSpec a;
    a.name = "cf1";
    a.uri = "radio://0/80/2M/E7E7E7E701";
    a.mocap_id = 7;
    a.initial_position_m = ns::Vec3(0.1f, -0.35f, 0.0f);
    r.vehicles.push_back(a);
    VehicleSpec b;
    b.name = "no";  // a YAML 1.1 boolean when plain: must come back as the name
    b.uri = "radio://0/90/2M/E7E7E7E70A";
    b.mocap_id = 42;
    b.initial_position_m = ns::Vec3(1.0f / 3.0f, 2.5f, 0.02f);
    b.q_bm = ns::eulerToQuat(0.02f, -0.01f, 1.5f);
    b.has_marker_calibration = true;
    b.mass_kg = 0.0312f;
    b.has_mass = true;
    b.type = "cf21";
    r.vehicles.push_back(b);
    VehicleSpec c;
    c.name = "spare";
    c.uri = "udp://127.0.0.1:19950";
    c.mocap_id = 7;  // same body as cf1, allowed because it is disabled
    c.enabled = false;
    r.vehicles.push_back(c);
    return r;
}

void expectSame(const Roster& a, const Roster& b, float quat_tol) {
    ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
    for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
        const VehicleSpec& x = a.vehicles[i];
        const VehicleSpec& y = b.vehicles[i];
        SCOPED_TRACE(x.name);
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.uri, y.uri);
        EXPECT_EQ(x.mocap_id, y.mocap_id);
        EXPECT_EQ(x.initial_position_m, y.initial_position_m);  // bit-exact floats
        EXPECT_EQ(x.has_marker_calibration, y.has_marker_calibration);
        EXPECT_LE(x.q_bm.angularDistance(y.q_bm), quat_tol);
        EXPECT_EQ(x.has_mass, y.has_mass);
        EXPECT_EQ(x.mass_kg, y.mass_kg);
        EXPECT_EQ(x.enabled, y.enabled);
        EXPECT_EQ(x.type, y.type);
    }
}

std::filesystem::path tempFile(const char* name) {
    return std::filesystem::temp_directory_path() /
           (std::string("ns_roster_") + std::to_string(::getpid()) + "_" + name);
}

std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace

TEST(RosterSave, YamlReadsBackAsTheSameRoster) {
    const Roster r = sample();
    const std::string text = rosterToYaml(r);
    const Roster back = parseRoster(text, "saved.yaml");
    expectSame(r, back, 1e-6f);  // q_bm is renormalised on load
    // A second round trip changes nothing at all.
    expectSame(back, parseRoster(rosterToYaml(back), "again.yaml"), 0.0f);
    EXPECT_EQ(rosterToYaml(back), rosterToYaml(parseRoster(rosterToYaml(back))));
}

TEST(RosterSave, AV1FileSavedAndReloadedKeepsEveryField) {
    const Roster v1 = parseRoster(R"(
crazyflies:
  - id: 3
    channel: 100
    initialPosition: [0.5, 0.25, 0.0]
    markerCalibration: {yaw: 0.3}
    mass: 0.04
)");
    const Roster back = parseRoster(rosterToYaml(v1));
    expectSame(v1, back, 1e-6f);
    EXPECT_EQ(back.vehicles[0].name, "cf3");
    EXPECT_EQ(back.vehicles[0].uri, "radio://0/100/2M/E7E7E7E703");
}

TEST(RosterSave, SaveWritesTheFileAndLoadRosterReadsItBack) {
    const auto path = tempFile("ok.yaml");
    saveRoster(sample(), path);
    expectSame(sample(), loadRoster(path), 1e-6f);
    EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
    std::filesystem::remove(path);
}

TEST(RosterSave, AnInvalidRosterIsRefusedAndTheOldFileKept) {
    const auto path = tempFile("keep.yaml");
    saveRoster(sample(), path);
    const std::string before = slurp(path);
    Roster bad = sample();
    bad.vehicles[1].mocap_id = 7;  // cf1's rigid body
    try {
        saveRoster(bad, path);
        FAIL() << "saved a roster with a duplicate mocap id";
    } catch (const RosterError& e) {
        EXPECT_EQ(e.field(), "no.mocapId");
        EXPECT_NE(std::string(e.what()).find("cf1"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(path), before);
    std::filesystem::remove(path);
}

TEST(RosterSave, AnUnwritablePathIsARosterErrorNotACrash) {
    try {
        saveRoster(sample(), "/nonexistent-dir/crazyflies.yaml");
        FAIL();
    } catch (const RosterError& e) {
        EXPECT_EQ(e.field(), "file");
    }
}

TEST(RosterSave, AnEditedFieldThatIsWrongNamesItsLine) {
    std::string text = rosterToYaml(sample());
    const std::string from = "mass: 0.0312";
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, from.size(), "mass: heavy");
    int line = 1;
    for (std::size_t i = 0; i < at; ++i) {
        line += text[i] == '\n';
    }
    try {
        parseRoster(text, "edited.yaml");
        FAIL();
    } catch (const RosterError& e) {
        EXPECT_EQ(e.line(), line);
        EXPECT_EQ(e.field(), "robots.no.mass");
        EXPECT_NE(std::string(e.what()).find("edited.yaml:" + std::to_string(line)),
                  std::string::npos)
            << e.what();
    }
}
