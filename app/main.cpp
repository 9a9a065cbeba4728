// nanoswarm: the operator console. With no roster it starts the built-in simulated swarm (4
// vehicles on the emulated radio), so a new user can fly at once; --roster FILE opens the real
// swarm. A problem opening it is shown in the window, which keeps running.
#include <QApplication>
#include <QCommandLineParser>
#include <cstdio>
#include <memory>

#include "app/ui/console_session.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/screenshot_run.hpp"
#include "app/ui/translator.hpp"
#include "app/ui/viewer_cli.hpp"

int main(int argc, char** argv) {
    nsui::prepareViewerCli(argc, argv);  // --render: offscreen, no display needed
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("nanoswarm"));
    QApplication::setApplicationDisplayName(QStringLiteral("nanoswarm"));
    QApplication::setDesktopFileName(QStringLiteral("nanoswarm"));
    // Before any translated text: --lang, NANOSWARM_LANG or View → Language (translator.hpp).
    nsui::setUpLanguage(QApplication::arguments());

    QCommandLineParser cli;
    cli.setApplicationDescription(
        QApplication::translate("main", "Crazyflie swarm ground station"));
    cli.addHelpOption();
    QCommandLineOption roster(
        QStringLiteral("roster"),
        QApplication::translate("main", "Swarm file (Crazyswarm crazyflies.yaml)."),
        QStringLiteral("FILE"));
    QCommandLineOption sim(QStringLiteral("sim"),
                           QApplication::translate("main", "Run N simulated vehicles (default 4)."),
                           QStringLiteral("N"));
    QCommandLineOption shot(QStringLiteral("screenshot"),
                            QStringLiteral("Take off all, wait, save a PNG of the window, quit."),
                            QStringLiteral("FILE"));
    shot.setFlags(QCommandLineOption::HiddenFromHelp);
    QCommandLineOption after(QStringLiteral("after-s"),
                             QStringLiteral("Seconds to wait for --screenshot (default 8)."),
                             QStringLiteral("S"), QStringLiteral("8"));
    after.setFlags(QCommandLineOption::HiddenFromHelp);
    cli.addOptions({roster, sim, shot, after, nsui::languageOption()});
    nsui::addViewerOptions(cli);
    cli.process(app);
    // `nanoswarm LOGFILE` (only the log viewer) and `--render`: no live swarm.
    if (const auto rc = nsui::runViewerCli(cli)) {
        return *rc;
    }

    nsui::SessionOptions options;
    if (cli.isSet(sim)) {
        bool ok = false;
        options.simVehicles = cli.value(sim).toInt(&ok);
        if (!ok || options.simVehicles < 1 || options.simVehicles > 32) {
            std::fprintf(stderr, "nanoswarm: --sim wants 1..32 vehicles, got '%s'\n",
                         qPrintable(cli.value(sim)));
            return 2;
        }
    } else if (cli.isSet(roster)) {
        options.roster = cli.value(roster).toStdString();
    }

    std::unique_ptr<nsui::ConsoleSession> session;
    try {
        session = std::make_unique<nsui::ConsoleSession>(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nanoswarm: cannot start the station: %s\n", e.what());
        return 1;
    }
    if (!session->problem().empty()) {
        std::fprintf(stderr, "nanoswarm: %s\n", session->problem().c_str());
    }
    nsui::MainWindow window(std::move(session));
    window.show();
    if (cli.isSet(shot)) {
        nsui::scheduleScreenshot(window, cli.value(shot), cli.value(after).toDouble());
    }
    return QApplication::exec();
}
