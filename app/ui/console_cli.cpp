#include "app/ui/console_cli.hpp"

#include <arpa/inet.h>

#include <QCoreApplication>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/recorder/log_reader.hpp"
#include "app/ui/translator.hpp"
#include "app/ui/viewer_cli.hpp"

#ifndef NANOSWARM_VERSION
#define NANOSWARM_VERSION "unknown"
#endif

namespace ns::ui {
namespace {

const QString kRoster = QStringLiteral("roster");
const QString kSim = QStringLiteral("sim");
const QString kScreenshot = QStringLiteral("screenshot");
const QString kScreenshotPlot = QStringLiteral("screenshot-plot");
const QString kAfter = QStringLiteral("after-s");
const QString kRender = QStringLiteral("render");
// The Motive PC (docs/mocap-natnet.md); over the roster's motion_capture section.
const QString kNatNetServer = QStringLiteral("natnet-server");
const QString kNatNetLocal = QStringLiteral("natnet-local");
const QString kNatNetUnicast = QStringLiteral("natnet-unicast");
const QString kNatNetUp = QStringLiteral("natnet-up");
const QStringList kNatNetOptions = {kNatNetServer, kNatNetLocal, kNatNetUnicast, kNatNetUp};
// A recording's mocap frames played into the console (app/station/mocap_replay.hpp).
const QString kMocapReplay = QStringLiteral("mocap-replay");
const QString kReplaySpeed = QStringLiteral("replay-speed");
constexpr double kMinReplaySpeed = 0.01;
constexpr double kMaxReplaySpeed = 100.0;
// viewer_cli.hpp's options that only mean something to --render.
const QStringList kFigureOptions = {QStringLiteral("preset"),  QStringLiteral("out"),
                                    QStringLiteral("size"),    QStringLiteral("vehicles"),
                                    QStringLiteral("vehicle"), QStringLiteral("from"),
                                    QStringLiteral("to")};

// A whole decimal number, digits only: QString::toInt took " 5" and "+5".
std::optional<int> wholeNumber(const QString& text) {
    if (text.isEmpty() || text.size() > 9) {
        return std::nullopt;
    }
    int v = 0;
    for (const QChar c : text) {
        if (c < QLatin1Char('0') || c > QLatin1Char('9')) {
            return std::nullopt;
        }
        v = v * 10 + (c.unicode() - '0');
    }
    return v;
}

// QGuiApplication's own options (QApplication takes them out of argv): a first parse before
// the application exists must not call them unknown.
QStringList withoutQtOptions(const QStringList& args) {
    static const QStringList with_value = {
        QStringLiteral("platform"),      QStringLiteral("platformpluginpath"),
        QStringLiteral("platformtheme"), QStringLiteral("plugin"),
        QStringLiteral("qmljsdebugger"), QStringLiteral("style"),
        QStringLiteral("stylesheet"),    QStringLiteral("session"),
        QStringLiteral("display"),       QStringLiteral("qwindowgeometry"),
        QStringLiteral("geometry"),      QStringLiteral("qwindowtitle"),
        QStringLiteral("title"),         QStringLiteral("qwindowicon"),
        QStringLiteral("icon")};
    static const QStringList flags = {QStringLiteral("reverse"), QStringLiteral("widgetcount"),
                                      QStringLiteral("nograb"), QStringLiteral("dograb"),
                                      QStringLiteral("sync")};
    QStringList out;
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (a == QStringLiteral("--")) {
            out << args.mid(i);
            break;
        }
        QString name = a;
        if (name.startsWith(QStringLiteral("--"))) {
            name.remove(0, 1);
        }
        if (i > 0 && name.startsWith(QLatin1Char('-'))) {
            name.remove(0, 1);
            if (with_value.contains(name) && i + 1 < args.size()) {
                ++i;
                continue;
            }
            if (flags.contains(name)) {
                continue;
            }
        }
        out << a;
    }
    return out;
}

bool isIpv4(const QString& text) {
    in_addr a{};
    return ::inet_pton(AF_INET, text.toStdString().c_str(), &a) == 1;
}

void addNatNetOptions(QCommandLineParser& parser) {
    parser.addOptions(
        {QCommandLineOption(
             kNatNetServer,
             QCoreApplication::translate("main",
                                         "Motive PC's IPv4 address (with --roster; default the "
                                         "roster's motion_capture.hostname, else 127.0.0.1)."),
             QStringLiteral("ADDR")),
         QCommandLineOption(kNatNetLocal,
                            QCoreApplication::translate(
                                "main", "This machine's IPv4 address on the mocap network."),
                            QStringLiteral("ADDR")),
         QCommandLineOption(
             kNatNetUnicast,
             QCoreApplication::translate("main", "Motive streams unicast (default: multicast).")),
         QCommandLineOption(
             kNatNetUp,
             QCoreApplication::translate("main", "Motive's streaming Up Axis: y or z (default z)."),
             QStringLiteral("y|z"))});
}

void addReplayOptions(QCommandLineParser& parser) {
    parser.addOptions(
        {QCommandLineOption(
             kMocapReplay,
             QCoreApplication::translate(
                 "ns::ui::ReplayOptions",
                 "Replay the motion capture of a flight log into the console, at its recorded "
                 "pace: the log's vehicles (or --roster's), no radio, nothing flies."),
             QStringLiteral("LOG")),
         QCommandLineOption(
             kReplaySpeed,
             QCoreApplication::translate("ns::ui::ReplayOptions",
                                         "With --mocap-replay: times the recorded pace (0.01..100, "
                                         "default 1)."),
             QStringLiteral("X"))});
}

}  // namespace

ConsoleCommandLine::ConsoleCommandLine() {
    parser_.setApplicationDescription(
        QCoreApplication::translate("main", "Crazyflie swarm ground station"));
    parser_.addHelpOption();
    parser_.addVersionOption();
    const QCommandLineOption roster(
        kRoster, QCoreApplication::translate("main", "Swarm file (Crazyswarm crazyflies.yaml)."),
        QStringLiteral("FILE"));
    const QCommandLineOption sim(
        kSim, QCoreApplication::translate("main", "Run N simulated vehicles (default 4)."),
        QStringLiteral("N"));
    QCommandLineOption shot(kScreenshot,
                            QStringLiteral("Take off all, wait, save a PNG of the window, quit."),
                            QStringLiteral("FILE"));
    shot.setFlags(QCommandLineOption::HiddenFromHelp);
    QCommandLineOption after(kAfter,
                             QStringLiteral("Seconds to wait for --screenshot (default 8)."),
                             QStringLiteral("S"));
    after.setFlags(QCommandLineOption::HiddenFromHelp);
    QCommandLineOption plot(
        kScreenshotPlot,
        QStringLiteral("With --screenshot: the plot to show (app/ui/screenshot_run.hpp)."),
        QStringLiteral("PRESET|VARIABLES"));
    plot.setFlags(QCommandLineOption::HiddenFromHelp);
    parser_.addOptions({roster, sim, shot, after, plot, languageOption()});
    addNatNetOptions(parser_);
    addReplayOptions(parser_);
    addViewerOptions(parser_);
}

bool ConsoleCommandLine::refuse(const QString& why) {
    error_ = why;
    return false;
}

// An option given twice: the parser keeps the last, which is rarely what was meant.
bool ConsoleCommandLine::checkRepeats() {
    for (const QString& name : parser_.optionNames()) {
        if (name == QStringLiteral("vehicle")) {
            continue;  // viewer_cli.hpp: repeat it to name several vehicles
        }
        if (parser_.values(name).size() > 1) {
            return refuse(QStringLiteral("--%1 is given twice; give it once").arg(name));
        }
    }
    return true;
}

bool ConsoleCommandLine::checkViewer() {
    const QStringList logs = parser_.positionalArguments();
    const bool render = parser_.isSet(kRender);
    if (logs.size() > 1) {
        return refuse(QStringLiteral("one flight log at a time (got %1: %2); open one, then "
                                     "the next with File > Open log... in the viewer")
                          .arg(logs.size())
                          .arg(logs.join(QStringLiteral(", "))));
    }
    if (render && !logs.isEmpty()) {
        return refuse(QStringLiteral("--render draws the log given to it; '%1' would be ignored")
                          .arg(logs.front()));
    }
    if (!render) {
        for (const QString& o : kFigureOptions) {
            if (parser_.isSet(o)) {
                return refuse(QStringLiteral("--%1 only goes with --render LOGFILE").arg(o));
            }
        }
    }
    if (render || !logs.isEmpty()) {
        for (const QString& o :
             QStringList{kRoster, kSim, kScreenshot, kAfter, kMocapReplay, kReplaySpeed} +
                 kNatNetOptions) {
            if (parser_.isSet(o)) {
                return refuse(
                    QStringLiteral("--%1 is for the live console; %2 opens no swarm")
                        .arg(o, render ? QStringLiteral("--render") : QStringLiteral("a LOGFILE")));
            }
        }
    }
    return true;
}

bool ConsoleCommandLine::checkConsole() {
    if (parser_.isSet(kRoster) && parser_.isSet(kSim)) {
        return refuse(
            QStringLiteral("--roster and --sim exclude each other (--roster FILE flies "
                           "the file's vehicles, --sim N simulated ones)"));
    }
    if (parser_.isSet(kSim)) {
        const QString text = parser_.value(kSim);
        const auto n = wholeNumber(text);
        if (!n || *n < 1 || *n > kMaxSimVehicles) {
            return refuse(QStringLiteral("--sim wants 1..%1 vehicles, got '%2'")
                              .arg(kMaxSimVehicles)
                              .arg(text));
        }
        session_.sim_vehicles = *n;
    }
    if (parser_.isSet(kRoster)) {
        const QString file = parser_.value(kRoster);
        if (file.isEmpty()) {
            return refuse(QStringLiteral("--roster wants a file name"));
        }
        session_.roster = file.toStdString();
    }
    if (!checkNatNet() || !checkReplay()) {
        return false;
    }
    if (parser_.isSet(kAfter) && !parser_.isSet(kScreenshot)) {
        return refuse(QStringLiteral("--after-s only goes with --screenshot FILE"));
    }
    if (parser_.isSet(kScreenshotPlot) && !parser_.isSet(kScreenshot)) {
        return refuse(QStringLiteral("--screenshot-plot only goes with --screenshot FILE"));
    }
    if (parser_.isSet(kScreenshot)) {
        screenshot_ = parser_.value(kScreenshot);
        screenshot_plot_ = parser_.value(kScreenshotPlot);
        if (parser_.isSet(kAfter)) {
            bool ok = false;
            const double s = parser_.value(kAfter).toDouble(&ok);
            if (!ok || !std::isfinite(s) || s < 0.0 || s > 600.0) {
                return refuse(QStringLiteral("--after-s wants 0..600 seconds, got '%1'")
                                  .arg(parser_.value(kAfter)));
            }
            screenshot_after_s_ = s;
        }
    }
    return true;
}

bool ConsoleCommandLine::checkNatNet() {
    for (const QString& o : kNatNetOptions) {
        if (parser_.isSet(o) && !parser_.isSet(kRoster)) {
            return refuse(QStringLiteral("--%1 only goes with --roster FILE (the simulated swarm "
                                         "has no NatNet)")
                              .arg(o));
        }
    }
    for (const QString& o : {kNatNetServer, kNatNetLocal}) {
        if (parser_.isSet(o) && !isIpv4(parser_.value(o))) {
            return refuse(QStringLiteral("--%1 wants an IPv4 address like 192.168.1.10, got '%2'")
                              .arg(o, parser_.value(o)));
        }
    }
    if (parser_.isSet(kNatNetServer)) {
        session_.natnet_server = parser_.value(kNatNetServer).toStdString();
    }
    if (parser_.isSet(kNatNetLocal)) {
        session_.natnet_local = parser_.value(kNatNetLocal).toStdString();
    }
    session_.natnet_unicast = parser_.isSet(kNatNetUnicast);
    if (parser_.isSet(kNatNetUp)) {
        const QString up = parser_.value(kNatNetUp).toLower();
        if (up != QStringLiteral("y") && up != QStringLiteral("z")) {
            return refuse(QStringLiteral("--natnet-up wants y or z (Motive's Up Axis), got '%1'")
                              .arg(parser_.value(kNatNetUp)));
        }
        session_.natnet_y_up = up == QStringLiteral("y");
    }
    return true;
}

bool ConsoleCommandLine::checkReplay() {
    if (!parser_.isSet(kMocapReplay)) {
        return !parser_.isSet(kReplaySpeed) ||
               refuse(QStringLiteral("--replay-speed only goes with --mocap-replay LOG"));
    }
    if (parser_.isSet(kSim)) {
        return refuse(QStringLiteral(
            "--mocap-replay and --sim exclude each other (a replay shows the recorded poses of "
            "the log's vehicles; the simulated swarm makes its own)"));
    }
    for (const QString& o : kNatNetOptions) {
        if (parser_.isSet(o)) {
            return refuse(QStringLiteral("--%1 has no meaning with --mocap-replay (the poses come "
                                         "from the log, not from Motive)")
                              .arg(o));
        }
    }
    if (parser_.isSet(kReplaySpeed)) {
        bool ok = false;
        const double x = parser_.value(kReplaySpeed).toDouble(&ok);
        if (!ok || !std::isfinite(x) || x < kMinReplaySpeed || x > kMaxReplaySpeed) {
            return refuse(QStringLiteral("--replay-speed wants 0.01..100, got '%1'")
                              .arg(parser_.value(kReplaySpeed)));
        }
        session_.replay_speed = x;
    }
    return checkReplayLog(parser_.value(kMocapReplay));
}

// The log must exist, be a flight log this build reads and hold raw frames: a replay that could
// only say "nothing to play" is refused before a window opens.
bool ConsoleCommandLine::checkReplayLog(const QString& file) {
    const std::string path = file.toStdString();
    std::error_code ec;
    if (file.isEmpty() || !std::filesystem::exists(path, ec)) {
        return refuse(QStringLiteral("--mocap-replay: '%1' does not exist").arg(file));
    }
    if (!ns::rec::isFlightLog(path)) {
        return refuse(QStringLiteral("--mocap-replay: '%1' is not a flight log").arg(file));
    }
    try {
        const ns::rec::LogReader log(path);
        if (log.mocapFrameCount() == 0) {
            return refuse(QStringLiteral("--mocap-replay: '%1' holds no raw mocap frames "
                                         "(recorded before log format 2, or by nanoswarm-sim)")
                              .arg(file));
        }
    } catch (const ns::rec::LogReadError& e) {
        return refuse(QStringLiteral("--mocap-replay: %1").arg(QString::fromStdString(e.what())));
    }
    session_.mocap_replay = path;
    return true;
}

ConsoleCommandLine::Outcome ConsoleCommandLine::parse(const QStringList& arguments) {
    error_.clear();
    session_ = SessionOptions{};
    screenshot_.reset();
    screenshot_after_s_ = 8.0;
    screenshot_plot_.clear();
    if (!parser_.parse(arguments)) {
        error_ = parser_.errorText();
        return Outcome::Error;
    }
    if (parser_.isSet(QStringLiteral("help")) || parser_.isSet(QStringLiteral("help-all"))) {
        return Outcome::Help;
    }
    if (parser_.isSet(QStringLiteral("version"))) {
        return Outcome::Version;
    }
    if (!checkRepeats() || !checkViewer()) {
        return Outcome::Error;
    }
    if (parser_.isSet(kRender) || !parser_.positionalArguments().isEmpty()) {
        return Outcome::Viewer;
    }
    return checkConsole() ? Outcome::Console : Outcome::Error;
}

bool wantsHelpOrVersion(const QStringList& arguments) {
    static const QStringList flags = {QStringLiteral("-h"), QStringLiteral("--help"),
                                      QStringLiteral("-?"), QStringLiteral("--help-all"),
                                      QStringLiteral("-v"), QStringLiteral("--version")};
    for (qsizetype i = 1; i < arguments.size(); ++i) {
        if (arguments[i] == QStringLiteral("--")) {
            return false;  // what follows are file names
        }
        if (flags.contains(arguments[i])) {
            return true;
        }
    }
    return false;
}

QStringList argumentsOf(int argc, char** argv) {
    QStringList out;
    for (int i = 0; i < argc; ++i) {
        out << QString::fromLocal8Bit(argv[i]);
    }
    return out;
}

void setApplicationNames() {
    QCoreApplication::setApplicationName(QStringLiteral("nanoswarm"));
    QCoreApplication::setApplicationVersion(QStringLiteral(NANOSWARM_VERSION));
}

std::optional<int> answerWithoutWindow(int argc, char** argv) {
    const QStringList args = argumentsOf(argc, argv);
    const bool text_only = wantsHelpOrVersion(args);
    if (!text_only) {
        // Parsed before the translator exists: only a refusal (English) is answered here.
        ConsoleCommandLine first;
        if (first.parse(withoutQtOptions(args)) != ConsoleCommandLine::Outcome::Error) {
            return std::nullopt;
        }
    }
    QCoreApplication app(argc, argv);
    setApplicationNames();
    setUpLanguage(QCoreApplication::arguments());  // --help in the chosen language
    ConsoleCommandLine cli;
    switch (cli.parse(withoutQtOptions(args))) {
        case ConsoleCommandLine::Outcome::Help:
            std::fputs(qPrintable(cli.helpText()), stdout);
            return 0;
        case ConsoleCommandLine::Outcome::Version:
            std::printf("nanoswarm %s\n", NANOSWARM_VERSION);
            return 0;
        case ConsoleCommandLine::Outcome::Error:
            std::fprintf(stderr, "nanoswarm: %s (see nanoswarm --help)\n", qPrintable(cli.error()));
            return kUsageExitCode;
        case ConsoleCommandLine::Outcome::Console:
        case ConsoleCommandLine::Outcome::Viewer:
            break;
    }
    return std::nullopt;  // not reached: the first parse said otherwise
}

}  // namespace ns::ui
