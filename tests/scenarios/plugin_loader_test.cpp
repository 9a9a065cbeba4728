// Loading controller plugins: every way it can go wrong is a PluginError with one line naming
// the plugin and the reason; a good plugin resolves its required and optional symbols.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "app/sim/compare.hpp"
#include "app/sim/plugin_controller.hpp"
#include "app/sim/plugin_library.hpp"
#include "plugin_test_paths.hpp"

using namespace ns;
using namespace ns::sim;

namespace {

std::string loadError(const std::string& path) {
    try {
        PluginLibrary::open(path);
    } catch (const PluginError& e) {
        return e.what();
    }
    return "";
}

void expectOneLineMentioning(const std::string& msg, const std::string& what) {
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

}  // namespace

TEST(PluginLoader, OpensTheExamplePlugin) {
    const auto lib = PluginLibrary::open(NS_PLUGIN_NANOSWARM_PATH);
    EXPECT_NE(lib->create, nullptr);
    EXPECT_NE(lib->step, nullptr);
    EXPECT_NE(lib->destroy, nullptr);
    EXPECT_NE(lib->telemetry_count, nullptr);
    EXPECT_EQ(lib->last_error, nullptr);  // optional, and the example has none

    PluginController c(lib, "", fw::defaultFlightParams());
    const std::vector<std::string>& names = c.telemetryNames();
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(names.front(), "thrust_N");
    std::vector<double> values;
    c.telemetryValues(values);
    EXPECT_EQ(values.size(), names.size());
}

TEST(PluginLoader, MissingFileIsRejected) {
    const std::string msg = loadError("/nonexistent/dir/libnothing.so");
    expectOneLineMentioning(msg, "plugin '/nonexistent/dir/libnothing.so'");
    expectOneLineMentioning(msg, "No such file");
    // Without a '/', the working directory is meant, not the library search path.
    expectOneLineMentioning(loadError("libm.so.6"), "No such file");
    expectOneLineMentioning(loadError(""), "empty path");
}

TEST(PluginLoader, FileThatIsNotALibraryIsRejected) {
    const std::string path = ::testing::TempDir() + "not_a_plugin.so";
    std::ofstream(path) << "this is text, not ELF\n";
    expectOneLineMentioning(loadError(path), "cannot load");
    expectOneLineMentioning(loadError(::testing::TempDir()), "not a regular file");
}

TEST(PluginLoader, WrongAbiVersionIsRejected) {
    const std::string msg = loadError(NS_PLUGIN_TEST_ABI_PATH);
    expectOneLineMentioning(msg, NS_PLUGIN_TEST_ABI_PATH);
    expectOneLineMentioning(msg, "ABI version " + std::to_string(NS_PLUGIN_ABI_VERSION + 1));
    expectOneLineMentioning(msg, "implements version " + std::to_string(NS_PLUGIN_ABI_VERSION));
}

TEST(PluginLoader, MissingSymbolIsRejected) {
    expectOneLineMentioning(loadError(NS_PLUGIN_TEST_NOSTEP_PATH), "missing symbol ns_plugin_step");
}

TEST(PluginLoader, ControllerSpecs) {
    std::string path;
    EXPECT_TRUE(parsePluginSpec("plugin:./x.so", path));
    EXPECT_EQ(path, "./x.so");
    EXPECT_FALSE(parsePluginSpec("nanoswarm", path));

    const ControllerChoice p = parseControllerChoice("plugin:/a/b/libc.so");
    EXPECT_EQ(p.plugin_path, "/a/b/libc.so");
    EXPECT_EQ(p.label(), "plugin:libc.so");
    const ControllerChoice b = parseControllerChoice("euler-pid");
    EXPECT_TRUE(b.plugin_path.empty());
    EXPECT_EQ(b.kind, fw::ControllerKind::EulerPid);
    EXPECT_THROW(parseControllerChoice("mellinger"), std::invalid_argument);
    EXPECT_THROW(parseControllerChoice("plugin:"), std::invalid_argument);

    EXPECT_EQ(parseControllerList("paper,nanoswarm,plugin:x.so").size(), 3u);
    EXPECT_THROW(parseControllerList("paper,,nanoswarm"), std::invalid_argument);
    EXPECT_THROW(parseControllerList("paper,paper"), std::invalid_argument);
    EXPECT_THROW(parseControllerList(""), std::invalid_argument);
}
