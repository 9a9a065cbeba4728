#include "widgets/plot/plot_presets.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <cmath>
#include <numbers>

#include "widgets/plot_model/palette.hpp"

namespace ns::widgets {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// One vehicle's traces: its id and the name its legends carry.
struct PresetVehicle {
    int id = 0;
    QString name;
};

TraceSpec trace(const PresetVehicle& vehicle, const QString& variable, const QString& label,
                QColor color, PlotAxis axis = PlotAxis::Left, double scale = 1.0,
                const QString& unit = {}) {
    TraceSpec t;
    t.vehicle = vehicle.id;
    t.variable = variable;
    t.label = vehicle.name + QLatin1Char(' ') + label;
    t.color = color;
    t.axis = axis;
    t.scale = scale;
    t.unit = unit;
    return t;
}

QString vehicleList(const QList<int>& vehicles, const VehicleNameLookup& names) {
    QStringList s;
    for (int v : vehicles) {
        s << vehicleLabel(names, v);
    }
    return s.join(QStringLiteral(", "));
}

}  // namespace

const char* plotPresetName(PlotPreset preset) {
    switch (preset) {
        // English; shown through QCoreApplication::translate("ns::widgets", name).
        case PlotPreset::Attitude:
            return QT_TRANSLATE_NOOP("ns::widgets", "Attitude, torque, disturbance");
        case PlotPreset::Position:
            return QT_TRANSLATE_NOOP("ns::widgets", "Position");
        case PlotPreset::Force:
            return QT_TRANSLATE_NOOP("ns::widgets", "Force and force disturbance");
        case PlotPreset::Track:
            return QT_TRANSLATE_NOOP("ns::widgets", "x-y track");
    }
    return QT_TRANSLATE_NOOP("ns::widgets", "Plot");
}

PlotPanelSpec plotPreset(PlotPreset preset, const QList<int>& vehicles,
                         const VehicleNameLookup& names) {
    PlotPanelSpec spec;
    spec.title = QStringLiteral("%1 — %2").arg(
        QCoreApplication::translate("ns::widgets", plotPresetName(preset)),
        vehicleList(vehicles, names));
    spec.vehicle_names = names;
    // Components of one vehicle keep its hue family but step in hue; with one vehicle on the
    // plot there is no family to keep, so they step far enough apart to tell roll from pitch.
    const int hue_step = vehicles.size() == 1 ? 90 : 25;
    auto colorOf = [hue_step](int vehicle_index, int component, bool secondary) {
        return componentColor(vehicle_index, component, secondary, hue_step);
    };
    for (int vi = 0; vi < vehicles.size(); ++vi) {
        const PresetVehicle v{vehicles[vi], vehicleLabel(names, vehicles[vi])};
        switch (preset) {
            case PlotPreset::Attitude: {
                // Euler angles of q_bi (att.*) and of q_di (attDes.*), shown in degrees as in
                // the figures; τ (eq. 10) and d̂ (eq. 12) on the right axis.
                spec.left_title = QCoreApplication::translate("ns::widgets", "attitude");
                spec.right_title = QCoreApplication::translate("ns::widgets", "torque");
                const QString deg = QStringLiteral("deg");
                spec.traces << trace(v, "att.roll", "Φ", colorOf(vi, 0, false), PlotAxis::Left,
                                     kRadToDeg, deg)
                            << trace(v, "attDes.roll", "Φd", colorOf(vi, 0, true), PlotAxis::Left,
                                     kRadToDeg, deg)
                            << trace(v, "att.pitch", "Θ", colorOf(vi, 1, false), PlotAxis::Left,
                                     kRadToDeg, deg)
                            << trace(v, "attDes.pitch", "Θd", colorOf(vi, 1, true), PlotAxis::Left,
                                     kRadToDeg, deg)
                            << trace(v, "tau.x", "τΦ", colorOf(vi, 2, false), PlotAxis::Right)
                            << trace(v, "tau.y", "τΘ", colorOf(vi, 3, false), PlotAxis::Right)
                            << trace(v, "torqueObs.x", "d̂Φ", colorOf(vi, 2, true), PlotAxis::Right)
                            << trace(v, "torqueObs.y", "d̂Θ", colorOf(vi, 3, true), PlotAxis::Right);
                break;
            }
            case PlotPreset::Position: {
                // p̂_b against the filtered desired position p_d (eq. 18).
                spec.left_title = QCoreApplication::translate("ns::widgets", "position");
                const char* axes[] = {"x", "y", "z"};
                for (int k = 0; k < 3; ++k) {
                    const QString a = QString::fromLatin1(axes[k]);
                    spec.traces << trace(v, "stateEstimate." + a, a, colorOf(vi, k, false))
                                << trace(v, "ctrltarget." + a, a + "d", colorOf(vi, k, true));
                }
                break;
            }
            case PlotPreset::Force: {
                // f_i (eq. 19) and f̂_e (eq. 24); landing events as markers (fig. 24).
                spec.left_title = QCoreApplication::translate("ns::widgets", "force");
                const char* fi[] = {"forceCtl.fiX", "forceCtl.fiY", "forceCtl.fiZ"};
                const char* fe[] = {"forceObs.x", "forceObs.y", "forceObs.z"};
                const char* axes[] = {"x", "y", "z"};
                for (int k = 0; k < 3; ++k) {
                    const QString a = QString::fromLatin1(axes[k]);
                    spec.traces << trace(v, fi[k], "fi," + a, colorOf(vi, k, false))
                                << trace(v, fe[k], "f̂e," + a, colorOf(vi, k, true));
                }
                break;
            }
            case PlotPreset::Track: {
                spec.kind = PlotPanelSpec::Kind::XY;
                spec.window_s = 30.0;
                XYTraceSpec actual;
                actual.vehicle = v.id;
                actual.x_variable = QStringLiteral("stateEstimate.x");
                actual.y_variable = QStringLiteral("stateEstimate.y");
                actual.label = v.name + QStringLiteral(" p");
                actual.color = colorOf(vi, 0, false);
                XYTraceSpec desired = actual;
                desired.x_variable = QStringLiteral("ctrltarget.x");
                desired.y_variable = QStringLiteral("ctrltarget.y");
                desired.label = v.name + QStringLiteral(" pd");
                desired.color = colorOf(vi, 0, true);
                spec.xy_traces << actual << desired;
                break;
            }
        }
    }
    return spec;
}

PlotDock* createPlotDock(PlotPreset preset, const QList<int>& vehicles, TelemetryModel* model,
                         UnitLookup units, const VehicleNameLookup& names, QWidget* parent) {
    return new PlotDock(model, std::move(units), plotPreset(preset, vehicles, names), parent);
}

}  // namespace ns::widgets
