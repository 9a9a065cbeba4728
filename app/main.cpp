// nanoswarm: the operator console. With no roster it starts the built-in simulated swarm (4
// vehicles on the emulated radio), so a new user can fly at once; --roster FILE opens the real
// swarm. A problem opening it is shown in the window, which keeps running. The command line is
// checked before any window exists (app/ui/console_cli.hpp): --help, --version and a refused
// command line are answered on the terminal, with no display needed.
#include <QApplication>
#include <cstdio>
#include <memory>

#include "app/ui/console_cli.hpp"
#include "app/ui/console_session.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/screenshot_run.hpp"
#include "app/ui/translator.hpp"
#include "app/ui/viewer_cli.hpp"

int main(int argc, char** argv) {
    if (const auto rc = nsui::answerWithoutWindow(argc, argv)) {
        return *rc;
    }
    nsui::prepareViewerCli(argc, argv);  // --render: offscreen, no display needed
    QApplication app(argc, argv);
    nsui::setApplicationNames();
    QApplication::setApplicationDisplayName(QStringLiteral("nanoswarm"));
    QApplication::setDesktopFileName(QStringLiteral("nanoswarm"));
    // Before any translated text: --lang, NANOSWARM_LANG or View → Language (translator.hpp).
    nsui::setUpLanguage(QApplication::arguments());

    nsui::ConsoleCommandLine cli;
    const auto outcome = cli.parse(QApplication::arguments());  // Qt's own options taken out
    if (outcome == nsui::ConsoleCommandLine::Outcome::Error) {
        std::fprintf(stderr, "nanoswarm: %s (see nanoswarm --help)\n", qPrintable(cli.error()));
        return nsui::kUsageExitCode;
    }
    // `nanoswarm LOGFILE` (only the log viewer) and `--render`: no live swarm.
    if (outcome == nsui::ConsoleCommandLine::Outcome::Viewer) {
        if (const auto rc = nsui::runViewerCli(cli.parser())) {
            return *rc;
        }
    }

    std::unique_ptr<nsui::ConsoleSession> session;
    try {
        session = std::make_unique<nsui::ConsoleSession>(cli.session());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nanoswarm: cannot start the station: %s\n", e.what());
        return 1;
    }
    if (!session->problem().empty()) {
        std::fprintf(stderr, "nanoswarm: %s\n", session->problem().c_str());
    }
    nsui::MainWindow window(std::move(session));
    window.show();
    if (const auto shot = cli.screenshot()) {
        nsui::scheduleScreenshot(window, *shot, cli.screenshotAfter_s());
    }
    return QApplication::exec();
}
