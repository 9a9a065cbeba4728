#pragma once
// Plot presets that mirror the paper's figures, built from the firmware's log variable names
// (firmware/telemetry.cpp), so a preset plots real telemetry without any renaming.
#include <QList>

#include "widgets/plot/plot_dock.hpp"
#include "widgets/plot/plot_panel.hpp"

namespace ns::widgets {

enum class PlotPreset : uint8_t {
    Attitude,  // figs. 13, 15, 19: desired vs actual roll/pitch with τ and d̂
    Position,  // figs. 14, 16, 20: desired vs actual position
    Force,     // figs. 17, 21, 24: control force f_i and force disturbance f̂_e
    Track,     // figs. 18, 22: x–y track, desired and actual
};
inline constexpr PlotPreset kAllPlotPresets[] = {PlotPreset::Attitude, PlotPreset::Position,
                                                 PlotPreset::Force, PlotPreset::Track};

const char* plotPresetName(PlotPreset preset);
// Titles and legends name each vehicle through `names` (the roster's names); without it, or for
// an id it does not know, "cf<id>".
PlotPanelSpec plotPreset(PlotPreset preset, const QList<int>& vehicles,
                         const VehicleNameLookup& names = {});
PlotDock* createPlotDock(PlotPreset preset, const QList<int>& vehicles, TelemetryModel* model,
                         UnitLookup units, const VehicleNameLookup& names,
                         QWidget* parent = nullptr);

}  // namespace ns::widgets
