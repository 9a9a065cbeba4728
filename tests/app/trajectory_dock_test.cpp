// The "Trajectory" dock in the console over the built-in simulated swarm (offscreen, real time),
// driven through its buttons: generate a figure-8 (the check passes, the top view previews one
// path per vehicle), upload (a bar per vehicle reaching 100 %), start refused on the ground, take
// off, start all, the vehicles fly it; unload clears the preview. Space still e-stops with a spin
// box of the dock focused (the console's key filter, app/ui/estop_keys.hpp).
#include <gtest/gtest.h>

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>

#include "app/ui/trajectory_dock.hpp"
#include "console_fixture.hpp"

using console::Console;
using console::waitFor;
using ns::station::PilotMode;

TEST(TrajectoryDock, GeneratesChecksUploadsAndStartsFromItsButtons) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    auto* panel = c.window->findChild<ns::ui::TrajectoryPanel*>();
    ASSERT_NE(panel, nullptr);
    auto* dock = c.window->findChild<QDockWidget*>(QStringLiteral("trajectory"));  // it scrolls
    ASSERT_NE(dock, nullptr);
    EXPECT_EQ(dock->windowTitle(), QStringLiteral("Trajectory"));
    EXPECT_FALSE(panel->uploadButton()->isEnabled()) << "nothing loaded yet";

    panel->sizeBox()->setValue(0.8);
    panel->speedBox()->setValue(0.4);
    panel->heightBox()->setValue(0.8);
    panel->generateButton()->click();
    ASSERT_TRUE(waitFor([&] { return panel->checkTable()->rowCount() == 2; }, 5000))
        << panel->statusText().toStdString();
    EXPECT_TRUE(panel->sourceText().startsWith(QStringLiteral("figure-8")))
        << panel->sourceText().toStdString();
    EXPECT_TRUE(panel->summaryText().contains(QStringLiteral("all 2 pass")))
        << panel->summaryText().toStdString();
    EXPECT_EQ(c.window->topView()->previewPaths().size(), 2);

    panel->uploadButton()->click();
    ASSERT_TRUE(waitFor(
        [&] {
            for (const char* v : {"cf1", "cf2"}) {
                auto* bar = panel->progressBar(QString::fromLatin1(v));
                if (bar == nullptr || bar->value() != bar->maximum()) {
                    return false;
                }
            }
            return true;
        },
        20000))
        << panel->statusText().toStdString();

    panel->startAllButton()->click();
    ASSERT_TRUE(
        waitFor([&] { return panel->statusText().contains(QStringLiteral("refused")); }, 3000));
    EXPECT_TRUE(panel->statusText().contains(QStringLiteral("not hovering")))
        << panel->statusText().toStdString();

    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.8f)) << c.describe();
    QTest::qWait(1000);
    panel->startAllButton()->click();
    ASSERT_TRUE(waitFor(
        [&] { return c.all([](const auto& s) { return s.mode == PilotMode::Trajectory; }); }, 3000))
        << panel->statusText().toStdString() << c.describe();

    // Space with a spin box of the dock focused is still the e-stop.
    dock->raise();  // the side docks are tabs
    QApplication::setActiveWindow(c.window.get());
    panel->timeScaleBox()->setFocus();
    ASSERT_TRUE(waitFor([&] { return panel->timeScaleBox()->hasFocus(); }, 1000));
    const double scale = panel->timeScaleBox()->value();
    c.session().armEstopProbe();
    QTest::keyClick(panel->timeScaleBox(), Qt::Key_Space);
    ASSERT_TRUE(waitFor([&] { return c.session().estopSeen().has_value(); }, 1000))
        << "the spin box ate the Space";
    ASSERT_TRUE(waitFor(
        [&] { return c.all([](const auto& s) { return s.mode == PilotMode::Stopped; }); }, 2000));
    EXPECT_EQ(panel->timeScaleBox()->value(), scale) << "the key reached the field";

    panel->unloadButton()->click();
    ASSERT_TRUE(waitFor([&] { return c.window->topView()->previewPaths().isEmpty(); }, 3000));
    EXPECT_EQ(panel->sourceText(), QStringLiteral("none loaded"));
}
