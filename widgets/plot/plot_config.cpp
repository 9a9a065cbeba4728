#include "widgets/plot/plot_config.hpp"

#include <cmath>

namespace ns::widgets {
namespace {

constexpr int kConfigVersion = 1;

QJsonObject traceToJson(const TraceSpec& t) {
    QJsonObject o;
    o[QStringLiteral("vehicle")] = t.vehicle;
    o[QStringLiteral("variable")] = t.variable;
    o[QStringLiteral("label")] = t.label;
    o[QStringLiteral("color")] = t.color.isValid() ? t.color.name() : QString();
    o[QStringLiteral("style")] = static_cast<int>(t.style);
    o[QStringLiteral("right")] = t.axis == PlotAxis::Right;
    o[QStringLiteral("scale")] = t.scale;
    o[QStringLiteral("unit")] = t.unit;
    o[QStringLiteral("visible")] = t.visible;
    return o;
}

std::optional<TraceSpec> traceFromJson(const QJsonObject& o) {
    TraceSpec t;
    t.variable = o.value(QStringLiteral("variable")).toString();
    if (t.variable.isEmpty()) {
        return std::nullopt;
    }
    t.vehicle = o.value(QStringLiteral("vehicle")).toInt();
    t.label = o.value(QStringLiteral("label")).toString();
    t.color = QColor(o.value(QStringLiteral("color")).toString());
    const int style = o.value(QStringLiteral("style")).toInt(static_cast<int>(Qt::SolidLine));
    t.style = style >= Qt::SolidLine && style <= Qt::DashDotDotLine
                  ? static_cast<Qt::PenStyle>(style)
                  : Qt::SolidLine;
    t.axis = o.value(QStringLiteral("right")).toBool() ? PlotAxis::Right : PlotAxis::Left;
    t.scale = o.value(QStringLiteral("scale")).toDouble(1.0);
    if (!std::isfinite(t.scale) || t.scale == 0.0) {
        t.scale = 1.0;
    }
    t.unit = o.value(QStringLiteral("unit")).toString();
    t.visible = o.value(QStringLiteral("visible")).toBool(true);
    return t;
}

QJsonObject xyToJson(const XYTraceSpec& t) {
    QJsonObject o;
    o[QStringLiteral("vehicle")] = t.vehicle;
    o[QStringLiteral("x")] = t.x_variable;
    o[QStringLiteral("y")] = t.y_variable;
    o[QStringLiteral("label")] = t.label;
    o[QStringLiteral("color")] = t.color.isValid() ? t.color.name() : QString();
    return o;
}

std::optional<XYTraceSpec> xyFromJson(const QJsonObject& o) {
    XYTraceSpec t;
    t.vehicle = o.value(QStringLiteral("vehicle")).toInt();
    t.x_variable = o.value(QStringLiteral("x")).toString();
    t.y_variable = o.value(QStringLiteral("y")).toString();
    if (t.x_variable.isEmpty() || t.y_variable.isEmpty()) {
        return std::nullopt;
    }
    t.label = o.value(QStringLiteral("label")).toString();
    t.color = QColor(o.value(QStringLiteral("color")).toString());
    return t;
}

}  // namespace

QJsonObject plotPanelSpecToJson(const PlotPanelSpec& spec) {
    QJsonObject o;
    o[QStringLiteral("version")] = kConfigVersion;
    o[QStringLiteral("title")] = spec.title;
    o[QStringLiteral("xy")] = spec.kind == PlotPanelSpec::Kind::XY;
    o[QStringLiteral("left_title")] = spec.left_title;
    o[QStringLiteral("right_title")] = spec.right_title;
    o[QStringLiteral("window_s")] = spec.window_s;
    o[QStringLiteral("events")] = spec.show_events;
    o[QStringLiteral("log_rate_hz")] = spec.log_rate_hz;
    QJsonArray traces;
    for (const auto& t : spec.traces) {
        traces.append(traceToJson(t));
    }
    o[QStringLiteral("traces")] = traces;
    QJsonArray xy;
    for (const auto& t : spec.xy_traces) {
        xy.append(xyToJson(t));
    }
    o[QStringLiteral("xy_traces")] = xy;
    return o;
}

std::optional<PlotPanelSpec> plotPanelSpecFromJson(const QJsonObject& o) {
    if (o.value(QStringLiteral("version")).toInt() != kConfigVersion) {
        return std::nullopt;
    }
    PlotPanelSpec spec;
    spec.title = o.value(QStringLiteral("title")).toString();
    spec.kind = o.value(QStringLiteral("xy")).toBool() ? PlotPanelSpec::Kind::XY
                                                       : PlotPanelSpec::Kind::Time;
    spec.left_title = o.value(QStringLiteral("left_title")).toString();
    spec.right_title = o.value(QStringLiteral("right_title")).toString();
    const double window_s = o.value(QStringLiteral("window_s")).toDouble(10.0);
    spec.window_s = std::isfinite(window_s) && window_s > 0.0 ? window_s : 10.0;
    spec.show_events = o.value(QStringLiteral("events")).toBool(true);
    const double rate_hz = o.value(QStringLiteral("log_rate_hz")).toDouble(0.0);
    spec.log_rate_hz = std::isfinite(rate_hz) && rate_hz > 0.0 ? rate_hz : 0.0;
    for (const auto& v : o.value(QStringLiteral("traces")).toArray()) {
        if (auto t = traceFromJson(v.toObject())) {
            spec.traces << *t;
        }
    }
    for (const auto& v : o.value(QStringLiteral("xy_traces")).toArray()) {
        if (auto t = xyFromJson(v.toObject())) {
            spec.xy_traces << *t;
        }
    }
    if (spec.traces.isEmpty() && spec.xy_traces.isEmpty()) {
        return std::nullopt;
    }
    return spec;
}

}  // namespace ns::widgets
