#include <gtest/gtest.h>

#include <QApplication>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QValueAxis>
#include <QtCharts/QXYSeries>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "firmware/telemetry.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/plot/plot_dock.hpp"
#include "widgets/plot/plot_panel.hpp"
#include "widgets/plot/plot_presets.hpp"

namespace ns::widgets {
namespace {

const QColor kRed(255, 0, 0);

UnitLookup firmwareUnits() {
    return [](const QString& name) {
        const fw::LogVarDescriptor* d = fw::findLogVar(name.toLatin1().constData());
        return d ? QString::fromLatin1(d->unit) : QString();
    };
}

void feedSine(TelemetryModel& m, int vehicle, const QString& var, double t0, double t1,
              double amplitude = 1.0, double rate_hz = 100.0) {
    for (double t = t0; t < t1; t += 1.0 / rate_hz) {
        m.push(vehicle, var, t, amplitude * std::sin(3.0 * t));
    }
}

class PlotPanelTest : public ::testing::Test {
protected:
    void SetUp() override { test::testApp(); }

    // A panel with one red trace, shown and laid out.
    std::unique_ptr<PlotPanel> redPanel(TelemetryModel& model, int vehicle = 1,
                                        const QString& var = "stateEstimate.z",
                                        double simplify_px = 0.0) {
        auto panel = std::make_unique<PlotPanel>(&model, firmwareUnits());
        panel->setFrameRate(0);  // frames driven by the test
        panel->setSimplifyTolerance(simplify_px);
        PlotPanelSpec spec;
        spec.title = "test";
        spec.left_title = "height";
        TraceSpec t;
        t.vehicle = vehicle;
        t.variable = var;
        t.color = kRed;
        spec.traces << t;
        panel->setSpec(spec);
        panel->resize(640, 400);
        panel->show();
        QApplication::processEvents();
        return panel;
    }

    // What the chart draws inside its plot area (no legend, no axis labels).
    static QImage plotImage(PlotPanel& p) {
        const QImage view = p.chartView()->viewport()->grab().toImage();
        const QRectF area = p.chart()->plotArea();
        const QPoint tl = p.chartView()->mapFromScene(area.topLeft());
        const QPoint br = p.chartView()->mapFromScene(area.bottomRight());
        return view.copy(QRect(tl, br).adjusted(2, 2, -2, -2));
    }

    static void settle(PlotPanel& p) {
        p.renderFrame();
        QApplication::processEvents();
    }
};

TEST_F(PlotPanelTest, PanelWithDataRendersTheTrace) {
    TelemetryModel model;
    auto empty = redPanel(model);
    settle(*empty);
    const QImage blank = plotImage(*empty);

    feedSine(model, 1, "stateEstimate.z", 0.0, 8.0);
    auto panel = redPanel(model);
    settle(*panel);
    settle(*panel);
    const QImage img = plotImage(*panel);
    ASSERT_FALSE(img.isNull());
    const double sd_blank = test::greyStdDev(blank);
    const double sd = test::greyStdDev(img);
    EXPECT_LT(sd_blank, 0.05) << "an empty plot area is (nearly) uniform";
    EXPECT_GT(sd, 0.04);
    if (std::getenv("NS_SAVE_GRABS")) {
        panel->grab().save("/tmp/plots_panel.png");
        img.save("/tmp/plots_area.png");
        blank.save("/tmp/plots_blank.png");
    }
    std::printf("plot area grey std-dev: %.4f with data, %.4f empty\n", sd, sd_blank);
    EXPECT_GT(sd, 2.0 * sd_blank);
    EXPECT_EQ(test::countColor(blank, kRed), 0);
    EXPECT_GT(test::countColor(img, kRed), 400) << "an 8 s sine across ~450 of 550 px";
    EXPECT_GT(test::greyStdDev(panel->grab().toImage()), 0.05);
    EXPECT_GT(panel->series(1, "stateEstimate.z")->count(), 100);
    EXPECT_EQ(panel->axisTitle(PlotAxis::Left), "height [m]");
}

// Red pixels of one image with no red pixel within one pixel of them in the other: what moved
// further than the aliased rasteriser's own rounding.
int redMovedFurtherThanOnePixel(const QImage& a, const QImage& b) {
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    const auto red = [](const QImage& img, int c, int r) {
        if (c < 0 || r < 0 || c >= img.width() || r >= img.height()) {
            return false;
        }
        const QRgb p = img.pixel(c, r);
        return qRed(p) > 200 && qGreen(p) < 80 && qBlue(p) < 80;
    };
    const auto nearRed = [&](const QImage& img, int c, int r) {
        for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
                if (red(img, c + dc, r + dr)) {
                    return true;
                }
            }
        }
        return false;
    };
    int n = 0;
    for (int r = 0; r < std::min(x.height(), y.height()); ++r) {
        for (int c = 0; c < std::min(x.width(), y.width()); ++c) {
            n += (red(x, c, r) && !nearRed(y, c, r)) + (red(y, c, r) && !nearRed(x, c, r));
        }
    }
    return n;
}

TEST_F(PlotPanelTest, SimplifiedTraceLooksTheSameWithFewerPoints) {
    TelemetryModel model;
    // A flight-like trace: slow steps and a little sensor noise.
    for (int i = 0; i < 1000; ++i) {
        const double t = i * 0.01;
        const double step = std::tanh(4.0 * std::sin(0.8 * t));
        model.push(1, "stateEstimate.z", t, step + 0.002 * std::sin(91.0 * t));
    }
    auto exact = redPanel(model, 1, "stateEstimate.z", 0.0);
    auto simple = redPanel(model, 1, "stateEstimate.z", 0.5);
    settle(*exact);
    settle(*simple);
    settle(*exact);
    settle(*simple);
    const int n_exact = exact->series(1, "stateEstimate.z")->count();
    const int n_simple = simple->series(1, "stateEstimate.z")->count();
    EXPECT_EQ(n_exact, 1000);
    EXPECT_LT(n_simple, n_exact / 3);
    const QImage a = plotImage(*exact);
    const QImage b = plotImage(*simple);
    const int trace = test::countColor(a, kRed);
    ASSERT_GT(trace, 500);
    EXPECT_LE(redMovedFurtherThanOnePixel(a, b), trace / 100);
}

TEST_F(PlotPanelTest, PauseFreezesTheSeriesAndResumeCatchesUp) {
    TelemetryModel model;
    auto panel = redPanel(model);
    feedSine(model, 1, "stateEstimate.z", 0.0, 3.0);
    settle(*panel);
    QXYSeries* s = panel->series(1, "stateEstimate.z");
    const QList<QPointF> before = s->points();
    ASSERT_GT(before.size(), 100);

    panel->setPaused(true);
    feedSine(model, 1, "stateEstimate.z", 3.0, 6.0, 4.0);
    settle(*panel);
    settle(*panel);
    EXPECT_EQ(s->points(), before);
    EXPECT_TRUE(panel->isPaused());

    panel->setPaused(false);
    settle(*panel);
    EXPECT_NE(s->points(), before);
    double peak = 0;
    for (const QPointF& p : s->points()) {
        peak = std::max(peak, std::abs(p.y()));
    }
    EXPECT_GT(peak, 3.5) << "the samples pushed while paused are shown after resume";
}

TEST_F(PlotPanelTest, LongWindowIsDecimatedToThePlotWidth) {
    TelemetryModel model;
    auto panel = redPanel(model);
    panel->setTimeWindow(60.0);
    feedSine(model, 1, "stateEstimate.z", 0.0, 60.0, 1.0, 200.0);  // 12 000 samples
    settle(*panel);
    settle(*panel);
    const double width = panel->chart()->plotArea().width();
    ASSERT_GT(width, 100.0);
    const int n = panel->series(1, "stateEstimate.z")->count();
    EXPECT_LE(n, 2 * static_cast<int>(width) + 4);
    EXPECT_GT(n, static_cast<int>(width));
}

TEST_F(PlotPanelTest, ClearShowsOnlyNewSamples) {
    TelemetryModel model;
    auto panel = redPanel(model);
    feedSine(model, 1, "stateEstimate.z", 0.0, 3.0);
    settle(*panel);
    panel->clear();
    EXPECT_EQ(panel->series(1, "stateEstimate.z")->count(), 0);
    settle(*panel);
    EXPECT_EQ(panel->series(1, "stateEstimate.z")->count(), 0);
    feedSine(model, 1, "stateEstimate.z", 3.0, 3.5);
    settle(*panel);
    const QList<QPointF> pts = panel->series(1, "stateEstimate.z")->points();
    ASSERT_FALSE(pts.isEmpty());
    EXPECT_LE(pts.size(), 51);
    EXPECT_GT(pts.front().x(), -0.51) << "nothing from before the clear";
}

TEST_F(PlotPanelTest, FixedAndAutomaticYRange) {
    TelemetryModel model;
    auto panel = redPanel(model);
    feedSine(model, 1, "stateEstimate.z", 0.0, 3.0, 5.0);
    settle(*panel);
    auto [lo, hi] = panel->range(PlotAxis::Left);
    EXPECT_LE(lo, -4.9);
    EXPECT_GE(hi, 4.9);
    EXPECT_LT(hi - lo, 15.0);

    panel->setFixedRange(PlotAxis::Left, -1.0, 1.0);
    feedSine(model, 1, "stateEstimate.z", 3.0, 6.0, 8.0);
    settle(*panel);
    std::tie(lo, hi) = panel->range(PlotAxis::Left);
    EXPECT_DOUBLE_EQ(lo, -1.0);
    EXPECT_DOUBLE_EQ(hi, 1.0);
    EXPECT_FALSE(panel->autoRange(PlotAxis::Left));

    panel->setAutoRange(PlotAxis::Left, true);
    settle(*panel);
    std::tie(lo, hi) = panel->range(PlotAxis::Left);
    EXPECT_GE(hi, 7.9);
}

TEST_F(PlotPanelTest, EventMarkersForThePanelsVehiclesOnly) {
    TelemetryModel model;
    auto mine = redPanel(model, 1);
    auto other = redPanel(model, 2);
    feedSine(model, 1, "stateEstimate.z", 0.0, 4.0);
    feedSine(model, 2, "stateEstimate.z", 0.0, 4.0);
    model.push(1, "event.landing", 1.0, 0.0);
    model.push(1, "event.landing", 2.0, 1.0);
    settle(*mine);
    settle(*other);
    EXPECT_EQ(mine->visibleMarkerCount(), 1);
    EXPECT_EQ(other->visibleMarkerCount(), 0);
    // Out of the window: gone.
    mine->setTimeWindow(1.0);
    settle(*mine);
    EXPECT_EQ(mine->visibleMarkerCount(), 0);
}

TEST_F(PlotPanelTest, PresetsLabelAxesWithFirmwareUnits) {
    TelemetryModel model;
    PlotDock dock(&model, firmwareUnits(), plotPreset(PlotPreset::Attitude, {3}));
    EXPECT_EQ(dock.panel()->axisTitle(PlotAxis::Left), "attitude [deg]");
    EXPECT_FALSE(dock.panel()->chart()->axes(Qt::Vertical).back()->isVisible());  // one axis
    // Shown in degrees: 0.1 rad → 5.73°.
    dock.panel()->setFrameRate(0);
    dock.resize(600, 400);
    dock.show();
    QApplication::processEvents();
    model.push(3, "att.roll", 0.0, 0.1);
    model.push(3, "att.roll", 0.01, 0.1);
    settle(*dock.panel());
    ASSERT_GT(dock.panel()->series(3, "att.roll")->count(), 0);
    EXPECT_NEAR(dock.panel()->series(3, "att.roll")->points().back().y(), 5.7296, 1e-3);

    PlotPanel force(&model, firmwareUnits());
    force.setSpec(plotPreset(PlotPreset::Force, {3}));
    EXPECT_EQ(force.axisTitle(PlotAxis::Left), "force [N]");
    EXPECT_EQ(force.axisTitle(PlotAxis::Right), "thrust [N]");
    PlotPanel torque(&model, firmwareUnits());
    torque.setSpec(plotPreset(PlotPreset::Torque, {3}));
    EXPECT_EQ(torque.axisTitle(PlotAxis::Left), "torque [Nm]");
}

TEST_F(PlotPanelTest, TrackPresetPairsXAndYByTime) {
    TelemetryModel model;
    PlotPanel panel(&model, firmwareUnits());
    panel.setFrameRate(0);
    panel.setSpec(plotPreset(PlotPreset::Track, {1}));
    panel.resize(500, 500);
    panel.show();
    QApplication::processEvents();
    for (int i = 0; i < 1000; ++i) {
        const double t = i * 0.01;
        model.push(1, "stateEstimate.x", t, std::cos(t));
        model.push(1, "stateEstimate.y", t, std::sin(t));
        if (i % 2 == 0) {  // desired at half the rate: pairs only where both exist
            model.push(1, "ctrltarget.x", t, 2.0 * std::cos(t));
            model.push(1, "ctrltarget.y", t, 2.0 * std::sin(t));
        }
    }
    settle(panel);
    const QList<QPointF> track = panel.series(1, "stateEstimate.x")->points();
    ASSERT_GT(track.size(), 100);
    for (const QPointF& p : track) {
        ASSERT_NEAR(std::hypot(p.x(), p.y()), 1.0, 1e-9);
    }
    const QList<QPointF> desired = panel.series(1, "ctrltarget.x")->points();
    ASSERT_GT(desired.size(), 100);
    for (const QPointF& p : desired) {
        ASSERT_NEAR(std::hypot(p.x(), p.y()), 2.0, 1e-9);
    }
    EXPECT_EQ(panel.axisTitle(PlotAxis::Left), "y [m]");
    EXPECT_GT(test::greyStdDev(panel.grab().toImage()), 0.05);
}

TEST_F(PlotPanelTest, OpenGLIsRefusedOffscreen) {
    TelemetryModel model;
    PlotPanel panel(&model);
    if (QGuiApplication::platformName() == "offscreen") {
        EXPECT_FALSE(PlotPanel::openGLUsable());
        EXPECT_FALSE(panel.setUseOpenGL(true));
    }
    EXPECT_FALSE(panel.setUseOpenGL(false));
}

}  // namespace
}  // namespace ns::widgets
