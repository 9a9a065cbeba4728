// Plots of anything (docs/station.md, "Live plots"): the log-configuration editor lists the
// vehicle's real log TOC and packs a choice into log blocks; chosen variables are logged by the
// simulated vehicle through the station's extra-telemetry blocks and drawn by a live plot; a
// closed plot gives its block back; the plot docks survive a save and restore; new docks are
// tabbed, not squeezed side by side.
#include <gtest/gtest.h>

#include <QSettings>
#include <QTemporaryDir>
#include <QXYSeries>

#include "app/ui/log_config_dialog.hpp"
#include "app/ui/plot_docks.hpp"
#include "console_fixture.hpp"
#include "widgets/plot/plot_dock.hpp"

namespace {

using console::Console;
using console::waitFor;

const QStringList kChosen = {QStringLiteral("gyro.x"), QStringLiteral("gyro.y"),
                             QStringLiteral("motor.f1")};

std::size_t samples(const ns::widgets::TelemetryModel& m, int vehicle, const QString& variable) {
    const auto* ring = m.ring(vehicle, variable);
    return ring == nullptr ? 0 : ring->size();
}

TEST(ConsoleLogVariables, TheEditorListsTheTocAndShowsTheBlockSplit) {
    Console c(1);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    const QList<ns::ui::LogTocItem> toc = c.window->plotDocks()->logToc("cf1");
    ASSERT_GT(toc.size(), 50);  // the firmware's whole log table (core/catalog/log_vars.tsv)
    ns::ui::LogConfigDialog dialog(toc, {{1, QStringLiteral("cf1")}}, {1});
    EXPECT_EQ(dialog.visibleVariableCount(), toc.size());
    dialog.setFilter(QStringLiteral("gyro"));
    EXPECT_EQ(dialog.visibleVariableCount(), 3);
    dialog.setFilter(QString());
    dialog.setChosen(kChosen);
    const auto choice = dialog.choice();
    EXPECT_EQ(choice.variables.size(), 3);
    EXPECT_EQ(choice.vehicles, QList<int>{1});
    EXPECT_TRUE(dialog.blocksText().startsWith(QStringLiteral("Log blocks per vehicle: 1 ")))
        << dialog.blocksText().toStdString();
    // 8 floats do not fit one 26-byte block: the station splits them as the radio does.
    QStringList many;
    for (const char* v :
         {"acc.x", "acc.y", "acc.z", "gyro.x", "gyro.y", "gyro.z", "motor.f1", "motor.f2"}) {
        many << QString::fromLatin1(v);
    }
    EXPECT_EQ(ns::ui::logBlocksFor(toc, many), 2);
}

TEST(ConsoleLogVariables, ChosenVariablesAreLoggedAndPlotted) {
    Console c(1);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    auto& model = *c.window->telemetry();
    model.drain();
    EXPECT_EQ(samples(model, 1, QStringLiteral("motor.f1")), 0u);  // not in the presets' blocks
    ns::ui::PlotDocks& docks = *c.window->plotDocks();
    auto* dock = docks.openVariables(kChosen, {1}, 50.0);
    ASSERT_NE(dock, nullptr);
    EXPECT_EQ(docks.wantedVariables().at("cf1").size(), 3u);
    c.window->takeoffTargets();
    ASSERT_TRUE(waitFor(
        [&] {
            model.drain();
            return samples(model, 1, QStringLiteral("motor.f1")) > 50 &&
                   samples(model, 1, QStringLiteral("gyro.x")) > 50;
        },
        15000))
        << c.describe();
    EXPECT_EQ(docks.requestedVariables().at("cf1").size(), 3u);
    // The dock draws them: gyro (deg/s) on the left axis, the motor force (N) on the right.
    ASSERT_TRUE(waitFor(
        [&] {
            auto* s = dock->panel()->series(1, QStringLiteral("motor.f1"));
            return s != nullptr && s->count() > 10;
        },
        5000));
    EXPECT_TRUE(dock->panel()->axisTitle(ns::widgets::PlotAxis::Left).contains("deg/s"));
    EXPECT_TRUE(dock->panel()->axisTitle(ns::widgets::PlotAxis::Right).contains("[N]"));
    // Closing the plot gives the log block back.
    dock->close();
    ASSERT_TRUE(waitFor([&] { return docks.requestedVariables().empty(); }, 5000));
}

TEST(ConsoleLogVariables, PlotDocksSurviveSaveAndRestoreAndOpenTabbed) {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("plots.ini")), QSettings::IniFormat);
    QStringList titles;
    {
        Console c(2);
        ns::ui::PlotDocks& docks = *c.window->plotDocks();
        docks.openPreset(ns::widgets::PlotPreset::Force, {1, 2});
        docks.openVariables(kChosen, {2}, 25.0);
        const auto open = docks.docks();
        ASSERT_EQ(open.size(), 3);  // the default attitude plot and the two new ones
        // Tabbed together: each one has the full width of the row.
        EXPECT_EQ(c.window->tabifiedDockWidgets(open.front()).size(), 2);
        open[1]->panel()->setTraceVisible(1, QStringLiteral("forceObs.x"), false);
        for (auto* d : open) {
            titles << d->panel()->spec().title;
        }
        docks.save(settings);
    }
    Console c(2);
    ns::ui::PlotDocks& docks = *c.window->plotDocks();
    ASSERT_TRUE(docks.restore(settings));
    const auto open = docks.docks();
    ASSERT_EQ(open.size(), 3);
    QStringList restored;
    for (auto* d : open) {
        restored << d->panel()->spec().title;
    }
    EXPECT_EQ(restored, titles);
    EXPECT_FALSE(open[1]->panel()->traceVisible(1, QStringLiteral("forceObs.x")));
    EXPECT_DOUBLE_EQ(open[2]->panel()->spec().log_rate_hz, 25.0);
    EXPECT_EQ(docks.wantedVariables().at("cf2").size(), 3u);
}

}  // namespace
