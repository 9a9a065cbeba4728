// The trace item (widgets/plot_model) draws, in a log panel, a series where the axes say, clipped
// to the plot area, and follows a pan: a constant trace is found on the pixel row its value maps
// to, never left or right of the plot, and at the same row after the view moved.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QImage>
#include <QThread>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "tests/widgets/log_viewer_source_fixture.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/log_viewer/log_fetcher.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/log_viewer/log_time_model.hpp"

namespace {

using namespace ns::widgets;
using ns::widgets::test::sineSamples;
using ns::widgets::test::testApp;
using ns::widgets::test::VectorSource;
using ns::widgets::test::waitFor;

bool reddish(QRgb c) {
    return qRed(c) > 150 && qGreen(c) < 110 && qBlue(c) < 110;
}

// Rows of column x (viewport pixels) where the red trace is.
std::vector<int> redRows(const QImage& img, int x) {
    std::vector<int> rows;
    for (int y = 0; y < img.height(); ++y) {
        if (reddish(img.pixel(x, y))) {
            rows.push_back(y);
        }
    }
    return rows;
}

// A panel over 0…100 s with a blue sine (channel 1, about ±1.1: the y range) and a red trace
// (channel 2) of the given samples.
struct TwoTracePanel {
    explicit TwoTracePanel(QList<QPointF> red_samples)
        : source(std::make_shared<VectorSource>(50)) {
        source->set(1, sineSamples(0.0, 100.0, 50.0, 0.1, 1.0));
        source->set(2, std::move(red_samples));
        time.setFullRange(0.0, 100.0);
        fetcher = std::make_unique<LogFetcher>(source);
        panel = std::make_unique<LogPlotPanel>(&time, fetcher.get());
        panel->setReadoutVisible(false);
        panel->resize(900, 500);
        panel->show();
        LogSeriesSpec wave;
        wave.channel = 1;
        wave.color = QColor(20, 20, 200);
        panel->addSeries(wave);
        LogSeriesSpec red;
        red.channel = 2;
        red.color = QColor(255, 0, 0);
        panel->addSeries(red);
    }
    bool settled() {
        return waitFor([&] { return panel->dataCurrent() && fetcher->idle() && !panel->moving(); });
    }
    std::shared_ptr<VectorSource> source;
    LogTimeModel time;
    std::unique_ptr<LogFetcher> fetcher;
    std::unique_ptr<LogPlotPanel> panel;
};

TEST(TraceItem, DrawsWhereTheAxesSayClippedToThePlot) {
    testApp();
    QList<QPointF> level;
    for (int i = 0; i <= 1000; ++i) {
        level.append(QPointF(i * 0.1, 0.5));
    }
    TwoTracePanel rig(level);
    LogPlotPanel& panel = *rig.panel;
    LogTimeModel& time = rig.time;
    LogFetcher& fetcher = *rig.fetcher;
    time.setView(40.0, 60.0);
    const auto settled = [&] { return rig.settled(); };
    ASSERT_TRUE(settled());

    const auto check = [&](const char* when) {
        QCoreApplication::processEvents();
        const QImage img = panel.chartView()->viewport()->grab().toImage();
        const QRectF area = panel.chart()->plotArea();
        const QPointF top_left = panel.chartView()->mapFromScene(area.topLeft());
        const QPointF bottom_right = panel.chartView()->mapFromScene(area.bottomRight());
        const auto [y0, y1] = panel.yRange();
        const double want = bottom_right.y() - (0.5 - y0) / (y1 - y0) * area.height();
        for (double f : {0.1, 0.5, 0.9}) {
            const int x = static_cast<int>(top_left.x() + f * area.width());
            const auto rows = redRows(img, x);
            ASSERT_FALSE(rows.empty()) << when << " x " << x;
            for (int r : rows) {
                EXPECT_NEAR(r, want, 2.0) << when << " x " << x;
            }
        }
        // The trace runs from t = 0 to 100, far beyond the window: nothing outside the plot.
        for (int x : {static_cast<int>(top_left.x()) - 4, static_cast<int>(bottom_right.x()) + 4}) {
            if (x >= 0 && x < img.width()) {
                EXPECT_TRUE(redRows(img, x).empty()) << when << " x " << x;
            }
        }
    };
    check("at rest");
    time.pan(0.25);
    ASSERT_TRUE(waitFor([&] { return panel.dataCurrent() && fetcher.idle(); }));
    check("after a pan");  // usually still in the fast style
    ASSERT_TRUE(settled());
    check("settled again");
}

TEST(TraceItem, ANonFiniteSampleIsAGapNotAStroke) {
    testApp();
    QList<QPointF> level;
    for (int i = 0; i <= 1000; ++i) {
        const double t = i * 0.1;
        const bool fault = t > 49.45 && t < 50.55;  // a sensor fault: NaN, then ±inf
        level.append(QPointF(t, fault ? (i % 2 ? std::numeric_limits<double>::quiet_NaN()
                                               : std::numeric_limits<double>::infinity())
                                      : 0.5));
    }
    TwoTracePanel rig(level);
    LogPlotPanel& panel = *rig.panel;
    rig.time.setView(45.0, 55.0);  // every sample exact
    ASSERT_TRUE(rig.settled());
    QCoreApplication::processEvents();
    // Handed to the rasterizer, such points stalled a paint for over 20 s (a frozen viewer);
    // a gap costs nothing. The bound is far above a normal paint, far below the stall.
    const auto paint_start = std::chrono::steady_clock::now();
    const QImage img = panel.chartView()->viewport()->grab().toImage();
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - paint_start).count(),
              3.0);
    const QRectF area = panel.chart()->plotArea();
    const QPointF top_left = panel.chartView()->mapFromScene(area.topLeft());
    const auto column = [&](double f) { return static_cast<int>(top_left.x() + f * area.width()); };
    EXPECT_FALSE(redRows(img, column(0.2)).empty());  // the line either side of the fault
    EXPECT_FALSE(redRows(img, column(0.8)).empty());
    EXPECT_TRUE(redRows(img, column(0.5)).empty());  // and nothing drawn through it
    const auto [y0, y1] = panel.yRange();
    EXPECT_TRUE(std::isfinite(y0) && std::isfinite(y1));
}

}  // namespace
