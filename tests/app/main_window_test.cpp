// The operator console over the built-in simulated swarm (offscreen): take off all, see them
// fly, screenshot; the e-stop shortcut reaches the radio fast and stops everyone; keyboard-only
// selection and take-off.
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QTest>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "app/ui/main_window.hpp"
#include "app/ui/sim_backend.hpp"

namespace {

using Steady = std::chrono::steady_clock;

QApplication& app() {
    static int argc = 1;
    static char name[] = "test_app";
    static char* argv[] = {name, nullptr};
    static QApplication* a = new QApplication(argc, argv);
    return *a;
}

// Processes events until `done` holds or the time is up.
bool waitFor(const std::function<bool()>& done, int timeout_ms) {
    const auto end = Steady::now() + std::chrono::milliseconds(timeout_ms);
    while (Steady::now() < end) {
        if (done()) {
            return true;
        }
        QTest::qWait(20);
    }
    return done();
}

bool linksUp(const nsui::SwarmSnapshot& s) {
    for (const auto& v : s.vehicles) {
        if (v.status.link != ns::widgets::LinkHealth::Connected ||
            !std::isfinite(v.status.mocap_age_ms) || v.status.mocap_age_ms > 100.0f) {
            return false;
        }
    }
    return !s.vehicles.empty();
}

bool allFlying(const nsui::SwarmSnapshot& s, float min_z) {
    for (const auto& v : s.vehicles) {
        if (v.status.flight_state != ns::FlightState::Flying || v.status.position_m.z() < min_z) {
            return false;
        }
    }
    return !s.vehicles.empty();
}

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

struct Console {
    std::shared_ptr<nsui::SimBackend> backend;
    std::unique_ptr<nsui::MainWindow> window;
    explicit Console(int vehicles) {
        app();
        nsui::SimBackendConfig c;
        c.vehicles = vehicles;
        backend = std::make_shared<nsui::SimBackend>(c);
        window = std::make_unique<nsui::MainWindow>(backend);
        window->show();
        QApplication::setActiveWindow(window.get());
    }
};

TEST(MainWindow, FourSimulatedVehiclesTakeOffFlyAndTheScreenshotIsNotBlank) {
    Console c(4);
    ASSERT_TRUE(waitFor([&] { return linksUp(c.backend->snapshot()); }, 8000))
        << "links or mocap did not come up";
    EXPECT_EQ(c.window->swarmTable()->swarmModel()->rowCount(), 4);
    EXPECT_EQ(c.window->topView()->vehicleIds().size(), 4);
    // Sitting on the ground before take-off.
    for (const auto& v : c.backend->snapshot().vehicles) {
        EXPECT_LT(v.status.position_m.z(), 0.1f) << v.status.name.toStdString();
    }
    c.window->takeoffTargets();
    ASSERT_TRUE(waitFor([&] { return allFlying(c.backend->snapshot(), 0.8f); }, 20000))
        << "not every vehicle reached Flying near 1 m";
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
}

TEST(MainWindow, SpaceEStopsEveryVehicleWithinTwentyMilliseconds) {
    Console c(4);
    ASSERT_TRUE(waitFor([&] { return linksUp(c.backend->snapshot()); }, 8000));
    c.window->takeoffTargets();
    ASSERT_TRUE(waitFor([&] { return allFlying(c.backend->snapshot(), 0.5f); }, 20000));

    c.backend->armEstopProbe();
    const auto pressed = Steady::now();
    QTest::keyClick(c.window.get(), Qt::Key_Space);
    ASSERT_TRUE(waitFor([&] { return c.backend->estopSeen().has_value(); }, 1000))
        << "no e-stop packet reached the radio";
    const double latency_ms =
        std::chrono::duration<double, std::milli>(*c.backend->estopSeen() - pressed).count();
    std::printf("e-stop latency key press -> packet on the emulated radio: %.2f ms\n", latency_ms);
    RecordProperty("estop_latency_us", static_cast<int>(latency_ms * 1000.0));
    EXPECT_LE(latency_ms, 20.0);

    ASSERT_TRUE(waitFor(
        [&] {
            for (const auto& v : c.backend->engine().snapshots()) {
                if (v.state != ns::FlightState::Emergency || v.motors_on) {
                    return false;
                }
            }
            return true;
        },
        3000))
        << "not every vehicle is in Emergency with motors off";
}

TEST(MainWindow, EscapeEStopsFromAChildWidgetToo) {
    Console c(2);
    ASSERT_TRUE(waitFor([&] { return linksUp(c.backend->snapshot()); }, 8000));
    c.window->takeoffTargets();
    ASSERT_TRUE(waitFor([&] { return allFlying(c.backend->snapshot(), 0.5f); }, 20000));
    c.window->swarmTable()->setFocus();
    QTest::keyClick(c.window->swarmTable(), Qt::Key_Escape);
    EXPECT_TRUE(waitFor(
        [&] {
            for (const auto& v : c.backend->engine().snapshots()) {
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
    ASSERT_TRUE(waitFor([&] { return linksUp(c.backend->snapshot()); }, 8000));
    QTest::keyClick(c.window.get(), Qt::Key_N);  // cf1
    QTest::keyClick(c.window.get(), Qt::Key_N);  // cf2
    QTest::keyClick(c.window.get(), Qt::Key_N);  // cf3
    QTest::keyClick(c.window.get(), Qt::Key_P);  // back to cf2
    ASSERT_EQ(c.window->targetIds(), std::vector<int>{2});
    QTest::keyClick(c.window.get(), Qt::Key_T);
    ASSERT_TRUE(waitFor(
        [&] {
            const auto s = c.backend->snapshot();
            return s.vehicles[1].status.flight_state == ns::FlightState::Flying &&
                   s.vehicles[1].status.position_m.z() > 0.8f;
        },
        20000));
    const auto s = c.backend->snapshot();
    EXPECT_LT(s.vehicles[0].status.position_m.z(), 0.1f);
    EXPECT_LT(s.vehicles[2].status.position_m.z(), 0.1f);
    QTest::keyClick(c.window.get(), Qt::Key_L);  // land it again
    EXPECT_TRUE(waitFor(
        [&] { return c.backend->snapshot().vehicles[1].status.position_m.z() < 0.1f; }, 15000));
    // A for all: the selection is empty again and actions apply to everyone.
    QTest::keyClick(c.window.get(), Qt::Key_A);
    EXPECT_EQ(c.window->targetIds().size(), 3u);
}

TEST(MainWindow, AFormationThatWouldCollideIsRefusedWithTheNames) {
    Console c(2);
    ASSERT_TRUE(waitFor([&] { return linksUp(c.backend->snapshot()); }, 8000));
    c.window->takeoffTargets();
    ASSERT_TRUE(waitFor([&] { return allFlying(c.backend->snapshot(), 0.8f); }, 20000));
    // cf1 onto cf2's spot while cf2 holds there.
    const auto s = c.backend->snapshot();
    const auto r = c.backend->goTo(1, s.vehicles[1].status.position_m);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("cf1"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("cf2"), std::string::npos) << r.message;
    // A move clear of the other is accepted.
    const ns::Vec3 away = s.vehicles[0].status.position_m - ns::Vec3(0.5f, 0.0f, 0.0f);
    EXPECT_TRUE(c.backend->goTo(1, away).ok);
}

}  // namespace
