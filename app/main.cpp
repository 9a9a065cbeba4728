// nanoswarm: the operator console. With no roster it starts the built-in simulated swarm (4
// vehicles on the emulated radio), so a new user can fly at once.
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "app/station/roster.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/sim_backend.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("nanoswarm"));
    QApplication::setApplicationDisplayName(QStringLiteral("nanoswarm"));
    QApplication::setDesktopFileName(QStringLiteral("nanoswarm"));

    QCommandLineParser cli;
    cli.setApplicationDescription(QStringLiteral("Crazyflie swarm ground station"));
    cli.addHelpOption();
    QCommandLineOption roster(QStringLiteral("roster"),
                              QStringLiteral("Swarm file (Crazyswarm crazyflies.yaml)."),
                              QStringLiteral("FILE"));
    QCommandLineOption sim(QStringLiteral("sim"),
                           QStringLiteral("Run N simulated vehicles (default 4)."),
                           QStringLiteral("N"));
    QCommandLineOption shot(QStringLiteral("screenshot"),
                            QStringLiteral("Take off all, wait, save a PNG of the window, quit."),
                            QStringLiteral("FILE"));
    shot.setFlags(QCommandLineOption::HiddenFromHelp);
    QCommandLineOption after(QStringLiteral("after-s"),
                             QStringLiteral("Seconds to wait for --screenshot (default 8)."),
                             QStringLiteral("S"), QStringLiteral("8"));
    after.setFlags(QCommandLineOption::HiddenFromHelp);
    cli.addOptions({roster, sim, shot, after});
    cli.process(app);

    nsui::SimBackendConfig config;
    QString problem;
    if (cli.isSet(sim)) {
        bool ok = false;
        config.vehicles = cli.value(sim).toInt(&ok);
        if (!ok || config.vehicles < 1 || config.vehicles > 32) {
            std::fprintf(stderr, "nanoswarm: --sim wants 1..32 vehicles, got '%s'\n",
                         qPrintable(cli.value(sim)));
            return 2;
        }
    } else if (cli.isSet(roster)) {
        try {
            const auto r = station::loadRoster(cli.value(roster).toStdString());
            config.names.clear();
            for (const auto* v : r.enabled()) {
                config.names.push_back(v->name);
            }
            config.vehicles = std::max<int>(1, static_cast<int>(config.names.size()));
            // The radio engine for real vehicles (app/station's Station) is not wired in yet:
            // fly the roster's vehicles in the simulator meanwhile, and say so.
            problem = QStringLiteral(
                          "The real-swarm radio engine is not available in this build; "
                          "simulating the roster's %1 vehicles.")
                          .arg(config.vehicles);
        } catch (const station::RosterError& e) {
            problem = QStringLiteral(
                          "Could not load the swarm file (line %1, field '%2'):\n%3\n\n"
                          "Running the built-in simulated swarm instead.")
                          .arg(e.line())
                          .arg(QString::fromStdString(e.field()), QString::fromUtf8(e.what()));
        } catch (const std::exception& e) {
            problem = QStringLiteral(
                          "Could not load the swarm file: %1\n\nRunning the built-in "
                          "simulated swarm instead.")
                          .arg(QString::fromUtf8(e.what()));
        }
    }

    std::shared_ptr<nsui::SwarmBackend> backend;
    try {
        backend = std::make_shared<nsui::SimBackend>(config);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nanoswarm: cannot start the simulated swarm: %s\n", e.what());
        return 1;
    }
    nsui::MainWindow window(backend);
    window.show();

    if (!problem.isEmpty()) {
        std::fprintf(stderr, "nanoswarm: %s\n", qPrintable(problem));
        if (!cli.isSet(shot)) {
            auto* box = new QMessageBox(QMessageBox::Warning, QStringLiteral("nanoswarm"), problem,
                                        QMessageBox::Ok, &window);
            box->setAttribute(Qt::WA_DeleteOnClose);
            box->open();  // not modal to the app: the console keeps running
        }
    }

    if (cli.isSet(shot)) {
        const QString file = cli.value(shot);
        const int wait_ms = static_cast<int>(cli.value(after).toDouble() * 1000.0);
        // Let the links come up and the poses arrive before taking off.
        QTimer::singleShot(1500, &window, [&window] { window.takeoffTargets(); });
        QTimer::singleShot(1500 + wait_ms, &window, [&window, file] {
            window.refresh();
            const bool ok = window.grab().save(file);
            std::fprintf(stderr, "nanoswarm: screenshot %s %s\n", qPrintable(file),
                         ok ? "saved" : "FAILED");
            QApplication::exit(ok ? 0 : 1);
        });
    }
    return QApplication::exec();
}
