#pragma once
// Plot presets that mirror the paper's figures, built from the firmware's log variable names
// (firmware/telemetry.cpp), so a preset plots real telemetry without any renaming.
#include <QList>

#include "widgets/plot/plot_dock.hpp"
#include "widgets/plot/plot_panel.hpp"

namespace ns::widgets {

// One quantity per axis, each with its unit: the figures' panels, not their overlays (a torque's
// noise on a second axis drowned the angles; the 0.33 N hover thrust flattened the lateral
// forces).
enum class PlotPreset : uint8_t {
    Attitude,  // figs. 13, 15, 19 (upper): desired vs actual roll/pitch [deg]
    Torque,    // figs. 13, 15, 19 (lower): torque τ and torque disturbance d̂ [N·m]
    Position,  // figs. 14, 16, 20: desired vs actual position [m]
    Force,  // figs. 17, 21, 24: force f_i and force disturbance f̂_e [N]; thrust on its own axis
    Track,  // figs. 18, 22: x–y track, desired and actual
};
inline constexpr PlotPreset kAllPlotPresets[] = {PlotPreset::Attitude, PlotPreset::Torque,
                                                 PlotPreset::Position, PlotPreset::Force,
                                                 PlotPreset::Track};

const char* plotPresetName(PlotPreset preset);
// Titles and legends name each vehicle through `names` (the roster's names); without it, or for
// an id it does not know, "cf<id>". With one vehicle only the title names it: the legend entries
// are just the quantities ("Φ", "Φd"), short enough to read in full.
PlotPanelSpec plotPreset(PlotPreset preset, const QList<int>& vehicles,
                         const VehicleNameLookup& names = {});
PlotDock* createPlotDock(PlotPreset preset, const QList<int>& vehicles, TelemetryModel* model,
                         UnitLookup units, const VehicleNameLookup& names,
                         QWidget* parent = nullptr);

}  // namespace ns::widgets
