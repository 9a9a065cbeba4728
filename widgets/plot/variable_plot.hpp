#pragma once
// A live plot of log variables the operator chose (app/ui/log_config_dialog.hpp), for any set of
// vehicles: one quantity per axis, as the presets do. The variables are grouped by unit; the
// first unit goes on the left axis, the second on the right, and every further pair of units
// gets a plot of its own, so no axis mixes metres with newtons.
#include <QList>
#include <QStringList>

#include "widgets/plot/plot_panel.hpp"

namespace ns::widgets {

QList<PlotPanelSpec> variablePlots(const QStringList& variables, const QList<int>& vehicles,
                                   const UnitLookup& units, const VehicleNameLookup& names,
                                   double log_rate_hz);

}  // namespace ns::widgets
