// The plot defects an operator reported (docs/station.md, "Live plots"): legend clicks hide a
// trace, a telemetry gap breaks the line, numbers carry no floating-point noise, event labels do
// not print over each other, a plot's configuration survives a save and restore, and the
// presets keep one quantity per axis.
#include <gtest/gtest.h>

#include <QApplication>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QXYSeries>
#include <cmath>
#include <limits>

#include "tests/widgets/qt_test_app.hpp"
#include "widgets/plot/plot_config.hpp"
#include "widgets/plot/plot_panel.hpp"
#include "widgets/plot/plot_presets.hpp"
#include "widgets/plot/variable_plot.hpp"
#include "widgets/plot_model/decimate.hpp"
#include "widgets/plot_model/event_markers.hpp"
#include "widgets/plot_model/nice_ticks.hpp"
#include "widgets/plot_model/number_format.hpp"

namespace ns::widgets {
namespace {

class PlotReadability : public ::testing::Test {
protected:
    void SetUp() override { test::testApp(); }

    std::unique_ptr<PlotPanel> panelWith(TelemetryModel& model, const QList<TraceSpec>& traces) {
        auto panel = std::make_unique<PlotPanel>(&model);
        panel->setFrameRate(0);
        panel->setSimplifyTolerance(0.0);
        PlotPanelSpec spec;
        spec.traces = traces;
        panel->setSpec(spec);
        panel->resize(640, 400);
        panel->show();
        QApplication::processEvents();
        return panel;
    }
};

TraceSpec traceOf(int vehicle, const QString& variable) {
    TraceSpec t;
    t.vehicle = vehicle;
    t.variable = variable;
    return t;
}

int breaks(const QList<QPointF>& points) {
    int n = 0;
    for (const QPointF& p : points) {
        n += isBreakPoint(p) ? 1 : 0;
    }
    return n;
}

TEST_F(PlotReadability, ALegendClickHidesItsTraceAndItsRange) {
    TelemetryModel model;
    auto panel = panelWith(model, {traceOf(1, "a.small"), traceOf(1, "a.big")});
    for (int i = 0; i < 200; ++i) {
        model.push(1, "a.small", i * 0.01, std::sin(i * 0.1));
        model.push(1, "a.big", i * 0.01, 100.0 * std::sin(i * 0.1));
    }
    panel->renderFrame();
    ASSERT_GT(panel->range(PlotAxis::Left).second, 50.0);
    const QList<QLegendMarker*> markers = panel->chart()->legend()->markers();
    ASSERT_EQ(markers.size(), 2);
    Q_EMIT markers[1]->clicked();  // what a click on the entry does
    EXPECT_FALSE(panel->traceVisible(1, "a.big"));
    EXPECT_TRUE(panel->traceVisible(1, "a.small"));
    EXPECT_FALSE(panel->spec().traces[1].visible);  // saved with the configuration
    for (int f = 0; f < 40; ++f) {
        panel->renderFrame();
    }
    // The hidden trace is not drawn and no longer holds the axis open.
    EXPECT_LT(panel->range(PlotAxis::Left).second, 5.0);
    Q_EMIT markers[1]->clicked();
    EXPECT_TRUE(panel->traceVisible(1, "a.big"));
    panel->renderFrame();
    EXPECT_GT(panel->range(PlotAxis::Left).second, 50.0);
}

TEST_F(PlotReadability, AGapInTheSamplesBreaksTheLine) {
    TelemetryModel model;
    auto panel = panelWith(model, {traceOf(1, "v.x")});
    // 100 Hz for a second, two seconds of silence (a lost link), 100 Hz again.
    for (int i = 0; i < 100; ++i) {
        model.push(1, "v.x", i * 0.01, 1.0);
    }
    for (int i = 0; i < 100; ++i) {
        model.push(1, "v.x", 3.0 + i * 0.01, 2.0);
    }
    panel->renderFrame();
    const QList<QPointF> points = panel->series(1, "v.x")->points();
    ASSERT_EQ(breaks(points), 1);
    for (qsizetype i = 0; i < points.size(); ++i) {
        if (isBreakPoint(points[i])) {
            EXPECT_LT(points[i - 1].x(), points[i].x());
            EXPECT_GT(points[i + 1].x(), points[i].x());
            EXPECT_NEAR(points[i - 1].y(), 1.0, 1e-12);
            EXPECT_NEAR(points[i + 1].y(), 2.0, 1e-12);
        }
    }
}

TEST(PlotGaps, DecimationAndSimplificationKeepTheBreak) {
    TimeSeries s;
    for (int i = 0; i < 5000; ++i) {
        s.push(i * 0.001, 0.5);
    }
    for (int i = 0; i < 5000; ++i) {
        s.push(10.0 + i * 0.001, 0.5);
    }
    ASSERT_TRUE(gapThreshold_s(s));
    EXPECT_NEAR(*gapThreshold_s(s), kGapIntervals * 0.001, 1e-9);
    DecimateRequest req;
    req.t0_s = 0.0;
    req.t1_s = 15.0;
    req.columns = 300;  // decimated: far more samples than columns
    req.max_gap_s = gapThreshold_s(s);
    QList<QPointF> out;
    decimateMinMax(s, req, out);
    EXPECT_EQ(breaks(out), 1);
    // A constant line simplifies to its ends, but not across the gap.
    simplifyPolyline(out, 100.0, 100.0, 0.5);
    ASSERT_EQ(breaks(out), 1);
    EXPECT_EQ(out.size(), 5);  // two ends, the break, two ends
    // Without a threshold nothing breaks (the log viewer's old behaviour, kept on request).
    req.max_gap_s.reset();
    decimateMinMax(s, req, out);
    EXPECT_EQ(breaks(out), 0);
}

TEST(PlotNumbers, NoFloatingPointNoise) {
    EXPECT_EQ(formatPlotValue(-2.77556e-17, 2.0), "0");
    EXPECT_EQ(formatPlotValue(-4.06e-44, 0.0), "0");
    EXPECT_EQ(formatPlotValue(-0.0, 0.0), "0");
    EXPECT_EQ(formatFixed(-0.0004, 3), "0");
    EXPECT_EQ(formatFixed(-0.0005, 3), "-0.001");  // or "0"; never "-0.000"
    EXPECT_EQ(formatPlotValue(0.123456, 1.0), "0.123");
    EXPECT_EQ(formatPlotValue(-12.3456, 100.0), "-12.3");
    EXPECT_EQ(formatPlotValue(0.3337, 0.0), "0.3337");
    EXPECT_EQ(decimalsFor(0.01), 2);
    EXPECT_EQ(decimalsFor(0.02), 2);
    EXPECT_EQ(decimalsFor(5.0), 0);
    // Tick labels of ranges around zero: no "-0", no exponent.
    for (double lo : {-1.0, -0.3, -0.05, -2.77556e-17, -1e-3}) {
        const auto t = niceTicks(lo, -lo + 0.4, 5);
        ASSERT_TRUE(t);
        for (const QString& label : niceTickLabels(*t)) {
            EXPECT_FALSE(label == "-0" || (label.startsWith("-0.0") && label.toDouble() == 0.0))
                << label.toStdString();
            EXPECT_FALSE(label.contains('e')) << label.toStdString();
        }
    }
}

TEST_F(PlotReadability, EventLabelsInLanesDoNotOverlap) {
    QGraphicsScene scene;
    auto* root = new QGraphicsRectItem(0, 0, 600, 300);
    scene.addItem(root);
    EventMarkers markers(root, 10.0);
    const QRectF area(0, 0, 600, 300);
    // Twelve collisions 4 px apart: far closer than a label is wide.
    for (int i = 0; i < 12; ++i) {
        PlotEvent e;
        e.kind = EventKind::Collision;
        e.vehicle = i;
        e.vehicle_name = QStringLiteral("cf%1").arg(i + 1);
        markers.place(i, e, 100.0 + 4.0 * i, area);
    }
    markers.finish(12);
    const QList<QRectF> labels = markers.visibleLabelRects();
    ASSERT_EQ(labels.size(), EventMarkers::kLanes);  // the rest joined a cluster
    for (qsizetype i = 0; i < labels.size(); ++i) {
        for (qsizetype j = i + 1; j < labels.size(); ++j) {
            EXPECT_FALSE(labels[i].intersects(labels[j])) << i << " and " << j;
        }
    }
    // Far apart, every label is shown, all in the first lane.
    for (int i = 0; i < 4; ++i) {
        PlotEvent e;
        e.kind = EventKind::Landing;
        markers.place(i, e, 20.0 + 140.0 * i, area);
    }
    markers.finish(4);
    const QList<QRectF> spread = markers.visibleLabelRects();
    ASSERT_EQ(spread.size(), 4);
    for (const QRectF& r : spread) {
        EXPECT_DOUBLE_EQ(r.top(), spread.front().top());
    }
    // At the right edge a label goes left of its line instead of being cut off.
    PlotEvent note;
    note.kind = EventKind::Note;
    note.vehicle_name = QStringLiteral("cf1");
    markers.place(0, note, 598.0, area);
    markers.finish(1);
    ASSERT_EQ(markers.visibleLabelRects().size(), 1);
    EXPECT_LE(markers.visibleLabelRects().front().right(), 598.0);
}

TEST(PlotConfig, SpecRoundTripsThroughJson) {
    PlotPanelSpec spec = plotPreset(PlotPreset::Force, {2});
    spec.traces[1].visible = false;
    spec.window_s = 30.0;
    spec.log_rate_hz = 25.0;
    const auto back = plotPanelSpecFromJson(plotPanelSpecToJson(spec));
    ASSERT_TRUE(back);
    EXPECT_EQ(back->title, spec.title);
    EXPECT_EQ(back->left_title, spec.left_title);
    EXPECT_EQ(back->right_title, spec.right_title);
    EXPECT_DOUBLE_EQ(back->window_s, 30.0);
    EXPECT_DOUBLE_EQ(back->log_rate_hz, 25.0);
    ASSERT_EQ(back->traces.size(), spec.traces.size());
    for (qsizetype i = 0; i < spec.traces.size(); ++i) {
        const TraceSpec& a = spec.traces[i];
        const TraceSpec& b = back->traces[i];
        EXPECT_EQ(a.vehicle, b.vehicle);
        EXPECT_EQ(a.variable, b.variable);
        EXPECT_EQ(a.label, b.label);
        EXPECT_EQ(a.color.rgb(), b.color.rgb());
        EXPECT_EQ(a.axis, b.axis);
        EXPECT_DOUBLE_EQ(a.scale, b.scale);
        EXPECT_EQ(a.unit, b.unit);
        EXPECT_EQ(a.visible, b.visible);
    }
    const PlotPanelSpec track = plotPreset(PlotPreset::Track, {1});
    const auto track_back = plotPanelSpecFromJson(plotPanelSpecToJson(track));
    ASSERT_TRUE(track_back);
    EXPECT_EQ(track_back->kind, PlotPanelSpec::Kind::XY);
    EXPECT_EQ(track_back->xy_traces.size(), track.xy_traces.size());
    EXPECT_FALSE(plotPanelSpecFromJson(QJsonObject{{"version", 99}}));
}

TEST(PlotPresets, OneQuantityPerAxisAndShortLegends) {
    const PlotPanelSpec attitude = plotPreset(PlotPreset::Attitude, {1});
    for (const auto& t : attitude.traces) {
        EXPECT_EQ(t.axis, PlotAxis::Left) << t.variable.toStdString();
        EXPECT_EQ(t.unit, "deg");
        EXPECT_FALSE(t.label.startsWith("cf")) << t.label.toStdString();  // one vehicle
    }
    const PlotPanelSpec force = plotPreset(PlotPreset::Force, {1, 2});
    for (const auto& t : force.traces) {
        // The hover thrust alone on the right axis.
        EXPECT_EQ(t.axis == PlotAxis::Right, t.variable == "forceCtl.fiZ")
            << t.variable.toStdString();
        EXPECT_TRUE(t.label.startsWith("cf")) << t.label.toStdString();  // two vehicles
    }
    const auto units = [](const QString& v) {
        return v.startsWith("gyro")    ? QStringLiteral("deg/s")
               : v.startsWith("motor") ? QStringLiteral("N")
                                       : QStringLiteral("m");
    };
    const auto plots =
        variablePlots({"gyro.x", "motor.f1", "gyro.y", "pose.x"}, {1}, units, {}, 50);
    ASSERT_EQ(plots.size(), 2);  // deg/s | N, then m
    for (const auto& t : plots[0].traces) {
        EXPECT_EQ(t.axis == PlotAxis::Left, t.variable.startsWith("gyro"));
    }
    EXPECT_EQ(plots[1].traces.size(), 1);
    EXPECT_DOUBLE_EQ(plots[0].log_rate_hz, 50.0);
}

}  // namespace
}  // namespace ns::widgets
