// nanoswarm's command line (app/ui/console_cli.hpp): refused command lines, --help and
// --version without a display. The parser is tested directly, and the real program is run with
// no display at all (no DISPLAY, WAYLAND_DISPLAY or QT_QPA_PLATFORM), where it used to abort
// in QApplication before reading its options.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "app/ui/console_cli.hpp"
#include "console_fixture.hpp"

#ifndef NANOSWARM_PATH
#error "NANOSWARM_PATH must name the nanoswarm binary"
#endif

using ns::ui::ConsoleCommandLine;
using Outcome = ns::ui::ConsoleCommandLine::Outcome;

namespace {

struct Parsed {
    Outcome outcome;
    std::string error;
};

Parsed parse(ConsoleCommandLine& cli, QStringList args) {
    args.prepend(QStringLiteral("nanoswarm"));
    const Outcome o = cli.parse(args);
    return {o, cli.error().toStdString()};
}

Parsed parse(QStringList args) {
    ConsoleCommandLine cli;
    return parse(cli, std::move(args));
}

void expectRefused(const QStringList& args, const std::string& mentions) {
    const Parsed p = parse(args);
    EXPECT_EQ(p.outcome, Outcome::Error) << args.join(QLatin1Char(' ')).toStdString();
    EXPECT_NE(p.error.find(mentions), std::string::npos)
        << args.join(QLatin1Char(' ')).toStdString() << ": " << p.error;
}

struct ProgramRun {
    int status = -1;
    std::string out;
    std::string err;
};

std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

// The real program with no display; `timeout` ends a console that would start after all.
ProgramRun runWithoutDisplay(const std::string& args) {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string base = ::testing::TempDir() + "nanoswarm_cli_" + test->name();
    const std::string cmd =
        std::string("env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM timeout -s KILL 20 '") +
        NANOSWARM_PATH + "' " + args + " >'" + base + ".out' 2>'" + base + ".err'";
    const int raw = std::system(cmd.c_str());
    ProgramRun r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    return r;
}

}  // namespace

TEST(ConsoleCli, ConflictingOptionsAreRefused) {
    console::app();  // one QApplication for the whole suite
    // Each of these used to drop one part silently.
    expectRefused({QStringLiteral("a.nslog"), QStringLiteral("b.nslog")}, "one flight log");
    expectRefused({QStringLiteral("--roster"), QStringLiteral("x.yaml"), QStringLiteral("--sim"),
                   QStringLiteral("2")},
                  "exclude each other");
    expectRefused({QStringLiteral("a.nslog"), QStringLiteral("--sim"), QStringLiteral("3")},
                  "--sim is for the live console");
    expectRefused({QStringLiteral("--render"), QStringLiteral("a.nslog"), QStringLiteral("b.nslog"),
                   QStringLiteral("--out"), QStringLiteral("f.png")},
                  "'b.nslog' would be ignored");
    expectRefused({QStringLiteral("--render"), QStringLiteral("a.nslog"), QStringLiteral("--out"),
                   QStringLiteral("f.png"), QStringLiteral("--roster"), QStringLiteral("x.yaml")},
                  "--roster");
    expectRefused({QStringLiteral("--out"), QStringLiteral("f.png")}, "only goes with --render");
    expectRefused({QStringLiteral("--roster"), QStringLiteral("a.yaml"), QStringLiteral("--roster"),
                   QStringLiteral("b.yaml")},
                  "--roster is given twice");
    expectRefused({QStringLiteral("--after-s"), QStringLiteral("3")}, "--screenshot");
    expectRefused({QStringLiteral("--frobnicate")}, "frobnicate");
}

TEST(ConsoleCli, SimIsAWholeNumberInRange) {
    console::app();
    for (const char* bad :
         {" 5", "5 ", "+5", "-1", "0", "33", "2147483648", "4294967297", "0x4", "four", ""}) {
        expectRefused({QStringLiteral("--sim"), QString::fromLatin1(bad)}, "--sim wants 1..32");
    }
    ConsoleCommandLine cli;
    ASSERT_EQ(parse(cli, {QStringLiteral("--sim"), QStringLiteral("32")}).outcome,
              Outcome::Console);
    EXPECT_EQ(cli.session().sim_vehicles, 32);
    EXPECT_TRUE(cli.session().roster.empty());
}

TEST(ConsoleCli, WhatIsAcceptedStillWorks) {
    console::app();
    ConsoleCommandLine cli;
    ASSERT_EQ(parse(cli, {}).outcome, Outcome::Console) << cli.error().toStdString();
    EXPECT_EQ(cli.session().sim_vehicles, 4);
    ASSERT_EQ(parse(cli, {QStringLiteral("--roster"), QStringLiteral("lab.yaml"),
                          QStringLiteral("--lang"), QStringLiteral("de")})
                  .outcome,
              Outcome::Console);
    EXPECT_EQ(cli.session().roster, "lab.yaml");
    EXPECT_EQ(parse(cli, {QStringLiteral("flight.nslog")}).outcome, Outcome::Viewer);
    EXPECT_EQ(
        parse(cli, {QStringLiteral("--render"), QStringLiteral("f.nslog"), QStringLiteral("--out"),
                    QStringLiteral("fig.png"), QStringLiteral("--vehicle"), QStringLiteral("cf1"),
                    QStringLiteral("--vehicle"), QStringLiteral("cf2")})
            .outcome,
        Outcome::Viewer);
    ASSERT_EQ(parse(cli, {QStringLiteral("--screenshot"), QStringLiteral("s.png"),
                          QStringLiteral("--after-s"), QStringLiteral("2.5")})
                  .outcome,
              Outcome::Console);
    EXPECT_EQ(cli.screenshot(), QStringLiteral("s.png"));
    EXPECT_DOUBLE_EQ(cli.screenshotAfter_s(), 2.5);
    EXPECT_EQ(parse(cli, {QStringLiteral("--help")}).outcome, Outcome::Help);
    EXPECT_EQ(parse(cli, {QStringLiteral("--version")}).outcome, Outcome::Version);
    // Qt's own options are QApplication's: main() parses after it took them out.
    EXPECT_TRUE(ns::ui::wantsHelpOrVersion({QStringLiteral("nanoswarm"), QStringLiteral("-h")}));
    EXPECT_FALSE(ns::ui::wantsHelpOrVersion(
        {QStringLiteral("nanoswarm"), QStringLiteral("--"), QStringLiteral("--help")}));
}

TEST(ConsoleCli, HelpAndVersionNeedNoDisplay) {
    const ProgramRun help = runWithoutDisplay("--help");
    EXPECT_EQ(help.status, 0) << help.err;  // was an abort in QApplication (no xcb display)
    EXPECT_NE(help.out.find("--roster"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--render"), std::string::npos) << help.out;
    const ProgramRun version = runWithoutDisplay("--version");
    EXPECT_EQ(version.status, 0) << version.err;
    EXPECT_NE(version.out.find("nanoswarm "), std::string::npos) << version.out;
}

TEST(ConsoleCli, ARefusedCommandLineIsOneLineAndStatus2WithoutADisplay) {
    for (const char* args : {"a.nslog b.nslog", "--roster x.yaml --sim 2", "--sim ' 5'",
                             "--sim 2147483648", "--bogus", "-platform offscreen --sim 0"}) {
        const ProgramRun r = runWithoutDisplay(args);
        EXPECT_EQ(r.status, ns::ui::kUsageExitCode) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_EQ(r.err.rfind("nanoswarm: ", 0), 0u) << args << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << args;
    }
}
