#pragma once
// The paper's figure presets (widgets/plot/plot_presets: the same names and traces as the live
// plots) laid out over the channels of a recording.
#include <QList>
#include <QString>
#include <QStringList>
#include <functional>
#include <optional>

#include "widgets/log_viewer/log_data.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/log_viewer/log_xy_panel.hpp"
#include "widgets/plot/plot_presets.hpp"

namespace ns::widgets {

// The channel of (vehicle, name) in the recording, if it has one.
using ChannelLookup = std::function<std::optional<LogChannelDesc>(int vehicle, const QString&)>;

struct LogPresetLayout {
    QString title;
    bool xy = false;
    QString left_title;
    QString right_title;
    QList<LogSeriesSpec> series;  // !xy
    QList<LogXYTrack> tracks;     // xy
    QStringList missing;          // "cf5 att.roll": traces the recording lacks
};

// Traces a log lacks are looked up under their recorded stand-ins: the mocap pose for
// stateEstimate.x/y/z and the station's setpoint for ctrltarget.x/y/z.
// Titles and labels carry the vehicles' names in the recording (`names`: its vehicles table),
// not their 0-based ids.
LogPresetLayout logPreset(PlotPreset preset, const QList<int>& vehicles,
                          const ChannelLookup& lookup, const VehicleNameLookup& names);
// The name lookup over a recording's vehicle list.
VehicleNameLookup logVehicleNames(const QList<LogVehicleDesc>& vehicles);

// "attitude", "torque", "position", "force", "track" (the --render names).
std::optional<PlotPreset> plotPresetFromKey(const QString& key);
QString plotPresetKey(PlotPreset preset);

}  // namespace ns::widgets
