#pragma once
// Which log variables the console asks every vehicle for, and their units: exactly what the plot
// presets (widgets/plot/plot_presets.hpp) draw, so every preset has data, with the units from
// the log description the firmware's log table is built from (core/catalog/log_vars.tsv), so the
// axes say what they show.
#include <QString>
#include <string>
#include <vector>

namespace ns::ui {

// Every variable of every preset's traces, once, in preset order.
std::vector<std::string> presetTelemetryVariables();
// The event counters that become plot markers ("event.landing", ...): slow, with the status.
std::vector<std::string> eventCounterVariables();
// "rad", "N", "m/s" ...; empty when the firmware does not log the variable.
QString firmwareUnit(const QString& variable);

}  // namespace ns::ui
