// Gain profiles: save/load round trip, and files with bad entries or no profile at all.
#include <gtest/gtest.h>

#include <fstream>

#include "app/station/gain_profile.hpp"
#include "serve_rig.hpp"

namespace {

const ns::station::ParamCatalog& table() {
    static const ns::station::ParamCatalog c = ns::station::ParamCatalog::fromFirmwareTable();
    return c;
}

void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

}  // namespace

TEST(GainProfile, SaveLoadRoundTripKeepsEveryValueAndItsOrder) {
    rig::TempDir dir;
    ns::station::GainProfile p;
    p.name = "stiff: position";
    p.description = "kp up, \"quoted\"";
    p.values = {{"posCtl.kpX", 7.3f},
                {"attFilt.stiffness", 900.0},
                {"veh.mass", 0.0345f},
                {"ctrl.type", 1.0},
                {"land.thresh", 0.123456789f}};
    const auto path = dir.path / "p.yaml";
    ns::station::saveGainProfile(p, path);
    const auto l = ns::station::loadGainProfile(path, table());
    EXPECT_TRUE(l.ok()) << l.describeIssues();
    EXPECT_EQ(l.profile.name, p.name);
    EXPECT_EQ(l.profile.description, p.description);
    ASSERT_EQ(l.profile.values.size(), p.values.size());
    for (std::size_t i = 0; i < p.values.size(); ++i) {
        EXPECT_EQ(l.profile.values[i].first, p.values[i].first);
        // Floats survive exactly (9 significant digits).
        EXPECT_EQ(static_cast<float>(l.profile.values[i].second),
                  static_cast<float>(p.values[i].second))
            << p.values[i].first;
    }
}

TEST(GainProfile, BadEntriesAreReportedWithNameAndLineTheRestLoads) {
    rig::TempDir dir;
    const auto path = dir.path / "bad.yaml";
    write(path,
          "format: nanoswarm-gain-profile\n"
          "version: 1\n"
          "name: bad\n"
          "params:\n"
          "  posCtl.kpX: 8\n"         // 5: fine
          "  posCtl.kpQ: 8\n"         // 6: unknown
          "  posCtl.kdX: lots\n"      // 7: not a number
          "  attCtl.kpX: 5000\n"      // 8: beyond 2000
          "  ctrl.type: 1.5\n"        // 9: not an integer
          "  sys.tickHz: 1000\n"      // 10: read-only
          "  posCtl.kdY: [1, 2]\n");  // 11: not a scalar
    const auto l = ns::station::loadGainProfile(path, table());
    ASSERT_EQ(l.profile.values.size(), 1u);
    EXPECT_EQ(l.profile.values[0].first, "posCtl.kpX");
    ASSERT_EQ(l.issues.size(), 6u) << l.describeIssues();
    const std::vector<std::pair<std::string, int>> want = {{"posCtl.kpQ", 6},  {"posCtl.kdX", 7},
                                                           {"attCtl.kpX", 8},  {"ctrl.type", 9},
                                                           {"sys.tickHz", 10}, {"posCtl.kdY", 11}};
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(l.issues[i].param, want[i].first);
        EXPECT_EQ(l.issues[i].line, want[i].second) << l.issues[i].message;
        EXPECT_NE(l.issues[i].message.find(want[i].first), std::string::npos);
    }
    EXPECT_NE(l.describeIssues().find("line 8: attCtl.kpX"), std::string::npos)
        << l.describeIssues();
}

TEST(GainProfile, NotAProfileIsAClearErrorNotACrash) {
    rig::TempDir dir;
    const auto expectError = [&](const std::string& text, const std::string& needle) {
        const auto path = dir.path / "x.yaml";
        write(path, text);
        try {
            (void)ns::station::loadGainProfile(path, table());
            ADD_FAILURE() << "no error for: " << text;
        } catch (const ns::station::GainProfileError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectError("params: [unclosed", "YAML");
    expectError("- a\n- b\n", "not a gain profile");
    expectError("name: x\n", "params");
    expectError("params: 3\n", "params");
    expectError("format: roster\nparams: {}\n", "format");
    expectError("version: 7\nparams: {}\n", "version");
    EXPECT_THROW((void)ns::station::loadGainProfile(dir.path / "missing.yaml", table()),
                 ns::station::GainProfileError);
    EXPECT_THROW(ns::station::saveGainProfile({}, dir.path / "no" / "dir" / "p.yaml"),
                 ns::station::GainProfileError);
}
