// What makes a log panel pan fluidly, checked for what it must not break: the envelope keeps
// every bucket's extremes whatever order joins them; the fast style while moving gives the
// full-quality pens back; a held paint is released even when the detail is late; the y range
// kept while moving still holds the data, and a settled panel shows a fresh fetch of its window
// with the y range fitted to it; the cursor readout is not read again on every pan.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChartView>
#include <QLineSeries>
#include <QTableWidget>
#include <QThread>
#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <random>
#include <thread>

#include "tests/widgets/log_viewer_source_fixture.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/log_viewer/log_fetcher.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/log_viewer/log_time_model.hpp"
#include "widgets/plot_model/number_format.hpp"

namespace {

using namespace ns::widgets;
using ns::widgets::test::sineSamples;
using ns::widgets::test::testApp;
using ns::widgets::test::VectorSource;
using ns::widgets::test::waitFor;

// Answers like VectorSource, `delay_ms` late (a slow disk).
class SlowSource : public VectorSource {
public:
    using VectorSource::VectorSource;
    std::atomic<int> delay_ms{0};
    LogEnvelope overview(int channel, double t0, double t1, int buckets) const override {
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms.load()));
        return VectorSource::overview(channel, t0, t1, buckets);
    }
};

struct Rig {
    std::shared_ptr<SlowSource> source = std::make_shared<SlowSource>(50);
    LogTimeModel time;
    std::unique_ptr<LogFetcher> fetcher;
    std::vector<std::unique_ptr<LogPlotPanel>> panels;

    Rig() {
        testApp();
        source->set(1, sineSamples(0.0, 600.0, 100.0, 0.05, 1.0));
        source->set(2, sineSamples(0.0, 600.0, 100.0, 0.013, 2.0, 0.5));
        source->set(3, sineSamples(0.0, 600.0, 10.0, 0.1, 1.0));
        fetcher = std::make_unique<LogFetcher>(source);
        time.setFullRange(0.0, 600.0);
    }
    ~Rig() { panels.clear(); }  // before the fetcher
    LogPlotPanel* panel() {
        panels.push_back(std::make_unique<LogPlotPanel>(&time, fetcher.get()));
        LogPlotPanel* p = panels.back().get();
        p->resize(1000, 600);
        p->show();
        for (int ch : {1, 2}) {
            LogSeriesSpec s;
            s.channel = ch;
            s.label = QStringLiteral("ch%1").arg(ch);
            p->addSeries(s);
        }
        return p;
    }
    bool current(LogPlotPanel* p) {
        return waitFor([&] { return p->dataCurrent() && fetcher->idle(); });
    }
    bool settled(LogPlotPanel* p) {
        return waitFor([&] { return p->dataCurrent() && fetcher->idle() && !p->moving(); });
    }
};

double travel(const QList<QPointF>& pts) {
    double d = 0.0;
    for (qsizetype i = 1; i < pts.size(); ++i) {
        d += std::abs(pts[i].y() - pts[i - 1].y());
    }
    return d;
}

TEST(LogPlotMotion, EnvelopeKeepsEveryBucketsExtremesAndJoinsThemShorter) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> v(-5.0, 5.0);
    for (int round = 0; round < 20; ++round) {
        LogEnvelope e;
        QList<QPointF> fixed_order;  // min then max in every bucket
        for (int i = 0; i < 300; ++i) {
            LogBucket b{i * 0.1, (i + 1) * 0.1};
            if (rng() % 7 != 0) {  // some buckets empty
                const double a = v(rng);
                const double c = rng() % 5 == 0 ? a : v(rng);  // some flat
                b.vmin = std::min(a, c);
                b.vmax = std::max(a, c);
                b.n = 10;
                const double mid = 0.5 * (b.t0_s + b.t1_s);
                fixed_order.append(QPointF(mid, b.vmin));
                if (b.vmax != b.vmin) {
                    fixed_order.append(QPointF(mid, b.vmax));
                }
            }
            e.buckets.append(b);
        }
        const QList<QPointF> pts = envelopePoints(e);
        ASSERT_EQ(pts.size(), fixed_order.size());
        for (qsizetype i = 0; i < pts.size(); ++i) {
            ASSERT_EQ(pts[i].x(), fixed_order[i].x()) << i;  // bucket order, at the middle
        }
        // Per bucket the same pair of values, in either order.
        for (qsizetype i = 0; i < pts.size();) {
            qsizetype j = i;
            while (j < pts.size() && pts[j].x() == pts[i].x()) {
                ++j;
            }
            QList<double> got, want;
            for (qsizetype k = i; k < j; ++k) {
                got.append(pts[k].y());
                want.append(fixed_order[k].y());
            }
            std::sort(got.begin(), got.end());
            EXPECT_EQ(got, want) << "bucket at " << pts[i].x();
            i = j;
        }
        EXPECT_LE(travel(pts), travel(fixed_order) + 1e-9);
        EXPECT_LT(travel(pts), 0.9 * travel(fixed_order));  // random data: clearly shorter
    }
}

TEST(LogPlotMotion, FewerBucketsWhileMovingButTheSameKindOfAnswer) {
    testApp();
    // 5 Hz in chunks of 2 samples: 300 s = 750 chunks, 1500 samples.
    VectorSource slow(2);
    slow.set(5, sineSamples(0.0, 300.0, 5.0, 0.05, 1.0));
    FetchRequest moving;
    moving.t0_s = 0.0;
    moving.t1_s = 300.0;
    moving.columns = 500;
    moving.exact_columns = 1000;
    // At rest (1000 columns) the window is shown exactly; judged at 500 buckets it would have
    // been drawn from the chunk summaries.
    const FetchedTrace t = fetchTrace(slow, 5, moving);
    EXPECT_TRUE(t.exact);
    EXPECT_EQ(t.points, slow.data(5));

    // 100 Hz in chunks of 50: a 300 s window is 600 chunks, judged at 1000 columns too few
    // for summaries, so the samples are reduced to min/max per (2 px) bucket: every point is a
    // stored sample, at most two per bucket.
    VectorSource fast(50);
    fast.set(1, sineSamples(0.0, 600.0, 100.0, 0.05, 1.0));
    moving.t0_s = 100.0;
    moving.t1_s = 400.0;
    const FetchedTrace r = fetchTrace(fast, 1, moving);
    EXPECT_FALSE(r.exact);
    EXPECT_LE(r.points.size(), 2 * moving.columns + 2);  // + a sample exactly at the end
    EXPECT_GT(r.points.size(), moving.columns);
    const auto& all = fast.data(1);
    for (const auto& p : r.points) {
        ASSERT_TRUE(
            std::binary_search(all.begin(), all.end(), p,
                               [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }) &&
            *std::lower_bound(all.begin(), all.end(), p,
                              [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }) ==
                p)
            << p.x();
    }
    // A whole hour of summaries: half the points of the view at rest.
    moving.t0_s = 0.0;
    moving.t1_s = 600.0;
    FetchRequest rest = moving;
    rest.columns = rest.exact_columns;
    const auto wide_moving = fetchTrace(fast, 1, moving).points.size();
    const auto wide_rest = fetchTrace(fast, 1, rest).points.size();
    EXPECT_LE(wide_moving, 2 * moving.columns);
    EXPECT_GT(wide_rest, 2 * moving.columns);
}

TEST(LogPlotMotion, MovingDrawsFastThenGivesTheFullQualityPensBack) {
    Rig rig;
    LogPlotPanel* p = rig.panel();
    ASSERT_TRUE(rig.settled(p));
    const QPen full = p->series(1)->pen();
    ASSERT_GT(full.widthF(), 1.0);
    EXPECT_TRUE(p->chartView()->renderHints() & QPainter::Antialiasing);

    rig.time.pan(0.02);
    EXPECT_TRUE(p->moving());
    EXPECT_LE(p->series(1)->pen().widthF(), 1.0);
    EXPECT_EQ(p->series(1)->pen().color(), full.color());
    EXPECT_FALSE(p->chartView()->renderHints() & QPainter::Antialiasing);
    // A series added mid-motion is drawn fast too, and gets its own full pen back.
    LogSeriesSpec extra;
    extra.channel = 3;
    extra.color = QColor(10, 200, 30);
    p->addSeries(extra);
    EXPECT_LE(p->series(3)->pen().widthF(), 1.0);

    ASSERT_TRUE(rig.settled(p));
    EXPECT_EQ(p->series(1)->pen(), full);
    EXPECT_EQ(p->series(3)->pen().color(), QColor(10, 200, 30));
    EXPECT_EQ(p->series(3)->pen().widthF(), full.widthF());
    EXPECT_TRUE(p->chartView()->renderHints() & QPainter::Antialiasing);
}

TEST(LogPlotMotion, AHeldPaintIsReleasedWhenTheDetailIsLate) {
    Rig rig;
    LogPlotPanel* p = rig.panel();
    ASSERT_TRUE(rig.settled(p));
    QWidget* vp = p->chartView()->viewport();
    ASSERT_TRUE(vp->updatesEnabled());
    rig.source->delay_ms = 400;
    const auto start = std::chrono::steady_clock::now();
    rig.time.pan(0.02);
    EXPECT_FALSE(vp->updatesEnabled());  // waiting for the detail
    ASSERT_TRUE(waitFor([&] { return vp->updatesEnabled(); }, 1000));
    const double held_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    EXPECT_FALSE(p->dataCurrent());  // the moved axis is drawn before the late detail
    EXPECT_LT(held_ms, 300.0);
    rig.source->delay_ms = 0;
    ASSERT_TRUE(rig.settled(p));
    EXPECT_TRUE(vp->updatesEnabled());
}

TEST(LogPlotMotion, PanningKeepsTheDataInRangeAndSettlesToAFreshFetch) {
    Rig rig;
    LogPlotPanel* p = rig.panel();
    rig.time.setView(100.0, 400.0);
    ASSERT_TRUE(rig.settled(p));
    for (int k = 0; k < 40; ++k) {
        rig.time.pan(0.02);
        ASSERT_TRUE(rig.current(p));
        const auto [lo, hi] = p->yRange();
        for (int ch : {1, 2}) {
            for (const auto& pt : p->series(ch)->points()) {
                if (pt.x() >= rig.time.viewStart() && pt.x() <= rig.time.viewEnd()) {
                    ASSERT_GE(pt.y(), lo) << "step " << k;
                    ASSERT_LE(pt.y(), hi) << "step " << k;
                }
            }
        }
    }
    ASSERT_TRUE(rig.settled(p));
    // At rest: the full detail, equal to a fresh fetch of the same window and width…
    const FetchRequest& last = p->lastRequest();
    EXPECT_EQ(last.columns, last.exact_columns);
    EXPECT_NEAR(last.t0_s, rig.time.viewStart() - 0.02 * rig.time.viewSpan(), 1e-9);
    EXPECT_NEAR(last.t1_s, rig.time.viewEnd() + 0.02 * rig.time.viewSpan(), 1e-9);
    for (int ch : {1, 2}) {
        EXPECT_EQ(p->series(ch)->points(), fetchTrace(*rig.source, ch, last).points) << ch;
    }
    // …and the y range fitted to it again (5 % padding), not the one kept while moving.
    double lo = 1e300;
    double hi = -1e300;
    for (int ch : {1, 2}) {
        for (const auto& pt : p->series(ch)->points()) {
            if (pt.x() >= rig.time.viewStart() && pt.x() <= rig.time.viewEnd()) {
                lo = std::min(lo, pt.y());
                hi = std::max(hi, pt.y());
            }
        }
    }
    const auto [ylo, yhi] = p->yRange();
    EXPECT_NEAR(ylo, lo - 0.05 * (hi - lo), 1e-9);
    EXPECT_NEAR(yhi, hi + 0.05 * (hi - lo), 1e-9);
}

TEST(LogPlotMotion, TheReadoutIsNotReadAgainOnPans) {
    Rig rig;
    LogPlotPanel* p = rig.panel();
    ASSERT_TRUE(rig.settled(p));  // 600 s: the chunk summaries, no samples read
    rig.time.setCursor(250.0);
    const QString shown = p->readoutTable()->item(0, 1)->text();
    const auto [lo, hi] = p->yRange();
    ASSERT_EQ(shown, formatPlotValue(*p->valueAt(1, 250.0), hi - lo));
    const int reads = rig.source->sample_calls.load();
    for (int k = 0; k < 5; ++k) {
        rig.time.pan(-0.02);
        ASSERT_TRUE(rig.current(p));
    }
    EXPECT_EQ(rig.source->sample_calls.load(), reads);
    EXPECT_EQ(p->readoutTable()->item(0, 1)->text(), shown);
    // Moving the cursor reads it again.
    rig.time.setCursor(251.0);
    EXPECT_GT(rig.source->sample_calls.load(), reads);
    EXPECT_EQ(p->readoutTable()->item(0, 1)->text(),
              formatPlotValue(*p->valueAt(1, 251.0), p->yRange().second - p->yRange().first));
}

}  // namespace
