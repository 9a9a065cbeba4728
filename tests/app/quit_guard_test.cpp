// Quitting with vehicles in the air asks first (app/ui/quit_guard.hpp): Cancel keeps the console
// and the swarm flying, E-STOP stops everyone and closes, Land all lands and closes once they are
// down; with nothing in the air, and in runs nobody watches, the window closes at once.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QTest>

#include "app/sim/serve_engine.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/quit_guard.hpp"
#include "app/ui/screenshot_run.hpp"
#include "console_fixture.hpp"

namespace {

using console::Console;
using console::waitFor;

QAbstractButton* button(QMessageBox* box, const char* name) {
    return box == nullptr ? nullptr : box->findChild<QAbstractButton*>(QString::fromLatin1(name));
}

bool anyMotorsOn(Console& c) {
    for (const auto& v : c.session().simulator()->snapshots()) {
        if (v.motors_on) {
            return true;
        }
    }
    return false;
}

void takeOff(Console& c) {
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();
}

TEST(QuitGuard, NothingAirborneClosesAtOnce) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EXPECT_TRUE(c.window->close());
    EXPECT_FALSE(c.window->isVisible());
    EXPECT_EQ(c.window->quitGuard()->question(), nullptr);
}

TEST(QuitGuard, AirborneAsksAndCancelKeepsTheWindowAndTheSwarmFlying) {
    Console c(2);
    takeOff(c);
    // Ctrl+Q, as the operator quits.
    QTest::keyClick(c.window.get(), Qt::Key_Q, Qt::ControlModifier);
    QMessageBox* box = c.window->quitGuard()->question();
    ASSERT_NE(box, nullptr) << "no question with two vehicles in the air";
    EXPECT_TRUE(waitFor([&] { return box->isVisible(); }, 1000));
    EXPECT_TRUE(box->text().contains(QStringLiteral("2 vehicles are airborne")))
        << box->text().toStdString();
    EXPECT_TRUE(c.window->isVisible());
    // A second close while asking does not close either.
    EXPECT_FALSE(c.window->close());
    ASSERT_NE(button(box, "quitCancel"), nullptr);
    button(box, "quitCancel")->click();
    QTest::qWait(300);
    EXPECT_TRUE(c.window->isVisible());
    EXPECT_EQ(c.window->quitGuard()->question(), nullptr);
    EXPECT_TRUE(c.waitFlying(0.5f, 1000)) << "Cancel touched the swarm" << c.describe();
    // Asked again next time.
    EXPECT_FALSE(c.window->close());
    EXPECT_NE(c.window->quitGuard()->question(), nullptr);
}

TEST(QuitGuard, EStopStopsEveryoneAndCloses) {
    Console c(2);
    takeOff(c);
    EXPECT_FALSE(c.window->close());
    QMessageBox* box = c.window->quitGuard()->question();
    ASSERT_NE(button(box, "quitEStop"), nullptr);
    c.session().armEstopProbe();
    button(box, "quitEStop")->click();
    EXPECT_TRUE(waitFor([&] { return c.session().estopSeen().has_value(); }, 1000))
        << "no e-stop packet reached the radio";
    EXPECT_TRUE(waitFor([&] { return !c.window->isVisible(); }, 1000));
    EXPECT_TRUE(waitFor([&] { return !anyMotorsOn(c); }, 3000));
}

TEST(QuitGuard, LandAllLandsThenCloses) {
    Console c(2);
    takeOff(c);
    EXPECT_FALSE(c.window->close());
    QMessageBox* box = c.window->quitGuard()->question();
    ASSERT_NE(button(box, "quitLandAll"), nullptr);
    button(box, "quitLandAll")->click();
    QTest::qWait(100);
    EXPECT_TRUE(c.window->isVisible()) << "closed before the vehicles were down";
    EXPECT_TRUE(c.window->quitGuard()->landingBeforeQuit());
    ASSERT_TRUE(waitFor([&] { return !c.window->isVisible(); }, ns::ui::QuitGuard::kLandTimeout_ms))
        << c.describe();
    for (const auto& v : c.session().simulator()->snapshots()) {
        EXPECT_LT(v.position_m.z(), 0.1);
        EXPECT_NE(v.state, ns::FlightState::Emergency) << "landed, not e-stopped";
    }
}

TEST(QuitGuard, AScreenshotRunDoesNotAsk) {
    Console c(2);
    takeOff(c);
    console::TempDir dir;
    // The PNG would be saved a minute from now; the test is over long before.
    ns::ui::scheduleScreenshot(*c.window, QString::fromStdString((dir.path / "s.png").string()),
                               60.0);
    EXPECT_TRUE(c.window->close());
    EXPECT_EQ(c.window->quitGuard()->question(), nullptr);
}

}  // namespace
