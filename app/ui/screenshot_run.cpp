#include "app/ui/screenshot_run.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "app/ui/main_window.hpp"
#include "app/ui/plot_docks.hpp"
#include "app/ui/quit_guard.hpp"
#include "app/ui/status_view.hpp"
#include "widgets/log_viewer/log_presets.hpp"

namespace ns::ui {

namespace {
bool readyToFly(const std::vector<ns::station::VehicleStatus>& status) {
    for (const auto& s : status) {
        if (s.enabled && (!s.connect.ready() || !s.has_pose || s.mocap_lost)) {
            return false;
        }
    }
    return !status.empty();
}
}  // namespace

bool openScreenshotPlot(MainWindow& window, const QString& plot) {
    constexpr double kRate_hz = 50.0;
    const QList<int> first{vehicleId(0)};
    PlotDocks& docks = *window.plotDocks();
    if (const auto preset = ns::widgets::plotPresetFromKey(plot)) {
        docks.closeAll();
        return docks.openPreset(*preset, first) != nullptr;
    }
    const QStringList variables = plot.split(QLatin1Char(','), Qt::SkipEmptyParts);
    for (const QString& v : variables) {
        if (!v.contains(QLatin1Char('.'))) {
            return false;
        }
    }
    if (variables.isEmpty()) {
        return false;
    }
    docks.closeAll();
    return docks.openVariables(variables, first, kRate_hz) != nullptr;
}

void scheduleScreenshot(MainWindow& window, const QString& file, double after_s,
                        const QString& plot) {
    if (!plot.isEmpty() && !openScreenshotPlot(window, plot)) {
        std::fprintf(stderr, "nanoswarm: --screenshot-plot %s names no preset or variables\n",
                     qPrintable(plot));
        QTimer::singleShot(0, &window, [] { QApplication::exit(1); });
        return;
    }
    // Nobody is there to answer "vehicles are airborne": a close must not wait for an answer.
    window.quitGuard()->setEnabled(false);
    auto* wait = new QTimer(&window);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    wait->setInterval(100);
    QObject::connect(wait, &QTimer::timeout, &window, [&window, wait, clock, file, after_s, plot] {
        // Take off once ready, or give up waiting after 30 s and show what there is.
        if (!readyToFly(window.station().status()) && clock->elapsed() < 30000) {
            return;
        }
        wait->stop();
        wait->deleteLater();
        window.takeoffTargets();
        if (!plot.isEmpty()) {
            // Hovering traces are flat lines: a move to the circle gives the plots something to
            // show (a tilt, a thrust step, the position error).
            QTimer::singleShot(static_cast<int>(after_s * 500.0), &window,
                               [&window] { window.formationCircle(); });
        }
        QTimer::singleShot(static_cast<int>(after_s * 1000.0), &window, [&window, file] {
            window.refresh();
            const bool ok = window.grab().save(file);
            std::fprintf(stderr, "nanoswarm: screenshot %s %s\n", qPrintable(file),
                         ok ? "saved" : "FAILED");
            QApplication::exit(ok ? 0 : 1);
        });
    });
    wait->start();
}

}  // namespace ns::ui
