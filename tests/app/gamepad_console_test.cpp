// The gamepad dock and the roster editor inside the real console (MainWindow over the built-in
// simulated swarm): installed once, listed in the menus, and the gamepad's e-stop button
// reaches the emulated radio for every vehicle, with its latency measured.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QMenu>

#include <chrono>
#include <cstdio>

#include "../gamepad/virtual_pad.hpp"
#include "app/sim/serve_engine.hpp"
#include "app/ui/gamepad_panel.hpp"
#include "app/ui/roster_editor.hpp"
#include "app/ui/roster_table_model.hpp"
#include "console_fixture.hpp"

namespace {

using console::Console;
using console::waitFor;
using Steady = std::chrono::steady_clock;

bool menuHas(QMenu* menu, const QString& text) {
    for (QAction* a : menu->actions()) {
        if (a->text().remove(QLatin1Char('&')) == text) {
            return true;
        }
    }
    return false;
}

}  // namespace

TEST(GamepadConsole, DockAndRosterMenusAreInstalled) {
    Console c(2);
    auto* panel = c.window->findChild<ns::ui::GamepadPanel*>();
    ASSERT_NE(panel, nullptr);
    EXPECT_EQ(c.window->findChildren<ns::ui::GamepadPanel*>().size(), 1);
    auto* dock = qobject_cast<QDockWidget*>(panel->parentWidget());
    ASSERT_NE(dock, nullptr);
    EXPECT_TRUE(menuHas(c.window->viewMenu(), dock->windowTitle()));
    EXPECT_EQ(panel->targetCombo()->count(), 2);

    auto* edit = c.window->findChild<QAction*>(QStringLiteral("editRosterAction"));
    ASSERT_NE(edit, nullptr);
    EXPECT_NE(c.window->findChild<QAction*>(QStringLiteral("openRosterAction")), nullptr);
    EXPECT_NE(c.window->findChild<QAction*>(QStringLiteral("saveRosterAction")), nullptr);
    EXPECT_TRUE(c.window->fileMenu()->actions().contains(edit));
    edit->trigger();
    auto* editor = c.window->findChild<ns::ui::RosterEditor*>();
    ASSERT_NE(editor, nullptr);
    EXPECT_TRUE(editor->isVisible());
    // The roster the station runs, to edit and save.
    EXPECT_EQ(editor->model()->rowCount(), 2);
    EXPECT_EQ(editor->roster().vehicles.size(), c.window->station().engine().vehicleNames().size());
    editor->hide();
}

TEST(GamepadConsole, GamepadEStopButtonReachesTheRadioForEveryone) {
    ns::station::test::SdlJoystickScope sdl;
    ASSERT_TRUE(sdl.ok());
    ns::station::test::VirtualPad pad;
    ASSERT_TRUE(pad.attachController("Console Pad"));
    Console c(2);
    auto* panel = c.window->findChild<ns::ui::GamepadPanel*>();
    ASSERT_NE(panel, nullptr);
    ASSERT_TRUE(waitFor([&] { return panel->controller().gamepadConnected(); }, 2000));
    ASSERT_TRUE(c.waitReady()) << c.describe();
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.4f)) << c.describe();
    EXPECT_FALSE(panel->controller().manual());  // no manual mode, no target needed

    c.session().armEstopProbe();
    const auto pressed = Steady::now();
    pad.setButton(ns::station::GamepadButton::B, true);
    ASSERT_TRUE(waitFor([&] { return c.session().estopSeen().has_value(); }, 1000))
        << "no e-stop packet reached the radio";
    pad.setButton(ns::station::GamepadButton::B, false);
    const double latency_ms =
        std::chrono::duration<double, std::milli>(*c.session().estopSeen() - pressed).count();
    std::printf("gamepad e-stop button -> packet on the emulated radio: %.2f ms\n", latency_ms);
    RecordProperty("gamepad_estop_latency_us", static_cast<int>(latency_ms * 1000.0));
    // One 100 Hz poll period plus the station's queue; generous for a loaded CI machine.
    EXPECT_LE(latency_ms, 50.0);
    ASSERT_TRUE(waitFor(
        [&] {
            for (const auto& v : c.session().simulator()->snapshots()) {
                if (v.state != ns::FlightState::Emergency) {
                    return false;
                }
            }
            return true;
        },
        2000));
}
