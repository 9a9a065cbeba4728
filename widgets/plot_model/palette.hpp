#pragma once
// The one palette of every plot, live (widgets/plot) or recorded (widgets/log_viewer): a trace
// given no colour takes the next series colour of its panel, and the paper presets colour by
// vehicle, the desired trace a lighter shade of the actual one.
#include <QColor>

namespace ns::widgets {

// The index-th colour for traces without one of their own (the tab10 order), cycling.
QColor seriesColor(int index);

// One hue per vehicle (by its index in the plot, not its id); `desired` is the lighter shade.
// Pairs read together without dashed pens (dashes make a stroke far slower).
QColor vehicleColor(int vehicle_index, bool desired);

// Component `component` (roll, pitch, …) of a vehicle: its hue family stepped by hue_step
// degrees per component.
QColor componentColor(int vehicle_index, int component, bool desired, int hue_step);

}  // namespace ns::widgets
