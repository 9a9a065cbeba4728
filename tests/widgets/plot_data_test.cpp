#include <gtest/gtest.h>

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "core/math/quaternion.hpp"
#include "firmware/telemetry.hpp"
#include "tests/widgets/qt_test_app.hpp"
#include "widgets/plot/plot_presets.hpp"
#include "widgets/plot/telemetry_model.hpp"
#include "widgets/plot_model/decimate.hpp"
#include "widgets/plot_model/time_series.hpp"

namespace ns::widgets {
namespace {

TEST(TimeSeries, WrapsKeepingTheNewestInOrder) {
    TimeSeries r(5);
    for (int i = 0; i < 8; ++i) {
        EXPECT_TRUE(r.push(i * 0.1, i));
    }
    ASSERT_EQ(r.size(), 5u);
    for (std::size_t i = 0; i < r.size(); ++i) {
        EXPECT_DOUBLE_EQ(r.at(i).value, 3.0 + i);
    }
    EXPECT_DOUBLE_EQ(r.newest().value, 7.0);
    EXPECT_EQ(r.lowerBound(0.0), 0u);
    EXPECT_EQ(r.lowerBound(0.45), 2u);  // first at t >= 0.45 is sample 5
    EXPECT_EQ(r.lowerBound(10.0), 5u);
}

TEST(TimeSeries, DropsSamplesOlderThanTheNewest) {
    TimeSeries r(4);
    r.push(1.0, 1.0);
    r.push(2.0, 2.0);
    EXPECT_FALSE(r.push(1.5, 9.0));
    EXPECT_EQ(r.size(), 2u);
    EXPECT_TRUE(r.push(2.0, 3.0));  // equal time is fine
    r.clear();
    EXPECT_TRUE(r.empty());
}

// A noisy signal with isolated one-sample spikes, wrapped around the ring a few times.
TimeSeries noisyRing(std::size_t capacity, std::size_t count, double rate_hz) {
    TimeSeries r(capacity);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.2);
    for (std::size_t i = 0; i < count; ++i) {
        const double t = i / rate_hz;
        double v = std::sin(2.0 * t) + noise(rng);
        if (i % 997 == 0) {
            v += (i % 2 == 0) ? 25.0 : -25.0;
        }
        r.push(t, v);
    }
    return r;
}

TEST(Decimate, KeepsMinAndMaxOfEveryColumn) {
    const TimeSeries ring = noisyRing(6000, 15000, 100.0);  // wraps 2.5 times
    DecimateRequest req;
    req.t1_s = ring.newest().time_s;
    req.t0_s = req.t1_s - 40.0;
    req.columns = 150;
    req.x_origin_s = req.t1_s;
    QList<QPointF> out;
    const ValueRange range = decimateMinMax(ring, req, out);
    ASSERT_LE(out.size(), 2 * req.columns + 1);
    // In time order.
    for (int i = 1; i < out.size(); ++i) {
        ASSERT_LE(out[i - 1].x(), out[i].x());
    }
    // Every column's extremes are present, with their own times.
    const double width = (req.t1_s - req.t0_s) / req.columns;
    const std::size_t first = ring.lowerBound(req.t0_s);
    double raw_min = 1e9;
    double raw_max = -1e9;
    for (int c = 0; c < req.columns; ++c) {
        const double c0 = req.t0_s + c * width;
        double lo = 1e9, hi = -1e9, tlo = 0, thi = 0;
        for (std::size_t i = first; i < ring.size(); ++i) {
            const TimedValue& s = ring.at(i);
            const int col = std::clamp(static_cast<int>(std::floor((s.time_s - req.t0_s) / width)),
                                       0, req.columns - 1);
            if (col != c) {
                continue;
            }
            if (s.value < lo) {
                lo = s.value;
                tlo = s.time_s;
            }
            if (s.value > hi) {
                hi = s.value;
                thi = s.time_s;
            }
        }
        ASSERT_LT(lo, 1e9) << "column " << c << " at " << c0 << " has samples";
        const auto has = [&](double t, double v) {
            return std::any_of(out.begin(), out.end(), [&](const QPointF& p) {
                return std::abs(p.x() - (t - req.x_origin_s)) < 1e-9 && p.y() == v;
            });
        };
        EXPECT_TRUE(has(tlo, lo)) << "min of column " << c;
        EXPECT_TRUE(has(thi, hi)) << "max of column " << c;
        raw_min = std::min(raw_min, lo);
        raw_max = std::max(raw_max, hi);
    }
    ASSERT_TRUE(range.valid);
    EXPECT_DOUBLE_EQ(range.min, raw_min);
    EXPECT_DOUBLE_EQ(range.max, raw_max);
    EXPECT_LT(raw_min, -20.0);  // the spikes survived
    EXPECT_GT(raw_max, 20.0);
}

TEST(Decimate, SparseWindowPassesThroughWithScaleAndContext) {
    TimeSeries ring(100);
    for (int i = 0; i < 50; ++i) {
        ring.push(i * 0.1, i);
    }
    DecimateRequest req;
    req.t0_s = 2.0;
    req.t1_s = 4.9;
    req.columns = 400;
    req.x_origin_s = 4.9;
    req.y_scale = 2.0;
    QList<QPointF> out;
    decimateMinMax(ring, req, out);
    const std::size_t first = ring.lowerBound(2.0);
    ASSERT_EQ(out.size(), static_cast<qsizetype>(ring.size() - first + 1));  // + context sample
    EXPECT_DOUBLE_EQ(out.front().y(), ring.at(first - 1).value * 2.0);
    for (std::size_t i = first; i < ring.size(); ++i) {
        const QPointF& p = out[static_cast<qsizetype>(i - first + 1)];
        EXPECT_NEAR(p.x(), ring.at(i).time_s - 4.9, 1e-12);
        EXPECT_DOUBLE_EQ(p.y(), ring.at(i).value * 2.0);
    }
    req.left_context = false;
    decimateMinMax(ring, req, out);
    EXPECT_EQ(out.size(), static_cast<qsizetype>(ring.size() - first));
}

// Vertical distance (in scaled units) from p to the kept polyline at p's x.
double distanceToPolyline(const QList<QPointF>& kept, const QPointF& p, double sx, double sy) {
    for (int k = 1; k < kept.size(); ++k) {
        if (p.x() <= kept[k].x()) {
            const QPointF a = kept[k - 1];
            const QPointF b = kept[k];
            const double u = b.x() > a.x() ? (p.x() - a.x()) / (b.x() - a.x()) : 0.0;
            return std::abs((a.y() + u * (b.y() - a.y()) - p.y()) * sy);
        }
    }
    (void)sx;
    return 1e9;
}

TEST(SimplifyPolyline, DropsOnlyPointsWithinToleranceOfTheResult) {
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (double noise_px : {0.0, 0.3, 3.0}) {
        QList<QPointF> pts;
        const double sx = 1.2;    // px per s
        const double sy = 100.0;  // px per unit
        for (int i = 0; i < 1000; ++i) {
            const double t = i;
            pts << QPointF(t, std::sin(t / 130.0) + noise_px / sy * noise(rng));
        }
        QList<QPointF> out = pts;
        simplifyPolyline(out, sx, sy, 0.5);
        ASSERT_GE(out.size(), 2);
        EXPECT_EQ(out.front(), pts.front());
        EXPECT_EQ(out.back(), pts.back());
        for (int i = 1; i < out.size(); ++i) {
            ASSERT_LT(out[i - 1].x(), out[i].x());
        }
        for (const QPointF& p : pts) {
            ASSERT_LE(distanceToPolyline(out, p, sx, sy), 0.5 + 1e-9) << "noise " << noise_px;
        }
        if (noise_px == 0.0) {
            EXPECT_LT(out.size(), 80) << "a smooth curve needs few points";
        }
        if (noise_px == 3.0) {
            EXPECT_GT(out.size(), 500) << "noise larger than the tolerance is kept";
        }
    }
}

TEST(SimplifyPolyline, KeepsMinMaxColumnsOfASpike) {
    QList<QPointF> pts = {{0, 0}, {1, 0}, {2, 0}, {2.5, 50}, {2.6, -50}, {3, 0}, {4, 0}, {5, 0}};
    simplifyPolyline(pts, 1.0, 1.0, 0.5);
    EXPECT_EQ(pts, (QList<QPointF>{{0, 0}, {2, 0}, {2.5, 50}, {2.6, -50}, {3, 0}, {5, 0}}));
}

TEST(TelemetryModel, SamplesFromAnotherThreadLandInBoundedRings) {
    test::testApp();
    TelemetryModel::Config cfg;
    cfg.history_s = 2.0;
    cfg.rate_hz = 100.0;
    TelemetryModel model(cfg);
    int updates = 0;
    QObject::connect(&model, &TelemetryModel::updated, [&] { ++updates; });
    std::thread producer([&] {
        for (int i = 0; i < 1000; ++i) {
            for (int v = 1; v <= 4; ++v) {
                model.push(v, QStringLiteral("stateEstimate.z"), i * 0.01, v * 1000.0 + i);
            }
        }
    });
    producer.join();
    model.drain();
    EXPECT_EQ(updates, 1);
    for (int v = 1; v <= 4; ++v) {
        const TimeSeries* r = model.ring(v, QStringLiteral("stateEstimate.z"));
        ASSERT_NE(r, nullptr);
        EXPECT_EQ(r->size(), model.ringCapacity());
        EXPECT_EQ(r->size(), 201u);
        EXPECT_DOUBLE_EQ(r->newest().value, v * 1000.0 + 999);
        for (std::size_t i = 1; i < r->size(); ++i) {
            ASSERT_EQ(r->at(i).value, r->at(i - 1).value + 1.0);
        }
    }
    ASSERT_TRUE(model.latestTime().has_value());
    EXPECT_DOUBLE_EQ(*model.latestTime(), 9.99);
    model.drain();
    EXPECT_EQ(updates, 1) << "nothing new, no update";
    EXPECT_EQ(model.ring(5, QStringLiteral("stateEstimate.z")), nullptr);
}

TEST(TelemetryModel, EventCountersBecomeEventsOnlyWhenTheyStep) {
    test::testApp();
    TelemetryModel model;
    const QString land = QStringLiteral("event.landing");
    model.push(2, land, 1.0, 3.0);  // history from before we listened
    model.push(2, land, 2.0, 3.0);
    model.push(2, land, 3.0, 4.0);
    model.push(2, land, 4.0, 4.0);
    model.push(3, QStringLiteral("event.collision"), 1.0, 0.0);
    model.push(3, QStringLiteral("event.collision"), 5.0, 1.0);
    model.pushEvent({6.0, 1, EventKind::EmergencyStop, {}, {}, {}});
    model.drain();
    ASSERT_EQ(model.events().size(), 3u);
    EXPECT_EQ(model.events()[0].kind, EventKind::Landing);
    EXPECT_EQ(model.events()[0].vehicle, 2);
    EXPECT_DOUBLE_EQ(model.events()[0].time_s, 3.0);
    EXPECT_EQ(model.events()[1].kind, EventKind::Collision);
    EXPECT_DOUBLE_EQ(model.events()[1].time_s, 5.0);
    EXPECT_EQ(model.events()[2].kind, EventKind::EmergencyStop);
}

TEST(TelemetryModel, AttitudeQuaternionBecomesEulerAngles) {
    test::testApp();
    TelemetryModel model;
    model.pushAttitude(1, QStringLiteral("attDes"), 0.5, eulerToQuat(0.1f, -0.2f, 0.3f));
    model.drain();
    const TimeSeries* roll = model.ring(1, QStringLiteral("attDes.roll"));
    const TimeSeries* pitch = model.ring(1, QStringLiteral("attDes.pitch"));
    const TimeSeries* yaw = model.ring(1, QStringLiteral("attDes.yaw"));
    ASSERT_TRUE(roll && pitch && yaw);
    EXPECT_NEAR(roll->newest().value, 0.1, 1e-5);
    EXPECT_NEAR(pitch->newest().value, -0.2, 1e-5);
    EXPECT_NEAR(yaw->newest().value, 0.3, 1e-5);
}

TEST(PlotPresets, PlotOnlyVariablesTheFirmwareLogs) {
    for (PlotPreset p : kAllPlotPresets) {
        const PlotPanelSpec spec = plotPreset(p, {1, 2});
        QStringList names;
        for (const TraceSpec& t : spec.traces) {
            names << t.variable;
        }
        for (const XYTraceSpec& t : spec.xy_traces) {
            names << t.x_variable << t.y_variable;
        }
        ASSERT_FALSE(names.isEmpty()) << plotPresetName(p);
        for (const QString& n : names) {
            EXPECT_NE(fw::findLogVar(n.toLatin1().constData()), nullptr)
                << plotPresetName(p) << ": " << n.toStdString();
        }
        // Both vehicles are in every preset.
        int v1 = 0, v2 = 0;
        for (const TraceSpec& t : spec.traces) {
            (t.vehicle == 1 ? v1 : v2)++;
        }
        for (const XYTraceSpec& t : spec.xy_traces) {
            (t.vehicle == 1 ? v1 : v2)++;
        }
        EXPECT_EQ(v1, v2) << plotPresetName(p);
        EXPECT_GT(v1, 0);
    }
}

}  // namespace
}  // namespace ns::widgets
