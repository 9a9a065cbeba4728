#include "widgets/plot/plot_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QOpenGLContext>
#include <QSet>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "widgets/plot_model/nice_ticks.hpp"
#include "widgets/plot_model/number_format.hpp"
#include "widgets/plot_model/palette.hpp"

namespace ns::widgets {
namespace {

constexpr int kMaxMarkers = 32;
// Frames the data must fit a much smaller range before the axis shrinks (about 1 s at 30 Hz), so
// the axis does not breathe with every oscillation.
constexpr int kShrinkFrames = 30;

constexpr int kTimeTicks = 6;  // nice_ticks targets
constexpr int kValueTicks = 5;

}  // namespace

QString vehicleLabel(const VehicleNameLookup& names, int vehicle) {
    if (names) {
        if (QString n = names(vehicle); !n.isEmpty()) {
            return n;
        }
    }
    return QStringLiteral("cf%1").arg(vehicle);
}

PlotPanel::PlotPanel(TelemetryModel* model, UnitLookup units, QWidget* parent)
    : QWidget(parent), model_(model), units_(std::move(units)) {
    chart_ = new QChart();
    chart_->setAnimationOptions(QChart::NoAnimation);
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->legend()->setShowToolTips(true);  // many traces elide their labels
    chart_->setMargins(QMargins(4, 4, 4, 4));
    x_axis_ = new QValueAxis(chart_);
    left_.axis = new QValueAxis(chart_);
    right_.axis = new QValueAxis(chart_);
    chart_->addAxis(x_axis_, Qt::AlignBottom);
    chart_->addAxis(left_.axis, Qt::AlignLeft);
    chart_->addAxis(right_.axis, Qt::AlignRight);
    trace_item_ = new TraceItem(chart_, x_axis_);
    trace_item_->setZValue(5);  // over the grid, under the markers
    connect(chart_, &QChart::plotAreaChanged, this, [this] { trace_item_->changed(); });
    setNiceRange(left_.axis, left_.min, left_.max, kValueTicks);
    setNiceRange(right_.axis, right_.min, right_.max, kValueTicks);
    xy_x_.axis = x_axis_;

    markers_ = std::make_unique<EventMarkers>(chart_, 100.0);
    view_ = new QChartView(chart_, this);
    // Raster, no antialiasing; each frame repaints the rectangle around what changed (the plot
    // area), not the legend and axis labels around it.
    view_->setRenderHint(QPainter::Antialiasing, false);
    view_->setViewportUpdateMode(QGraphicsView::BoundingRectViewportUpdate);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    buildControls();
    layout->addWidget(controls_);
    layout->addWidget(view_, 1);

    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &PlotPanel::renderFrame);
    setFrameRate(30.0);

    rebuildChart();
}

PlotPanel::~PlotPanel() = default;

void PlotPanel::buildControls() {
    controls_ = new QWidget(this);
    auto* row = new QHBoxLayout(controls_);
    row->setContentsMargins(4, 2, 4, 0);
    pause_button_ = new QToolButton(controls_);
    pause_button_->setText(tr("Pause"));
    pause_button_->setCheckable(true);
    pause_button_->setToolTip(tr("Freeze the plot; samples keep being recorded"));
    connect(pause_button_, &QToolButton::toggled, this, &PlotPanel::setPaused);
    auto* clear_button = new QToolButton(controls_);
    clear_button->setText(tr("Clear"));
    clear_button->setToolTip(tr("Show only samples that arrive from now on"));
    connect(clear_button, &QToolButton::clicked, this, &PlotPanel::clear);
    window_box_ = new QComboBox(controls_);
    for (int s : {5, 10, 30, 60}) {
        window_box_->addItem(tr("%1 s").arg(s), s);
    }
    window_box_->setToolTip(tr("Time window"));
    connect(window_box_, &QComboBox::activated, this,
            [this](int i) { setTimeWindow(window_box_->itemData(i).toDouble()); });
    auto_box_ = new QCheckBox(tr("Auto y"), controls_);
    auto_box_->setChecked(true);
    connect(auto_box_, &QCheckBox::toggled, this, [this](bool on) {
        setAutoRange(PlotAxis::Left, on);
        setAutoRange(PlotAxis::Right, on);
    });
    row->addWidget(pause_button_);
    row->addWidget(clear_button);
    row->addWidget(window_box_);
    row->addWidget(auto_box_);
    row->addStretch(1);
}

void PlotPanel::setSpec(const PlotPanelSpec& spec) {
    spec_ = spec;
    rebuildChart();
}

void PlotPanel::addTrace(const TraceSpec& trace) {
    spec_.traces.append(trace);
    rebuildChart();
}

void PlotPanel::addXYTrace(const XYTraceSpec& trace) {
    spec_.xy_traces.append(trace);
    rebuildChart();
}

void PlotPanel::clearTraces() {
    spec_.traces.clear();
    spec_.xy_traces.clear();
    rebuildChart();
}

QColor PlotPanel::nextColor() {
    return seriesColor(palette_index_++);
}

void PlotPanel::attachSeries(Trace& t) {
    t.series = new QLineSeries(this);
    t.legend = new QLineSeries(chart_);
    const QString label = t.is_xy ? t.xy.label : t.spec.label;
    const QColor color = t.is_xy ? t.xy.color : t.spec.color;
    const Qt::PenStyle style = t.is_xy ? t.xy.style : t.spec.style;
    const int vehicle = t.is_xy ? t.xy.vehicle : t.spec.vehicle;
    const QString what =
        t.is_xy ? t.xy.y_variable + QStringLiteral(" vs ") + t.xy.x_variable : t.spec.variable;
    t.series->setName(!label.isEmpty()
                          ? label
                          : vehicleLabel(spec_.vehicle_names, vehicle) + QLatin1Char(' ') + what);
    QPen pen(color.isValid() ? color : nextColor());
    pen.setWidth(1);
    pen.setStyle(style);
    t.series->setPen(pen);
    t.legend->setName(t.series->name());
    t.legend->setPen(pen);
    chart_->addSeries(t.legend);
    t.legend->attachAxis(x_axis_);
    const bool right = !t.is_xy && t.spec.axis == PlotAxis::Right;
    t.legend->attachAxis(right ? right_.axis : left_.axis);
    t.visible = t.is_xy || t.spec.visible;
    connectLegendMarker(t);
    showVisibility(t);
}

void PlotPanel::connectLegendMarker(Trace& t) {
    const QList<QLegendMarker*> markers = chart_->legend()->markers(t.legend);
    if (markers.isEmpty()) {
        return;
    }
    QLineSeries* key = t.legend;
    connect(markers.front(), &QLegendMarker::clicked, this, [this, key] {
        for (Trace& trace : traces_) {
            if (trace.legend == key) {
                trace.visible = !trace.visible;
                if (!trace.is_xy) {
                    setTraceVisible(trace.spec.vehicle, trace.spec.variable, trace.visible);
                } else {
                    showVisibility(trace);
                    drawTraces();
                }
                return;
            }
        }
    });
}

void PlotPanel::showVisibility(Trace& t) {
    const QList<QLegendMarker*> markers = chart_->legend()->markers(t.legend);
    if (markers.isEmpty()) {
        return;
    }
    QLegendMarker* m = markers.front();
    QColor text = chart_->legend()->labelColor();
    QColor swatch = t.series->pen().color();
    if (!t.visible) {
        text.setAlphaF(0.35);
        swatch.setAlphaF(0.25);
    }
    m->setLabelBrush(QBrush(text));
    m->setBrush(QBrush(swatch));
    QPen pen = m->pen();
    pen.setColor(swatch);
    m->setPen(pen);
}

void PlotPanel::setTraceVisible(int vehicle, const QString& variable, bool visible) {
    bool changed = false;
    for (int i = 0; i < static_cast<int>(traces_.size()); ++i) {
        Trace& t = traces_[static_cast<std::size_t>(i)];
        if (t.is_xy || t.spec.vehicle != vehicle || t.spec.variable != variable) {
            continue;
        }
        t.visible = visible;
        changed = changed || spec_.traces[i].visible != visible;
        spec_.traces[i].visible = visible;
        t.spec.visible = visible;
        showVisibility(t);
    }
    for (AxisState* a : {&left_, &right_}) {
        a->shrink_frames = kShrinkFrames;  // the range follows the traces left at once
    }
    drawTraces();
    if (changed) {
        Q_EMIT specChanged();
    }
}

bool PlotPanel::traceVisible(int vehicle, const QString& variable) const {
    for (const Trace& t : traces_) {
        if (!t.is_xy && t.spec.vehicle == vehicle && t.spec.variable == variable) {
            return t.visible;
        }
    }
    return false;
}

void PlotPanel::removeTraces() {
    chart_->removeAllSeries();  // deletes the legend series
    for (Trace& t : traces_) {
        delete t.series;
    }
    traces_.clear();
    trace_item_->setTraces({});
}

void PlotPanel::drawTraces() {
    std::vector<TraceItem::Trace> drawn;
    drawn.reserve(traces_.size());
    for (const Trace& t : traces_) {
        const bool right = !t.is_xy && t.spec.axis == PlotAxis::Right;
        drawn.push_back({t.visible ? t.series->points() : QList<QPointF>(), t.series->pen(),
                         right ? right_.axis : left_.axis, !t.is_xy});
    }
    trace_item_->setTraces(std::move(drawn));
}

bool PlotPanel::hasRightAxis() const {
    if (spec_.kind == PlotPanelSpec::Kind::XY) {
        return false;
    }
    return std::any_of(spec_.traces.begin(), spec_.traces.end(),
                       [](const TraceSpec& t) { return t.axis == PlotAxis::Right; });
}

void PlotPanel::rebuildChart() {
    removeTraces();
    palette_index_ = 0;
    chart_->setTitle(title_visible_ ? spec_.title : QString());
    if (spec_.kind == PlotPanelSpec::Kind::XY) {
        for (const XYTraceSpec& s : spec_.xy_traces) {
            Trace t;
            t.xy = s;
            t.is_xy = true;
            traces_.push_back(t);
        }
    } else {
        for (const TraceSpec& s : spec_.traces) {
            Trace t;
            t.spec = s;
            traces_.push_back(t);
        }
    }
    for (Trace& t : traces_) {
        attachSeries(t);
    }
    right_.axis->setVisible(hasRightAxis());
    xy_x_.automatic = true;
    for (AxisState* a : {&left_, &right_, &xy_x_}) {
        a->shrink_frames = 0;
    }
    if (spec_.kind == PlotPanelSpec::Kind::Time) {
        setNiceRange(x_axis_, -spec_.window_s, 0.0, kTimeTicks);
    }
    window_box_->setCurrentIndex(window_box_->findData(static_cast<int>(spec_.window_s)));
    refreshAxisTitles();
    markers_->hideAll();
}

QString PlotPanel::axisTitle(PlotAxis axis) const {
    if (axis == PlotAxis::Left) {
        return left_.axis->titleText();
    }
    return right_.axis->titleText();
}

void PlotPanel::refreshAxisTitles() {
    const auto unitOf = [this](const QString& variable) {
        return units_ ? units_(variable) : QString();
    };
    const auto withUnits = axisTitleWithUnits;
    if (spec_.kind == PlotPanelSpec::Kind::XY) {
        QStringList xu, yu;
        QStringList xn, yn;
        for (const XYTraceSpec& s : spec_.xy_traces) {
            const QString a = unitOf(s.x_variable);
            const QString b = unitOf(s.y_variable);
            if (!a.isEmpty() && !xu.contains(a)) {
                xu << a;
            }
            if (!b.isEmpty() && !yu.contains(b)) {
                yu << b;
            }
            const QString an = s.x_variable.section('.', -1);
            const QString bn = s.y_variable.section('.', -1);
            if (!xn.contains(an)) {
                xn << an;
            }
            if (!yn.contains(bn)) {
                yn << bn;
            }
        }
        x_axis_->setTitleText(withUnits(xn.join("/"), xu));
        left_.axis->setTitleText(withUnits(yn.join("/"), yu));
        right_.axis->setTitleText(QString());
        return;
    }
    x_axis_->setTitleText(tr("time relative to newest sample [s]"));
    QStringList lu, ru;
    for (const TraceSpec& s : spec_.traces) {
        const QString u = !s.unit.isEmpty() ? s.unit : unitOf(s.variable);
        QStringList& list = s.axis == PlotAxis::Left ? lu : ru;
        if (!u.isEmpty() && !list.contains(u)) {
            list << u;
        }
    }
    left_.axis->setTitleText(withUnits(spec_.left_title, lu));
    right_.axis->setTitleText(withUnits(spec_.right_title, ru));
}

void PlotPanel::setPaused(bool paused) {
    if (paused_ == paused) {
        return;
    }
    paused_ = paused;
    if (pause_button_->isChecked() != paused) {
        pause_button_->setChecked(paused);
    }
    Q_EMIT pausedChanged(paused);
}

void PlotPanel::clear() {
    model_->drain();
    const double now = model_->latestTime().value_or(last_now_s_);
    cleared_ = true;
    cleared_at_s_ = now;
    for (Trace& t : traces_) {
        t.series->clear();
    }
    drawTraces();
    markers_->hideAll();
}

void PlotPanel::setTimeWindow(double window_s) {
    if (!(window_s > 0.0)) {
        return;
    }
    spec_.window_s = window_s;
    if (spec_.kind == PlotPanelSpec::Kind::Time) {
        setNiceRange(x_axis_, -window_s, 0.0, kTimeTicks);
    }
    const int i = window_box_->findData(static_cast<int>(window_s));
    if (i >= 0 && std::abs(window_s - static_cast<int>(window_s)) < 1e-9) {
        window_box_->setCurrentIndex(i);
    }
}

void PlotPanel::setAutoRange(PlotAxis axis, bool on) {
    AxisState& a = axis == PlotAxis::Left ? left_ : right_;
    a.automatic = on;
    a.shrink_frames = 0;
    const bool all = left_.automatic && right_.automatic;
    if (auto_box_->isChecked() != all && (all || !on)) {
        const QSignalBlocker block(auto_box_);
        auto_box_->setChecked(all);
    }
}

bool PlotPanel::autoRange(PlotAxis axis) const {
    return axis == PlotAxis::Left ? left_.automatic : right_.automatic;
}

void PlotPanel::setFixedRange(PlotAxis axis, double min, double max) {
    if (!(max > min)) {
        return;
    }
    setAutoRange(axis, false);
    AxisState& a = axis == PlotAxis::Left ? left_ : right_;
    a.min = min;
    a.max = max;
    setNiceRange(a.axis, min, max, kValueTicks);
}

QPair<double, double> PlotPanel::range(PlotAxis axis) const {
    const QValueAxis* a = axis == PlotAxis::Left ? left_.axis : right_.axis;
    return {a->min(), a->max()};
}

void PlotPanel::setFrameRate(double hz) {
    if (hz <= 0.0) {
        timer_->stop();
        return;
    }
    timer_->start(std::max(1, static_cast<int>(std::lround(1000.0 / hz))));
}

void PlotPanel::setControlsVisible(bool visible) {
    controls_->setVisible(visible);
}

void PlotPanel::setTitleVisible(bool visible) {
    title_visible_ = visible;
    chart_->setTitle(visible ? spec_.title : QString());
}

bool PlotPanel::openGLUsable() {
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal")) {
        return false;
    }
    QOpenGLContext ctx;
    return ctx.create();
}

bool PlotPanel::setUseOpenGL(bool /*on*/) {
    return false;
}

QXYSeries* PlotPanel::series(int vehicle, const QString& variable) const {
    for (const Trace& t : traces_) {
        if (t.is_xy ? (t.xy.vehicle == vehicle && t.xy.x_variable == variable)
                    : (t.spec.vehicle == vehicle && t.spec.variable == variable)) {
            return t.series;
        }
    }
    return nullptr;
}

int PlotPanel::visibleMarkerCount() const {
    return markers_->shown();
}

int PlotPanel::plotColumns() const {
    double w = chart_->plotArea().width();
    if (w < 2.0) {
        w = view_->width();
    }
    return std::max(2, static_cast<int>(w * view_->devicePixelRatioF()));
}

void PlotPanel::applyAutoRange(AxisState& a, const ValueRange& r, bool instant) {
    if (!a.automatic || !r.valid) {
        return;
    }
    double lo = r.min;
    double hi = r.max;
    double span = hi - lo;
    if (span < 1e-9) {
        const double pad = std::max(std::abs(lo) * 0.1, 1e-3);
        lo -= pad;
        hi += pad;
        span = hi - lo;
    }
    lo -= 0.05 * span;
    hi += 0.05 * span;
    // Round the ends to a fine step (the data fill most of the axis) and tick at a coarser one.
    const double step = niceStep((hi - lo) / 8.0);
    const double nlo = std::floor(lo / step) * step;
    const double nhi = std::ceil(hi / step) * step;
    const bool expand = nlo < a.min || nhi > a.max;
    const bool smaller = (nhi - nlo) < 0.6 * (a.max - a.min);
    bool set = instant || expand;
    if (!set && smaller) {
        set = ++a.shrink_frames > kShrinkFrames;
    } else if (!smaller) {
        a.shrink_frames = 0;
    }
    if (!set || (nlo == a.min && nhi == a.max)) {
        return;
    }
    a.min = nlo;
    a.max = nhi;
    a.shrink_frames = 0;
    setNiceRange(a.axis, nlo, nhi, kValueTicks);
}

void PlotPanel::renderFrame() {
    if (paused_) {
        return;
    }
    model_->drain();
    const std::optional<double> latest = model_->latestTime();
    if (!latest) {
        return;
    }
    const double now = *latest;
    last_now_s_ = now;
    if (spec_.kind == PlotPanelSpec::Kind::XY) {
        updateXYTraces(now);
    } else {
        updateTimeTraces(now);
        updateMarkers(now);
    }
    ++frames_;
    Q_EMIT frameRendered();
}

void PlotPanel::updateTimeTraces(double now_s) {
    DecimateRequest req;
    req.t1_s = now_s;
    req.t0_s = now_s - spec_.window_s;
    req.left_context = true;
    if (cleared_ && cleared_at_s_ >= req.t0_s) {
        req.t0_s = std::nextafter(cleared_at_s_, now_s + 1.0);
        req.left_context = false;
    }
    req.columns = static_cast<int>(plotColumns() * (req.t1_s - req.t0_s) / spec_.window_s) + 1;
    req.x_origin_s = now_s;
    const double dpr = view_->devicePixelRatioF();
    const QRectF plot = chart_->plotArea();
    const double x_px = plot.width() * dpr / spec_.window_s;
    const double left_px = plot.height() * dpr / std::max(1e-12, left_.max - left_.min);
    const double right_px = plot.height() * dpr / std::max(1e-12, right_.max - right_.min);
    ValueRange left_range;
    ValueRange right_range;
    for (Trace& t : traces_) {
        const TimeSeries* ring = model_->ring(t.spec.vehicle, t.spec.variable);
        if (ring == nullptr) {
            if (t.series->count() > 0) {
                t.series->clear();
            }
            continue;
        }
        req.y_scale = t.spec.scale;
        req.max_gap_s = gapThreshold_s(*ring);
        const ValueRange r = decimateMinMax(*ring, req, scratch_);
        const bool right = t.spec.axis == PlotAxis::Right;
        if (simplify_px_ > 0.0 && plot.width() > 1.0) {
            simplifyPolyline(scratch_, x_px, right ? right_px : left_px, simplify_px_);
        }
        t.series->replace(scratch_);
        if (t.visible) {
            (right ? right_range : left_range).include(r);
        }
    }
    const bool instant = frames_ == 0;
    applyAutoRange(left_, left_range, instant);
    applyAutoRange(right_, right_range, instant);
    drawTraces();
}

void PlotPanel::updateXYTraces(double now_s) {
    double t0 = now_s - spec_.window_s;
    if (cleared_ && cleared_at_s_ >= t0) {
        t0 = std::nextafter(cleared_at_s_, now_s + 1.0);
    }
    const std::size_t max_points = 2 * static_cast<std::size_t>(plotColumns());
    ValueRange xr;
    ValueRange yr;
    for (Trace& t : traces_) {
        const TimeSeries* rx = model_->ring(t.xy.vehicle, t.xy.x_variable);
        const TimeSeries* ry = model_->ring(t.xy.vehicle, t.xy.y_variable);
        scratch_.clear();
        if (rx == nullptr || ry == nullptr) {
            if (t.series->count() > 0) {
                t.series->clear();
            }
            continue;
        }
        std::size_t i = rx->lowerBound(t0);
        std::size_t j = ry->lowerBound(t0);
        const std::size_t n = std::min(rx->size() - i, ry->size() - j);
        const std::size_t stride =
            std::max<std::size_t>(1, n / std::max<std::size_t>(1, max_points));
        std::size_t k = 0;
        // x and y are logged together, so equal times pair them; anything unpaired is skipped.
        while (i < rx->size() && j < ry->size()) {
            const TimedValue& a = rx->at(i);
            const TimedValue& b = ry->at(j);
            if (std::abs(a.time_s - b.time_s) < 1e-6) {
                const bool last = i + 1 == rx->size() || j + 1 == ry->size();
                if (k % stride == 0 || last) {
                    scratch_.append(QPointF(a.value, b.value));
                    xr.include(a.value);
                    yr.include(b.value);
                }
                ++k;
                ++i;
                ++j;
            } else if (a.time_s < b.time_s) {
                ++i;
            } else {
                ++j;
            }
        }
        t.series->replace(scratch_);
    }
    const bool instant = frames_ == 0;
    applyAutoRange(xy_x_, xr, instant);
    applyAutoRange(left_, yr, instant);
    drawTraces();
}

void PlotPanel::updateMarkers(double now_s) {
    int shown = 0;
    if (spec_.show_events && !traces_.empty()) {
        QSet<int> vehicles;
        for (const Trace& t : traces_) {
            vehicles.insert(t.spec.vehicle);
        }
        double t0 = now_s - spec_.window_s;
        if (cleared_) {
            t0 = std::max(t0, cleared_at_s_);
        }
        const QRectF plot = chart_->plotArea();
        const auto& events = model_->events();
        for (auto it = events.rbegin(); it != events.rend() && shown < kMaxMarkers; ++it) {
            if (it->time_s < t0) {
                break;
            }
            if (it->time_s > now_s || !vehicles.contains(it->vehicle)) {
                continue;
            }
            const double x =
                chart_->mapToPosition(QPointF(it->time_s - now_s, 0.0), traces_.front().legend).x();
            PlotEvent e = *it;
            if (e.vehicle_name.isEmpty() && e.vehicle >= 0) {
                e.vehicle_name = vehicleLabel(spec_.vehicle_names, e.vehicle);
            }
            markers_->place(shown++, e, x, plot);
        }
    }
    markers_->finish(shown);
}

}  // namespace ns::widgets
