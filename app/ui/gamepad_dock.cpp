#include "app/ui/gamepad_dock.hpp"

#include "app/ui/main_window.hpp"

#ifdef NANOSWARM_HAVE_GAMEPAD
#include <QDockWidget>

#include "app/ui/event_log_dock.hpp"
#include "app/ui/gamepad_panel.hpp"
#endif

namespace ns::ui {

void installGamepadDock(MainWindow& window) {
#ifdef NANOSWARM_HAVE_GAMEPAD
    auto* dock =
        new QDockWidget(QCoreApplication::translate("ns::ui::GamepadDock", "Gamepad"), &window);
    dock->setObjectName(QStringLiteral("gamepadDock"));
    auto* panel = new GamepadPanel(window.station(), GamepadPanelOptions{}, dock);
    panel->setObjectName(QStringLiteral("gamepadPanel"));
    dock->setWidget(panel);
    window.addDock(dock, Qt::RightDockWidgetArea);
    // Its notes (a refused take-off, a mapping problem) stay in the event log, too.
    QObject::connect(panel, &GamepadPanel::message, &window, [&window](const QString& text) {
        window.eventLog()->addConsoleEntry(QString::fromLatin1(kEventKindCommand), QString(), text);
    });
    // The combo offers the vehicle selected in the swarm table; flying it is still the
    // explicit "Fly this vehicle" button.
    QObject::connect(&window, &MainWindow::selectionChanged, panel, [&window, panel] {
        const std::vector<std::string> names = window.selectedVehicleNames();
        if (names.size() == 1 && !panel->controller().manual()) {
            panel->setTargetChoice(QString::fromStdString(names.front()));
        }
    });
#else
    (void)window;
#endif
}

}  // namespace ns::ui
