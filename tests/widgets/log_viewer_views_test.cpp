// The log viewer's views over an in-memory source (offscreen): synchronized panels, level of
// detail, cursor readout against the samples, statistics and RMSE against a direct computation,
// scale/offset, event markers, the channel tree filter, presets over recorded names.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QKeyEvent>
#include <QLineSeries>
#include <QMouseEvent>
#include <QTableWidget>
#include <QThread>
#include <QValueAxis>
#include <chrono>
#include <cmath>
#include <functional>

#include "tests/widgets/log_viewer_source_fixture.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/log_viewer/log_viewer_widget.hpp"
#include "widgets/plot_model/number_format.hpp"

namespace {

using namespace ns::widgets;
using ns::widgets::test::sineSamples;
using ns::widgets::test::testApp;
using ns::widgets::test::VectorSource;
using ns::widgets::test::waitFor;

void mouse(QWidget* w, QEvent::Type type, QPoint at, Qt::MouseButton button,
           Qt::MouseButtons buttons) {
    QMouseEvent e(type, QPointF(at), w->mapToGlobal(QPointF(at)), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

void key(QWidget* w, int k) {
    QKeyEvent press(QEvent::KeyPress, k, Qt::NoModifier);
    QApplication::sendEvent(w, &press);
}

struct Rig {
    std::shared_ptr<VectorSource> source = std::make_shared<VectorSource>(50);
    std::unique_ptr<LogViewerWidget> viewer;
    QList<LogChannelDesc> channels;

    Rig() {
        testApp();
        // cf0: x at 100 Hz for 600 s, its setpoint at 50 Hz; cf1: x.
        source->set(1, sineSamples(0.0, 600.0, 100.0, 0.05, 1.0));
        source->set(2, sineSamples(0.0, 600.0, 50.0, 0.05, 1.0, 0.2));
        source->set(3, sineSamples(0.0, 600.0, 100.0, 0.02, 2.0));
        channels = {{1, 0, "cf0", "stateEstimate.x", "m", "telemetry"},
                    {2, 0, "cf0", "ctrltarget.x", "m", "telemetry"},
                    {3, 1, "cf1", "stateEstimate.x", "m", "telemetry"},
                    {4, 1, "cf1", "gamepad.roll", "", "gamepad"}};
        viewer = std::make_unique<LogViewerWidget>(source);
        viewer->resize(1400, 800);
        viewer->setLog(
            {{0, "cf0"}, {1, "cf1"}}, channels,
            {recordedEvent(100.0, 0, "takeoff", ""), recordedEvent(300.0, 1, "collision", "bump"),
             recordedEvent(450.0, -1, "estop", "")},
            0.0, 600.0);
        viewer->show();
    }
    bool settle() {
        return waitFor([&] { return viewer->dataCurrent() && viewer->fetcher()->idle(); });
    }
};

TEST(LogViewer, PanelsFollowOneTimeAxis) {
    Rig rig;
    auto* a = rig.viewer->addPanel();
    rig.viewer->plotChannel(1, a);
    auto* b = rig.viewer->addPanel();
    rig.viewer->plotChannel(3, b);
    ASSERT_TRUE(rig.settle());
    // A wheel notch over panel a zooms both around the mouse.
    auto* view = a->chartView();
    const QPoint at(view->width() / 2, view->height() / 2);
    QWheelEvent wheel(at, view->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &wheel);
    auto* ax = static_cast<QValueAxis*>(a->chart()->axes(Qt::Horizontal).front());
    auto* bx = static_cast<QValueAxis*>(b->chart()->axes(Qt::Horizontal).front());
    EXPECT_LT(ax->max() - ax->min(), 600.0 * 0.81);
    EXPECT_DOUBLE_EQ(ax->min(), bx->min());
    EXPECT_DOUBLE_EQ(ax->max(), bx->max());
    // Dragging panel b pans both by the same amount.
    const double before = ax->min();
    QWidget* vp = b->chartView()->viewport();
    mouse(vp, QEvent::MouseButtonPress, QPoint(600, 200), Qt::LeftButton, Qt::LeftButton);
    mouse(vp, QEvent::MouseMove, QPoint(400, 200), Qt::NoButton, Qt::LeftButton);
    mouse(vp, QEvent::MouseButtonRelease, QPoint(400, 200), Qt::LeftButton, Qt::NoButton);
    EXPECT_GT(ax->min(), before);  // dragged left: later times come into view
    EXPECT_DOUBLE_EQ(ax->min(), bx->min());
    // Keys move the shared axis too.
    rig.viewer->timeModel()->setView(100.0, 200.0);
    key(a->chartView(), Qt::Key_Right);
    EXPECT_NEAR(bx->min(), 110.0, 1e-9);
    key(a->chartView(), Qt::Key_Home);
    EXPECT_NEAR(bx->min(), 0.0, 1e-9);
    EXPECT_NEAR(bx->max(), 600.0, 1e-9);
}

TEST(LogViewer, WideRangesUseSummariesNarrowOnesExactSamples) {
    Rig rig;
    auto* p = rig.viewer->addPanel();
    rig.viewer->plotChannel(1, p);
    ASSERT_TRUE(rig.settle());
    const int columns = static_cast<int>(p->chart()->plotArea().width());
    ASSERT_GT(columns, 300);
    // 600 s at 100 Hz = 60000 samples in 1200 chunks: drawn from chunk summaries.
    EXPECT_LE(p->series(1)->count(), 2 * columns * 1.1);
    EXPECT_GT(p->series(1)->count(), columns / 2);
    // Zoomed to 4 s: every sample, exactly.
    rig.viewer->timeModel()->setView(100.0, 104.0);
    ASSERT_TRUE(rig.settle());
    const auto pts = p->series(1)->points();
    const auto exact = rig.source->samples(1, 100.0 - 0.08, 104.0 + 0.08);
    ASSERT_EQ(pts.size(), exact.size());
    for (qsizetype i = 0; i < pts.size(); ++i) {
        EXPECT_EQ(pts[i], exact[i]);
    }
}

TEST(LogViewer, EnvelopeHoldsTheExtremesOfTheSamples) {
    Rig rig;
    auto* p = rig.viewer->addPanel();
    rig.viewer->plotChannel(3, p);
    ASSERT_TRUE(rig.settle());
    double lo = 1e9, hi = -1e9;
    for (const auto& s : rig.source->data(3)) {
        lo = std::min(lo, s.y());
        hi = std::max(hi, s.y());
    }
    double plo = 1e9, phi = -1e9;
    for (const auto& s : p->series(3)->points()) {
        plo = std::min(plo, s.y());
        phi = std::max(phi, s.y());
    }
    EXPECT_DOUBLE_EQ(plo, lo);
    EXPECT_DOUBLE_EQ(phi, hi);
    EXPECT_LE(p->yRange().first, lo);
    EXPECT_GE(p->yRange().second, hi);
}

TEST(LogViewer, CursorReadoutShowsTheSampleAtTheCursor) {
    Rig rig;
    auto* p = rig.viewer->addPanel();
    rig.viewer->plotChannel(1, p);
    rig.viewer->plotChannel(2, p);
    ASSERT_TRUE(rig.settle());
    const auto& x = rig.source->data(1);
    const auto& sp = rig.source->data(2);
    for (int k : {0, 1234, 40001, 59999}) {
        const double t = x[k].x();
        rig.viewer->timeModel()->setCursor(t);
        ASSERT_TRUE(p->valueAt(1, t).has_value());
        EXPECT_DOUBLE_EQ(*p->valueAt(1, t), x[k].y());
        // The 50 Hz setpoint: its last sample at or before t.
        const auto last = std::find_if(sp.rbegin(), sp.rend(), [&](auto& s) { return s.x() <= t; });
        ASSERT_NE(last, sp.rend());
        EXPECT_DOUBLE_EQ(*p->valueAt(2, t), last->y());
        // To a thousandth of the axis span, without floating-point noise.
        const auto [lo, hi] = p->yRange();
        const QString text = p->readoutTable()->item(0, 1)->text();
        EXPECT_EQ(text, formatPlotValue(x[k].y(), hi - lo));
        EXPECT_NEAR(text.toDouble(), x[k].y(), (hi - lo) * 1e-3);
    }
    // A click in the plot puts the cursor under the mouse.
    auto* view = p->chartView();
    const QPoint mid(view->width() / 2, view->height() / 2);
    mouse(view->viewport(), QEvent::MouseButtonPress, mid, Qt::LeftButton, Qt::LeftButton);
    mouse(view->viewport(), QEvent::MouseButtonRelease, mid, Qt::LeftButton, Qt::NoButton);
    EXPECT_TRUE(rig.viewer->timeModel()->hasCursor());
    EXPECT_NEAR(rig.viewer->timeModel()->cursor(), 300.0, 30.0);
}

TEST(LogViewer, ScaleAndOffsetApplyToTheShownValues) {
    Rig rig;
    auto* p = rig.viewer->addPanel();
    rig.viewer->plotChannel(1, p);
    rig.viewer->timeModel()->setView(10.0, 11.0);
    ASSERT_TRUE(rig.settle());
    const auto before = p->series(1)->points();
    // Edited in the readout table, as a user does.
    p->readoutTable()->item(0, 3)->setText(QStringLiteral("2"));
    p->readoutTable()->item(0, 4)->setText(QStringLiteral("-0.5"));
    const auto after = p->series(1)->points();
    ASSERT_EQ(after.size(), before.size());
    for (qsizetype i = 0; i < after.size(); ++i) {
        EXPECT_DOUBLE_EQ(after[i].y(), before[i].y() * 2 - 0.5);
    }
    rig.viewer->timeModel()->setCursor(10.5);
    const auto raw = ns::widgets::sampleAtOrBefore(rig.source->data(1), 10.5, 1.0);
    EXPECT_DOUBLE_EQ(*p->valueAt(1, 10.5), raw->y() * 2 - 0.5);
}

TEST(LogViewer, StatisticsAndRmseMatchADirectComputation) {
    Rig rig;
    auto* p = rig.viewer->addPanel();
    rig.viewer->plotChannel(1, p);
    rig.viewer->plotChannel(2, p);
    rig.viewer->timeModel()->setView(50.0, 170.0);
    ASSERT_TRUE(rig.settle());
    rig.viewer->computeStats();
    auto* stats = rig.viewer->statsView();
    // Direct: mean/max of x over the window; RMSE of x against the setpoint interpolated.
    const auto& x = rig.source->data(1);
    const auto& sp = rig.source->data(2);
    double sum = 0, mx = -1e9, sq = 0;
    int n = 0, pairs = 0;
    for (const auto& s : x) {
        if (s.x() < 50.0 || s.x() > 170.0) {
            continue;
        }
        sum += s.y();
        mx = std::max(mx, s.y());
        ++n;
        // Linear interpolation of the setpoint, written out here independently.
        for (qsizetype k = 1; k < sp.size(); ++k) {
            if (sp[k].x() >= s.x() && sp[k - 1].x() <= s.x()) {
                if (sp[k].x() < 50.0 || sp[k - 1].x() > 170.0) {
                    break;
                }
                const double w = (s.x() - sp[k - 1].x()) / (sp[k].x() - sp[k - 1].x());
                const double v = sp[k - 1].y() + w * (sp[k].y() - sp[k - 1].y());
                sq += (s.y() - v) * (s.y() - v);
                ++pairs;
                break;
            }
        }
    }
    EXPECT_EQ(stats->stats(0).n, n);
    EXPECT_NEAR(stats->stats(0).mean, sum / n, 1e-12);
    EXPECT_DOUBLE_EQ(stats->stats(0).max, mx);
    stats->setTraces(0, 1);
    ASSERT_TRUE(stats->rmse().has_value());
    EXPECT_NEAR(stats->rmse()->pairs, pairs, 2);  // the window ends may pair one more or less
    EXPECT_NEAR(stats->rmse()->rmse, std::sqrt(sq / pairs), 2e-3);
    EXPECT_NEAR(stats->rmse()->rmse, 0.2, 0.05);  // the setpoint was the signal + 0.2
}

TEST(LogViewer, EventMarkersOfThePanelsVehiclesInView) {
    Rig rig;
    auto* p = rig.viewer->addPanel();
    rig.viewer->plotChannel(1, p);  // cf0: its takeoff and the station's e-stop, not cf1's bump
    ASSERT_TRUE(rig.settle());
    EXPECT_EQ(p->visibleMarkerCount(), 2);
    rig.viewer->timeModel()->setView(50.0, 150.0);
    EXPECT_EQ(p->visibleMarkerCount(), 1);
    rig.viewer->plotChannel(3, p);
    rig.viewer->timeModel()->setView(0.0, 600.0);
    EXPECT_EQ(p->visibleMarkerCount(), 3);
}

TEST(LogViewer, ChannelTreeChecksPlotAndFilters) {
    Rig rig;
    auto* tree = rig.viewer->channelTree();
    EXPECT_EQ(tree->visibleChannelCount(), 4);
    tree->setFilter(QStringLiteral("gamepad"));
    EXPECT_EQ(tree->visibleChannelCount(), 1);
    tree->setFilter(QStringLiteral("cf0"));
    EXPECT_EQ(tree->visibleChannelCount(), 2);
    tree->setFilter(QString());
    // Checking a channel plots it in the current panel (made on demand); unchecking removes it.
    Q_EMIT tree->channelToggled(3, true);
    ASSERT_EQ(rig.viewer->panels().size(), 1);
    EXPECT_TRUE(rig.viewer->panels().front()->hasSeries(3));
    EXPECT_TRUE(tree->isChecked(3));
    Q_EMIT tree->channelToggled(3, false);
    EXPECT_FALSE(rig.viewer->panels().front()->hasSeries(3));
}

TEST(LogViewer, PresetUsesRecordedChannelsAndNamesWhatIsMissing) {
    Rig rig;
    const QStringList missing = rig.viewer->applyPreset(PlotPreset::Position, {0});
    ASSERT_EQ(rig.viewer->panels().size(), 1);
    auto* p = rig.viewer->panels().front();
    EXPECT_TRUE(p->hasSeries(1));  // stateEstimate.x
    EXPECT_TRUE(p->hasSeries(2));  // ctrltarget.x
    EXPECT_TRUE(missing.contains(QStringLiteral("cf0 stateEstimate.y")));
    EXPECT_EQ(missing.size(), 4);  // y, z and their targets
    // Track preset → an x–y panel; with no y channel it has nothing to draw, and says so.
    const QStringList m2 = rig.viewer->applyPreset(PlotPreset::Track, {0});
    EXPECT_NE(rig.viewer->xyPanel(), nullptr);
    EXPECT_EQ(m2.size(), 2);
}

TEST(LogViewer, XYPanelPairsSamplesByTime) {
    testApp();
    auto source = std::make_shared<VectorSource>(50);
    QList<QPointF> xs, ys;
    for (int i = 0; i < 2000; ++i) {
        const double t = i * 0.01;
        xs.append(QPointF(t, std::cos(t)));
        if (i % 2 == 0) {
            ys.append(QPointF(t, std::sin(t)));  // y at half the rate
        }
    }
    source->set(1, xs);
    source->set(2, ys);
    LogTimeModel time;
    time.setFullRange(0.0, 19.99);
    LogFetcher fetcher(source);
    fetcher.setSynchronous(true);
    LogXYPanel xy(&time, &fetcher);
    xy.setTracks({LogXYTrack{1, 2, QStringLiteral("cf0"), {}}});
    const auto pts = xy.series(0)->points();
    ASSERT_GT(pts.size(), 1900);
    for (const auto& p : pts) {
        EXPECT_NEAR(std::hypot(p.x(), p.y()), 1.0, 2e-4);  // a unit circle
    }
    // Drawn by the trace item in the track's colour; the legend entry holds no points.
    xy.resize(500, 500);
    xy.show();
    QApplication::processEvents();
    const QColor colour = xy.series(0)->pen().color();
    EXPECT_GT(ns::widgets::test::countColor(xy.renderImage(), colour, 30), 500);
    EXPECT_EQ(xy.series(1), nullptr);
}

}  // namespace
