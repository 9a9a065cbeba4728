#include "widgets/log_viewer/log_xy_panel.hpp"

#include <QChart>
#include <QChartView>
#include <QLegend>
#include <QLineSeries>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>

#include "widgets/log_viewer/log_stats.hpp"
#include "widgets/plot_model/nice_ticks.hpp"
#include "widgets/plot_model/palette.hpp"
#include "widgets/plot_model/trace_item.hpp"

namespace ns::widgets {

LogXYPanel::LogXYPanel(LogTimeModel* time, LogFetcher* fetcher, QWidget* parent)
    : QWidget(parent), time_(time), fetcher_(fetcher) {
    chart_ = new QChart();
    chart_->setAnimationOptions(QChart::NoAnimation);
    chart_->legend()->setAlignment(Qt::AlignTop);
    chart_->setMargins(QMargins(4, 4, 4, 4));
    x_axis_ = new QValueAxis(chart_);
    y_axis_ = new QValueAxis(chart_);
    x_axis_->setTitleText(tr("x [m]"));
    y_axis_->setTitleText(tr("y [m]"));
    chart_->addAxis(x_axis_, Qt::AlignBottom);
    chart_->addAxis(y_axis_, Qt::AlignLeft);
    view_ = new QChartView(chart_, this);
    view_->setRenderHint(QPainter::Antialiasing, true);
    trace_item_ = new TraceItem(chart_, x_axis_);
    trace_item_->setZValue(5);  // over the grid
    for (QValueAxis* a : {x_axis_, y_axis_}) {
        connect(a, &QValueAxis::rangeChanged, this, [this] { trace_item_->changed(); });
    }
    connect(chart_, &QChart::plotAreaChanged, this, [this] { trace_item_->changed(); });
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_);
    fetch_timer_ = new QTimer(this);
    fetch_timer_->setSingleShot(true);
    fetch_timer_->setInterval(0);
    connect(fetch_timer_, &QTimer::timeout, this, &LogXYPanel::refetch);
    connect(time_, &LogTimeModel::viewChanged, this, [this] {
        if (fetcher_->synchronous()) {
            refetch();
        } else {
            fetch_pending_ = true;
            fetch_timer_->start();
        }
    });
}

LogXYPanel::~LogXYPanel() {
    fetcher_->cancel(this);
}

void LogXYPanel::setTitle(const QString& title) {
    chart_->setTitle(title);
}

void LogXYPanel::setAxisTitles(const QString& x, const QString& y) {
    x_axis_->setTitleText(x);
    y_axis_->setTitleText(y);
}

void LogXYPanel::setTracks(const QList<LogXYTrack>& tracks) {
    for (auto* l : lines_) {
        chart_->removeSeries(l);
        delete l;
    }
    qDeleteAll(data_);
    lines_.clear();
    data_.clear();
    tracks_ = tracks;
    for (int i = 0; i < tracks_.size(); ++i) {
        auto* l = new QLineSeries(chart_);
        l->setName(tracks_[i].label);
        QPen pen(tracks_[i].color.isValid() ? tracks_[i].color : seriesColor(i));
        pen.setWidthF(1.5);
        l->setPen(pen);
        chart_->addSeries(l);
        l->attachAxis(x_axis_);
        l->attachAxis(y_axis_);
        lines_.append(l);
        auto* d = new QLineSeries(this);
        d->setName(l->name());
        d->setPen(pen);
        data_.append(d);
    }
    drawTracks();
    refetch();
}

void LogXYPanel::drawTracks() {
    std::vector<TraceItem::Trace> drawn;
    drawn.reserve(static_cast<std::size_t>(data_.size()));
    for (const QLineSeries* d : data_) {
        drawn.push_back({d->points(), d->pen(), y_axis_, false});
    }
    trace_item_->setTraces(std::move(drawn));
}

QLineSeries* LogXYPanel::series(int index) const {
    return index >= 0 && index < data_.size() ? data_[index] : nullptr;
}

void LogXYPanel::refetch() {
    fetch_pending_ = false;
    fetch_timer_->stop();
    FetchRequest r;
    r.t0_s = time_->viewStart();
    r.t1_s = time_->viewEnd();
    r.exact_only = true;
    for (const auto& t : tracks_) {
        r.channels << t.x_channel << t.y_channel;
    }
    if (r.channels.isEmpty()) {
        return;
    }
    requested_generation_ =
        fetcher_->request(this, r, [this](const FetchResult& res) { apply(res); });
}

void LogXYPanel::apply(const FetchResult& r) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int i = 0; i < tracks_.size() && 2 * i + 1 < r.traces.size(); ++i) {
        const auto& xs = r.traces[2 * i].points;
        const auto& ys = r.traces[2 * i + 1].points;
        QList<QPointF> pts;
        pts.reserve(xs.size());
        for (const auto& p : xs) {
            if (const auto y = interpolateAt(ys, p.x())) {
                pts.append(QPointF(p.y(), *y));
                x0 = std::min(x0, p.y());
                x1 = std::max(x1, p.y());
                y0 = std::min(y0, *y);
                y1 = std::max(y1, *y);
            }
        }
        data_[i]->replace(pts);
    }
    drawTracks();
    if (std::isfinite(x0)) {
        const double span = std::max({x1 - x0, y1 - y0, 0.1}) * 1.1;
        const double cx = 0.5 * (x0 + x1);
        const double cy = 0.5 * (y0 + y1);
        setNiceRange(x_axis_, cx - span / 2, cx + span / 2, 6);
        setNiceRange(y_axis_, cy - span / 2, cy + span / 2, 6);
    }
    shown_generation_ = std::max(shown_generation_, r.generation);
    Q_EMIT dataShown();
}

QImage LogXYPanel::renderImage() const {
    return view_->grab().toImage();
}

}  // namespace ns::widgets
