// The swarm table tells the truth about a vehicle in trouble, and the console gets it back.
// Eight simulated vehicles fly (the `--sim 8` swarm, in process); one vehicle's radio is cut on
// the emulated air: within a second its row is red, says what to do, the Link column reads
// "lost" and the banner names it; a formation that would need it is refused with its name; once
// the radio is back, Connect brings its row back to the vehicle's own report. After an e-stop,
// Reboot (the nRF's reset, as cflib sends it) lets the vehicles fly again.
#include <gtest/gtest.h>

#include <chrono>

#include "app/sim/serve_engine.hpp"
#include "console_fixture.hpp"
#include "core/crtp/supervisor.hpp"
#include "widgets/swarm_table/swarm_table_model.hpp"

namespace {

using console::Console;
using console::waitFor;
using Model = ns::widgets::SwarmTableModel;
using Steady = std::chrono::steady_clock;

QString cell(ns::ui::MainWindow& w, int row, int col) {
    auto* m = w.swarmTable()->swarmModel();
    return m->data(m->index(row, col)).toString();
}

int severity(ns::ui::MainWindow& w, int row) {
    auto* m = w.swarmTable()->swarmModel();
    return m->data(m->index(row, 0), Model::SeverityRole).toInt();
}

constexpr int kCritical = static_cast<int>(ns::widgets::StatusSeverity::Critical);

std::string row(ns::ui::MainWindow& w, int r) {
    std::string out;
    for (int col = 0; col < w.swarmTable()->swarmModel()->columnCount(); ++col) {
        out += cell(w, r, col).toStdString() + " | ";
    }
    return out;
}

bool allRows(ns::ui::MainWindow& w, const QString& advice) {
    const int rows = w.swarmTable()->swarmModel()->rowCount();
    for (int r = 0; r < rows; ++r) {
        if (cell(w, r, Model::AdviceColumn) != advice) {
            return false;
        }
    }
    return rows > 0;
}

// Eight vehicles fetching their TOCs at once on a loaded machine sometimes miss an answer; the
// row then says "connect failed — press C", and so does the test.
bool readyPressingConnect(Console& c) {
    for (int attempt = 0; attempt < 3; ++attempt) {
        if (c.waitReady(20000)) {
            return true;
        }
        c.window->connectTargets();
    }
    return false;
}

TEST(ConsoleTruth, ACutLinkTurnsItsRowRedWithinASecondAndConnectBringsItBack) {
    Console c(8);
    ASSERT_TRUE(readyPressingConnect(c)) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();
    // Flying and saying so: the vehicles' own reports reach the table (with eight on one radio
    // they did not, and every row read "? · station: hovering", "ready — take off").
    ASSERT_TRUE(waitFor([&] { return allRows(*c.window, QStringLiteral("flying")); }, 3000))
        << row(*c.window, 0) << row(*c.window, 2);
    EXPECT_TRUE(cell(*c.window, 2, Model::StateColumn).startsWith(QStringLiteral("Flying")));

    const int cut = 2;  // cf3
    const auto t0 = Steady::now();
    c.session().simulator()->setRadioCut(static_cast<std::size_t>(cut), true);
    ASSERT_TRUE(waitFor(
        [&] {
            return severity(*c.window, cut) == kCritical &&
                   cell(*c.window, cut, Model::LinkColumn) == QStringLiteral("lost");
        },
        3000))
        << row(*c.window, cut) << c.describe();
    const auto took_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(Steady::now() - t0).count();
    RecordProperty("red_after_ms", static_cast<int>(took_ms));
    EXPECT_LE(took_ms, 1000) << row(*c.window, cut);
    EXPECT_TRUE(cell(*c.window, cut, Model::AdviceColumn).contains(QStringLiteral("link lost")))
        << row(*c.window, cut);
    EXPECT_TRUE(cell(*c.window, cut, Model::AdviceColumn).contains(QStringLiteral("press C")));
    EXPECT_TRUE(c.window->bannerText().contains(QStringLiteral("cf3: link lost")))
        << c.window->bannerText().toStdString();
    EXPECT_FALSE(c.window->bannerText().contains(QStringLiteral("cf1:")))
        << c.window->bannerText().toStdString();

    // A circle of everyone cannot include it: refused, with its name and why.
    ns::station::FormationSpec spec;
    spec.shape = ns::station::FormationShape::Circle;
    spec.center_m = ns::Vec3(0.6f, 0.6f, 1.0f);
    spec.spacing_m = 0.6f;
    const ns::station::CommandResult r = c.window->station().formation({}, spec).get();
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("cf3: link lost"), std::string::npos) << r.message;

    // Its watchdog lands it; the radio comes back; Connect gets its word back to the table.
    ASSERT_TRUE(
        waitFor([&] { return c.session().simulator()->snapshot(cut).position_m.z() < 0.1; }, 8000));
    c.session().simulator()->setRadioCut(static_cast<std::size_t>(cut), false);
    c.window->connectTargets();
    // Back: the row is the vehicle's own report again (down; without poses over the cut radio
    // its failsafe may have ended the landing in Emergency), no longer the lost link.
    EXPECT_TRUE(waitFor(
        [&] {
            const QString state = cell(*c.window, cut, Model::StateColumn);
            return cell(*c.window, cut, Model::LinkColumn) != QStringLiteral("lost") &&
                   (state.startsWith(QStringLiteral("Landed")) ||
                    state.startsWith(QStringLiteral("Emergency"))) &&
                   !cell(*c.window, cut, Model::AdviceColumn).contains(QStringLiteral("link"));
        },
        10000))
        << row(*c.window, cut) << c.describe();
    EXPECT_FALSE(c.window->bannerText().contains(QStringLiteral("cf3: link lost")));
    EXPECT_EQ(cell(*c.window, 0, Model::AdviceColumn), QStringLiteral("flying"));
    // And a reboot makes it ready to fly whatever its landing ended in.
    const ns::station::CommandResult rebooted = c.window->station().reboot({"cf3"}).get();
    EXPECT_TRUE(rebooted.ok) << rebooted.message;
    EXPECT_TRUE(waitFor(
        [&] {
            return cell(*c.window, cut, Model::AdviceColumn) == QStringLiteral("ready — take off");
        },
        10000))
        << row(*c.window, cut) << c.describe();
}

TEST(ConsoleTruth, AfterAnEStopTakeOffNamesTheReasonAndRebootLetsThemFlyAgain) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();
    c.window->emergencyStopAll();
    ASSERT_TRUE(waitFor(
        [&] { return allRows(*c.window, QStringLiteral("e-stopped — reboot (R) to fly again")); },
        3000))
        << row(*c.window, 0);
    ASSERT_TRUE(
        waitFor([&] { return c.session().simulator()->snapshot(0).position_m.z() < 0.1; }, 5000));

    const ns::station::CommandResult refused = c.window->station().takeoff({"cf1"}, 1.0f).get();
    EXPECT_FALSE(refused.ok);
    EXPECT_NE(refused.message.find("cf1: e-stopped — reboot it first"), std::string::npos)
        << refused.message;

    c.window->rebootAll();
    ASSERT_TRUE(waitFor(
        [&] {
            for (std::size_t i = 0; i < 2; ++i) {
                if ((c.session().simulator()->snapshot(i).supervisor_bits &
                     ns::crtp::supervisor_bits::kIsLocked) != 0) {
                    return false;
                }
            }
            return allRows(*c.window, QStringLiteral("ready — take off"));
        },
        15000))
        << row(*c.window, 0) << c.describe();
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    EXPECT_TRUE(c.waitFlying(0.5f)) << c.describe();
}

}  // namespace
