// A 0.5 s occlusion of one vehicle in the built-in swarm (Tools → Simulation → Hide from the
// cameras): the station sees the body lost at once and counts the occlusion; the vehicle's pose
// failsafe takes over after failsafe.poseTmo (0.2 s) and the engine reports it from the
// vehicle's own console line; the vehicle comes down blind and stops its motors (the documented
// end, docs/station.md "Mocap health"), while the others fly on; the flight log holds the
// mocap health channels, the lost / found notes and the vehicle's failsafe.
#include <gtest/gtest.h>

#include <QAction>
#include <QMenu>
#include <QStandardPaths>

#include "app/recorder/log_reader.hpp"
#include "app/sim/serve_engine.hpp"
#include "app/ui/recorder_controls.hpp"
#include "console_fixture.hpp"
#include "widgets/swarm_table/swarm_table_model.hpp"

namespace {

using console::Console;
using console::waitFor;

QAction* findAction(QWidget& window, const QString& text) {
    for (QMenu* menu : window.findChildren<QMenu*>()) {
        for (QAction* a : menu->actions()) {
            if (a->text().remove('&') == text) {
                return a;
            }
        }
    }
    return nullptr;
}

const ns::station::VehicleStatus& vehicle(const std::vector<ns::station::VehicleStatus>& all,
                                          const std::string& name) {
    for (const auto& s : all) {
        if (s.name == name) {
            return s;
        }
    }
    throw std::runtime_error("no vehicle " + name);
}

TEST(ConsoleOcclusion, HalfASecondUnseenEndsInThePoseFailsafeAndIsInTheLog) {
    QStandardPaths::setTestModeEnabled(true);  // recordings into a scratch folder
    Console c(3);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    auto* recorder = c.window->findChild<ns::ui::RecorderControls*>();
    ASSERT_NE(recorder, nullptr);
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();
    ASSERT_TRUE(waitFor([&] { return recorder->recorder().info().recording; }, 3000));
    // Healthy: the simulator's 100 Hz, a latency from its timestamps plus the radio's.
    ASSERT_TRUE(waitFor([&] { return vehicle(c.status(), "cf2").mocap.rate_hz > 80.0; }, 3000));
    const auto healthy = vehicle(c.status(), "cf2").mocap;
    ASSERT_TRUE(healthy.latency_ms.has_value());
    EXPECT_GE(*healthy.latency_ms, 10.0);  // the world's mocap.latency_s
    EXPECT_LT(*healthy.latency_ms, 100.0);
    EXPECT_EQ(healthy.occlusions, 0u);

    // The menu acts on the selection: cf2 only.
    c.window->selectNext();
    c.window->selectNext();
    ASSERT_EQ(c.window->targetNames(), std::vector<std::string>{"cf2"});
    QAction* hide = findAction(*c.window, QStringLiteral("Hide from the cameras for 0.5 s"));
    ASSERT_NE(hide, nullptr);
    hide->trigger();
    ASSERT_TRUE(waitFor([&] { return vehicle(c.status(), "cf2").mocap_lost; }, 300));
    EXPECT_EQ(vehicle(c.status(), "cf2").mocap.occlusions, 1u);
    EXPECT_FALSE(vehicle(c.status(), "cf1").mocap_lost);
    // The failsafe, told by the vehicle.
    ASSERT_TRUE(waitFor([&] { return vehicle(c.status(), "cf2").pose_failsafe; }, 2000))
        << c.describe();
    // The row says so, in red.
    auto* table = c.window->swarmTable()->swarmModel();
    EXPECT_TRUE(waitFor(
        [&] {
            return table->data(table->index(1, ns::widgets::SwarmTableModel::AdviceColumn))
                .toString()
                .startsWith(QStringLiteral("pose lost"));
        },
        1000));
    // Seen again after 0.5 s, but the failsafe goes on to the floor and stops the motors.
    ASSERT_TRUE(waitFor([&] { return !vehicle(c.status(), "cf2").mocap_lost; }, 2000));
    ASSERT_TRUE(waitFor(
        [&] {
            const auto s = vehicle(c.status(), "cf2");
            return s.position_m.z() < 0.1f && s.flight_state == ns::FlightState::Emergency;
        },
        8000))
        << c.describe();
    // Down: the failsafe is over, as far as the engine is concerned.
    EXPECT_TRUE(waitFor([&] { return !vehicle(c.status(), "cf2").pose_failsafe; }, 1000));
    EXPECT_GT(vehicle(c.status(), "cf1").position_m.z(), 0.4f);
    EXPECT_GT(vehicle(c.status(), "cf3").position_m.z(), 0.4f);

    const std::string file = recorder->recorder().info().file;
    recorder->recorder().stop();
    recorder->recorder().waitClosed();
    ns::rec::LogReader log(file);
    int cf2 = -1;
    for (const auto& v : log.vehicles()) {
        cf2 = v.name == "cf2" ? v.id : cf2;
    }
    ASSERT_GE(cf2, 0);
    const auto* tracked = log.findChannel(cf2, "mocap.tracked");
    ASSERT_NE(tracked, nullptr);
    int unseen = 0;
    for (const auto& s : log.samples(tracked->id, tracked->t0_s, tracked->t1_s)) {
        unseen += s.value < 0.5 ? 1 : 0;
    }
    EXPECT_GT(unseen, 10);  // ~0.5 s at the 50 Hz tick
    EXPECT_NE(log.findChannel(cf2, "mocap.latency"), nullptr);
    EXPECT_NE(log.findChannel(cf2, "mocap.age"), nullptr);
    bool lost_note = false, found_note = false, failsafe = false;
    for (const auto& e : log.events()) {
        if (e.vehicle_id != cf2) {
            continue;
        }
        lost_note = lost_note || e.text == "mocap: lost";
        found_note = found_note || e.text == "mocap: tracked again";
        failsafe = failsafe || e.text.find("pose lost") != std::string::npos;
    }
    EXPECT_TRUE(lost_note);
    EXPECT_TRUE(found_note);
    EXPECT_TRUE(failsafe);
}

}  // namespace
