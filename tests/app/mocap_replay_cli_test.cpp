// `nanoswarm --mocap-replay LOG [--replay-speed X]` (app/ui/console_cli.hpp): a good log opens
// the console on it; a missing file, a file that is no flight log, a log without raw frames and
// every contradictory combination are refused with one line (exit 2 from main()).
#include <gtest/gtest.h>

#include <fstream>

#include "app/recorder/log_writer.hpp"
#include "app/ui/console_cli.hpp"
#include "console_fixture.hpp"

namespace {

using ns::ui::ConsoleCommandLine;
using Outcome = ns::ui::ConsoleCommandLine::Outcome;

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

QString writeLog(const std::filesystem::path& path, bool with_frame) {
    auto w = ns::rec::LogWriter::create(path.string(), {});
    w->addVehicle({"cf1", "radio://0/80/2M/E7E7E7E701", 1});
    if (with_frame) {
        ns::rec::RecordedMocapFrame f;
        f.frame_number = 1;
        f.bodies.resize(1);
        w->mocapFrame(f);
    }
    w->close();
    return QString::fromStdString(path.string());
}

const QString kReplay = QStringLiteral("--mocap-replay");

}  // namespace

TEST(MocapReplayCli, AGoodLogOpensTheConsoleOnIt) {
    console::app();
    const console::TempDir dir;
    const QString log = writeLog(dir.path / "flight.nslog", true);
    ConsoleCommandLine cli;
    ASSERT_EQ(parse(cli, {kReplay, log}), Outcome::Console) << cli.error().toStdString();
    EXPECT_EQ(cli.session().mocap_replay, dir.path / "flight.nslog");
    EXPECT_EQ(cli.session().replay_speed, 1.0);
    ASSERT_EQ(parse(cli, {kReplay, log, QStringLiteral("--replay-speed"), QStringLiteral("2.5"),
                          QStringLiteral("--roster"), QStringLiteral("lab.yaml")}),
              Outcome::Console)
        << cli.error().toStdString();
    EXPECT_EQ(cli.session().replay_speed, 2.5);
    EXPECT_EQ(cli.session().roster, std::filesystem::path("lab.yaml"));
    EXPECT_TRUE(cli.helpText().contains(QStringLiteral("--mocap-replay")));
    EXPECT_TRUE(cli.helpText().contains(QStringLiteral("--replay-speed")));
}

TEST(MocapReplayCli, MissingNotALogNoFramesAndContradictionsAreRefused) {
    console::app();
    const console::TempDir dir;
    const QString log = writeLog(dir.path / "flight.nslog", true);
    const QString empty = writeLog(dir.path / "empty.nslog", false);
    const auto text = dir.path / "notes.txt";
    std::ofstream(text) << "not a log\n";
    const QString notes = QString::fromStdString(text.string());

    expectRefused({kReplay, QString::fromStdString((dir.path / "gone.nslog").string())},
                  "does not exist");
    expectRefused({kReplay, notes}, "is not a flight log");
    expectRefused({kReplay, empty}, "holds no raw mocap frames");
    expectRefused({kReplay, log, QStringLiteral("--sim"), QStringLiteral("2")},
                  "--mocap-replay and --sim exclude each other");
    expectRefused({kReplay, log, QStringLiteral("--roster"), QStringLiteral("lab.yaml"),
                   QStringLiteral("--natnet-unicast")},
                  "has no meaning with --mocap-replay");
    expectRefused({QStringLiteral("--replay-speed"), QStringLiteral("2")},
                  "only goes with --mocap-replay");
    expectRefused({kReplay, log, QStringLiteral("--replay-speed"), QStringLiteral("0")},
                  "--replay-speed wants 0.01..100");
    expectRefused({kReplay, log, QStringLiteral("--replay-speed"), QStringLiteral("fast")},
                  "--replay-speed wants 0.01..100");
    expectRefused({kReplay, log, log}, "for the live console");
    expectRefused({kReplay, log, kReplay, log}, "given twice");
}

#ifdef NANOSWARM_PATH
// The program itself: exit status 2 and the line on stderr, without a display.
TEST(MocapReplayCli, TheProgramExitsWithTwo) {
    const console::TempDir dir;
    const std::string gone = (dir.path / "gone.nslog").string();
    const std::string cmd = std::string(NANOSWARM_PATH) + " --mocap-replay " + gone + " --sim 2" +
                            " > /dev/null 2> " + (dir.path / "err.txt").string();
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 2);
    std::ifstream err(dir.path / "err.txt");
    const std::string line((std::istreambuf_iterator<char>(err)), {});
    EXPECT_NE(line.find("--mocap-replay and --sim exclude each other"), std::string::npos) << line;
}
#endif
