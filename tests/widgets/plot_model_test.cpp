// The plot model both plot stacks share (widgets/plot_model): one palette, one event style
// table with one parse from the recorded kind strings, and a landing that looks the same in a
// live plot dock and in the log viewer.
#include <gtest/gtest.h>

#include <QApplication>
#include <QBrush>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QPen>
#include <QtCharts/QChart>
#include <cmath>
#include <set>

#include "tests/widgets/log_viewer_source_fixture.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/plot/plot_panel.hpp"
#include "widgets/plot_model/decimate.hpp"
#include "widgets/plot_model/palette.hpp"
#include "widgets/plot_model/plot_event.hpp"
#include "widgets/plot_model/time_series.hpp"

namespace ns::widgets {
namespace {

TEST(TimeSeries, UnboundedKeepsEverySampleAndAnswersRanges) {
    QList<QPointF> pts;
    for (int i = 0; i < 1000; ++i) {
        pts.append(QPointF(i * 0.01, std::sin(i * 0.01)));
    }
    pts[500].setY(std::nan(""));  // a damaged value is no extreme
    const TimeSeries s = TimeSeries::fromPoints(pts);
    EXPECT_FALSE(s.bounded());
    ASSERT_EQ(s.size(), 1000u);
    EXPECT_EQ(s.lowerBound(1.0), 100u);
    EXPECT_EQ(s.upperBound(1.0), 101u);
    EXPECT_EQ(s.upperBound(100.0), 1000u);
    const ValueRange r = s.valueRange(1.0, 2.0);
    ASSERT_TRUE(r.valid);
    EXPECT_DOUBLE_EQ(r.min, std::sin(1.0));
    EXPECT_DOUBLE_EQ(r.max, std::sin(1.57));  // the sample nearest the peak
    const ValueRange all = s.valueRange(-1.0, 100.0);
    EXPECT_TRUE(std::isfinite(all.min) && std::isfinite(all.max));
    EXPECT_FALSE(s.valueRange(20.0, 30.0).valid);
    EXPECT_EQ(s.points().size(), 1000);
    EXPECT_DOUBLE_EQ(s.points(9.99).back().x(), 0.0);
}

TEST(TimeSeries, PointsAndTheStoreDecimateAlike) {
    QList<QPointF> pts;
    for (int i = 0; i < 20000; ++i) {
        pts.append(QPointF(i * 0.001, std::sin(i * 0.013) + (i % 97 == 0 ? 3.0 : 0.0)));
    }
    DecimateRequest req;
    req.t0_s = 2.0;
    req.t1_s = 17.0;
    req.columns = 300;
    req.left_context = false;
    QList<QPointF> from_points;
    QList<QPointF> from_store;
    const ValueRange a = decimateMinMax(pts, req, from_points);
    const ValueRange b = decimateMinMax(TimeSeries::fromPoints(pts), req, from_store);
    EXPECT_EQ(from_points, from_store);
    EXPECT_LE(from_points.size(), 2 * req.columns);
    EXPECT_DOUBLE_EQ(a.min, b.min);
    EXPECT_DOUBLE_EQ(a.max, b.max);
}

TEST(TimeSeries, ARingAnswersOverWhatItStillHolds) {
    TimeSeries ring(100);
    for (int i = 0; i < 250; ++i) {
        ring.push(i, i);
    }
    EXPECT_TRUE(ring.bounded());
    ASSERT_EQ(ring.size(), 100u);
    EXPECT_DOUBLE_EQ(ring.at(0).time_s, 150.0);
    const ValueRange r = ring.valueRange(0.0, 1000.0);
    EXPECT_DOUBLE_EQ(r.min, 150.0);
    EXPECT_DOUBLE_EQ(r.max, 249.0);
    ring.clear();
    EXPECT_TRUE(ring.empty());
    EXPECT_TRUE(ring.push(3.0, 1.0));
}

TEST(Palette, SeriesColoursCycleAndAreDistinct) {
    std::set<QRgb> seen;
    for (int i = 0; i < 10; ++i) {
        seen.insert(seriesColor(i).rgb());
    }
    EXPECT_EQ(seen.size(), 10u);
    EXPECT_EQ(seriesColor(0), QColor(31, 119, 180));
    EXPECT_EQ(seriesColor(10), seriesColor(0));
    EXPECT_EQ(seriesColor(-1), seriesColor(9));
    EXPECT_NE(vehicleColor(0, false), vehicleColor(1, false));
    EXPECT_EQ(vehicleColor(0, false).hsvHue(), vehicleColor(0, true).hsvHue());
    EXPECT_GT(vehicleColor(0, true).value(), vehicleColor(0, false).value());
}

TEST(EventStyle, EveryRecordedKindParsesAndRoundTrips) {
    for (const char* key :
         {"takeoff", "landing", "collision", "estop", "link_lost", "link_up", "mode", "note"}) {
        const EventKind k = eventKindFromString(QString::fromLatin1(key));
        EXPECT_NE(k, EventKind::Other) << key;
        EXPECT_STREQ(eventKindKey(k), key);
    }
    EXPECT_EQ(eventKindFromString(u"landing"), EventKind::Landing);
    EXPECT_EQ(eventKindFromString(u"estop"), EventKind::EmergencyStop);
}

TEST(EventStyle, AnUnknownKindIsNeutralUnderItsOwnName) {
    const PlotEvent e =
        recordedEvent(3.0, 2, QStringLiteral("battery_low"), QStringLiteral("3.1 V"));
    EXPECT_EQ(e.kind, EventKind::Other);
    EXPECT_EQ(eventLabel(e), QStringLiteral("battery_low cf2"));
    PlotEvent named = e;
    named.vehicle_name = QStringLiteral("cf9");  // the roster's name wins over the id
    EXPECT_EQ(eventLabel(named), QStringLiteral("battery_low cf9"));
    EXPECT_EQ(eventStyle(e.kind).color, eventStyle(EventKind::Note).color);
    EXPECT_EQ(eventKindFromString(u""), EventKind::Other);
    const PlotEvent station = recordedEvent(1.0, -1, QStringLiteral("estop"), {});
    EXPECT_EQ(eventLabel(station), QStringLiteral("e-stop"));
}

// The visible marker label of a chart: its text and colour.
std::pair<QString, QColor> markerLabel(QChart* chart) {
    for (QGraphicsItem* item : chart->childItems()) {
        auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item);
        if (text != nullptr && text->isVisible() && !text->text().isEmpty()) {
            return {text->text(), text->brush().color()};
        }
    }
    return {};
}

// The pen of the first visible line (no time cursor is set: only markers are lines).
QPen markerPen(QChart* chart) {
    for (QGraphicsItem* item : chart->childItems()) {
        auto* line = dynamic_cast<QGraphicsLineItem*>(item);
        if (line != nullptr && line->isVisible()) {
            return line->pen();
        }
    }
    return {};
}

TEST(EventStyle, ALandingLooksTheSameLiveAndInTheViewer) {
    test::testApp();
    // Live: the firmware's event.landing counter steps up.
    TelemetryModel model;
    PlotPanel live(&model);
    live.setFrameRate(0);
    PlotPanelSpec spec;
    TraceSpec t;
    t.vehicle = 1;
    t.variable = QStringLiteral("stateEstimate.z");
    spec.traces << t;
    live.setSpec(spec);
    live.resize(600, 400);
    live.show();
    for (int i = 0; i < 300; ++i) {
        model.push(1, t.variable, i * 0.01, 0.5);
    }
    model.push(1, QStringLiteral("event.landing"), 1.0, 0.0);
    model.push(1, QStringLiteral("event.landing"), 2.0, 1.0);
    QApplication::processEvents();
    live.renderFrame();
    ASSERT_EQ(live.visibleMarkerCount(), 1);

    // Viewer: the recorder's "landing" event.
    auto source = std::make_shared<test::VectorSource>(50);
    source->set(1, test::sineSamples(0.0, 10.0, 100.0, 0.5, 1.0));
    LogTimeModel time;
    time.setFullRange(0.0, 10.0);
    LogFetcher fetcher(source);
    fetcher.setSynchronous(true);
    LogPlotPanel viewer(&time, &fetcher);
    LogSeriesSpec s;
    s.channel = 1;
    s.vehicle = 1;
    viewer.addSeries(s);
    viewer.resize(600, 400);
    viewer.show();
    viewer.setEvents(
        {recordedEvent(2.0, 1, QStringLiteral("landing"), QStringLiteral("fsm landed"))});
    QApplication::processEvents();
    ASSERT_EQ(viewer.visibleMarkerCount(), 1);

    const auto [live_text, live_color] = markerLabel(live.chart());
    const auto [log_text, log_color] = markerLabel(viewer.chart());
    EXPECT_EQ(live_text, QStringLiteral("landing cf1"));
    EXPECT_EQ(live_text, log_text);
    EXPECT_EQ(live_color, eventStyle(EventKind::Landing).color);
    EXPECT_EQ(live_color, log_color);
    EXPECT_EQ(markerPen(live.chart()), markerPen(viewer.chart()));
    EXPECT_EQ(markerPen(live.chart()).color(), eventStyle(EventKind::Landing).color);
}

}  // namespace
}  // namespace ns::widgets
