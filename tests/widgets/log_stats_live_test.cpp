// Live statistics of the log viewer: after a view change, a scale edit or a new choice of traces
// the shown numbers equal a direct computation over the new range without anything pressed;
// they are computed off the GUI thread, debounced, and a superseded request is never shown.
#include <gtest/gtest.h>

#include <QApplication>
#include <QTableWidget>
#include <QThread>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>

#include "tests/widgets/log_viewer_source_fixture.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/log_viewer/log_stats_worker.hpp"
#include "widgets/log_viewer/log_viewer_widget.hpp"

namespace {

using namespace ns::widgets;
using ns::widgets::test::sineSamples;
using ns::widgets::test::testApp;
using ns::widgets::test::VectorSource;
using ns::widgets::test::waitFor;

// Counts the sample reads made on the GUI thread, and can be slowed down per read.
class WatchedSource : public VectorSource {
public:
    using VectorSource::VectorSource;
    QList<QPointF> samples(int channel, double t0, double t1) const override {
        if (QThread::currentThread() == QCoreApplication::instance()->thread()) {
            ++gui_reads;
        }
        ++reads_of[channel % 8];
        if (delay_ms > 0) {
            QThread::msleep(delay_ms);
        }
        return VectorSource::samples(channel, t0, t1);
    }
    mutable std::atomic<int> gui_reads{0};
    mutable std::array<std::atomic<int>, 8> reads_of{};
    std::atomic<int> delay_ms{0};
};

// What the statistics should be, written out independently of log_stats.cpp: n, mean and max of
// the shown values of `a` over [t0, t1], and the RMSE of a against b linearly interpolated.
struct Direct {
    int n = 0;
    double mean = 0.0;
    double max = -1e300;
    int pairs = 0;
    double rmse = 0.0;
};
Direct direct(const QList<QPointF>& a, const QList<QPointF>& b, double t0, double t1,
              double scale = 1.0, double offset = 0.0) {
    Direct d;
    double sum = 0.0;
    double sq = 0.0;
    QList<QPointF> bw;
    for (const auto& p : b) {
        if (p.x() >= t0 && p.x() <= t1) {
            bw.append(p);
        }
    }
    qsizetype k = 1;
    for (const auto& p : a) {
        if (p.x() < t0 || p.x() > t1) {
            continue;
        }
        const double v = p.y() * scale + offset;
        sum += v;
        d.max = std::max(d.max, v);
        ++d.n;
        while (k < bw.size() && bw[k].x() < p.x()) {
            ++k;
        }
        if (k < bw.size() && bw[k - 1].x() <= p.x()) {
            const double w = (p.x() - bw[k - 1].x()) / (bw[k].x() - bw[k - 1].x());
            const double e = v - (bw[k - 1].y() + w * (bw[k].y() - bw[k - 1].y()));
            sq += e * e;
            ++d.pairs;
        }
    }
    d.mean = sum / d.n;
    d.rmse = std::sqrt(sq / d.pairs);
    return d;
}

struct Rig {
    std::shared_ptr<WatchedSource> source = std::make_shared<WatchedSource>(50);
    std::unique_ptr<LogViewerWidget> viewer;
    LogPlotPanel* panel = nullptr;

    Rig() {
        testApp();
        // x at 100 Hz with a slow drift (so windows differ), its setpoint at 50 Hz, 0.2 above.
        source->set(1, sineSamples(0.0, 600.0, 100.0, 0.004, 1.0));
        source->set(2, sineSamples(0.0, 600.0, 50.0, 0.004, 1.0, 0.2));
        viewer = std::make_unique<LogViewerWidget>(source);
        viewer->resize(1400, 800);
        viewer->setLog({{0, "cf0"}},
                       {{1, 0, "cf0", "stateEstimate.x", "m", "telemetry"},
                        {2, 0, "cf0", "ctrltarget.x", "m", "telemetry"}},
                       {}, 0.0, 600.0);
        viewer->show();
        panel = viewer->addPanel();
        viewer->plotChannel(1, panel);
        viewer->plotChannel(2, panel);
    }
    bool settle() {
        return waitFor([&] {
            return viewer->statsCurrent() && viewer->dataCurrent() && viewer->fetcher()->idle();
        });
    }
};

void expectShows(const LogStatsView* stats, const Direct& d) {
    EXPECT_EQ(stats->stats(0).n, d.n);
    EXPECT_NEAR(stats->stats(0).mean, d.mean, 1e-9);
    EXPECT_DOUBLE_EQ(stats->stats(0).max, d.max);
    ASSERT_TRUE(stats->rmse().has_value());
    EXPECT_NEAR(stats->rmse()->pairs, d.pairs, 1);
    EXPECT_NEAR(stats->rmse()->rmse, d.rmse, 1e-3);
}

TEST(LogStatsLive, FollowTheVisibleRangeWithoutAsking) {
    Rig rig;
    auto* stats = rig.viewer->statsView();
    rig.viewer->timeModel()->setView(50.0, 170.0);
    ASSERT_TRUE(rig.settle());
    const Direct first = direct(rig.source->data(1), rig.source->data(2), 50.0, 170.0);
    expectShows(stats, first);
    EXPECT_NEAR(stats->rmse()->rmse, 0.2, 0.05);

    // Pan and zoom: nothing pressed, the numbers become those of the new window.
    const int gui_reads = rig.source->gui_reads;
    rig.viewer->timeModel()->setView(420.0, 480.0);
    EXPECT_TRUE(stats->updating());
    ASSERT_TRUE(rig.settle());
    const Direct second = direct(rig.source->data(1), rig.source->data(2), 420.0, 480.0);
    expectShows(stats, second);
    EXPECT_GT(std::abs(second.mean - first.mean), 0.1);  // the windows really differ
    EXPECT_NE(stats->stats(0).n, first.n);
    EXPECT_TRUE(stats->rangeText().contains(QStringLiteral("420")));
    // Every sample read for them was made off the GUI thread.
    EXPECT_EQ(rig.source->gui_reads, gui_reads);
}

TEST(LogStatsLive, FollowAScaleEditAndTheChosenTraces) {
    Rig rig;
    auto* stats = rig.viewer->statsView();
    rig.viewer->timeModel()->setView(100.0, 200.0);
    ASSERT_TRUE(rig.settle());
    // Scale 2 typed into the readout (column 3), as a user does.
    rig.panel->readoutTable()->item(0, 3)->setText(QStringLiteral("2"));
    EXPECT_TRUE(stats->updating());
    ASSERT_TRUE(rig.settle());
    const Direct scaled = direct(rig.source->data(1), rig.source->data(2), 100.0, 200.0, 2.0);
    expectShows(stats, scaled);
    // B − A instead of A − B: the setpoint's 50 Hz times are paired now.
    rig.panel->readoutTable()->item(0, 3)->setText(QStringLiteral("1"));
    stats->setTraces(1, 0);
    ASSERT_TRUE(rig.settle());
    const Direct swapped = direct(rig.source->data(2), rig.source->data(1), 100.0, 200.0);
    ASSERT_TRUE(stats->rmse().has_value());
    EXPECT_NEAR(stats->rmse()->pairs, swapped.pairs, 1);
    EXPECT_NEAR(stats->rmse()->rmse, swapped.rmse, 1e-3);
    EXPECT_LT(stats->rmse()->pairs, scaled.pairs);  // 50 Hz A: about half the pairs
}

TEST(LogStatsLive, ARestlessViewAsksOnceItRests) {
    Rig rig;
    rig.viewer
        ->hide();  // no painting between the steps: their spacing is the test's, not a paint's
    rig.viewer->timeModel()->setView(0.0, 60.0);
    ASSERT_TRUE(rig.settle());
    const uint64_t before = rig.viewer->statsWorker()->latest();
    // Twenty pan steps 10 ms apart, well inside the debounce time.
    for (int i = 0; i < 20; ++i) {
        rig.viewer->timeModel()->pan(0.05);
        const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(10);
        while (std::chrono::steady_clock::now() < end) {
            QCoreApplication::processEvents();
        }
    }
    ASSERT_TRUE(rig.settle());
    const uint64_t asked = rig.viewer->statsWorker()->latest() - before;
    EXPECT_GE(asked, 1u);
    EXPECT_LE(asked, 3u) << "a request per pan step would be 20";
    const double t0 = rig.viewer->timeModel()->viewStart();
    const double t1 = rig.viewer->timeModel()->viewEnd();
    expectShows(rig.viewer->statsView(), direct(rig.source->data(1), rig.source->data(2), t0, t1));
}

TEST(LogStatsWorker, OnlyTheNewestRequestIsDeliveredAndAStaleOneStopsEarly) {
    testApp();
    auto source = std::make_shared<WatchedSource>(50);
    source->set(1, sineSamples(0.0, 3600.0, 100.0, 0.01, 1.0));  // 360 k samples: 18 slices
    source->set(2, sineSamples(0.0, 3600.0, 100.0, 0.02, 1.0));
    source->delay_ms = 20;
    LogStatsWorker worker(source);
    QList<StatsResult> got;
    QObject::connect(&worker, &LogStatsWorker::computed, [&](const StatsResult& r) {
        EXPECT_EQ(r.generation, worker.latest());
        got.append(r);
    });
    StatsRequest old_req;
    old_req.t0_s = 0.0;
    old_req.t1_s = 3600.0;
    old_req.series = {{1, QStringLiteral("x"), {}}};
    const uint64_t g1 = worker.submit(old_req);
    // Let the old one start, then supersede it.
    ASSERT_TRUE(waitFor([&] { return source->reads_of[1] > 0; }));
    StatsRequest new_req;
    new_req.t0_s = 10.0;
    new_req.t1_s = 20.0;
    new_req.series = {{2, QStringLiteral("y"), {}}};
    const uint64_t g2 = worker.submit(new_req);
    EXPECT_GT(g2, g1);
    ASSERT_TRUE(waitFor([&] { return worker.idle() && !got.isEmpty(); }));
    waitFor([] { return false; }, 100);  // anything else queued would arrive now
    ASSERT_EQ(got.size(), 1);
    EXPECT_EQ(got[0].generation, g2);
    EXPECT_EQ(got[0].request, new_req);
    ASSERT_EQ(got[0].stats.size(), 1);
    EXPECT_EQ(got[0].stats[0].n, 1001);  // 10 s at 100 Hz, both ends included
    EXPECT_LT(source->reads_of[1], 10) << "the superseded request read on (18 slices)";
}

TEST(LogStatsWorker, SlicedReadsAreTheSamplesOnceEach) {
    testApp();
    VectorSource source(50);
    source.set(1, sineSamples(0.0, 600.0, 100.0, 0.01, 1.0));  // 60 k: 3 slices
    bool aborted = true;
    // Slice boundaries at 200 s and 400 s fall on sample times.
    const auto sliced = readSliced(source, 1, 0.0, 600.0, {}, &aborted);
    EXPECT_FALSE(aborted);
    EXPECT_EQ(sliced, source.samples(1, 0.0, 600.0));
    const auto part = readSliced(source, 1, 123.45, 456.78, {}, &aborted);
    EXPECT_EQ(part, source.samples(1, 123.45, 456.78));
    int calls = 0;
    readSliced(
        source, 1, 0.0, 600.0, [&] { return ++calls > 1; }, &aborted);
    EXPECT_TRUE(aborted);
}

}  // namespace
