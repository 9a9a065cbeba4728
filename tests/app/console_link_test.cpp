// The console stays responsive when the radio dies: with the window up and the simulated swarm
// flying, the emulated Crazyradio is unplugged; the GUI's event loop keeps servicing a 10 ms
// timer (largest gap measured over 2 s) and the swarm table says the links are lost.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <cstdio>

#include "console_fixture.hpp"
#include "radio/emulated_dongle.hpp"
#include "widgets/swarm_table/swarm_table_model.hpp"

namespace {

using console::Console;
using console::waitFor;

QString adviceOf(ns::ui::MainWindow& w, int row) {
    auto* m = w.swarmTable()->swarmModel();
    return m->data(m->index(row, ns::widgets::SwarmTableModel::AdviceColumn)).toString();
}

TEST(ConsoleLink, UnpluggedDongleKeepsTheWindowResponsiveAndTheTableSaysLinkLost) {
    Console c(4);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();

    QElapsedTimer clock;
    qint64 last_ms = -1, worst_ms = 0;
    int beats = 0;
    QTimer beat;
    beat.setTimerType(Qt::PreciseTimer);
    beat.setInterval(10);
    QObject::connect(&beat, &QTimer::timeout, [&] {
        const qint64 now = clock.elapsed();
        if (last_ms >= 0) {
            worst_ms = std::max(worst_ms, now - last_ms);
        }
        last_ms = now;
        ++beats;
    });
    clock.start();
    beat.start();
    c.session().emulatedDongle()->setUnplugged(true);
    waitFor([] { return false; }, 2000);
    beat.stop();
    std::printf("dongle unplugged in flight: %d timer beats in 2 s, largest gap %lld ms\n", beats,
                static_cast<long long>(worst_ms));
    RecordProperty("max_gap_ms", static_cast<int>(worst_ms));
    // A GUI thread that waited on the radio would stall until each link is declared lost (100
    // un-acked transfers with their retries, per vehicle) and then on every reconnect attempt;
    // the bound leaves room for a loaded CI machine running two tests at once.
    EXPECT_LT(worst_ms, 250);
    EXPECT_GT(beats, 100);  // a 10 ms timer, mostly on time

    // Every row ends up saying the link is lost and what the vehicle does about it.
    const int rows = c.window->swarmTable()->swarmModel()->rowCount();
    ASSERT_EQ(rows, 4);
    EXPECT_TRUE(waitFor(
        [&] {
            for (int r = 0; r < rows; ++r) {
                if (!adviceOf(*c.window, r).contains(QStringLiteral("link lost"))) {
                    return false;
                }
            }
            return true;
        },
        6000))
        << adviceOf(*c.window, 0).toStdString() << c.describe();
    EXPECT_TRUE(c.window->bannerText().contains(QStringLiteral("link lost")))
        << c.window->bannerText().toStdString();
    // The engine knows too: the vehicles are left to their watchdogs.
    for (const auto& s : c.status()) {
        EXPECT_EQ(s.mode, ns::station::PilotMode::LinkLost) << s.name;
    }
}

}  // namespace
