// The live plots get the station's full telemetry: with the simulated swarm flying, every trace
// of every paper-figure preset (attitude with τ and d̂, position, force with f̂_e, x–y track)
// receives samples at the telemetry rate, the docks opened from the Plots menu draw them, and a
// landing shows up as an event marker.
#include <gtest/gtest.h>

#include <QAction>
#include <QMenuBar>
#include <QXYSeries>
#include <cstdio>

#include "console_fixture.hpp"
#include "widgets/plot/plot_dock.hpp"
#include "widgets/plot/plot_presets.hpp"

namespace {

using console::Console;
using console::waitFor;
using ns::widgets::PlotPreset;

// Samples of (vehicle, variable) in the last `span_s` seconds of the ring.
std::size_t recent(const ns::widgets::TelemetryModel& m, int vehicle, const QString& variable,
                   double span_s) {
    const auto* ring = m.ring(vehicle, variable);
    if (ring == nullptr || ring->empty()) {
        return 0;
    }
    const double newest = ring->newest().time_s;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ring->size(); ++i) {
        n += ring->at(i).time_s >= newest - span_s ? 1 : 0;
    }
    return n;
}

TEST(ConsolePlots, EveryPresetTraceGetsSamplesWhileTheSwarmFlies) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.8f)) << c.describe();
    console::waitFor([] { return false; }, 1500);
    auto& model = *c.window->telemetry();
    model.drain();
    // 20 ms telemetry period: ~50 samples a second; allow for radio losses.
    const std::size_t want = 30;
    for (const auto preset : ns::widgets::kAllPlotPresets) {
        const auto spec = ns::widgets::plotPreset(preset, {1, 2});
        int traces = 0;
        for (const auto& t : spec.traces) {
            const std::size_t n = recent(model, t.vehicle, t.variable, 1.0);
            EXPECT_GE(n, want) << ns::widgets::plotPresetName(preset) << ": cf" << t.vehicle << " "
                               << t.variable.toStdString();
            ++traces;
        }
        for (const auto& t : spec.xy_traces) {
            EXPECT_GE(recent(model, t.vehicle, t.x_variable, 1.0), want)
                << t.x_variable.toStdString();
            EXPECT_GE(recent(model, t.vehicle, t.y_variable, 1.0), want)
                << t.y_variable.toStdString();
            ++traces;
        }
        std::printf("preset '%s': %d traces with samples\n", ns::widgets::plotPresetName(preset),
                    traces);
        EXPECT_GT(traces, 0);
    }
    // Values that mean something: hovering near 1 m, desired and actual close.
    const auto* z = model.ring(1, QStringLiteral("stateEstimate.z"));
    const auto* zd = model.ring(1, QStringLiteral("ctrltarget.z"));
    ASSERT_TRUE(z && zd);
    EXPECT_NEAR(z->newest().value, 1.0, 0.1);
    EXPECT_NEAR(zd->newest().value, 1.0, 0.1);
    // Hover thrust: f_i,z carries the weight (0.034 kg · 9.81 m/s²).
    const auto* fz = model.ring(1, QStringLiteral("forceCtl.fiZ"));
    ASSERT_TRUE(fz);
    EXPECT_NEAR(fz->newest().value, 0.034 * 9.81, 0.1);

    // The Plots menu opens a dock per preset, and each one draws.
    QMenu* plots = nullptr;
    for (QAction* a : c.window->menuBar()->actions()) {
        if (a->menu() && a->text().contains(QStringLiteral("Plots"))) {
            plots = a->menu();
        }
    }
    ASSERT_NE(plots, nullptr);
    // The console opens with the first vehicle's attitude traces; the menu adds one per preset.
    const auto opened = c.window->findChildren<ns::widgets::PlotDock*>().size();
    EXPECT_EQ(opened, 1);
    for (QAction* a : plots->actions()) {
        // The presets; "Log variables…" opens the editor (tests/app/console_log_variables_test).
        if (!a->isSeparator() && a->objectName() != QLatin1String("logVariables")) {
            a->trigger();
        }
    }
    const auto docks = c.window->findChildren<ns::widgets::PlotDock*>();
    ASSERT_EQ(static_cast<std::size_t>(docks.size() - opened),
              std::size(ns::widgets::kAllPlotPresets));
    ASSERT_TRUE(waitFor(
        [&] {
            for (auto* d : docks) {
                if (d->panel()->frameCount() < 5) {
                    return false;
                }
            }
            return true;
        },
        3000));
    for (auto* d : docks) {
        const auto& spec = d->panel()->spec();
        const QString var = spec.traces.isEmpty() ? spec.xy_traces.front().x_variable
                                                  : spec.traces.front().variable;
        const int vehicle =
            spec.traces.isEmpty() ? spec.xy_traces.front().vehicle : spec.traces.front().vehicle;
        auto* series = d->panel()->series(vehicle, var);
        ASSERT_NE(series, nullptr) << spec.title.toStdString();
        // Min/max decimation and line simplification leave few points of a steady hover; a
        // drawn line has at least two.
        EXPECT_GE(series->count(), 2) << spec.title.toStdString();
    }

    // A landing becomes an event marker for each vehicle (the firmware's event.landing counter).
    c.window->landTargets();
    EXPECT_TRUE(waitFor(
        [&] {
            model.drain();
            int landings = 0;
            for (const auto& e : model.events()) {
                landings += e.kind == ns::widgets::EventKind::Landing ? 1 : 0;
            }
            return landings >= 2;
        },
        15000))
        << c.describe();
}

}  // namespace
