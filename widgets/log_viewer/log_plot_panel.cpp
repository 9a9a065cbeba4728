#include "widgets/log_viewer/log_plot_panel.hpp"

#include <QChart>
#include <QGraphicsLineItem>
#include <QHeaderView>
#include <QLegend>
#include <QLineSeries>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "widgets/log_viewer/log_chart_view.hpp"
#include "widgets/plot_model/decimate.hpp"
#include "widgets/plot_model/nice_ticks.hpp"
#include "widgets/plot_model/number_format.hpp"
#include "widgets/plot_model/palette.hpp"
#include "widgets/plot_model/trace_item.hpp"

namespace ns::widgets {
namespace {

constexpr double kReadoutMaxAge_s = 5.0;
constexpr double kFetchMargin = 0.02;  // of the span, each side: lines reach the plot edges
constexpr int kMaxMarkers = 200;
constexpr int kMovingBucket_px = 2;
constexpr int kHoldPaint_ms = 30;   // longest wait for the detail before the moved axis is drawn
constexpr double kKeepYFill = 0.7;  // while moving: the data fills at least this much of the axis
constexpr int kXTicks = 8;          // nice_ticks targets: time labels are short, panels wide
constexpr int kYTicks = 5;

enum Column { kColSeries, kColValue, kColUnit, kColScale, kColOffset, kColCount };

// Scale and offset as typed: short, but never "1e-17" for a zero.
QString formatValue(double v) {
    return formatPlotValue(v, 0.0);
}

}  // namespace

LogPlotPanel::LogPlotPanel(LogTimeModel* time, LogFetcher* fetcher, QWidget* parent)
    : QWidget(parent), time_(time), fetcher_(fetcher) {
    buildChart();
    buildOverlays();
    buildTable();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(view_, 1);
    layout->addWidget(table_);
    buildTimers();
    connect(time_, &LogTimeModel::viewChanged, this, &LogPlotPanel::onView);
    connect(time_, &LogTimeModel::cursorChanged, this, &LogPlotPanel::onCursor);
    connect(chart_, &QChart::plotAreaChanged, this, &LogPlotPanel::onPlotArea);
    connect(table_, &QTableWidget::itemChanged, this, &LogPlotPanel::onTableEdit);
    setNiceRange(x_axis_, time_->viewStart(), time_->viewEnd(), kXTicks);
}

void LogPlotPanel::buildChart() {
    chart_ = new QChart();
    chart_->setAnimationOptions(QChart::NoAnimation);
    chart_->legend()->setAlignment(Qt::AlignTop);
    chart_->setMargins(QMargins(4, 4, 4, 4));
    x_axis_ = new QValueAxis(chart_);
    x_axis_->setTitleText(tr("time [s]"));
    x_axis_->setLabelFormat(QStringLiteral("%.6g"));
    left_axis_ = new QValueAxis(chart_);
    right_axis_ = new QValueAxis(chart_);
    chart_->addAxis(x_axis_, Qt::AlignBottom);
    chart_->addAxis(left_axis_, Qt::AlignLeft);
    chart_->addAxis(right_axis_, Qt::AlignRight);
    right_axis_->setVisible(false);
    // The grid follows the left axis only: two value axes' grids at their own ticks interleave.
    right_axis_->setGridLineVisible(false);
    right_axis_->setMinorGridLineVisible(false);
    view_ = new LogChartView(chart_, time_, this);
    view_->setRenderHint(QPainter::Antialiasing, true);
}

void LogPlotPanel::buildOverlays() {
    traces_ = new TraceItem(chart_, x_axis_);
    traces_->setZValue(5);  // over the grid, under the markers and the cursor
    for (QValueAxis* a : {x_axis_, left_axis_, right_axis_}) {
        connect(a, &QValueAxis::rangeChanged, this, [this] { traces_->changed(); });
    }
    markers_ = std::make_unique<EventMarkers>(chart_, 10.0);
    cursor_line_ = new QGraphicsLineItem(chart_);
    cursor_line_->setPen(QPen(QColor(60, 60, 60), 1.0, Qt::DashLine));
    cursor_line_->setZValue(20);
    cursor_line_->hide();
}

void LogPlotPanel::buildTable() {
    table_ = new QTableWidget(0, kColCount, this);
    table_->setHorizontalHeaderLabels(
        {tr("Series"), tr("At cursor"), tr("Unit"), tr("Scale"), tr("Offset")});
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(kColSeries, QHeaderView::Stretch);
    table_->setMaximumHeight(130);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);
}

void LogPlotPanel::buildTimers() {
    fetch_timer_ = new QTimer(this);
    fetch_timer_->setSingleShot(true);
    fetch_timer_->setInterval(0);  // coalesces the view changes of one event-loop pass
    connect(fetch_timer_, &QTimer::timeout, this, &LogPlotPanel::refetch);
    settle_timer_ = new QTimer(this);
    settle_timer_->setSingleShot(true);
    settle_timer_->setInterval(kSettle_ms);
    connect(settle_timer_, &QTimer::timeout, this, &LogPlotPanel::leaveMotion);
    hold_timer_ = new QTimer(this);
    hold_timer_->setSingleShot(true);
    hold_timer_->setInterval(kHoldPaint_ms);
    connect(hold_timer_, &QTimer::timeout, this, &LogPlotPanel::releasePaint);
}

void LogPlotPanel::onCursor() {
    updateCursor();
    for (auto& s : series_) {
        readCursorValue(*s);
    }
    updateReadout();
}

void LogPlotPanel::onPlotArea() {
    traces_->changed();
    updateCursor();
    updateMarkers();
    // The value labels of the first data usually shift the plot by a few pixels: not worth a
    // second fetch and paint. A real change of width is.
    const int columns = plotColumns();
    if (std::abs(columns - fetched_columns_) > std::max(3, columns / 100)) {
        scheduleFetch();
    }
}

void LogPlotPanel::onTableEdit(QTableWidgetItem* item) {
    if (filling_table_ || item->column() < kColScale) {
        return;
    }
    const int row = item->row();
    if (row < 0 || row >= static_cast<int>(series_.size())) {
        return;
    }
    bool ok = false;
    const double v = item->text().toDouble(&ok);
    SeriesTransform t = series_[row]->spec.transform;
    if (ok && std::isfinite(v)) {
        (item->column() == kColScale ? t.scale : t.offset) = v;
    }
    setTransform(series_[row]->spec.channel, t);
}

LogPlotPanel::~LogPlotPanel() {
    fetcher_->cancel(this);
}

void LogPlotPanel::setTitle(const QString& title) {
    chart_->setTitle(title);
}
QString LogPlotPanel::title() const {
    return chart_->title();
}

void LogPlotPanel::setAxisTitles(const QString& left, const QString& right) {
    left_quantity_ = left;
    right_quantity_ = right;
    refreshAxisTitles();
}

QString LogPlotPanel::axisTitle(bool right) const {
    return (right ? right_axis_ : left_axis_)->titleText();
}

void LogPlotPanel::refreshAxisTitles() {
    // The quantity the caller named and the units of the series on each axis.
    QStringList units[2];
    for (const auto& s : series_) {
        QStringList& list = units[s->spec.right_axis ? 1 : 0];
        if (!s->spec.unit.isEmpty() && !list.contains(s->spec.unit)) {
            list << s->spec.unit;
        }
    }
    left_axis_->setTitleText(axisTitleWithUnits(left_quantity_, units[0]));
    right_axis_->setTitleText(axisTitleWithUnits(right_quantity_, units[1]));
}

QChartView* LogPlotPanel::chartView() const {
    return view_;
}

LogPlotPanel::Series* LogPlotPanel::find(int channel) {
    for (auto& s : series_) {
        if (s->spec.channel == channel) {
            return s.get();
        }
    }
    return nullptr;
}

const LogPlotPanel::Series* LogPlotPanel::find(int channel) const {
    return const_cast<LogPlotPanel*>(this)->find(channel);
}

bool LogPlotPanel::hasSeries(int channel) const {
    return find(channel) != nullptr;
}

QLineSeries* LogPlotPanel::series(int channel) const {
    const Series* s = find(channel);
    return s ? s->data : nullptr;
}

void LogPlotPanel::addSeries(const LogSeriesSpec& spec) {
    if (hasSeries(spec.channel)) {
        return;
    }
    auto s = std::make_unique<Series>();
    s->spec = spec;
    if (!s->spec.color.isValid()) {
        s->spec.color = seriesColor(palette_++);
    }
    s->line = new QLineSeries(chart_);
    s->line->setName(spec.label);
    s->data = new QLineSeries(this);
    s->data->setName(spec.label);
    s->pen = QPen(s->spec.color);
    s->pen.setWidthF(1.5);
    QPen shown = s->pen;
    if (moving_) {
        shown.setWidthF(1.0);
    }
    s->line->setPen(shown);
    s->data->setPen(shown);
    chart_->addSeries(s->line);
    s->line->attachAxis(x_axis_);
    s->line->attachAxis(spec.right_axis ? right_axis_ : left_axis_);
    readCursorValue(*s);
    series_.push_back(std::move(s));
    right_axis_->setVisible(usesRightAxis());
    rebuildTable();
    refreshAxisTitles();
    scheduleFetch();
    Q_EMIT seriesChanged();
}

void LogPlotPanel::removeSeries(int channel) {
    const auto it = std::find_if(series_.begin(), series_.end(),
                                 [&](const auto& s) { return s->spec.channel == channel; });
    if (it == series_.end()) {
        return;
    }
    chart_->removeSeries((*it)->line);
    delete (*it)->line;
    delete (*it)->data;
    series_.erase(it);
    syncTraces();
    right_axis_->setVisible(usesRightAxis());
    rebuildTable();
    refreshAxisTitles();
    rescaleY();
    updateMarkers();
    Q_EMIT seriesChanged();
}

void LogPlotPanel::clearSeries() {
    while (!series_.empty()) {
        removeSeries(series_.back()->spec.channel);
    }
}

QList<LogSeriesSpec> LogPlotPanel::seriesSpecs() const {
    QList<LogSeriesSpec> out;
    for (const auto& s : series_) {
        out.append(s->spec);
    }
    return out;
}

void LogPlotPanel::setTransform(int channel, const SeriesTransform& t) {
    Series* s = find(channel);
    if (s == nullptr) {
        return;
    }
    s->spec.transform = t;
    applyPoints(*s);
    rescaleY();
    rebuildTable();
    refreshAxisTitles();
}

void LogPlotPanel::setEvents(const QList<PlotEvent>& events) {
    events_ = events;
    updateMarkers();
}

void LogPlotPanel::setReadoutVisible(bool visible) {
    table_->setVisible(visible);
}

bool LogPlotPanel::usesRightAxis() const {
    return std::any_of(series_.begin(), series_.end(),
                       [](const auto& s) { return s->spec.right_axis; });
}

int LogPlotPanel::plotColumns() const {
    const int w = static_cast<int>(chart_->plotArea().width());
    return std::clamp(w > 10 ? w : view_->width() - 80, 100, 4000);
}

void LogPlotPanel::onView(double t0_s, double t1_s) {
    // The axis moves at once; the chart is drawn when the new detail is in (a millisecond or
    // two later, usually), or after kHoldPaint_ms with the old points slid along — one paint
    // per step instead of two.
    holdPaint();
    setNiceRange(x_axis_, t0_s, t1_s, kXTicks);
    enterMotion();
    updateCursor();
    updateMarkers();
    scheduleFetch();
}

void LogPlotPanel::scheduleFetch() {
    if (fetcher_->synchronous()) {
        refetch();
    } else if (!fetch_timer_->isActive()) {
        fetch_pending_ = true;
        fetch_timer_->start();
    }
}

void LogPlotPanel::refetch() {
    fetch_pending_ = false;
    fetch_timer_->stop();
    FetchRequest r;
    const double span = time_->viewSpan();
    r.t0_s = time_->viewStart() - kFetchMargin * span;
    r.t1_s = time_->viewEnd() + kFetchMargin * span;
    fetched_columns_ = plotColumns();
    r.exact_columns = static_cast<int>(fetched_columns_ * (1.0 + 2 * kFetchMargin));
    // While moving, an envelope bucket is two pixels wide: half the points for Qt Charts to
    // lay out (it strokes every series' whole path at each change) and to draw.
    r.columns = moving_ ? std::max(1, r.exact_columns / kMovingBucket_px) : r.exact_columns;
    for (const auto& s : series_) {
        r.channels.append(s->spec.channel);
    }
    if (r.channels.isEmpty()) {
        requested_generation_ = shown_generation_;
        releasePaint();
        return;
    }
    last_request_ = r;
    const uint64_t g = fetcher_->request(this, r, [this](const FetchResult& res) { apply(res); });
    requested_generation_ = g;
}

void LogPlotPanel::apply(const FetchResult& r) {
    const auto start = std::chrono::steady_clock::now();
    for (const auto& t : r.traces) {
        if (Series* s = find(t.channel)) {
            s->raw = TimeSeries::fromPoints(t.points);
            s->exact = t.exact;
            applyPoints(*s);
        }
    }
    shown_generation_ = std::max(shown_generation_, r.generation);
    last_fetch_s_ = r.elapsed_s;
    rescaleY(moving_);
    releasePaint();
    // No readout here: the values at the cursor do not depend on the level of detail.
    last_apply_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Q_EMIT dataShown();
}

void LogPlotPanel::applyPoints(Series& s) {
    const SeriesTransform& t = s.spec.transform;
    s.shown.clear();
    s.shown.reserve(static_cast<qsizetype>(s.raw.size()));
    // A stretch without telemetry (a lost link, a pause in the recording) is not bridged by a
    // line: a break point (y = NaN, not drawn through) goes into the gap.
    const std::optional<double> gap_s = gapThreshold_s(s.raw);
    for (std::size_t i = 0; i < s.raw.size(); ++i) {
        const TimedValue& p = s.raw.at(i);
        if (gap_s && i > 0 && p.time_s - s.raw.at(i - 1).time_s > *gap_s) {
            const double mid = 0.5 * (p.time_s + s.raw.at(i - 1).time_s);
            s.shown.append(QPointF(mid, std::numeric_limits<double>::quiet_NaN()));
        }
        s.shown.append(QPointF(p.time_s, t.apply(p.value)));
    }
    s.data->replace(s.shown);  // not in the chart: the points for the API, nothing laid out
    syncTraces();
}

void LogPlotPanel::rescaleY() {
    rescaleY(false);
}

void LogPlotPanel::rescaleY(bool keep_if_fits) {
    const double t0 = time_->viewStart();
    const double t1 = time_->viewEnd();
    for (int axis = 0; axis < 2; ++axis) {
        double lo = std::numeric_limits<double>::infinity();
        double hi = -lo;
        for (const auto& s : series_) {
            if (s->spec.right_axis != (axis == 1)) {
                continue;
            }
            const ValueRange r = s->raw.valueRange(t0, t1);
            if (!r.valid) {
                continue;
            }
            // A negative scale turns the range over.
            const double a = s->spec.transform.apply(r.min);
            const double b = s->spec.transform.apply(r.max);
            lo = std::min({lo, a, b});
            hi = std::max({hi, a, b});
        }
        QValueAxis* a = axis == 0 ? left_axis_ : right_axis_;
        if (!std::isfinite(lo)) {
            setNiceRange(a, -1.0, 1.0, kYTicks);
            continue;
        }
        // While the view moves, a range that still holds the data and is not much too wide stays:
        // the axis does not twitch at every step, and the chart is not laid out again.
        if (keep_if_fits && lo >= a->min() && hi <= a->max() &&
            hi - lo >= kKeepYFill * (a->max() - a->min())) {
            continue;
        }
        const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1e-3, 0.1 * std::abs(hi));
        setNiceRange(a, lo - pad, hi + pad, kYTicks);
    }
}

void LogPlotPanel::syncTraces() {
    std::vector<TraceItem::Trace> t;
    t.reserve(series_.size());
    for (const auto& s : series_) {
        t.push_back(
            {s->shown, s->data->pen(), s->spec.right_axis ? right_axis_ : left_axis_, true});
    }
    traces_->setTraces(std::move(t));
}

QPair<double, double> LogPlotPanel::yRange(bool right) const {
    const QValueAxis* a = right ? right_axis_ : left_axis_;
    return {a->min(), a->max()};
}

std::optional<double> LogPlotPanel::valueAt(int channel, double t_s) const {
    const Series* s = find(channel);
    if (s == nullptr) {
        return std::nullopt;
    }
    const QList<QPointF> near =
        fetcher_->source().samples(channel, t_s - kReadoutMaxAge_s, t_s + 1e-9);
    const auto p = sampleAtOrBefore(near, t_s + 1e-9, kReadoutMaxAge_s);
    if (!p) {
        return std::nullopt;
    }
    return s->spec.transform.apply(p->y());
}

QList<QPointF> LogPlotPanel::visibleSamples(int channel) const {
    const Series* s = find(channel);
    if (s == nullptr) {
        return {};
    }
    QList<QPointF> out = fetcher_->source().samples(channel, time_->viewStart(), time_->viewEnd());
    for (auto& p : out) {
        p.setY(s->spec.transform.apply(p.y()));
    }
    return out;
}

void LogPlotPanel::updateCursor() {
    const double t = time_->cursor();
    if (!time_->hasCursor() || t < time_->viewStart() || t > time_->viewEnd()) {
        cursor_line_->hide();
        return;
    }
    const QRectF area = chart_->plotArea();
    const double x = view_->xOf(t);
    cursor_line_->setLine(x, area.top(), x, area.bottom());
    cursor_line_->show();
}

void LogPlotPanel::updateMarkers() {
    std::set<int> vehicles;
    for (const auto& s : series_) {
        vehicles.insert(s->spec.vehicle);
    }
    const QRectF area = chart_->plotArea();
    int shown = 0;
    for (const auto& e : events_) {
        if (shown >= kMaxMarkers) {
            break;
        }
        if (e.time_s < time_->viewStart() || e.time_s > time_->viewEnd()) {
            continue;
        }
        if (e.vehicle >= 0 && vehicles.count(e.vehicle) == 0) {
            continue;
        }
        markers_->place(shown++, e, view_->xOf(e.time_s), area);
    }
    markers_->finish(shown);
}

void LogPlotPanel::rebuildTable() {
    filling_table_ = true;
    table_->setRowCount(static_cast<int>(series_.size()));
    for (int row = 0; row < static_cast<int>(series_.size()); ++row) {
        const auto& s = *series_[row];
        auto* name = new QTableWidgetItem(s.spec.label);
        name->setForeground(s.spec.color);
        name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        table_->setItem(row, kColSeries, name);
        auto* value = new QTableWidgetItem(QStringLiteral("—"));
        value->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        table_->setItem(row, kColValue, value);
        auto* unit = new QTableWidgetItem(s.spec.unit);
        unit->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        table_->setItem(row, kColUnit, unit);
        table_->setItem(row, kColScale, new QTableWidgetItem(formatValue(s.spec.transform.scale)));
        table_->setItem(row, kColOffset,
                        new QTableWidgetItem(formatValue(s.spec.transform.offset)));
    }
    filling_table_ = false;
    updateReadout();
}

void LogPlotPanel::readCursorValue(Series& s) {
    s.at_cursor.reset();
    if (!time_->hasCursor()) {
        return;
    }
    const double t_s = time_->cursor();
    const QList<QPointF> near =
        fetcher_->source().samples(s.spec.channel, t_s - kReadoutMaxAge_s, t_s + 1e-9);
    if (const auto p = sampleAtOrBefore(near, t_s + 1e-9, kReadoutMaxAge_s)) {
        s.at_cursor = p->y();
    }
}

void LogPlotPanel::updateReadout() {
    filling_table_ = true;
    for (int row = 0; row < static_cast<int>(series_.size()); ++row) {
        const Series& s = *series_[row];
        // Resolved to a thousandth of the series' axis, tiny values as 0 (no "-2.77556e-17").
        const QValueAxis* axis = s.spec.right_axis ? right_axis_ : left_axis_;
        const QString text = s.at_cursor ? formatPlotValue(s.spec.transform.apply(*s.at_cursor),
                                                           axis->max() - axis->min())
                                         : QStringLiteral("—");
        if (QTableWidgetItem* item = table_->item(row, kColValue)) {
            item->setText(text);
        }
    }
    filling_table_ = false;
}

void LogPlotPanel::enterMotion() {
    settle_timer_->start();
    if (moving_) {
        return;
    }
    moving_ = true;
    view_->setRenderHint(QPainter::Antialiasing, false);
    for (auto& s : series_) {
        s->pen = s->data->pen();  // as set now (a figure style may have changed it)
        QPen fast = s->pen;
        fast.setWidthF(std::min(1.0, fast.widthF()));
        s->line->setPen(fast);
        s->data->setPen(fast);
    }
    syncTraces();
}

void LogPlotPanel::leaveMotion() {
    settle_timer_->stop();
    if (!moving_) {
        return;
    }
    moving_ = false;
    for (auto& s : series_) {
        s->line->setPen(s->pen);
        s->data->setPen(s->pen);
    }
    syncTraces();
    rescaleY();
    view_->setRenderHint(QPainter::Antialiasing, true);
    view_->viewport()->update();
    scheduleFetch();  // the full detail
}

void LogPlotPanel::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    scheduleFetch();  // a wider plot wants more columns
}

void LogPlotPanel::holdPaint() {
    if (paint_held_ || fetcher_->synchronous() || series_.empty()) {
        return;
    }
    paint_held_ = true;
    view_->viewport()->setUpdatesEnabled(false);
    hold_timer_->start();
}

void LogPlotPanel::releasePaint() {
    hold_timer_->stop();
    if (!paint_held_) {
        return;
    }
    paint_held_ = false;
    view_->viewport()->setUpdatesEnabled(true);  // also schedules the paint
}

QImage LogPlotPanel::renderImage() const {
    auto* self = const_cast<LogPlotPanel*>(this);
    self->releasePaint();
    self->leaveMotion();  // exports are drawn in full quality
    return view_->grab().toImage();
}

}  // namespace ns::widgets
