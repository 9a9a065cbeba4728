// `nanoswarm --render` (app/ui/viewer_cli.hpp) over logs with nothing to draw, impossible times
// and a truncated file: a figure without data is an error (exit 1), not a blank PNG; a damaged
// log is drawn from what could be read and its recovery report is handed on.
#ifdef NANOSWARM_HAVE_UI
#include <gtest/gtest.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QImage>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>

#include "app/recorder/log_writer.hpp"
#include "app/ui/log_viewer_window.hpp"
#include "app/ui/viewer_cli.hpp"
#include "tests/recorder/log_db.hpp"
#include "tests/recorder/log_reader_fixture.hpp"
#include "widgets/log_viewer/log_time_model.hpp"
#include "widgets/log_viewer/log_viewer_widget.hpp"

namespace {

QApplication& app() {
    static int argc = 1;
    static char name[] = "test_recorder";
    static char* argv[] = {name, nullptr};
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    static QApplication* a = new QApplication(argc, argv);
    return *a;
}

// How much the figure varies: a blank chart is nearly one colour.
double greyStdDev(const QImage& image) {
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    double sum = 0, sum2 = 0;
    const double n = double(img.width()) * img.height();
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width(); ++x) {
            const double g = qGray(img.pixel(x, y)) / 255.0;
            sum += g;
            sum2 += g * g;
        }
    }
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// Position of cf1 for the first 5 s; a note at 60 s makes the recording 60 s long.
void writeShortFlight(const std::string& path, bool absurd) {
    ns::rec::test::FixtureLog log(path, false);
    log.vehicle(0, "cf1");
    for (const char* axis : {"x", "y", "z"}) {
        const int c = log.channel(0, std::string("stateEstimate.") + axis, "m", "telemetry");
        log.samples(c, ns::rec::test::wiggle(0.0, 5.0, 100.0, axis[0]));
        if (absurd) {
            log.samples(c, {{1e9, 1.0f}});
            log.samples(c, {{-1e300, 1.0f}});
        }
    }
    log.event(60.0, -1, "note", "end");
    if (absurd) {
        log.event(1e300, -1, "note", "far future");
        log.event(-1e300, -1, "note", "far past");
    }
}

struct Render {
    int rc = -1;
    QString error;
    ns::ui::FigureInfo info;
    QImage image;
};

Render render(const QString& log, const QStringList& extra, const QString& out) {
    app();
    QCommandLineParser parser;
    ns::ui::addViewerOptions(parser);
    EXPECT_TRUE(parser.parse(QStringList{QStringLiteral("nanoswarm"), QStringLiteral("--render"),
                                         log, QStringLiteral("--out"), out} +
                             extra));
    Render r;
    r.rc = ns::ui::runViewerCli(parser).value_or(-1);
    QString ignored;
    const auto request = ns::ui::figureRequestFrom(parser, &ignored, &r.error);
    if (request) {
        r.image = ns::ui::renderLogFigure(*request, &r.error, &r.info);
    }
    return r;
}

}  // namespace

TEST(ViewerRender, AWindowWithoutDataExitsNonZeroWithAMessage) {
    rectest::TempDir dir;
    const auto log = dir.file("short.nslog");
    writeShortFlight(log, false);
    const QString out = QString::fromStdString(dir.file("empty.png"));
    const Render empty = render(QString::fromStdString(log),
                                {QStringLiteral("--from"), QStringLiteral("20"),
                                 QStringLiteral("--to"), QStringLiteral("40")},
                                out);
    EXPECT_EQ(empty.rc, 1);
    EXPECT_FALSE(QFile::exists(out));
    EXPECT_TRUE(empty.image.isNull());
    EXPECT_TRUE(empty.error.contains(QStringLiteral("no samples"))) << empty.error.toStdString();
    // The window with the flight draws.
    const Render full = render(QString::fromStdString(log),
                               {QStringLiteral("--from"), QStringLiteral("0"),
                                QStringLiteral("--to"), QStringLiteral("5")},
                               out);
    EXPECT_EQ(full.rc, 0) << full.error.toStdString();
    EXPECT_GT(greyStdDev(full.image), 0.05);
}

// Chunks and events at 1e9 s and ±1e300 s: the figure shows the flight's real 60 s (it was a
// blank chart over ±1e300 s, exit 0), quickly, and says what it skipped.
TEST(ViewerRender, AbsurdTimesAreSkippedAndTheFigureShowsTheFlight) {
    rectest::TempDir dir;
    const auto log = dir.file("absurd.nslog");
    writeShortFlight(log, true);
    const QString out = QString::fromStdString(dir.file("absurd.png"));
    const auto t0 = std::chrono::steady_clock::now();
    const Render r = render(QString::fromStdString(log), {}, out);
    const double took_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.rc, 0) << r.error.toStdString();
    EXPECT_LT(took_s, 10.0);
    EXPECT_NEAR(r.info.t0_s, 0.0, 1e-6);
    EXPECT_NEAR(r.info.t1_s, 60.0, 1e-6);
    EXPECT_GT(greyStdDev(r.image), 0.05);
    EXPECT_TRUE(r.info.warning.contains(QStringLiteral("impossible times")))
        << r.info.warning.toStdString();
}

// Three position channels at 100 Hz for 60 s, a commit a second, cut to 90 %.
static void writeTruncatedFlight(const std::string& log) {
    {
        auto w = ns::rec::LogWriter::create(log, {});
        if (!w) {
            ADD_FAILURE() << "cannot create " << log;
            return;
        }
        const int v = w->addVehicle({"cf1", "", 1});
        int c[3];
        for (int k = 0; k < 3; ++k) {
            c[k] = w->channel(v, std::string("stateEstimate.") + "xyz"[k], "m",
                              ns::rec::ChannelKind::Telemetry);
        }
        for (int i = 0; i < 6000; ++i) {
            for (int k = 0; k < 3; ++k) {
                w->sample(c[k], 0.01 * i, std::sin(0.01 * i + k));
            }
            if (i % 100 == 0) {
                w->flush();
            }
        }
        w->close();
    }
    std::filesystem::resize_file(log, std::filesystem::file_size(log) * 9 / 10);
}

// A log cut to 90 %: drawn from what could be read, the report handed on.
TEST(ViewerRender, TruncatedLogIsDrawnFromWhatCouldBeRead) {
    rectest::TempDir dir;
    const auto log = dir.file("cut.nslog");
    writeTruncatedFlight(log);
    const QString out = QString::fromStdString(dir.file("cut.png"));
    const Render r = render(QString::fromStdString(log), {}, out);
    EXPECT_EQ(r.rc, 0) << r.error.toStdString();
    EXPECT_GT(greyStdDev(r.image), 0.05);
    EXPECT_TRUE(r.info.warning.contains(QStringLiteral("truncated")))
        << r.info.warning.toStdString();
}

// The log viewer opens the same file (it said "database disk image is malformed") and its
// status line says what was recovered.
TEST(ViewerRender, TheViewerOpensATruncatedLogAndSaysSo) {
    app();
    rectest::TempDir dir;
    const auto log = dir.file("cut.nslog");
    writeTruncatedFlight(log);
    ns::ui::LogViewerWindow w;
    QString why;
    ASSERT_TRUE(w.openLog(QString::fromStdString(log), &why, true)) << why.toStdString();
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("damaged file")))
        << w.statusText().toStdString();
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("recovered")))
        << w.statusText().toStdString();
}

// The widest range a log can have (events at ±9.9e6 s, 5 s of data): the viewer opens it, shows
// the whole recording and zooms into the data without a loop that walks the 2e7 s.
TEST(ViewerRender, TheViewerShowsTheWidestPossibleRangeInBoundedTime) {
    app();
    rectest::TempDir dir;
    const auto log = dir.file("wide.nslog");
    {
        ns::rec::test::FixtureLog more(log, false);
        more.vehicle(0, "cf1");
        const int c = more.channel(0, "stateEstimate.x", "m", "telemetry");
        more.samples(c, ns::rec::test::wiggle(0.0, 5.0, 100.0, 0.0));
        more.event(-9.9e6, -1, "note", "far past");
        more.event(9.9e6, -1, "note", "far future");
    }
    const auto t0 = std::chrono::steady_clock::now();
    ns::ui::LogViewerWindow w;
    QString why;
    ASSERT_TRUE(w.openLog(QString::fromStdString(log), &why, true)) << why.toStdString();
    w.show();
    for (int i = 0; i < 20; ++i) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    ASSERT_NE(w.viewer(), nullptr);
    w.viewer()->timeModel()->showAll();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    w.viewer()->timeModel()->setView(0.0, 5.0);
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    const double took_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(took_s, 10.0);
    EXPECT_NEAR(w.viewer()->timeModel()->viewEnd(), 5.0, 1e-6);
}

#endif
