// Nice axis ticks: properties over many random ranges (1-2-5 steps, anchor on a multiple of the
// step, 3–10 ticks inside the range, distinct labels with no superfluous decimals), and the
// log panels' axes using them after a zoom.
#include <gtest/gtest.h>

#include <QChart>
#include <QSet>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <random>

#include "tests/widgets/log_viewer_source_fixture.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/log_viewer/log_xy_panel.hpp"
#include "widgets/plot/plot_panel.hpp"
#include "widgets/plot_model/nice_ticks.hpp"

namespace {

using namespace ns::widgets;

// m ∈ {1, 2, 5} with step = m · 10^k.
bool isOneTwoFive(double step) {
    const double k = std::floor(std::log10(step) + 1e-9);
    const double m = step / std::pow(10.0, k);
    return std::abs(m - 1.0) < 1e-9 || std::abs(m - 2.0) < 1e-9 || std::abs(m - 5.0) < 1e-9;
}

void expectNice(double lo, double hi, int target) {
    SCOPED_TRACE(testing::Message() << "[" << lo << ", " << hi << "] target " << target);
    const auto t = niceTicks(lo, hi, target);
    ASSERT_TRUE(t.has_value());
    EXPECT_TRUE(isOneTwoFive(t->step)) << t->step;
    const double k = t->anchor / t->step;
    EXPECT_NEAR(k, std::round(k), 1e-6) << "anchor " << t->anchor << " step " << t->step;
    // Ticks on the range ends may fall either side by the rounding of values this large.
    const double tol = 1e-9 * t->step + 1e-12 * std::max(std::abs(lo), std::abs(hi));
    EXPECT_GE(t->anchor, lo - tol);            // the first tick is inside …
    EXPECT_LT(t->anchor - t->step, lo + tol);  // … and the one before it is not
    EXPECT_GE(t->count, 3);
    EXPECT_LE(t->count, 10);
    EXPECT_LE(t->anchor + (t->count - 1) * t->step, hi + tol);
    EXPECT_GT(t->anchor + t->count * t->step, hi - tol);
    const QStringList labels = niceTickLabels(*t);
    ASSERT_EQ(labels.size(), t->count);
    EXPECT_EQ(QSet<QString>(labels.begin(), labels.end()).size(), labels.size())
        << labels.join(' ').toStdString();
    bool needs_last_decimal = t->decimals == 0;
    for (int i = 0; i < labels.size(); ++i) {
        // The label says the tick's value to its last digit.
        EXPECT_NEAR(labels[i].toDouble(), t->anchor + i * t->step, 0.01 * t->step)
            << labels[i].toStdString();
        EXPECT_FALSE(labels[i].startsWith(QStringLiteral("-0")) && labels[i].toDouble() == 0.0);
        needs_last_decimal = needs_last_decimal || !labels[i].endsWith(QLatin1Char('0'));
    }
    EXPECT_TRUE(needs_last_decimal) << "one decimal too many: " << labels.join(' ').toStdString();
}

TEST(NiceTicks, RandomRangesGetOneTwoFiveStepsOnAnchoredMultiples) {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> log_span(-6.0, 6.0);
    std::uniform_real_distribution<double> centre(-1.0, 1.0);
    std::uniform_int_distribution<int> target(3, 8);
    for (int i = 0; i < 5000; ++i) {
        const double span = std::pow(10.0, log_span(rng));
        const double lo = centre(rng) * span * 50.0;
        expectNice(lo, lo + span, target(rng));
    }
}

TEST(NiceTicks, TheCasesThatLookedOdd) {
    // A 30 s window panned to an odd start, a 1 ms zoom deep into an hour, a symmetric y range,
    // a window that ends exactly on a tick.
    expectNice(7.3, 37.3, 8);
    expectNice(3599.4975, 3599.4985, 8);
    expectNice(-0.63, 0.63, 5);
    expectNice(0.0, 10.0, 6);
    const auto t = niceTicks(7.2, 8.0, 5);
    ASSERT_TRUE(t);
    EXPECT_DOUBLE_EQ(t->step, 0.2);
    EXPECT_EQ(niceTickLabels(*t), QStringList({"7.2", "7.4", "7.6", "7.8", "8.0"}));
    EXPECT_EQ(niceTickFormat(*t), QStringLiteral("%.1f"));
}

TEST(NiceTicks, EmptyOrNonFiniteRangesGetNone) {
    EXPECT_FALSE(niceTicks(1.0, 1.0));
    EXPECT_FALSE(niceTicks(2.0, 1.0));
    EXPECT_FALSE(niceTicks(0.0, std::nan("")));
    EXPECT_FALSE(niceTicks(-INFINITY, 1.0));
}

TEST(NiceTicks, NiceStepIsTheSmallestOneTwoFiveAtOrAbove) {
    EXPECT_DOUBLE_EQ(niceStep(1.0), 1.0);
    EXPECT_DOUBLE_EQ(niceStep(1.01), 2.0);
    EXPECT_DOUBLE_EQ(niceStep(0.3), 0.5);
    EXPECT_DOUBLE_EQ(niceStep(6.0), 10.0);
    EXPECT_DOUBLE_EQ(niceStep(1234.0), 2000.0);
    EXPECT_DOUBLE_EQ(niceStep(0.0), 1.0);
    EXPECT_DOUBLE_EQ(niceStep(std::nan("")), 1.0);
}

TEST(NiceTicks, AxisGetsDynamicTicksOnTheRange) {
    ns::widgets::test::testApp();
    QValueAxis axis;
    setNiceRange(&axis, 12.34, 56.78, 8);
    EXPECT_DOUBLE_EQ(axis.min(), 12.34);
    EXPECT_DOUBLE_EQ(axis.max(), 56.78);
    EXPECT_EQ(axis.tickType(), QValueAxis::TicksDynamic);
    EXPECT_DOUBLE_EQ(axis.tickInterval(), 5.0);
    // Anchored on a multiple of the step that stays put while the view pans.
    const double anchor = axis.tickAnchor();
    EXPECT_NEAR(anchor / 5.0, std::round(anchor / 5.0), 1e-6);
    EXPECT_EQ(axis.labelFormat(), QStringLiteral("%.0f"));
    // Zoomed in a thousandfold and out again: the step follows both ways.
    setNiceRange(&axis, 17.34, 61.78, 8);
    EXPECT_EQ(axis.tickAnchor(), anchor);
    setNiceRange(&axis, 20.0021, 20.0463, 8);
    EXPECT_DOUBLE_EQ(axis.tickInterval(), 0.005);
    EXPECT_EQ(axis.labelFormat(), QStringLiteral("%.3f"));
    setNiceRange(&axis, 0.0, 3600.0, 8);
    EXPECT_DOUBLE_EQ(axis.tickInterval(), 500.0);
    setNiceRange(&axis, 3.0, 3.0, 8);  // degenerate: Qt's fixed ticks, no division by zero
    EXPECT_EQ(axis.tickType(), QValueAxis::TicksFixed);
}

TEST(NiceTicks, LogPanelAxesUseThemAfterAZoom) {
    ns::widgets::test::testApp();
    auto source = std::make_shared<ns::widgets::test::VectorSource>(50);
    source->set(1, ns::widgets::test::sineSamples(0.0, 100.0, 100.0, 0.1, 0.63));
    LogTimeModel time;
    time.setFullRange(0.0, 100.0);
    LogFetcher fetcher(source);
    fetcher.setSynchronous(true);
    LogPlotPanel panel(&time, &fetcher);
    LogSeriesSpec spec;
    spec.channel = 1;
    spec.label = QStringLiteral("cf0 x");
    panel.addSeries(spec);
    time.setView(7.4975, 19.8713);
    for (auto* a : panel.chart()->axes()) {
        auto* axis = qobject_cast<QValueAxis*>(a);
        ASSERT_NE(axis, nullptr);
        if (!axis->isVisible()) {
            continue;
        }
        SCOPED_TRACE(a->orientation() == Qt::Horizontal ? "x" : "y");
        EXPECT_EQ(axis->tickType(), QValueAxis::TicksDynamic);
        EXPECT_TRUE(isOneTwoFive(axis->tickInterval())) << axis->tickInterval();
        const double k = (axis->tickAnchor()) / axis->tickInterval();
        EXPECT_NEAR(k, std::round(k), 1e-6);
    }
    const auto* x = qobject_cast<QValueAxis*>(panel.chart()->axes(Qt::Horizontal).front());
    EXPECT_DOUBLE_EQ(x->min(), 7.4975);
    EXPECT_DOUBLE_EQ(x->tickInterval(), 2.0);  // 12.4 s over ~8 ticks: 8, 10, … 18
    EXPECT_EQ(x->labelFormat(), QStringLiteral("%.0f"));
}

TEST(NiceTicks, TrackPanelAxesUseThemToo) {
    ns::widgets::test::testApp();
    auto source = std::make_shared<ns::widgets::test::VectorSource>(50);
    QList<QPointF> xs;
    QList<QPointF> ys;
    for (int i = 0; i < 2000; ++i) {
        const double t = i * 0.01;
        xs.append(QPointF(t, 0.37 + 0.61 * std::cos(t)));  // an off-centre circle, odd radius
        ys.append(QPointF(t, -0.13 + 0.61 * std::sin(t)));
    }
    source->set(1, xs);
    source->set(2, ys);
    LogTimeModel time;
    time.setFullRange(0.0, 19.99);
    LogFetcher fetcher(source);
    fetcher.setSynchronous(true);
    LogXYPanel xy(&time, &fetcher);
    xy.setTracks({LogXYTrack{1, 2, QStringLiteral("cf0"), {}}});
    for (auto* a : xy.chart()->axes()) {
        auto* axis = qobject_cast<QValueAxis*>(a);
        ASSERT_NE(axis, nullptr);
        EXPECT_EQ(axis->tickType(), QValueAxis::TicksDynamic);
        EXPECT_TRUE(isOneTwoFive(axis->tickInterval())) << axis->tickInterval();
        const double k = axis->tickAnchor() / axis->tickInterval();
        EXPECT_NEAR(k, std::round(k), 1e-6);
    }
}

TEST(NiceTicks, LivePlotAxesUseThemToo) {
    ns::widgets::test::testApp();
    TelemetryModel model;
    PlotPanel panel(&model);
    panel.setFrameRate(0);
    PlotPanelSpec spec;
    TraceSpec t;
    t.vehicle = 1;
    t.variable = QStringLiteral("stateEstimate.z");
    spec.traces << t;
    panel.setSpec(spec);
    panel.resize(600, 400);
    panel.show();
    for (int i = 0; i < 500; ++i) {
        model.push(1, t.variable, i * 0.01, 0.37 + 0.61 * std::sin(i * 0.01));
    }
    panel.renderFrame();
    const auto* x = qobject_cast<QValueAxis*>(panel.chart()->axes(Qt::Horizontal).front());
    ASSERT_NE(x, nullptr);
    EXPECT_DOUBLE_EQ(x->min(), -10.0);
    EXPECT_DOUBLE_EQ(x->tickInterval(), 2.0);  // −10, −8, … 0
    EXPECT_EQ(x->labelFormat(), QStringLiteral("%.0f"));
    panel.setTimeWindow(60.0);
    EXPECT_DOUBLE_EQ(x->tickInterval(), 10.0);
    for (auto* a : panel.chart()->axes(Qt::Vertical)) {
        auto* axis = qobject_cast<QValueAxis*>(a);
        ASSERT_NE(axis, nullptr);
        EXPECT_EQ(axis->tickType(), QValueAxis::TicksDynamic);
        EXPECT_TRUE(isOneTwoFive(axis->tickInterval())) << axis->tickInterval();
        const auto ticks = niceTicks(axis->min(), axis->max(), 5);
        ASSERT_TRUE(ticks);
        EXPECT_EQ(axis->labelFormat(), niceTickFormat(*ticks));
    }
}

}  // namespace
