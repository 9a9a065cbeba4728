#include "app/ui/install_panels.hpp"

#include "app/ui/calibration_dock.hpp"
#include "app/ui/gamepad_dock.hpp"
#include "app/ui/language_menu.hpp"
#include "app/ui/log_viewer_window.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/mocap_settings_dialog.hpp"
#include "app/ui/recorder_controls.hpp"
#include "app/ui/roster_editor.hpp"
#include "app/ui/sim_faults_menu.hpp"
#include "app/ui/trajectory_dock.hpp"
#include "app/ui/tuning_dock.hpp"

namespace ns::ui {

// One line per panel: installXxx(window), declared in that panel's own header.
void installPanels([[maybe_unused]] MainWindow& window) {
    installGamepadDock(window);
    installRosterEditor(window);
    installRecorder(window);
    installTuning(window);
    installLogViewerMenu(window);
    installCalibration(window);
    installTrajectoryDock(window);
    installLanguageMenu(window);
    installSimFaultsMenu(window);
    installMocapSettings(window);
}

}  // namespace ns::ui
