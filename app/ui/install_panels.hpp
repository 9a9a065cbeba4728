#pragma once
// The one place where panels of the other parts of the console (gamepad, roster editor,
// recorder, log viewer, tuning, calibration, trajectory, language menu) join the main window.
// MainWindow's constructor calls it last, when the station, the menus and the tool bar exist.
namespace ns::ui {

class MainWindow;
void installPanels(MainWindow& window);

}  // namespace ns::ui
