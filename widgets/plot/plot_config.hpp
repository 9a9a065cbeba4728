#pragma once
// A plot dock's configuration as JSON, so the operator's plots (presets and chosen variables,
// hidden traces, time window) come back in the next run (app/ui/plot_docks.hpp keeps them in
// the settings). The vehicle name lookup is not stored: the caller supplies it again.
#include <QJsonArray>
#include <QJsonObject>
#include <optional>

#include "widgets/plot/plot_panel.hpp"

namespace ns::widgets {

QJsonObject plotPanelSpecToJson(const PlotPanelSpec& spec);
// Empty for anything that is not a stored spec (a damaged or foreign settings entry).
std::optional<PlotPanelSpec> plotPanelSpecFromJson(const QJsonObject& json);

}  // namespace ns::widgets
