#include "widgets/plot/variable_plot.hpp"

#include "widgets/plot_model/palette.hpp"

namespace ns::widgets {
namespace {

// The variables in groups of one unit each, in the order their units first appear.
QList<QStringList> byUnit(const QStringList& variables, const UnitLookup& units,
                          QStringList& unit_of_group) {
    QList<QStringList> groups;
    for (const QString& v : variables) {
        const QString u = units ? units(v) : QString();
        const qsizetype i = unit_of_group.indexOf(u);
        if (i < 0) {
            unit_of_group << u;
            groups << QStringList{v};
        } else {
            groups[i] << v;
        }
    }
    return groups;
}

QString vehiclesText(const QList<int>& vehicles, const VehicleNameLookup& names) {
    QStringList s;
    for (int v : vehicles) {
        s << vehicleLabel(names, v);
    }
    return s.join(QStringLiteral(", "));
}

// The quantity an axis shows: the variables' common group ("gyro") or their names.
QString quantityOf(const QStringList& variables) {
    QStringList groups;
    for (const QString& v : variables) {
        const QString g = v.section(QLatin1Char('.'), 0, 0);
        if (!groups.contains(g)) {
            groups << g;
        }
    }
    return groups.size() <= 2 ? groups.join(QStringLiteral(", ")) : QString();
}

}  // namespace

QList<PlotPanelSpec> variablePlots(const QStringList& variables, const QList<int>& vehicles,
                                   const UnitLookup& units, const VehicleNameLookup& names,
                                   double log_rate_hz) {
    QStringList unit_of_group;
    const QList<QStringList> groups = byUnit(variables, units, unit_of_group);
    QList<PlotPanelSpec> out;
    int color = 0;
    for (qsizetype g = 0; g < groups.size(); g += 2) {
        PlotPanelSpec spec;
        spec.vehicle_names = names;
        spec.log_rate_hz = log_rate_hz;
        QStringList shown;
        for (qsizetype side = 0; side < 2 && g + side < groups.size(); ++side) {
            const QStringList& group = groups[g + side];
            const PlotAxis axis = side == 0 ? PlotAxis::Left : PlotAxis::Right;
            (side == 0 ? spec.left_title : spec.right_title) = quantityOf(group);
            for (int v : vehicles) {
                for (const QString& name : group) {
                    TraceSpec t;
                    t.vehicle = v;
                    t.variable = name;
                    // One vehicle: the title names it, the legend needs only the variable.
                    t.label = vehicles.size() == 1
                                  ? name
                                  : vehicleLabel(names, v) + QLatin1Char(' ') + name;
                    t.color = seriesColor(color++);
                    t.axis = axis;
                    spec.traces << t;
                }
            }
            shown << group;
        }
        spec.title = QStringLiteral("%1 — %2").arg(shown.join(QStringLiteral(", ")),
                                                   vehiclesText(vehicles, names));
        out << spec;
    }
    return out;
}

}  // namespace ns::widgets
