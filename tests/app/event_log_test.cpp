// The event log dock (app/ui/event_log_dock.hpp) over the built-in simulated swarm: it keeps the
// station's events, the commands it refused and the vehicles' console lines with the roster
// names, filters them by vehicle, kind and text, shows one vehicle's console on a double-click in
// the swarm table, keeps the status bar's messages and drops its oldest rows past its bound.
#include <gtest/gtest.h>

#include <QTableView>

#include "app/ui/event_log_dock.hpp"
#include "console_fixture.hpp"

namespace {

using console::Console;
using console::waitFor;
using ns::ui::EventLogModel;

bool hasRow(const EventLogModel& m, const QString& kind, const QString& vehicle,
            const QString& text = QString()) {
    for (int r = 0; r < m.rowCount(); ++r) {
        const auto& e = m.entry(r);
        if (e.kind == kind && e.vehicle == vehicle && e.text.contains(text)) {
            return true;
        }
    }
    return false;
}

// Every row the view shows passes `pred`, and there is at least one.
template <typename P>
bool allShown(const ns::ui::EventLogView& v, P pred) {
    const auto* f = v.filter();
    const auto* m = qobject_cast<const EventLogModel*>(f->sourceModel());
    for (int r = 0; r < f->rowCount(); ++r) {
        if (!pred(m->entry(f->mapToSource(f->index(r, 0)).row()))) {
            return false;
        }
    }
    return f->rowCount() > 0;
}

TEST(EventLog, KeepsEventsRefusalsAndConsoleLinesWithNamesAndFiltersThem) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    auto* log = c.window->eventLog();
    ASSERT_NE(log, nullptr);
    const EventLogModel& m = *log->model();
    const QString event = QString::fromLatin1(ns::ui::kEventKindEvent);
    const QString refusal = QString::fromLatin1(ns::ui::kEventKindRefusal);
    const QString console = QString::fromLatin1(ns::ui::kEventKindConsole);
    // An engine event: each vehicle's connect sequence.
    EXPECT_TRUE(
        waitFor([&] { return hasRow(m, event, QStringLiteral("cf2"), "connected"); }, 2000));
    // A refusal: a go-to of a vehicle on the ground, named after it.
    auto g = c.window->station().goTo({{"cf2", ns::Vec3(0, 0, 1), std::nullopt}});
    ASSERT_FALSE(g.get().ok);
    EXPECT_TRUE(
        waitFor([&] { return hasRow(m, refusal, QStringLiteral("cf2"), "go-to refused"); }, 2000));
    // A console line of a simulated vehicle: its firmware's words on an e-stop.
    c.window->station().emergencyStop({"cf1"}).get();
    ASSERT_TRUE(waitFor([&] { return hasRow(m, console, QStringLiteral("cf1")); }, 3000))
        << c.describe();

    auto* view = log->view();
    view->showOnly(QStringLiteral("cf1"), console);
    EXPECT_TRUE(allShown(*view, [&](const auto& e) {
        return e.vehicle == QStringLiteral("cf1") && e.kind == console;
    }));
    view->showOnly(QString(), refusal);
    EXPECT_TRUE(allShown(*view, [&](const auto& e) { return e.kind == refusal; }));
    view->showOnly(QString(), QString());
    view->setSearch(QStringLiteral("GO-TO REFUSED"));  // any case, any column
    EXPECT_TRUE(allShown(*view, [](const auto& e) { return e.text.contains("go-to refused"); }));
    view->setSearch(QStringLiteral("no such words anywhere"));
    EXPECT_EQ(view->shownRows(), 0);
    view->setSearch(QString());
    EXPECT_EQ(view->shownRows(), m.rowCount());

    // A double-click on cf2's row in the swarm table: cf2's console.
    Q_EMIT c.window->swarmTable()->vehicleActivated(2);
    EXPECT_TRUE(log->isVisible());
    EXPECT_EQ(log->windowTitle(), QStringLiteral("Console of cf2"));
    EXPECT_TRUE(view->shownRows() == 0 || allShown(*view, [&](const auto& e) {
                    return e.vehicle == QStringLiteral("cf2") && e.kind == console;
                }));
}

TEST(EventLog, StatusBarMessagesAndCommandResultsAreKept) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    const EventLogModel& m = *c.window->eventLog()->model();
    const QString command = QString::fromLatin1(ns::ui::kEventKindCommand);
    c.window->showStatus(QStringLiteral("a note for the log"));
    EXPECT_TRUE(hasRow(m, command, QString(), QStringLiteral("a note for the log")));
    c.window->landAll();  // nobody flies: done, and said so
    EXPECT_TRUE(
        waitFor([&] { return hasRow(m, command, QString(), QStringLiteral("Land all")); }, 2000));
    // A station refusal is kept once, as a refusal (a take-off of vehicles already down is
    // fine; a go-to of grounded ones is refused by the engine).
    c.window->selectAll();
    const auto r = c.window->station().goTo({{"cf1", ns::Vec3(0.0f, 0.0f, 1.0f), {}}}).get();
    ASSERT_FALSE(r.ok);
    EXPECT_TRUE(waitFor(
        [&] {
            return hasRow(m, QString::fromLatin1(ns::ui::kEventKindRefusal), QString(),
                          QStringLiteral("cf1")) ||
                   hasRow(m, QString::fromLatin1(ns::ui::kEventKindRefusal), QStringLiteral("cf1"),
                          QString());
        },
        2000));
}

TEST(EventLog, DropsTheOldestRowsPastItsBoundAndSaysSo) {
    console::app();
    EventLogModel m(nullptr, 3);
    for (int i = 0; i < 5; ++i) {
        m.append({static_cast<double>(i), QStringLiteral("cf1"), QStringLiteral("event"),
                  QString::number(i)});
    }
    ASSERT_EQ(m.rowCount(), 3);
    EXPECT_EQ(m.droppedRows(), 2u);
    EXPECT_EQ(m.entry(0).text, QStringLiteral("2"));
    EXPECT_EQ(m.entry(2).text, QStringLiteral("4"));
    EXPECT_EQ(ns::ui::kMaxEventLogRows, 20000u);
}

}  // namespace
