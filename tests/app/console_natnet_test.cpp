// The console's NatNet settings (issue 13 item 1): --natnet-server, --natnet-local,
// --natnet-unicast and --natnet-up on top of the roster's motion_capture section
// (app/ui/console_cli.hpp, app/ui/console_session.hpp natNetSettings()).
#include <gtest/gtest.h>

#include <string>

#include "app/station/roster.hpp"
#include "app/ui/console_cli.hpp"
#include "app/ui/console_session.hpp"
#include "console_fixture.hpp"

using nsui::ConsoleCommandLine;
using Outcome = nsui::ConsoleCommandLine::Outcome;

namespace {

Outcome parse(ConsoleCommandLine& cli, QStringList args) {
    args.prepend(QStringLiteral("nanoswarm"));
    return cli.parse(args);
}

void expectRefused(QStringList args, const std::string& mentions) {
    ConsoleCommandLine cli;
    const std::string line = args.join(QLatin1Char(' ')).toStdString();
    EXPECT_EQ(parse(cli, std::move(args)), Outcome::Error) << line;
    EXPECT_NE(cli.error().toStdString().find(mentions), std::string::npos)
        << line << ": " << cli.error().toStdString();
}

const char* const kRoster = R"(robots:
  cf1:
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0, 0, 0]
motion_capture:
  hostname: 192.168.1.10
  interface_ip: 192.168.1.20
  up_axis: y
)";

}  // namespace

TEST(ConsoleNatNet, OptionsOverTheRostersSection) {
    console::app();
    ConsoleCommandLine cli;
    ASSERT_EQ(parse(cli, {QStringLiteral("--roster"), QStringLiteral("lab.yaml"),
                          QStringLiteral("--natnet-server"), QStringLiteral("10.0.0.7"),
                          QStringLiteral("--natnet-unicast"), QStringLiteral("--natnet-up"),
                          QStringLiteral("Z")}),
              Outcome::Console)
        << cli.error().toStdString();
    const station::Roster r = station::parseRoster(kRoster);
    const station::MocapSettings m = nsui::natNetSettings(r, cli.session());
    EXPECT_EQ(m.serverAddress, "10.0.0.7");     // the option
    EXPECT_EQ(m.localAddress, "192.168.1.20");  // the roster
    EXPECT_FALSE(m.multicast);                  // the option
    EXPECT_FALSE(m.yUp);                        // the option over the roster's y

    ASSERT_EQ(parse(cli, {QStringLiteral("--roster"), QStringLiteral("lab.yaml")}),
              Outcome::Console);
    const station::MocapSettings from_file = nsui::natNetSettings(r, cli.session());
    EXPECT_EQ(from_file, *r.mocap);
    // Neither a section nor options: what the console always did.
    EXPECT_EQ(nsui::natNetSettings(station::Roster{}, cli.session()), station::MocapSettings{});
    EXPECT_EQ(station::MocapSettings{}.serverAddress, "127.0.0.1");
}

TEST(ConsoleNatNet, BadOrMisplacedOptionsAreRefused) {
    console::app();
    const QString roster = QStringLiteral("--roster");
    const QString file = QStringLiteral("lab.yaml");
    expectRefused({QStringLiteral("--natnet-server"), QStringLiteral("10.0.0.7")},
                  "only goes with --roster");
    expectRefused({QStringLiteral("--natnet-unicast")}, "only goes with --roster");
    expectRefused({roster, file, QStringLiteral("--natnet-server"), QStringLiteral("motive.lab")},
                  "IPv4");
    expectRefused({roster, file, QStringLiteral("--natnet-local"), QStringLiteral("10.0.0")},
                  "IPv4");
    expectRefused({roster, file, QStringLiteral("--natnet-up"), QStringLiteral("x")}, "y or z");
    expectRefused({QStringLiteral("f.nslog"), QStringLiteral("--natnet-up"), QStringLiteral("y")},
                  "for the live console");
}
