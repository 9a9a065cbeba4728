// The console's NatNet settings (a real Motive PC's settings, docs/mocap-natnet.md):
// --natnet-server, --natnet-local,
// --natnet-unicast and --natnet-up on top of the roster's motion_capture section
// (app/ui/console_cli.hpp, app/ui/console_session.hpp natNetSettings()).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QLabel>
#include <array>
#include <fstream>
#include <string>

#include "app/station/roster.hpp"
#include "app/ui/console_cli.hpp"
#include "app/ui/console_session.hpp"
#include "console_fixture.hpp"

using ns::ui::ConsoleCommandLine;
using Outcome = ns::ui::ConsoleCommandLine::Outcome;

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
    const ns::station::Roster r = ns::station::parseRoster(kRoster);
    const ns::station::MocapSettings m = ns::ui::natNetSettings(r, cli.session());
    EXPECT_EQ(m.server_address, "10.0.0.7");     // the option
    EXPECT_EQ(m.local_address, "192.168.1.20");  // the roster
    EXPECT_FALSE(m.multicast);                  // the option
    EXPECT_FALSE(m.y_up);                       // the option over the roster's y

    ASSERT_EQ(parse(cli, {QStringLiteral("--roster"), QStringLiteral("lab.yaml")}),
              Outcome::Console);
    const ns::station::MocapSettings from_file = ns::ui::natNetSettings(r, cli.session());
    EXPECT_EQ(from_file, *r.mocap);
    // Neither a section nor options: what the console always did.
    EXPECT_EQ(ns::ui::natNetSettings(ns::station::Roster{}, cli.session()),
              ns::station::MocapSettings{});
    EXPECT_EQ(ns::station::MocapSettings{}.server_address, "127.0.0.1");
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

namespace {

// A UDP socket on a loopback address, port of the kernel's choosing.
struct Udp {
    explicit Udp(const char* address) {
        fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        ::inet_pton(AF_INET, address, &sa.sin_addr);
        ok = ::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0;
        socklen_t len = sizeof sa;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
        port = ntohs(sa.sin_port);
    }
    ~Udp() { ::close(fd); }
    Udp(const Udp&) = delete;
    Udp& operator=(const Udp&) = delete;
    bool receivedWithin(int ms) const {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, ms) != 1) {
            return false;
        }
        std::array<char, 512> buf{};
        return ::recv(fd, buf.data(), buf.size(), 0) > 0;
    }
    int fd = -1;
    bool ok = false;
    uint16_t port = 0;
};

uint16_t freePort() {
    const Udp probe("127.0.0.1");
    return probe.port;  // closed again: free for the client's data socket
}

// One udp:// vehicle (nobody answers) and the Motive PC on 127.0.0.2, unicast, ephemeral ports.
void writeLabRoster(const std::filesystem::path& file, uint16_t motive_command_port) {
    std::ofstream f(file);
    f << "robots:\n  cf1:\n    uri: udp://127.0.0.1:" << freePort()
      << "\n    mocap_id: 1\n    initial_position: [0, 0, 0]\n"
      << "motion_capture:\n  hostname: 127.0.0.2\n  interface_ip: 127.0.0.1\n"
      << "  transmission: unicast\n  port_command: " << motive_command_port
      << "\n  port_data: " << freePort() << "\n";
}

}  // namespace

// The console's real-swarm path builds its NatNet client from the roster's section: the connect
// goes to the Motive PC the file names (before, always to 127.0.0.1:1510), and a PC that does
// not answer is named in the source's last error.
TEST(ConsoleNatNet, TheConsoleConnectsToTheRostersMotivePcAndSaysWhenItIsSilent) {
    console::app();
    const Udp motive("127.0.0.2");  // takes the connect, never answers
    ASSERT_TRUE(motive.ok) << "127.0.0.2 is not usable here";
    const console::TempDir dir;
    const auto file = dir.path / "lab.yaml";
    writeLabRoster(file, motive.port);
    ns::ui::SessionOptions o;
    o.roster = file;
    o.toc_cache_dir = console::sharedCache();
    ns::ui::ConsoleSession session(o);
    ASSERT_FALSE(session.simulated()) << session.problem();
    ASSERT_NE(session.mocap(), nullptr);
    EXPECT_NE(session.mocap()->name().find("unicast 127.0.0.2"), std::string::npos)
        << session.mocap()->name();
    EXPECT_TRUE(motive.receivedWithin(2000)) << "no connect reached 127.0.0.2";
    const std::string expected = "NatNet: no answer from 127.0.0.2:" + std::to_string(motive.port) +
                                 " \u2014 is Motive streaming, is the address right?";
    EXPECT_TRUE(
        console::waitFor([&] { return session.mocap()->stats().last_error == expected; }, 5000))
        << "last error: '" << session.mocap()->stats().last_error << "'";
    session.stop();
}

// The same silence in the window: the warning line names the PC.
TEST(ConsoleNatNet, TheWarningLineNamesASilentMotivePc) {
    console::app();
    const Udp motive("127.0.0.2");
    ASSERT_TRUE(motive.ok) << "127.0.0.2 is not usable here";
    const console::TempDir dir;
    const auto file = dir.path / "lab.yaml";
    writeLabRoster(file, motive.port);
    ns::ui::SessionOptions o = console::Console::options(1);
    o.roster = file;
    console::Console c(o);
    auto* banner = c.window->findChild<QLabel*>(QStringLiteral("banner"));
    ASSERT_NE(banner, nullptr);
    const QString expected = QStringLiteral("NatNet: no answer from 127.0.0.2:%1").arg(motive.port);
    EXPECT_TRUE(console::waitFor(
        [&] { return banner->isVisible() && banner->text().contains(expected); }, 6000))
        << banner->text().toStdString();
}
