#include "app/ui/screenshot_run.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "app/ui/main_window.hpp"
#include "app/ui/quit_guard.hpp"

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

void scheduleScreenshot(MainWindow& window, const QString& file, double after_s) {
    // Nobody is there to answer "vehicles are airborne": a close must not wait for an answer.
    window.quitGuard()->setEnabled(false);
    auto* wait = new QTimer(&window);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    wait->setInterval(100);
    QObject::connect(wait, &QTimer::timeout, &window, [&window, wait, clock, file, after_s] {
        // Take off once ready, or give up waiting after 30 s and show what there is.
        if (!readyToFly(window.station().status()) && clock->elapsed() < 30000) {
            return;
        }
        wait->stop();
        wait->deleteLater();
        window.takeoffTargets();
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
