#pragma once
// Tools → Simulation: faults to try the console and the vehicles against, on the built-in
// simulated swarm only (a real swarm has no such menu): hide the selected vehicles from the
// cameras for 0.5 s (the firmware's pose failsafe acts after failsafe.poseTmo = 0.2 s,
// docs/station.md "Mocap health"), cut or restore their radio links.
namespace ns::ui {

class MainWindow;

inline constexpr double kSimOcclusion_s = 0.5;

void installSimFaultsMenu(MainWindow& window);

}  // namespace ns::ui
