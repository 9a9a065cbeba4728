// The log viewer window and its command line over files written by the real recorder
// (offscreen): open, first plot, CSV and PNG export of the visible range, clear refusal of bad
// files, damaged chunks reported, drag-and-drop, File → Open log… in the console, --render.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <QCommandLineParser>
#include <QFile>
#include <QImage>
#include <QLineSeries>
#include <QMenu>
#include <QMimeData>
#include <QTextStream>
#include <QTreeWidget>
#include <QUrl>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "app/recorder/log_reader.hpp"
#include "app/recorder/log_writer.hpp"
#include "app/ui/log_viewer_window.hpp"
#include "app/ui/viewer_cli.hpp"
#include "tests/app/console_fixture.hpp"

namespace {

using console::app;
using console::TempDir;
using console::waitFor;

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

// Two vehicles flying circles for 30 s, recorded with the station's LogWriter.
std::string writeFlight(const std::filesystem::path& dir, bool close = true) {
    const std::string path = (dir / "flight.nslog").string();
    std::string error;
    ns::rec::WriterOptions opt;
    opt.source = "sim";
    auto w = ns::rec::LogWriter::create(path, opt, &error);
    EXPECT_TRUE(w) << error;
    for (int v = 0; v < 2; ++v) {
        const int id = w->addVehicle({"cf" + std::to_string(v), "", v});
        const int x = w->channel(id, "stateEstimate.x", "m", ns::rec::ChannelKind::Telemetry);
        const int y = w->channel(id, "stateEstimate.y", "m", ns::rec::ChannelKind::Telemetry);
        const int z = w->channel(id, "stateEstimate.z", "m", ns::rec::ChannelKind::Telemetry);
        const int dx = w->channel(id, "ctrltarget.x", "m", ns::rec::ChannelKind::Telemetry);
        const int dy = w->channel(id, "ctrltarget.y", "m", ns::rec::ChannelKind::Telemetry);
        const int dz = w->channel(id, "ctrltarget.z", "m", ns::rec::ChannelKind::Telemetry);
        for (int i = 0; i < 3000; ++i) {
            const double t = i * 0.01;
            const double a = 0.4 * t + v;
            w->sample(x, t, std::cos(a) + 0.01 * std::sin(40 * t));
            w->sample(y, t, std::sin(a));
            w->sample(z, t, std::min(1.0, t / 3.0));
            w->sample(dx, t, std::cos(a));
            w->sample(dy, t, std::sin(a));
            w->sample(dz, t, 1.0);
        }
        w->event(1.0, id, "takeoff");
        w->event(28.0, id, "landing");
    }
    w->event(15.0, -1, "note", "half way");
    if (close) {
        w->close();
    } else {
        w->flush();
    }
    EXPECT_TRUE(w->ok()) << w->error();
    return path;
}

TEST(LogViewerWindow, OpensARecordingAndShowsTheFirstPlot) {
    app();
    TempDir dir;
    const auto path = writeFlight(dir.path);
    ns::ui::LogViewerWindow w;
    w.show();
    QString why;
    ASSERT_TRUE(w.openLog(QString::fromStdString(path), &why, true)) << why.toStdString();
    ASSERT_NE(w.viewer(), nullptr);
    ASSERT_EQ(w.viewer()->panels().size(), 1);  // the Position preset of cf0
    auto* panel = w.viewer()->panels().front();
    EXPECT_EQ(panel->seriesSpecs().size(), 6);
    ASSERT_TRUE(waitFor([&] { return w.viewer()->dataCurrent(); }, 5000));
    EXPECT_GT(panel->series(panel->seriesSpecs().front().channel)->count(), 100);
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("2 vehicles")))
        << w.statusText().toStdString();
    EXPECT_FALSE(w.statusText().contains(QStringLiteral("not closed cleanly")));
    EXPECT_GT(greyStdDev(panel->renderImage()), 0.05);
}

TEST(LogViewerWindow, ExportsTheVisibleRangeAsCsvAndThePanelAsPng) {
    app();
    TempDir dir;
    const auto path = writeFlight(dir.path);
    ns::ui::LogViewerWindow w;
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(w.openLog(QString::fromStdString(path), nullptr, true));
    w.viewer()->timeModel()->setView(10.0, 12.0);
    ASSERT_TRUE(waitFor([&] { return w.viewer()->dataCurrent(); }, 5000));
    const QString csv = QString::fromStdString((dir.path / "visible.csv").string());
    QString why;
    ASSERT_TRUE(w.exportVisibleCsv(csv, &why)) << why.toStdString();
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly | QIODevice::Text));
    QTextStream in(&f);
    // The panel's series only (the Position preset of cf0), each with its unit.
    EXPECT_EQ(in.readLine(), QStringLiteral("t_s,vehicle,channel,unit,value"));
    int rows = 0;
    bool in_range = true;
    bool only_panel = true;
    double x_at_11 = NAN;
    while (!in.atEnd()) {
        const QStringList cells = in.readLine().split(QLatin1Char(','));
        ASSERT_EQ(cells.size(), 5);
        const double t = cells[0].toDouble();
        in_range = in_range && t >= 10.0 - 1e-6 && t <= 12.0 + 1e-6;
        only_panel =
            only_panel && cells[1] == QLatin1String("cf0") && cells[3] == QLatin1String("m");
        if (cells[1] == QLatin1String("cf0") && cells[2] == QLatin1String("stateEstimate.x") &&
            std::abs(t - 11.0) < 1e-6) {
            x_at_11 = cells[4].toDouble();
        }
        ++rows;
    }
    EXPECT_TRUE(in_range);
    EXPECT_TRUE(only_panel);
    EXPECT_EQ(rows, 6 * 201);  // the panel's six channels, 100 Hz, both ends included
    EXPECT_TRUE(QFile::exists(QString::fromStdString((dir.path / "visible_events.csv").string())));
    EXPECT_NEAR(x_at_11, std::cos(0.4 * 11.0) + 0.01 * std::sin(440.0), 1e-6);
    const QString png = QString::fromStdString((dir.path / "panel.png").string());
    ASSERT_TRUE(w.exportPanelPng(png, &why)) << why.toStdString();
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(greyStdDev(image), 0.02);  // a white chart with axes and lines, not blank
}

TEST(LogViewerWindow, AxesCarryUnitsAndTheChannelColumnIsReadable) {
    app();
    TempDir dir;
    const auto path = writeFlight(dir.path);
    ns::ui::LogViewerWindow w;
    w.resize(1366, 768);
    w.show();
    ASSERT_TRUE(w.openLog(QString::fromStdString(path), nullptr, true));
    ASSERT_TRUE(waitFor([&] { return w.viewer()->dataCurrent(); }, 5000));
    auto* panel = w.viewer()->panels().front();
    EXPECT_EQ(panel->axisTitle(false), QStringLiteral("position [m]"));
    // A channel ticked by hand: the axis names its unit too.
    w.viewer()->clearPanels();
    auto* own = w.viewer()->addPanel();
    own->addSeries({w.viewer()->findChannel(1, QStringLiteral("stateEstimate.z"))->id,
                    1,
                    QStringLiteral("cf1 z"),
                    QStringLiteral("m"),
                    {},
                    false,
                    {}});
    EXPECT_EQ(own->axisTitle(false), QStringLiteral("[m]"));
    QCoreApplication::processEvents();
    // The channel names get the tree's room (it opened 30 px wide).
    const QTreeWidget* tree = w.viewer()->channelTree()->tree();
    EXPECT_GE(tree->columnWidth(0), 100) << tree->columnWidth(0);
}

TEST(LogViewerWindow, RefusesABadFileWithAClearMessageAndStaysUsable) {
    app();
    TempDir dir;
    const auto bad = dir.path / "notes.nslog";
    std::ofstream(bad) << "this is not a flight log\n";
    ns::ui::LogViewerWindow w;
    QString why;
    EXPECT_FALSE(w.openLog(QString::fromStdString(bad.string()), &why, true));
    EXPECT_TRUE(why.contains(QStringLiteral("not an SQLite file"))) << why.toStdString();
    EXPECT_EQ(w.viewer(), nullptr);
    // A good file opens in the same window afterwards.
    EXPECT_TRUE(w.openLog(QString::fromStdString(writeFlight(dir.path)), &why, true));
}

TEST(LogViewerWindow, ReportsDamagedChunksAndShowsTheRest) {
    app();
    TempDir dir;
    const auto path = writeFlight(dir.path);
    {
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
        // Tear the blob of one chunk of cf0's x: the reader must skip and count it.
        ASSERT_EQ(sqlite3_exec(db,
                               "UPDATE chunks SET data = substr(data, 1, 20) WHERE id = (SELECT "
                               "min(c.id) FROM chunks c JOIN channels ch ON ch.id = c.channel_id "
                               "WHERE ch.vehicle_id = 0 AND ch.name = 'stateEstimate.x' AND "
                               "c.t0_s > 5)",
                               nullptr, nullptr, nullptr),
                  SQLITE_OK);
        sqlite3_close(db);
    }
    ns::ui::LogViewerWindow w;
    w.show();
    ASSERT_TRUE(w.openLog(QString::fromStdString(path), nullptr, true));
    w.viewer()->timeModel()->setView(4.0, 8.0);  // zoomed in: exact samples are decoded
    ASSERT_TRUE(waitFor([&] { return w.viewer()->dataCurrent(); }, 5000));
    ASSERT_TRUE(waitFor(
        [&] { return w.statusText().contains(QStringLiteral("1 damaged chunk(s) skipped")); },
        3000))
        << w.statusText().toStdString();
    auto* panel = w.viewer()->panels().front();
    EXPECT_GT(panel->series(panel->seriesSpecs().front().channel)->count(), 200);
}

TEST(LogViewerWindow, OpensALogDroppedOnIt) {
    app();
    TempDir dir;
    const auto path = writeFlight(dir.path);
    ns::ui::LogViewerWindow w;
    w.show();
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(QString::fromStdString(path))});
    EXPECT_EQ(ns::ui::LogViewerWindow::logFileIn(&mime), QString::fromStdString(path));
    // As a drag does: enter (accepted: a log), then drop.
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &drop);
    EXPECT_EQ(w.logPath(), QString::fromStdString(path));
    ASSERT_NE(w.viewer(), nullptr);
    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(QStringLiteral("/tmp/x.csv"))});
    EXPECT_TRUE(ns::ui::LogViewerWindow::logFileIn(&text).isEmpty());
}

TEST(LogViewerWindow, RenderWritesANonBlankFigureOfTheAskedSize) {
    app();
    TempDir dir;
    const auto log = QString::fromStdString(writeFlight(dir.path));
    for (const char* preset : {"position", "track"}) {
        const QString out =
            QString::fromStdString((dir.path / (std::string(preset) + ".png")).string());
        QCommandLineParser parser;
        ns::ui::addViewerOptions(parser);
        ASSERT_TRUE(parser.parse({QStringLiteral("nanoswarm"), QStringLiteral("--render"), log,
                                  QStringLiteral("--preset"), QString::fromLatin1(preset),
                                  QStringLiteral("--out"), out, QStringLiteral("--size"),
                                  QStringLiteral("900x600")}))
            << parser.errorText().toStdString();
        const auto rc = ns::ui::runViewerCli(parser);
        ASSERT_TRUE(rc.has_value());
        EXPECT_EQ(*rc, 0) << preset;
        const QImage image(out);
        ASSERT_FALSE(image.isNull()) << preset;
        EXPECT_EQ(image.size(), QSize(900, 600));
        EXPECT_GT(greyStdDev(image), 0.05) << preset;
    }
    // A bad file or a bad preset: exit code 1, no figure.
    for (const QStringList& args :
         {QStringList{QStringLiteral("--render"), QStringLiteral("/nonexistent.nslog")},
          QStringList{QStringLiteral("--render"), log, QStringLiteral("--preset"),
                      QStringLiteral("nonsense")}}) {
        const QString out = QString::fromStdString((dir.path / "bad.png").string());
        QCommandLineParser parser;
        ns::ui::addViewerOptions(parser);
        ASSERT_TRUE(parser.parse(QStringList{QStringLiteral("nanoswarm")} + args +
                                 QStringList{QStringLiteral("--out"), out}));
        EXPECT_EQ(ns::ui::runViewerCli(parser).value_or(-1), 1);
        EXPECT_FALSE(QFile::exists(out));
    }
    // No viewer arguments: the console starts as usual.
    QCommandLineParser parser;
    ns::ui::addViewerOptions(parser);
    ASSERT_TRUE(parser.parse({QStringLiteral("nanoswarm")}));
    EXPECT_FALSE(ns::ui::runViewerCli(parser).has_value());
}

TEST(LogViewerWindow, RenderDrawsTheAskedTimeWindowAndRefusesABadOne) {
    app();
    TempDir dir;
    const auto log = QString::fromStdString(writeFlight(dir.path));
    const QString out = QString::fromStdString((dir.path / "window.png").string());
    const auto parse = [&](const QStringList& extra) {
        auto parser = std::make_unique<QCommandLineParser>();
        ns::ui::addViewerOptions(*parser);
        EXPECT_TRUE(
            parser->parse(QStringList{QStringLiteral("nanoswarm"), QStringLiteral("--render"), log,
                                      QStringLiteral("--out"), out} +
                          extra))
            << parser->errorText().toStdString();
        return parser;
    };
    const QStringList window = {QStringLiteral("--from"),    QStringLiteral("5"),
                                QStringLiteral("--to"),      QStringLiteral("12.5"),
                                QStringLiteral("--vehicle"), QStringLiteral("cf1")};
    EXPECT_EQ(ns::ui::runViewerCli(*parse(window)).value_or(-1), 0);
    const QImage image(out);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(greyStdDev(image), 0.05);
    // The axis the figure was drawn with is the asked window, for the asked vehicle.
    QString ignored;
    QString why;
    const auto request = ns::ui::figureRequestFrom(*parse(window), &ignored, &why);
    ASSERT_TRUE(request) << why.toStdString();
    ns::ui::FigureInfo info;
    const QImage again = ns::ui::renderLogFigure(*request, &why, &info);
    ASSERT_FALSE(again.isNull()) << why.toStdString();
    EXPECT_NEAR(info.t0_s, 5.0, 1e-9);
    EXPECT_NEAR(info.t1_s, 12.5, 1e-9);
    int cf1 = -1;
    const ns::rec::LogReader reader(log.toStdString());
    for (const auto& v : reader.vehicles()) {
        cf1 = v.name == "cf1" ? v.id : cf1;
    }
    EXPECT_EQ(info.vehicles, QList<int>{cf1});
    ns::ui::FigureInfo whole;
    ASSERT_FALSE(ns::ui::renderLogFigure(*ns::ui::figureRequestFrom(*parse({}), &ignored, &why),
                                         &why, &whole)
                     .isNull());
    EXPECT_NEAR(whole.t0_s, 0.0, 1e-9);
    EXPECT_GT(whole.t1_s, 29.0);
    // Reversed, empty, outside the recording, not a number, an unknown vehicle: exit 1, no PNG,
    // a sentence that names the culprit.
    struct Bad {
        QStringList args;
        QString says;
    };
    const QList<Bad> bad = {
        {{QStringLiteral("--from"), QStringLiteral("12"), QStringLiteral("--to"),
          QStringLiteral("5")},
         QStringLiteral("end after it starts")},
        {{QStringLiteral("--from"), QStringLiteral("5"), QStringLiteral("--to"),
          QStringLiteral("5")},
         QStringLiteral("end after it starts")},
        {{QStringLiteral("--from"), QStringLiteral("-10")}, QStringLiteral("not inside")},
        {{QStringLiteral("--to"), QStringLiteral("100")}, QStringLiteral("not inside")},
        {{QStringLiteral("--from"), QStringLiteral("abc")}, QStringLiteral("'abc'")},
        {{QStringLiteral("--to"), QStringLiteral("nan")}, QStringLiteral("'nan'")},
        {{QStringLiteral("--vehicle"), QStringLiteral("cf9")}, QStringLiteral("cf9")},
    };
    for (const Bad& b : bad) {
        SCOPED_TRACE(b.args.join(' ').toStdString());
        QFile::remove(out);
        EXPECT_EQ(ns::ui::runViewerCli(*parse(b.args)).value_or(-1), 1);
        EXPECT_FALSE(QFile::exists(out));
        QString message;
        const auto r = ns::ui::figureRequestFrom(*parse(b.args), &ignored, &message);
        if (r) {
            EXPECT_TRUE(ns::ui::renderLogFigure(*r, &message).isNull());
        }
        EXPECT_TRUE(message.contains(b.says)) << message.toStdString();
    }
}

// 30 min at 100 Hz (180 k samples a channel) through the real reader: the live statistics of
// the whole window are exact, and the GUI thread keeps turning while they are computed.
TEST(LogViewerWindow, LiveStatisticsOfHalfAnHourAreExact) {
    app();
    TempDir dir;
    const std::string path = (dir.path / "long.nslog").string();
    {
        std::string error;
        auto w = ns::rec::LogWriter::create(path, ns::rec::WriterOptions{}, &error);
        ASSERT_TRUE(w) << error;
        const int id = w->addVehicle({"cf0", "", 0});
        const int x = w->channel(id, "stateEstimate.x", "m", ns::rec::ChannelKind::Telemetry);
        const int dx = w->channel(id, "ctrltarget.x", "m", ns::rec::ChannelKind::Telemetry);
        std::vector<ns::rec::LogWriter::Sample> batch;
        for (int i = 0; i < 180000; ++i) {
            const double t = i * 0.01;
            batch.push_back({x, t, std::sin(0.01 * t) + 0.01 * std::sin(40.0 * t)});
            batch.push_back({dx, t, std::sin(0.01 * t)});
            if (batch.size() >= 2000) {
                w->samples(batch);
                batch.clear();
            }
        }
        w->samples(batch);
        w->close();
    }
    ns::ui::LogViewerWindow win;
    win.show();
    QString why;
    ASSERT_TRUE(win.openLog(QString::fromStdString(path), &why, true)) << why.toStdString();
    auto* viewer = win.viewer();
    viewer->timeModel()->showAll();
    auto* stats = viewer->statsView();
    double gap_s = 0.0;  // the longest GUI-thread turn while the statistics are computed
    const auto settle = [&] {
        auto last = std::chrono::steady_clock::now();
        return waitFor(
            [&] {
                const auto now = std::chrono::steady_clock::now();
                gap_s = std::max(gap_s, std::chrono::duration<double>(now - last).count());
                last = now;
                return viewer->statsCurrent() && viewer->dataCurrent();
            },
            30000);
    };
    ASSERT_TRUE(settle());
    const QStringList labels = stats->seriesLabels();
    const int ix = static_cast<int>(labels.indexOf(QStringLiteral("cf0 x")));
    const int idx = static_cast<int>(labels.indexOf(QStringLiteral("cf0 xd")));
    ASSERT_GE(ix, 0) << labels.join(',').toStdString();
    ASSERT_GE(idx, 0);
    stats->setTraces(idx, ix);  // setpoint − x: not the default pair, so it is computed anew
    gap_s = 0.0;
    ASSERT_TRUE(settle());
    const ns::rec::LogReader reader(path);
    ASSERT_EQ(reader.vehicles().size(), 1u);
    const ns::rec::LogChannel* xch =
        reader.findChannel(reader.vehicles().front().id, "stateEstimate.x");
    ASSERT_NE(xch, nullptr);
    const auto raw = reader.samples(xch->id, 0.0, 1800.0);
    double sum = 0.0;
    double mx = -1e300;
    double sq = 0.0;
    for (const auto& p : raw) {
        sum += p.value;
        mx = std::max(mx, p.value);
        const double d = 0.01 * std::sin(40.0 * p.t_s);  // x and its setpoint at the same instant
        sq += d * d;
    }
    ASSERT_EQ(raw.size(), 180000u);
    EXPECT_EQ(stats->stats(ix).n, 180000);
    EXPECT_NEAR(stats->stats(ix).mean, sum / 180000.0, 1e-9);
    EXPECT_DOUBLE_EQ(stats->stats(ix).max, mx);
    ASSERT_TRUE(stats->rmse().has_value());
    EXPECT_EQ(stats->rmse()->pairs, 180000);
    EXPECT_NEAR(stats->rmse()->rmse, std::sqrt(sq / 180000.0), 1e-9);
    std::printf(
        "[ stats ] 2 x 180000 samples + RMSE off the GUI thread: %.1f ms; longest GUI "
        "turn meanwhile %.1f ms\n",
        1e3 * stats->result()->elapsed_s, 1e3 * gap_s);
}

}  // namespace
