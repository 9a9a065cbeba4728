#include "widgets/log_viewer/log_presets.hpp"

#include <QCoreApplication>

namespace ns::widgets {
namespace {

QString standIn(const QString& variable) {
    static const QStringList kEstimate = {QStringLiteral("stateEstimate.x"),
                                          QStringLiteral("stateEstimate.y"),
                                          QStringLiteral("stateEstimate.z")};
    static const QStringList kTarget = {QStringLiteral("ctrltarget.x"),
                                        QStringLiteral("ctrltarget.y"),
                                        QStringLiteral("ctrltarget.z")};
    const QString axis = variable.section(QLatin1Char('.'), 1);
    if (kEstimate.contains(variable)) {
        return QStringLiteral("mocap.") + axis;
    }
    if (kTarget.contains(variable)) {
        return QStringLiteral("setpoint.") + axis;
    }
    return {};
}

std::optional<LogChannelDesc> resolve(const ChannelLookup& lookup, int vehicle,
                                      const QString& variable) {
    if (auto c = lookup(vehicle, variable)) {
        return c;
    }
    const QString alt = standIn(variable);
    return alt.isEmpty() ? std::nullopt : lookup(vehicle, alt);
}

}  // namespace

VehicleNameLookup logVehicleNames(const QList<LogVehicleDesc>& vehicles) {
    return [vehicles](int id) {
        for (const auto& v : vehicles) {
            if (v.id == id) {
                return v.name;
            }
        }
        return QString();
    };
}

LogPresetLayout logPreset(PlotPreset preset, const QList<int>& vehicles,
                          const ChannelLookup& lookup, const VehicleNameLookup& names) {
    const PlotPanelSpec spec = plotPreset(preset, vehicles, names);
    LogPresetLayout out;
    out.title = spec.title;
    out.left_title = spec.left_title;
    out.right_title = spec.right_title;
    out.xy = spec.kind == PlotPanelSpec::Kind::XY;
    for (const auto& t : spec.traces) {
        const auto c = resolve(lookup, t.vehicle, t.variable);
        if (!c) {
            out.missing << vehicleLabel(names, t.vehicle) + QLatin1Char(' ') + t.variable;
            continue;
        }
        LogSeriesSpec s;
        s.channel = c->id;
        s.vehicle = t.vehicle;
        // The live preset leaves a lone vehicle's name to the title; here series of other
        // vehicles may join the panel and the statistics list them together: the name stays.
        const QString prefix = vehicleLabel(names, t.vehicle) + QLatin1Char(' ');
        s.label = t.label.isEmpty()      ? prefix + c->name
                  : vehicles.size() == 1 ? prefix + t.label
                                         : t.label;
        s.unit = t.unit.isEmpty() ? c->unit : t.unit;
        s.color = t.color;
        s.right_axis = t.axis == PlotAxis::Right;
        s.transform.scale = t.scale;
        out.series.append(s);
    }
    for (const auto& t : spec.xy_traces) {
        const auto x = resolve(lookup, t.vehicle, t.x_variable);
        const auto y = resolve(lookup, t.vehicle, t.y_variable);
        if (!x || !y) {
            out.missing << QStringLiteral("%1 %2/%3")
                               .arg(vehicleLabel(names, t.vehicle), t.x_variable, t.y_variable);
            continue;
        }
        const QString label = vehicles.size() == 1
                                  ? vehicleLabel(names, t.vehicle) + QLatin1Char(' ') + t.label
                                  : t.label;
        out.tracks.append(LogXYTrack{x->id, y->id, label, t.color});
    }
    return out;
}

std::optional<PlotPreset> plotPresetFromKey(const QString& key) {
    for (PlotPreset p : kAllPlotPresets) {
        if (plotPresetKey(p).compare(key.trimmed(), Qt::CaseInsensitive) == 0) {
            return p;
        }
    }
    return std::nullopt;
}

QString plotPresetKey(PlotPreset preset) {
    switch (preset) {
        case PlotPreset::Attitude:
            return QStringLiteral("attitude");
        case PlotPreset::Torque:
            return QStringLiteral("torque");
        case PlotPreset::Position:
            return QStringLiteral("position");
        case PlotPreset::Force:
            return QStringLiteral("force");
        case PlotPreset::Track:
            return QStringLiteral("track");
    }
    return {};
}

}  // namespace ns::widgets
