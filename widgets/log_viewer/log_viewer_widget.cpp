#include "widgets/log_viewer/log_viewer_widget.hpp"

#include <algorithm>

#include <QChartView>
#include <QEvent>
#include <QHBoxLayout>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>

namespace ns::widgets {

LogViewerWidget::LogViewerWidget(std::shared_ptr<const LogDataSource> source, QWidget* parent)
    : QWidget(parent), source_(std::move(source)) {
    time_ = new LogTimeModel(this);
    fetcher_ = new LogFetcher(source_, this);
    tree_ = new ChannelTree(this);
    plots_ = new QSplitter(Qt::Vertical, this);
    plots_->setChildrenCollapsible(false);
    stats_ = new LogStatsView(this);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(tree_);
    split->addWidget(plots_);
    split->addWidget(stats_);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setStretchFactor(2, 0);
    split->setSizes({260, 900, 380});
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split);
    connect(tree_, &ChannelTree::channelToggled, this, [this](int channel, bool on) {
        if (on) {
            plotChannel(channel);
        } else {
            unplotChannel(channel);
        }
    });
    stats_worker_ = new LogStatsWorker(source_, this);
    stats_timer_ = new QTimer(this);
    stats_timer_->setSingleShot(true);
    stats_timer_->setInterval(kStatsDebounce_ms);
    connect(stats_timer_, &QTimer::timeout, this, &LogViewerWidget::submitStats);
    connect(stats_worker_, &LogStatsWorker::computed, this, &LogViewerWidget::showStats);
    connect(time_, &LogTimeModel::viewChanged, this, &LogViewerWidget::scheduleStats);
    connect(this, &LogViewerWidget::currentPanelChanged, this, &LogViewerWidget::scheduleStats);
    // A new choice of traces is no drag: ask at once.
    connect(stats_, &LogStatsView::tracesChanged, this, &LogViewerWidget::submitStats);
}

LogViewerWidget::~LogViewerWidget() {
    // Panels cancel their fetches before the fetcher (a child created earlier) goes.
    clearPanels();
}

void LogViewerWidget::setLog(const QList<LogVehicleDesc>& vehicles,
                             const QList<LogChannelDesc>& channels, const QList<PlotEvent>& events,
                             double t0_s, double t1_s) {
    clearPanels();
    vehicles_ = vehicles;
    channels_ = channels;
    events_ = events;
    tree_->setChannels(vehicles, channels);
    time_->setFullRange(t0_s, t1_s);
}

std::optional<LogChannelDesc> LogViewerWidget::channel(int id) const {
    for (const auto& c : channels_) {
        if (c.id == id) {
            return c;
        }
    }
    return std::nullopt;
}

std::optional<LogChannelDesc> LogViewerWidget::findChannel(int vehicle, const QString& name) const {
    for (const auto& c : channels_) {
        if (c.vehicle == vehicle && c.name == name) {
            return c;
        }
    }
    return std::nullopt;
}

LogPlotPanel* LogViewerWidget::addPanel() {
    auto* p = new LogPlotPanel(time_, fetcher_, plots_);
    p->setEvents(events_);
    p->chartView()->installEventFilter(this);
    plots_->addWidget(p);
    panels_.append(p);
    connect(p, &LogPlotPanel::seriesChanged, this, [this, p] {
        syncTree();
        if (p == current_) {
            scheduleStats();
        }
    });
    // Scale and offset are edited in the readout table; its other cells change with the cursor,
    // so only a changed request counts.
    connect(p->readoutTable(), &QTableWidget::itemChanged, this, [this, p] {
        if (p == current_ && stats_asked_ && statsRequest().series != stats_asked_->series) {
            scheduleStats();
        }
    });
    setCurrentPanel(p);
    return p;
}

void LogViewerWidget::removePanel(LogPlotPanel* panel) {
    if (!panels_.removeOne(panel)) {
        return;
    }
    delete panel;
    if (current_ == panel) {
        setCurrentPanel(panels_.isEmpty() ? nullptr : panels_.back());
    }
    syncTree();
}

void LogViewerWidget::clearPanels() {
    while (!panels_.isEmpty()) {
        delete panels_.takeLast();
    }
    delete xy_;
    xy_ = nullptr;
    current_ = nullptr;
    syncTree();
}

void LogViewerWidget::setCurrentPanel(LogPlotPanel* panel) {
    if (current_ == panel) {
        return;
    }
    current_ = panel;
    for (auto* p : panels_) {
        p->chartView()->setFrameShape(p == panel && panels_.size() > 1 ? QFrame::Box
                                                                       : QFrame::NoFrame);
    }
    Q_EMIT currentPanelChanged(panel);
}

bool LogViewerWidget::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::FocusIn) {
        for (auto* p : panels_) {
            if (p->chartView() == watched) {
                setCurrentPanel(p);
            }
        }
    }
    return QWidget::eventFilter(watched, event);
}

LogSeriesSpec LogViewerWidget::seriesFor(const LogChannelDesc& c) const {
    LogSeriesSpec s;
    s.channel = c.id;
    s.vehicle = c.vehicle;
    s.label = QStringLiteral("%1 %2").arg(c.vehicle_name, c.name);
    s.unit = c.unit;
    return s;
}

void LogViewerWidget::plotChannel(int channel_id, LogPlotPanel* panel) {
    const auto c = channel(channel_id);
    if (!c) {
        return;
    }
    if (panel == nullptr) {
        panel = current_ != nullptr ? current_ : addPanel();
    }
    panel->addSeries(seriesFor(*c));
}

void LogViewerWidget::unplotChannel(int channel_id) {
    for (auto* p : panels_) {
        p->removeSeries(channel_id);
    }
}

void LogViewerWidget::syncTree() {
    for (const auto& c : channels_) {
        bool plotted = false;
        for (auto* p : panels_) {
            plotted = plotted || p->hasSeries(c.id);
        }
        tree_->setChecked(c.id, plotted);
    }
}

QStringList LogViewerWidget::applyPreset(PlotPreset preset, const QList<int>& vehicles) {
    clearPanels();
    const LogPresetLayout layout = logPreset(
        preset, vehicles, [this](int v, const QString& n) { return findChannel(v, n); },
        logVehicleNames(vehicles_));
    if (layout.xy) {
        xy_ = new LogXYPanel(time_, fetcher_, plots_);
        xy_->setTitle(layout.title);
        plots_->addWidget(xy_);
        xy_->setTracks(layout.tracks);
    } else {
        LogPlotPanel* p = addPanel();
        p->setTitle(layout.title);
        p->setAxisTitles(layout.left_title, layout.right_title);
        for (const auto& s : layout.series) {
            p->addSeries(s);
        }
    }
    if (!layout.missing.isEmpty()) {
        Q_EMIT status(
            tr("Not in this recording: %1").arg(layout.missing.join(QStringLiteral(", "))));
    }
    return layout.missing;
}

std::vector<int> LogViewerWidget::plottedChannels() const {
    std::vector<int> out;
    const auto add = [&out](int channel) {
        if (std::find(out.begin(), out.end(), channel) == out.end()) {
            out.push_back(channel);
        }
    };
    for (const auto* p : panels_) {
        for (const auto& s : p->seriesSpecs()) {
            add(s.channel);
        }
    }
    if (xy_ != nullptr) {
        for (const auto& t : xy_->tracks()) {
            add(t.x_channel);
            add(t.y_channel);
        }
    }
    return out;
}

bool LogViewerWidget::dataCurrent() const {
    for (auto* p : panels_) {
        if (!p->dataCurrent()) {
            return false;
        }
    }
    return xy_ == nullptr || xy_->dataCurrent();
}

StatsRequest LogViewerWidget::statsRequest() const {
    StatsRequest r;
    r.t0_s = time_->viewStart();
    r.t1_s = time_->viewEnd();
    if (current_ != nullptr) {
        for (const auto& s : current_->seriesSpecs()) {
            r.series.append(StatsSeries{s.channel, s.label, s.transform});
        }
    }
    r.trace_a = stats_->traceA();
    r.trace_b = stats_->traceB();
    return r;
}

StatsRequest LogViewerWidget::labelledStatsRequest() {
    StatsRequest r = statsRequest();
    QStringList labels;
    for (const auto& series : r.series) {
        labels << series.label;
    }
    stats_->setSeriesLabels(labels);  // the trace choice refers to these
    r.trace_a = stats_->traceA();
    r.trace_b = stats_->traceB();
    return r;
}

void LogViewerWidget::scheduleStats() {
    stats_->markUpdating();
    stats_timer_->start();  // restarts: debounced
}

void LogViewerWidget::submitStats() {
    stats_timer_->stop();
    const StatsRequest r = labelledStatsRequest();
    if (stats_asked_ && r == *stats_asked_) {
        if (stats_shown_ != stats_worker_->latest()) {
            return;  // this very question is being answered
        }
        if (stats_->result()) {
            showStats(*stats_->result());  // panned away and back: what is shown is current
            return;
        }
    }
    stats_->markUpdating();
    stats_asked_ = r;
    stats_worker_->submit(r);
}

void LogViewerWidget::showStats(const StatsResult& result) {
    stats_shown_ = result.generation;
    stats_->showResult(result);
}

bool LogViewerWidget::statsCurrent() const {
    return !stats_timer_->isActive() && stats_worker_->idle() &&
           stats_shown_ == stats_worker_->latest() && !stats_->updating();
}

void LogViewerWidget::computeStats() {
    stats_timer_->stop();
    stats_worker_->discard();  // an answer on its way would be older than this one
    const StatsRequest r = labelledStatsRequest();
    stats_asked_ = r;
    if (auto result = computeRangeStats(*source_, r)) {
        result->generation = stats_worker_->latest();
        showStats(*result);
    }
}

}  // namespace ns::widgets
