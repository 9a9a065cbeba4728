#pragma once
// nanoswarm's command line, parsed before any window exists:
//
//   nanoswarm [--sim N | --roster FILE] [--lang CODE]   the console (default: 4 simulated)
//             [--natnet-server ADDR] [--natnet-local ADDR] [--natnet-unicast] [--natnet-up y|z]
//                                                        with --roster: the Motive PC
//             [--mocap-replay LOG [--replay-speed X]]    a recording's mocap, nothing flies
//   nanoswarm LOGFILE                                    the log viewer alone
//   nanoswarm --render LOGFILE --out FIG.png [...]       a figure, headless (viewer_cli.hpp)
//   nanoswarm --help | --version
//
// --help, --version and a command line that is refused are answered on the terminal with only a
// QCoreApplication, so they work without a display (main.cpp). What is refused, with one line
// on stderr and exit status 2 (kUsageExitCode): options the program does not know, a value
// that is not a whole number in range (--sim 1..32), options that contradict each other
// (--roster and --sim; a LOGFILE or --render with console options; figure options without
// --render; --mocap-replay with --sim or a --natnet-* option), an option given twice, more than
// one LOGFILE, and a --mocap-replay LOG that is missing, no flight log or holds no raw frames.
// Before, the odd one out was dropped silently: `nanoswarm a.nslog b.nslog` opened the live
// console, `--roster X --sim 2` flew two simulated vehicles.
#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "app/ui/console_session.hpp"

namespace ns::ui {

inline constexpr int kUsageExitCode = 2;
inline constexpr int kMaxSimVehicles = 32;

class ConsoleCommandLine {
public:
    enum class Outcome { Console, Viewer, Help, Version, Error };

    // Every option of the program (console, viewer_cli.hpp's, --lang, --help, --version), with
    // the descriptions in the language installed at this moment.
    ConsoleCommandLine();

    // `arguments` as main() got them (program name first). Needs no QCoreApplication.
    Outcome parse(const QStringList& arguments);

    // After Outcome::Error: one line, English like the roster's errors (docs/translations.md).
    const QString& error() const { return error_; }
    // After Outcome::Console.
    const SessionOptions& session() const { return session_; }
    std::optional<QString> screenshot() const { return screenshot_; }
    double screenshotAfter_s() const { return screenshot_after_s_; }
    QString screenshotPlot() const { return screenshot_plot_; }
    // For runViewerCli() after Outcome::Viewer, and for the help text.
    const QCommandLineParser& parser() const { return parser_; }
    QString helpText() const { return parser_.helpText(); }

private:
    bool refuse(const QString& why);
    bool checkRepeats();
    bool checkViewer();
    bool checkConsole();
    bool checkNatNet();
    bool checkReplay();
    bool checkReplayLog(const QString& file);

    QCommandLineParser parser_;
    QString error_;
    SessionOptions session_;
    std::optional<QString> screenshot_;
    double screenshot_after_s_ = 8.0;
    QString screenshot_plot_;
};

// True when `arguments` ask for --help (-h, -?, --help-all) or --version (-v) before a "--".
bool wantsHelpOrVersion(const QStringList& arguments);

// argv as QStrings (the local 8-bit encoding, as QCoreApplication decodes it).
QStringList argumentsOf(int argc, char** argv);

// Before any application object: when the command line only wants text (help, version) or is
// refused, answers it with a QCoreApplication — no display needed — and returns the exit
// status; nothing when the window (or the viewer) should start.
std::optional<int> answerWithoutWindow(int argc, char** argv);

// main()'s application names and version, for QCoreApplication and QApplication alike.
void setApplicationNames();

}  // namespace ns::ui
