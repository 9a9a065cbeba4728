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
    t.label = vehicle.name.isEmpty() ? label : vehicle.name + QLatin1Char(' ') + label;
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
            return QT_TRANSLATE_NOOP("ns::widgets", "Attitude");
        case PlotPreset::Torque:
            return QT_TRANSLATE_NOOP("ns::widgets", "Torque and torque disturbance");
        case PlotPreset::Position:
            return QT_TRANSLATE_NOOP("ns::widgets", "Position");
        case PlotPreset::Force:
            return QT_TRANSLATE_NOOP("ns::widgets", "Force and force disturbance");
        case PlotPreset::Track:
            return QT_TRANSLATE_NOOP("ns::widgets", "x-y track");
    }
    return QT_TRANSLATE_NOOP("ns::widgets", "Plot");
}

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ns::widgets", text);
}

// Component colours of one vehicle: its hue family, stepped in hue; with one vehicle on the plot
// there is no family to keep, so they step far enough apart to tell roll from pitch.
struct PresetColors {
    int hue_step = 25;
    QColor operator()(int vehicle_index, int component, bool secondary) const {
        return componentColor(vehicle_index, component, secondary, hue_step);
    }
};

void addAttitude(PlotPanelSpec& spec, const PresetVehicle& v, int vi, const PresetColors& c) {
    // Euler angles of q_bi (att.*) and of q_di (attDes.*), in degrees as in the figures.
    spec.left_title = tr("attitude");
    const QString deg = QStringLiteral("deg");
    spec.traces << trace(v, "att.roll", "Φ", c(vi, 0, false), PlotAxis::Left, kRadToDeg, deg)
                << trace(v, "attDes.roll", "Φd", c(vi, 0, true), PlotAxis::Left, kRadToDeg, deg)
                << trace(v, "att.pitch", "Θ", c(vi, 1, false), PlotAxis::Left, kRadToDeg, deg)
                << trace(v, "attDes.pitch", "Θd", c(vi, 1, true), PlotAxis::Left, kRadToDeg, deg);
}

void addTorque(PlotPanelSpec& spec, const PresetVehicle& v, int vi, const PresetColors& c) {
    // τ (eq. 10) and d̂ (eq. 12): both torques, one axis.
    spec.left_title = tr("torque");
    spec.traces << trace(v, "tau.x", "τΦ", c(vi, 0, false))
                << trace(v, "torqueObs.x", "d̂Φ", c(vi, 0, true))
                << trace(v, "tau.y", "τΘ", c(vi, 1, false))
                << trace(v, "torqueObs.y", "d̂Θ", c(vi, 1, true));
}

void addPosition(PlotPanelSpec& spec, const PresetVehicle& v, int vi, const PresetColors& c) {
    // p̂_b against the filtered desired position p_d (eq. 18).
    spec.left_title = tr("position");
    const char* axes[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const QString a = QString::fromLatin1(axes[k]);
        spec.traces << trace(v, "stateEstimate." + a, a, c(vi, k, false))
                    << trace(v, "ctrltarget." + a, a + "d", c(vi, k, true));
    }
}

void addForce(PlotPanelSpec& spec, const PresetVehicle& v, int vi, const PresetColors& c) {
    // f_i (eq. 19) and f̂_e (eq. 24); the hover thrust f_i,z (m g ≈ 0.33 N) on the right axis, so
    // it does not flatten the lateral forces and the disturbance around zero.
    spec.left_title = tr("force");
    spec.right_title = tr("thrust");
    spec.traces << trace(v, "forceCtl.fiX", "fi,x", c(vi, 0, false))
                << trace(v, "forceObs.x", "f̂e,x", c(vi, 0, true))
                << trace(v, "forceCtl.fiY", "fi,y", c(vi, 1, false))
                << trace(v, "forceObs.y", "f̂e,y", c(vi, 1, true))
                << trace(v, "forceObs.z", "f̂e,z", c(vi, 2, true))
                << trace(v, "forceCtl.fiZ", "fi,z", c(vi, 2, false), PlotAxis::Right);
}

void addTrack(PlotPanelSpec& spec, const PresetVehicle& v, int vi, const PresetColors& c) {
    spec.kind = PlotPanelSpec::Kind::XY;
    spec.window_s = 30.0;
    XYTraceSpec actual;
    actual.vehicle = v.id;
    actual.x_variable = QStringLiteral("stateEstimate.x");
    actual.y_variable = QStringLiteral("stateEstimate.y");
    actual.label = v.name.isEmpty() ? QStringLiteral("p") : v.name + QStringLiteral(" p");
    actual.color = c(vi, 0, false);
    XYTraceSpec desired = actual;
    desired.x_variable = QStringLiteral("ctrltarget.x");
    desired.y_variable = QStringLiteral("ctrltarget.y");
    desired.label = v.name.isEmpty() ? QStringLiteral("pd") : v.name + QStringLiteral(" pd");
    desired.color = c(vi, 0, true);
    spec.xy_traces << actual << desired;
}

using PresetBuilder = void (*)(PlotPanelSpec&, const PresetVehicle&, int, const PresetColors&);

PresetBuilder builderOf(PlotPreset preset) {
    switch (preset) {
        case PlotPreset::Attitude:
            return addAttitude;
        case PlotPreset::Torque:
            return addTorque;
        case PlotPreset::Position:
            return addPosition;
        case PlotPreset::Force:
            return addForce;
        case PlotPreset::Track:
            return addTrack;
    }
    return addPosition;
}

}  // namespace

PlotPanelSpec plotPreset(PlotPreset preset, const QList<int>& vehicles,
                         const VehicleNameLookup& names) {
    PlotPanelSpec spec;
    spec.title =
        QStringLiteral("%1 — %2").arg(tr(plotPresetName(preset)), vehicleList(vehicles, names));
    spec.vehicle_names = names;
    const PresetColors colors{vehicles.size() == 1 ? 90 : 25};
    const PresetBuilder build = builderOf(preset);
    for (int vi = 0; vi < vehicles.size(); ++vi) {
        // One vehicle: its name is in the title, the legend needs only the quantity.
        const QString name = vehicles.size() == 1 ? QString() : vehicleLabel(names, vehicles[vi]);
        build(spec, PresetVehicle{vehicles[vi], name}, vi, colors);
    }
    return spec;
}

PlotDock* createPlotDock(PlotPreset preset, const QList<int>& vehicles, TelemetryModel* model,
                         UnitLookup units, const VehicleNameLookup& names, QWidget* parent) {
    return new PlotDock(model, std::move(units), plotPreset(preset, vehicles, names), parent);
}

}  // namespace ns::widgets
