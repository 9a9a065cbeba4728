#include "app/ui/plot_variables.hpp"

#include <algorithm>

#include "core/catalog/catalog.hpp"
#include "widgets/plot/plot_presets.hpp"

namespace ns::ui {

std::vector<std::string> presetTelemetryVariables() {
    std::vector<std::string> out;
    auto add = [&](const QString& v) {
        const std::string s = v.toStdString();
        if (!s.empty() && std::find(out.begin(), out.end(), s) == out.end()) {
            out.push_back(s);
        }
    };
    for (const auto preset : ns::widgets::kAllPlotPresets) {
        const auto spec = ns::widgets::plotPreset(preset, {1});
        for (const auto& t : spec.traces) {
            add(t.variable);
        }
        for (const auto& t : spec.xy_traces) {
            add(t.x_variable);
            add(t.y_variable);
        }
    }
    return out;
}

std::vector<std::string> eventCounterVariables() {
    return {"event.landing", "event.collision", "event.estop"};
}

QString firmwareUnit(const QString& variable) {
    const QByteArray name = variable.toLatin1();
    const auto* d = ns::catalog::findLogVarSpec(name.constData());
    if (d == nullptr || d->unit == nullptr) {
        return {};
    }
    const QString unit = QString::fromLatin1(d->unit);
    // Counts, enums and unit-less quaternion parts have no unit to print on an axis.
    if (unit == QLatin1String("1") || unit == QLatin1String("enum") ||
        unit == QLatin1String("count") || unit == QLatin1String("bool")) {
        return {};
    }
    return unit;
}

}  // namespace ns::ui
