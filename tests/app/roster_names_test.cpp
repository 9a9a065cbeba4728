// Plots name the vehicles as the roster does, never by an index: a roster of cf5 and cf9 (rows
// 1 and 2 of the console, ids 0 and 1 of a recording) shows "cf5" / "cf9" in the live plots'
// titles, legends and event markers, in the log viewer, in `--render` figures and in the CSV
// export (widgets/plot/plot_presets.hpp, widgets/log_viewer/log_presets.hpp).
#include <gtest/gtest.h>

#include <QAction>
#include <QGraphicsSimpleTextItem>
#include <QMenuBar>
#include <QXYSeries>
#include <QtCharts/QChart>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/recorder/csv_export.hpp"
#include "app/recorder/log_writer.hpp"
#include "app/ui/log_viewer_window.hpp"
#include "app/ui/viewer_cli.hpp"
#include "console_fixture.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/log_viewer/log_viewer_widget.hpp"
#include "widgets/plot/plot_dock.hpp"

namespace {

using console::Console;
using console::TempDir;
using console::waitFor;

// Two vehicles whose names are not their positions in the file.
void writeRoster(const std::filesystem::path& file) {
    std::ofstream(file) << "robots:\n"
                           "  cf5:\n    uri: radio://0/80/2M/E7E7E7E705\n"
                           "    initial_position: [0, 0, 0]\n"
                           "  cf9:\n    uri: radio://0/80/2M/E7E7E7E709\n"
                           "    initial_position: [0.6, 0, 0]\n";
}

// The texts of the chart's visible event markers.
QStringList markerTexts(QChart* chart) {
    QStringList out;
    for (QGraphicsItem* item : chart->childItems()) {
        if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item); text && text->isVisible()) {
            out << text->text();
        }
    }
    return out;
}

ns::widgets::PlotDock* dockOf(Console& c, int vehicle) {
    for (auto* d : c.window->findChildren<ns::widgets::PlotDock*>()) {
        for (const auto& t : d->panel()->spec().traces) {
            if (t.vehicle == vehicle) {
                return d;
            }
        }
    }
    return nullptr;
}

TEST(RosterNames, LivePlotTitlesLegendsAndMarkersCarryTheRosterNames) {
    TempDir dir;
    writeRoster(dir.path / "crazyflies.yaml");
    ns::ui::SessionOptions o = Console::options(2);
    o.roster = dir.path / "crazyflies.yaml";
    Console c(o);
    ASSERT_TRUE(c.session().simulated()) << c.session().problem();
    ASSERT_EQ(c.status().size(), 2u);
    ASSERT_EQ(c.status()[0].name, "cf5");
    ASSERT_EQ(c.status()[1].name, "cf9");
    ASSERT_TRUE(c.waitReady()) << c.describe();

    // The dock the console opens by itself: the first vehicle's attitude.
    ns::widgets::PlotDock* first = dockOf(c, 1);
    ASSERT_NE(first, nullptr);
    EXPECT_TRUE(first->windowTitle().contains(QStringLiteral("cf5")))
        << first->windowTitle().toStdString();
    ASSERT_NE(first->panel()->series(1, QStringLiteral("att.roll")), nullptr);
    // One vehicle: the title names it, the legend entries are the bare quantities (readable in
    // full, not "cf…").
    EXPECT_EQ(first->panel()->series(1, QStringLiteral("att.roll"))->name(), QStringLiteral("Φ"));

    // The second vehicle selected, Plots → Position.
    c.window->selectNext();
    c.window->selectNext();
    ASSERT_EQ(c.window->selectedVehicleNames(), std::vector<std::string>{"cf9"});
    QAction* position = nullptr;
    for (QAction* menu : c.window->menuBar()->actions()) {
        for (QAction* a : menu->menu() ? menu->menu()->actions() : QList<QAction*>()) {
            if (a->text() == QStringLiteral("Position")) {
                position = a;
            }
        }
    }
    ASSERT_NE(position, nullptr);
    position->trigger();
    ns::widgets::PlotDock* second = dockOf(c, 2);
    ASSERT_NE(second, nullptr);
    EXPECT_TRUE(second->windowTitle().contains(QStringLiteral("cf9")))
        << second->windowTitle().toStdString();
    QStringList legend;
    for (auto* s : second->panel()->chart()->series()) {
        legend << s->name();
    }
    EXPECT_TRUE(legend.contains(QStringLiteral("x"))) << legend.join(", ").toStdString();
    EXPECT_FALSE(legend.join(' ').contains(QStringLiteral("cf2")))
        << legend.join(", ").toStdString();

    // A landing of the second vehicle, marked on its plot with its name.
    ASSERT_TRUE(waitFor(
        [&] {
            c.window->telemetry()->drain();
            const auto* ring = c.window->telemetry()->ring(2, QStringLiteral("stateEstimate.x"));
            return ring != nullptr && !ring->empty();
        },
        5000));
    const double now_s =
        c.window->telemetry()->ring(2, QStringLiteral("stateEstimate.x"))->newest().time_s;
    c.window->telemetry()->pushEvent(
        ns::widgets::PlotEvent{now_s - 0.5, 2, ns::widgets::EventKind::Landing, {}, {}, {}});
    ASSERT_TRUE(waitFor(
        [&] {
            second->panel()->renderFrame();
            return second->panel()->visibleMarkerCount() > 0;
        },
        3000));
    const QStringList markers = markerTexts(second->panel()->chart());
    EXPECT_TRUE(markers.contains(QStringLiteral("landing cf9"))) << markers.join(", ").toStdString();
}

// Two vehicles recorded as cf5 (id 0) and cf9 (id 1), with attitude, position and events.
std::string writeLog(const std::filesystem::path& dir) {
    const std::string path = (dir / "names.nslog").string();
    std::string error;
    auto w = ns::rec::LogWriter::create(path, ns::rec::WriterOptions{}, &error);
    if (!w) {
        ADD_FAILURE() << error;
        return path;
    }
    for (const char* name : {"cf5", "cf9"}) {
        const int id = w->addVehicle({name, "", std::nullopt});
        std::vector<int> ch;
        for (const char* v : {"att.roll", "attDes.roll", "stateEstimate.x", "stateEstimate.y",
                              "ctrltarget.x", "ctrltarget.y"}) {
            ch.push_back(w->channel(id, v, "m", ns::rec::ChannelKind::Telemetry));
        }
        for (int i = 0; i < 500; ++i) {
            for (std::size_t k = 0; k < ch.size(); ++k) {
                w->sample(ch[k], i * 0.01, 0.1 * static_cast<double>(k) + 0.001 * i);
            }
        }
        w->event(2.0, id, "landing");
    }
    w->close();
    EXPECT_TRUE(w->ok()) << w->error();
    return path;
}

TEST(RosterNames, TheLogViewerNamesTheRecordedVehicles) {
    console::app();
    TempDir dir;
    const std::string path = writeLog(dir.path);
    ns::ui::LogViewerWindow w;
    QString why;
    ASSERT_TRUE(w.openLog(QString::fromStdString(path), &why, true)) << why.toStdString();
    ASSERT_NE(w.viewer(), nullptr);
    w.viewer()->applyPreset(ns::widgets::PlotPreset::Position, {0, 1});
    ASSERT_EQ(w.viewer()->panels().size(), 1);
    auto* panel = w.viewer()->panels().front();
    EXPECT_EQ(panel->title(), QStringLiteral("Position — cf5, cf9"));
    QStringList labels;
    for (const auto& s : panel->seriesSpecs()) {
        labels << s.label;
    }
    EXPECT_TRUE(labels.contains(QStringLiteral("cf5 x"))) << labels.join(", ").toStdString();
    EXPECT_TRUE(labels.contains(QStringLiteral("cf9 xd"))) << labels.join(", ").toStdString();
    EXPECT_FALSE(labels.join(' ').contains(QStringLiteral("cf0")));
    EXPECT_FALSE(labels.join(' ').contains(QStringLiteral("cf1")));
    ASSERT_TRUE(waitFor([&] { return w.viewer()->dataCurrent(); }, 5000));
    const QStringList markers = markerTexts(panel->chart());
    EXPECT_TRUE(markers.contains(QStringLiteral("landing cf9"))) << markers.join(", ").toStdString();
}

TEST(RosterNames, RenderTitlesTheFigureWithTheVehicleAskedFor) {
    console::app();
    TempDir dir;
    ns::ui::FigureRequest r;
    r.log = QString::fromStdString(writeLog(dir.path));
    r.preset = QStringLiteral("attitude");
    r.vehicle_names = {QStringLiteral("cf9")};
    QString why;
    ns::ui::FigureInfo info;
    const QImage image = ns::ui::renderLogFigure(r, &why, &info);
    ASSERT_FALSE(image.isNull()) << why.toStdString();
    EXPECT_EQ(info.vehicles, QList<int>{1});
    EXPECT_TRUE(info.title.endsWith(QStringLiteral("— cf9"))) << info.title.toStdString();
    EXPECT_TRUE(info.legend.contains(QStringLiteral("cf9 Φ"))) << info.legend.join(", ").toStdString();
    EXPECT_FALSE(info.title.contains(QStringLiteral("cf1")));

    r.vehicle_names = {QStringLiteral("cf5")};
    r.preset = QStringLiteral("track");
    ASSERT_FALSE(ns::ui::renderLogFigure(r, &why, &info).isNull()) << why.toStdString();
    EXPECT_TRUE(info.title.endsWith(QStringLiteral("— cf5"))) << info.title.toStdString();
    EXPECT_TRUE(info.legend.contains(QStringLiteral("cf5 p"))) << info.legend.join(", ").toStdString();
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(RosterNames, CsvFilesAndColumnsCarryTheRecordedNames) {
    TempDir dir;
    const std::string log = writeLog(dir.path);
    ns::rec::CsvExportOptions wide;
    const auto w = ns::rec::exportCsv(log, dir.path.string(), "wide", wide);
    ASSERT_TRUE(w.ok) << w.error;
    EXPECT_TRUE(std::filesystem::exists(dir.path / "wide_cf5.csv"));
    EXPECT_TRUE(std::filesystem::exists(dir.path / "wide_cf9.csv"));
    const std::string events = readFile((dir.path / "wide_events.csv").string());
    EXPECT_NE(events.find("cf9,landing"), std::string::npos) << events;

    ns::rec::CsvExportOptions long_layout;
    long_layout.layout = ns::rec::CsvLayout::Long;
    const auto l = ns::rec::exportCsv(log, dir.path.string(), "long", long_layout);
    ASSERT_TRUE(l.ok) << l.error;
    const std::string rows = readFile((dir.path / "long.csv").string());
    EXPECT_EQ(rows.rfind("t_s,vehicle,channel,value\n", 0), 0u);
    EXPECT_NE(rows.find(",cf5,att.roll,"), std::string::npos);
    EXPECT_NE(rows.find(",cf9,att.roll,"), std::string::npos);
    EXPECT_EQ(rows.find(",cf0,"), std::string::npos);
}

}  // namespace
