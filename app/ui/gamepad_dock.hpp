#pragma once
// The gamepad dock (GamepadPanel: manual flight of one vehicle with an SDL gamepad, axis
// monitor, mapping editor) on the main window's Station, listed in the View menu. Without SDL2
// at build time it installs nothing.
namespace ns::ui {

class MainWindow;

void installGamepadDock(MainWindow& window);

}  // namespace ns::ui
