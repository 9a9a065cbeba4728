// Tools → Motion capture… (app/ui/mocap_settings_dialog.hpp): pre-filled from the roster, the
// settings are checked with a readable reason, Apply restarts the session's source with them
// (here: onto the simulator's NatNet server playing the Motive PC on 127.0.0.2, unicast, on an
// ephemeral command port, and frames arrive), Save to roster writes them into the file's
// motion_capture section and keeps every other key; the simulated swarm shows them read-only.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QComboBox>
#include <QLineEdit>
#include <QSpinBox>
#include <fstream>
#include <sstream>

#include "app/sim/natnet.hpp"
#include "app/station/roster.hpp"
#include "app/ui/mocap_settings_dialog.hpp"
#include "console_fixture.hpp"

namespace {

using console::waitFor;

uint16_t freeUdpPort() {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    ::inet_pton(AF_INET, "127.0.0.1", &sa.sin_addr);
    ::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    socklen_t len = sizeof sa;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
    ::close(fd);
    return ntohs(sa.sin_port);
}

// A lab roster: one udp:// vehicle nobody answers, Crazyswarm keys the station ignores, and a
// motion_capture section that points at a Motive PC that is not there.
std::filesystem::path writeRoster(const std::filesystem::path& dir) {
    const auto file = dir / "lab.yaml";
    std::ofstream f(file);
    f << "fileversion: 3\n"
      << "robots:\n  cf1:\n    uri: udp://127.0.0.1:" << freeUdpPort()
      << "\n    mocap_id: 1\n    initial_position: [0, 0, 0]\n    type: cf21\n"
      << "robot_types:\n  cf21:\n    motion_capture:\n      marker: default_single_marker\n"
      << "all:\n  firmware_params:\n    stabilizer:\n      estimator: 2\n"
      << "motion_capture:\n  hostname: 127.0.0.3\n  interface_ip: 127.0.0.1\n"
      << "  multicast_address: 239.255.42.98\n  port_command: " << freeUdpPort()
      << "\n  port_data: " << freeUdpPort() << "\n  up_axis: y\n  length_unit: mm\n";
    return file;
}

struct LabConsole {
    explicit LabConsole(const std::filesystem::path& roster) : c(options(roster)) {
        dialog = c.window->findChild<ns::ui::MocapSettingsDialog*>(
            QStringLiteral("mocapSettingsDialog"));
        if (dialog != nullptr) {
            dialog->reload();
            dialog->show();
        }
    }
    static ns::ui::SessionOptions options(const std::filesystem::path& roster) {
        ns::ui::SessionOptions o = console::Console::options(1);
        o.roster = roster;
        return o;
    }
    template <class W>
    W* field(const char* name) {
        return dialog->findChild<W*>(QString::fromLatin1(name));
    }
    console::Console c;
    ns::ui::MocapSettingsDialog* dialog = nullptr;
};

}  // namespace

TEST(MocapSettingsDialog, PrefilledFromTheRoster) {
    const console::TempDir dir;
    const auto file = writeRoster(dir.path);
    LabConsole lab(file);
    ASSERT_NE(lab.dialog, nullptr);
    ASSERT_FALSE(lab.c.session().simulated()) << lab.c.session().problem();
    EXPECT_FALSE(lab.dialog->readOnly());
    const ns::station::MocapSettings want = *ns::station::loadRoster(file).mocap;
    EXPECT_EQ(lab.dialog->settings(), want);
    EXPECT_EQ(lab.field<QLineEdit>("server")->text(), QStringLiteral("127.0.0.3"));
    EXPECT_EQ(lab.field<QLineEdit>("group")->text(), QStringLiteral("239.255.42.98"));
    EXPECT_EQ(lab.field<QComboBox>("upAxis")->currentIndex(), 1);      // y
    EXPECT_EQ(lab.field<QComboBox>("lengthUnit")->currentIndex(), 2);  // mm
    EXPECT_EQ(lab.field<QSpinBox>("commandPort")->value(), want.command_port);
    // The status line shows the running source.
    EXPECT_TRUE(
        waitFor([&] { return lab.dialog->statusText().contains(QStringLiteral("NatNet")); }, 2000))
        << lab.dialog->statusText().toStdString();
}

TEST(MocapSettingsDialog, BadSettingsAreRefusedWithTheReason) {
    const console::TempDir dir;
    LabConsole lab(writeRoster(dir.path));
    ASSERT_NE(lab.dialog, nullptr);
    auto* before = lab.c.session().mocap();
    lab.field<QLineEdit>("server")->setText(QStringLiteral("motive.lab"));
    EXPECT_FALSE(lab.dialog->apply());
    EXPECT_TRUE(lab.dialog->errorText().contains(QStringLiteral("Server address")));
    EXPECT_TRUE(lab.dialog->errorText().contains(QStringLiteral("not an IPv4 address")));
    lab.field<QLineEdit>("server")->setText(QStringLiteral("10.0.0.7"));
    lab.field<QLineEdit>("group")->setText(QStringLiteral("10.1.2.3"));
    EXPECT_FALSE(lab.dialog->saveToRoster());
    EXPECT_TRUE(lab.dialog->errorText().contains(QStringLiteral("not a multicast address")))
        << lab.dialog->errorText().toStdString();
    lab.field<QLineEdit>("group")->setText(QStringLiteral("239.255.42.99"));
    lab.field<QSpinBox>("dataPort")->setValue(lab.field<QSpinBox>("commandPort")->value());
    EXPECT_FALSE(lab.dialog->apply());
    EXPECT_TRUE(lab.dialog->errorText().contains(QStringLiteral("must differ")));
    EXPECT_EQ(lab.c.session().mocap(), before) << "a refused Apply restarted the source";
}

TEST(MocapSettingsDialog, ApplyRestartsTheSourceAndFramesArrive) {
    const console::TempDir dir;
    LabConsole lab(writeRoster(dir.path));
    ASSERT_NE(lab.dialog, nullptr);
    ns::sim::NatNetConfig server;
    server.multicast = false;
    server.interface_address = "127.0.0.2";
    server.command_port = 0;
    server.data_port = 0;
    ns::sim::NatNetEmitter motive(server, {{"cf1", 1}});
    lab.field<QLineEdit>("server")->setText(QStringLiteral("127.0.0.2"));
    lab.field<QLineEdit>("local")->setText(QStringLiteral("127.0.0.1"));
    lab.field<QComboBox>("transmission")->setCurrentIndex(1);  // unicast
    lab.field<QComboBox>("upAxis")->setCurrentIndex(0);        // z
    lab.field<QComboBox>("lengthUnit")->setCurrentIndex(0);    // m
    lab.field<QSpinBox>("commandPort")->setValue(motive.commandPort());
    lab.field<QSpinBox>("dataPort")->setValue(freeUdpPort());
    ASSERT_TRUE(lab.dialog->apply()) << lab.dialog->errorText().toStdString();
    auto* source = lab.c.session().mocap();
    ASSERT_NE(source, nullptr);
    EXPECT_NE(source->name().find("unicast 127.0.0.2"), std::string::npos) << source->name();
    EXPECT_EQ(lab.c.session().mocapSettings()->server_address, "127.0.0.2");
    int n = 0;
    const bool arrived = waitFor(
        [&] {
            motive.send(ns::sim::natnet::Frame{.number = ++n, .bodies = {{.id = 1, .z = 0.25f}}});
            return source->stats().frames >= 20;
        },
        5000);
    EXPECT_TRUE(arrived) << source->stats().last_error;
    EXPECT_TRUE(waitFor(
        [&] {
            const auto s = lab.c.window->station().engine().status("cf1");
            return s && s->has_pose && std::abs(s->position_m.z() - 0.25f) < 1e-4f;
        },
        2000))
        << "the restarted source's poses do not reach the station";
    lab.dialog->refreshStatus();
    EXPECT_TRUE(lab.dialog->statusText().contains(QStringLiteral("unicast 127.0.0.2")))
        << lab.dialog->statusText().toStdString();
}

TEST(MocapSettingsDialog, SaveToRosterKeepsEveryOtherKeyAndLoadsBackEqual) {
    const console::TempDir dir;
    const auto file = writeRoster(dir.path);
    LabConsole lab(file);
    ASSERT_NE(lab.dialog, nullptr);
    lab.field<QLineEdit>("server")->setText(QStringLiteral("192.168.1.10"));
    lab.field<QComboBox>("transmission")->setCurrentIndex(1);
    lab.field<QComboBox>("lengthUnit")->setCurrentIndex(1);  // cm
    lab.field<QSpinBox>("vrpnPort")->setValue(3999);
    ASSERT_TRUE(lab.dialog->saveToRoster()) << lab.dialog->errorText().toStdString();
    EXPECT_TRUE(lab.dialog->noticeText().contains(QStringLiteral("Saved")));
    const ns::station::Roster back = ns::station::loadRoster(file);
    ASSERT_TRUE(back.mocap.has_value());
    EXPECT_EQ(*back.mocap, lab.dialog->settings());
    EXPECT_EQ(back.mocap->server_address, "192.168.1.10");
    EXPECT_FALSE(back.mocap->multicast);
    EXPECT_EQ(back.mocap->scale, 0.01);
    EXPECT_EQ(back.mocap->vrpn_port, 3999);
    ASSERT_EQ(back.vehicles.size(), 1u);
    EXPECT_EQ(back.vehicles[0].type, "cf21");
    std::stringstream text;
    text << std::ifstream(file).rdbuf();
    for (const char* kept : {"fileversion: 3", "robot_types:", "default_single_marker",
                             "firmware_params:", "estimator: 2", "multicast_address: 239.255.42.98",
                             "length_unit: cm"}) {
        EXPECT_NE(text.str().find(kept), std::string::npos) << kept << " lost:\n" << text.str();
    }
    EXPECT_EQ(text.str().find("multicast_group"), std::string::npos) << "two spellings of a key";
}

TEST(MocapSettingsDialog, TheSimulatedSwarmShowsTheDefaultsReadOnly) {
    console::Console c(1);
    auto* dialog =
        c.window->findChild<ns::ui::MocapSettingsDialog*>(QStringLiteral("mocapSettingsDialog"));
    ASSERT_NE(dialog, nullptr);
    dialog->reload();
    EXPECT_TRUE(dialog->readOnly());
    EXPECT_EQ(dialog->settings(), ns::station::MocapSettings{});
    EXPECT_FALSE(dialog->apply());
    EXPECT_FALSE(dialog->saveToRoster());
    auto* note = dialog->findChild<QLabel*>(QStringLiteral("note"));
    ASSERT_NE(note, nullptr);
    EXPECT_TRUE(note->text().contains(QStringLiteral("simulated swarm")));
    EXPECT_TRUE(dialog->findChild<QLineEdit*>(QStringLiteral("server"))->isReadOnly());
}
