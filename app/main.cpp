// nanoswarm: the operator console. With no roster it starts the built-in simulated swarm (4
// vehicles on the emulated radio), so a new user can fly at once; --roster FILE opens the real
// swarm. A problem opening it is shown in the window, which keeps running. The command line is
// checked before any window exists (app/ui/console_cli.hpp): --help, --version and a refused
// command line are answered on the terminal, with no display needed.
#include <QApplication>
#include <QSettings>
#include <cstdio>
#include <memory>

#include "app/ui/console_cli.hpp"
#include "app/ui/console_session.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/plot_docks.hpp"
#include "app/ui/screenshot_run.hpp"
#include "app/ui/translator.hpp"
#include "app/ui/viewer_cli.hpp"
#include "app/ui/window_layout.hpp"

int main(int argc, char** argv) {
    if (const auto rc = ns::ui::answerWithoutWindow(argc, argv)) {
        return *rc;
    }
    ns::ui::prepareViewerCli(argc, argv);  // --render: offscreen, no display needed
    QApplication app(argc, argv);
    ns::ui::setApplicationNames();
    QApplication::setApplicationDisplayName(QStringLiteral("nanoswarm"));
    QApplication::setDesktopFileName(QStringLiteral("nanoswarm"));
    // Before any translated text: --lang, NANOSWARM_LANG or View → Language (translator.hpp).
    ns::ui::setUpLanguage(QApplication::arguments());

    ns::ui::ConsoleCommandLine cli;
    const auto outcome = cli.parse(QApplication::arguments());  // Qt's own options taken out
    if (outcome == ns::ui::ConsoleCommandLine::Outcome::Error) {
        std::fprintf(stderr, "nanoswarm: %s (see nanoswarm --help)\n", qPrintable(cli.error()));
        return ns::ui::kUsageExitCode;
    }
    // `nanoswarm LOGFILE` (only the log viewer) and `--render`: no live swarm.
    if (outcome == ns::ui::ConsoleCommandLine::Outcome::Viewer) {
        if (const auto rc = ns::ui::runViewerCli(cli.parser())) {
            return *rc;
        }
    }

    std::unique_ptr<ns::ui::ConsoleSession> session;
    try {
        session = std::make_unique<ns::ui::ConsoleSession>(cli.session());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nanoswarm: cannot start the station: %s\n", e.what());
        return 1;
    }
    if (!session->problem().empty()) {
        std::fprintf(stderr, "nanoswarm: %s\n", session->problem().c_str());
    }
    ns::ui::MainWindow window(std::move(session));
    QSettings settings;  // the operator's dock layout from the last run (app/ui/window_layout.hpp)
    const auto shot = cli.screenshot();
    if (!shot) {  // a screenshot shows the default layout, whatever this machine's user arranged
        // The plot docks first: the window layout puts them back by their names.
        window.plotDocks()->restore(settings);
        ns::ui::restoreWindowLayout(window, settings);
        QObject::connect(&app, &QApplication::aboutToQuit, [&] {
            window.plotDocks()->save(settings);
            ns::ui::saveWindowLayout(window, settings);
        });
    }
    window.show();
    if (shot) {
        ns::ui::scheduleScreenshot(window, *shot, cli.screenshotAfter_s(), cli.screenshotPlot());
    }
    return QApplication::exec();
}
