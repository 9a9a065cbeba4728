// The operator console on the station engine over the built-in simulated swarm (offscreen): the
// station connects everyone by itself, take off all, see them fly, screenshot; the e-stop
// shortcut reaches the radio fast and stops everyone; keyboard-only selection and take-off; a
// colliding go-to is refused with the names; a bad roster or a missing dongle is said in the
// window, which keeps running on the simulated swarm.
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QImage>
#include <QTest>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include "app/sim/serve_engine.hpp"
#include "app/ui/main_window.hpp"
#include "console_fixture.hpp"

namespace {

using console::Console;
using console::waitFor;
using Steady = std::chrono::steady_clock;

double grayStdDev(const QImage& image) {
    const QImage g = image.convertToFormat(QImage::Format_Grayscale8);
    double sum = 0.0, sum2 = 0.0;
    const double n = static_cast<double>(g.width()) * g.height();
    for (int y = 0; y < g.height(); ++y) {
        const uchar* row = g.constScanLine(y);
        for (int x = 0; x < g.width(); ++x) {
            sum += row[x];
            sum2 += static_cast<double>(row[x]) * row[x];
        }
    }
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// The window icon is drawn from the SVG in the static library's resources (they were never
// initialised, so Qt said "Cannot open ':/icons/nanoswarm.svg'" at every start), and the title
// names the application once: Qt appends the display name itself.
TEST(MainWindow, TheIconIsShownAndTheTitleNamesTheApplicationOnce) {
    Console c(1);
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/icons/nanoswarm.svg")));
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/icons/estop.svg")));
    EXPECT_FALSE(c.window->windowIcon().pixmap(32, 32).isNull()) << "no SVG icon (libqt6svg6?)";
    EXPECT_FALSE(c.window->windowTitle().contains(QStringLiteral("nanoswarm")))
        << c.window->windowTitle().toStdString();
}

TEST(MainWindow, FourSimulatedVehiclesTakeOffFlyAndTheScreenshotIsNotBlank) {
    Console c(4);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EXPECT_EQ(c.window->swarmTable()->swarmModel()->rowCount(), 4);
    EXPECT_EQ(c.window->topView()->vehicleIds().size(), 4);
    // Sitting on the ground before take-off.
    for (const auto& s : c.status()) {
        EXPECT_LT(s.position_m.z(), 0.1f) << s.name;
    }
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.8f)) << c.describe();
    QTest::qWait(500);  // a little trail
    c.window->refresh();
    const QImage shot = c.window->grab().toImage();
    ASSERT_FALSE(shot.isNull());
    EXPECT_GE(shot.width(), 800);
    const double sd = grayStdDev(shot);
    EXPECT_GT(sd, 12.0) << "the window looks blank";
    EXPECT_TRUE(shot.save(QStringLiteral("nanoswarm_main_window.png")));
    std::printf("screenshot: nanoswarm_main_window.png (%dx%d, gray std-dev %.1f)\n", shot.width(),
                shot.height(), sd);
    // The top view draws its vehicles where they are.
    const auto* v1 = c.window->topView()->vehicle(1);
    ASSERT_NE(v1, nullptr);
    EXPECT_GT(v1->altitude_m, 0.8);
    EXPECT_TRUE(v1->has_setpoint);
}

TEST(MainWindow, SpaceEStopsEveryVehicleWithinTwentyMilliseconds) {
    Console c(4);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();

    c.session().armEstopProbe();
    const auto pressed = Steady::now();
    QTest::keyClick(c.window.get(), Qt::Key_Space);
    ASSERT_TRUE(waitFor([&] { return c.session().estopSeen().has_value(); }, 1000))
        << "no e-stop packet reached the radio";
    const double latency_ms =
        std::chrono::duration<double, std::milli>(*c.session().estopSeen() - pressed).count();
    std::printf("e-stop latency key press -> packet on the emulated radio: %.2f ms\n", latency_ms);
    RecordProperty("estop_latency_us", static_cast<int>(latency_ms * 1000.0));
    EXPECT_LE(latency_ms, 20.0);

    ASSERT_TRUE(waitFor(
        [&] {
            for (const auto& v : c.session().simulator()->snapshots()) {
                if (v.state != ns::FlightState::Emergency || v.motors_on) {
                    return false;
                }
            }
            return true;
        },
        3000))
        << "not every vehicle is in Emergency with motors off";
    EXPECT_TRUE(waitFor(
        [&] {
            c.window->refresh();
            for (const auto& s : c.window->lastStatus()) {
                if (s.mode != ns::station::PilotMode::Stopped) {
                    return false;
                }
            }
            return true;
        },
        1000));
}

TEST(MainWindow, EscapeEStopsFromAChildWidgetToo) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();
    c.window->swarmTable()->setFocus();
    QTest::keyClick(c.window->swarmTable(), Qt::Key_Escape);
    EXPECT_TRUE(waitFor(
        [&] {
            for (const auto& v : c.session().simulator()->snapshots()) {
                if (v.motors_on) {
                    return false;
                }
            }
            return true;
        },
        3000));
}

TEST(MainWindow, KeyboardSelectsOneVehicleAndTakesOnlyItOff) {
    Console c(3);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    int changes = 0;
    QObject::connect(c.window.get(), &ns::ui::MainWindow::selectionChanged, [&] { ++changes; });
    QTest::keyClick(c.window.get(), Qt::Key_N);  // cf1
    QTest::keyClick(c.window.get(), Qt::Key_N);  // cf2
    QTest::keyClick(c.window.get(), Qt::Key_N);  // cf3
    QTest::keyClick(c.window.get(), Qt::Key_P);  // back to cf2
    ASSERT_EQ(c.window->targetIds(), std::vector<int>{2});
    EXPECT_EQ(c.window->selectedVehicleNames(), std::vector<std::string>{"cf2"});
    EXPECT_EQ(changes, 4);
    QTest::keyClick(c.window.get(), Qt::Key_T);
    auto sim = [&](std::size_t i) { return c.session().simulator()->snapshot(i); };
    ASSERT_TRUE(waitFor(
        [&] { return sim(1).state == ns::FlightState::Flying && sim(1).position_m.z() > 0.8; },
        20000))
        << c.describe();
    EXPECT_LT(sim(0).position_m.z(), 0.1);
    EXPECT_LT(sim(2).position_m.z(), 0.1);
    QTest::keyClick(c.window.get(), Qt::Key_L);  // land it again
    EXPECT_TRUE(waitFor([&] { return sim(1).position_m.z() < 0.1 && !sim(1).motors_on; }, 15000))
        << c.describe();
    // A for all: every row is selected and actions apply to everyone (by broadcast).
    QTest::keyClick(c.window.get(), Qt::Key_A);
    EXPECT_EQ(c.window->targetIds().size(), 3u);
    EXPECT_EQ(c.window->selectedVehicleNames().size(), 3u);
    EXPECT_TRUE(c.window->targetNames().empty());
}

TEST(MainWindow, AGoToThatWouldCollideIsRefusedWithTheNames) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.8f)) << c.describe();
    // cf1 onto cf2's spot while cf2 holds there.
    const auto s = c.status();
    ns::station::GoToTarget onto{"cf1", s[1].position_m, std::nullopt};
    const auto r = c.window->station().goTo({onto}).get();
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("cf1"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("cf2"), std::string::npos) << r.message;
    // A move clear of the other is accepted.
    ns::station::GoToTarget away{"cf1", s[0].position_m - ns::Vec3(0.5f, 0.0f, 0.0f), std::nullopt};
    const auto ok = c.window->station().goTo({away}).get();
    EXPECT_TRUE(ok.ok) << ok.message;
}

TEST(MainWindow, ABadRosterIsNamedByLineAndFieldAndTheSimulatedSwarmRuns) {
    console::TempDir dir;
    const auto file = dir.path / "crazyflies.yaml";
    std::ofstream(file) << "crazyflies:\n  - id: 1\n    channel: 80\n    initialPosition: [0, 0]\n";
    ns::ui::SessionOptions o = Console::options(2);
    o.roster = file;
    Console c(o);
    EXPECT_TRUE(c.session().simulated());
    const std::string problem = c.window->problemText().toStdString();
    EXPECT_NE(problem.find("line 4"), std::string::npos) << problem;
    EXPECT_NE(problem.find("initialPosition"), std::string::npos) << problem;
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EXPECT_EQ(c.status().size(), 2u);
}

TEST(MainWindow, ARosterWithoutItsDongleSaysHowToFixItAndSimulatesTheRoster) {
    console::TempDir dir;
    const auto file = dir.path / "crazyflies.yaml";
    std::ofstream(file) << "robots:\n"
                           "  alpha:\n    uri: radio://0/80/2M/E7E7E7E701\n"
                           "    initial_position: [0, 0, 0]\n"
                           "  beta:\n    uri: radio://0/80/2M/E7E7E7E702\n"
                           "    initial_position: [0.5, 0, 0]\n";
    ns::ui::SessionOptions o = Console::options(4);
    o.roster = file;
    Console c(o);
    // This machine has no Crazyradio plugged in (the test would see a real one otherwise).
    ASSERT_TRUE(c.session().simulated()) << c.session().problem();
    const std::string problem = c.window->problemText().toStdString();
    EXPECT_NE(problem.find("udev"), std::string::npos) << problem;
    EXPECT_NE(problem.find("1915"), std::string::npos) << problem;
    ASSERT_EQ(c.status().size(), 2u);
    EXPECT_EQ(c.status()[0].name, "alpha");
    EXPECT_EQ(c.status()[1].name, "beta");
    ASSERT_TRUE(c.waitReady()) << c.describe();
}

}  // namespace
