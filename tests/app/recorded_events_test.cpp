// The log viewer lists a recording's events (app/ui/recorded_events_dock.hpp): refusals and
// console lines under their vehicle's roster name, with the recording's time, filtered by kind.
#include <gtest/gtest.h>

#include <QAction>
#include <QMenu>
#include <QMenuBar>

#include "app/recorder/log_writer.hpp"
#include "app/ui/event_log_view.hpp"
#include "app/ui/log_viewer_window.hpp"
#include "app/ui/recorded_events_dock.hpp"
#include "tests/app/console_fixture.hpp"

namespace {

TEST(RecordedEvents, TheLogViewerListsRefusalsAndConsoleLinesWithTheirVehicles) {
    console::app();
    console::TempDir dir;
    const std::string path = (dir.path / "events.nslog").string();
    std::string error;
    auto w = ns::rec::LogWriter::create(path, ns::rec::WriterOptions{}, &error);
    ASSERT_TRUE(w) << error;
    const int cf7 = w->addVehicle({"cf7", "", 7});
    const int z = w->channel(cf7, "stateEstimate.z", "m", ns::rec::ChannelKind::Telemetry);
    for (int i = 0; i < 100; ++i) {
        w->sample(z, i * 0.1, 0.5);
    }
    w->event(1.5, cf7, "refusal", "go-to refused: cf7: grounded, not hovering");
    w->event(2.5, cf7, "console", "console: CMD: stop, motors off");
    w->event(3.0, -1, "note", "EMERGENCY STOP: cf7");
    w->close();
    ASSERT_TRUE(w->ok()) << w->error();

    ns::ui::LogViewerWindow viewer;
    QString why;
    ASSERT_TRUE(viewer.openLog(QString::fromStdString(path), &why, true)) << why.toStdString();
    auto* dock = viewer.eventsDock();
    ASSERT_NE(dock, nullptr);
    const auto& m = *dock->model();
    ASSERT_EQ(m.rowCount(), 3);
    EXPECT_EQ(m.entry(0).vehicle, QStringLiteral("cf7"));
    EXPECT_EQ(m.entry(0).kind, QStringLiteral("refusal"));
    EXPECT_DOUBLE_EQ(m.entry(0).time_s, 1.5);
    EXPECT_EQ(m.entry(2).vehicle, QString());
    dock->view()->showOnly(QStringLiteral("cf7"), QStringLiteral("console"));
    ASSERT_EQ(dock->view()->shownRows(), 1);
    // A recorded note is the station's event, as the live log calls it.
    dock->view()->showOnly(QString(), QStringLiteral("event"));
    EXPECT_EQ(dock->view()->shownRows(), 1);
    // View → Events shows the list.
    bool listed = false;
    for (QMenu* menu : viewer.menuBar()->findChildren<QMenu*>()) {
        listed = listed || menu->actions().contains(dock->toggleViewAction());
    }
    EXPECT_TRUE(listed);
}

}  // namespace
