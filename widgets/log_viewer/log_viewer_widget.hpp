#pragma once
// The offline log viewer's views in one widget: the channel tree, a column of time-synchronized
// plot panels (plus an x–y track panel for the Track preset) and the statistics of the current
// panel over the visible window, kept up to date as the window, the panel's series or the chosen
// traces change (debounced, computed by a LogStatsWorker thread). It takes plain listings and a
// LogDataSource; app/ui connects it to a file.
#include <QList>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "widgets/log_viewer/channel_tree.hpp"
#include "widgets/log_viewer/log_data.hpp"
#include "widgets/log_viewer/log_fetcher.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/log_viewer/log_presets.hpp"
#include "widgets/log_viewer/log_stats_view.hpp"
#include "widgets/log_viewer/log_stats_worker.hpp"
#include "widgets/log_viewer/log_time_model.hpp"
#include "widgets/log_viewer/log_xy_panel.hpp"

QT_BEGIN_NAMESPACE
class QSplitter;
class QTimer;
QT_END_NAMESPACE

namespace ns::widgets {

class LogViewerWidget : public QWidget {
    Q_OBJECT
public:
    explicit LogViewerWidget(std::shared_ptr<const LogDataSource> source,
                             QWidget* parent = nullptr);
    ~LogViewerWidget() override;

    void setLog(const QList<LogVehicleDesc>& vehicles, const QList<LogChannelDesc>& channels,
                const QList<PlotEvent>& events, double t0_s, double t1_s);
    const QList<LogChannelDesc>& channels() const { return channels_; }
    const QList<LogVehicleDesc>& vehicles() const { return vehicles_; }
    std::optional<LogChannelDesc> channel(int id) const;
    std::optional<LogChannelDesc> findChannel(int vehicle, const QString& name) const;

    LogTimeModel* timeModel() const { return time_; }
    LogFetcher* fetcher() const { return fetcher_; }
    ChannelTree* channelTree() const { return tree_; }
    LogStatsView* statsView() const { return stats_; }
    LogStatsWorker* statsWorker() const { return stats_worker_; }
    QList<LogPlotPanel*> panels() const { return panels_; }
    LogXYPanel* xyPanel() const { return xy_; }
    // The channel ids of every series on the panels (x–y tracks included), each once, in panel
    // order: what "Export visible range to CSV" writes.
    std::vector<int> plottedChannels() const;
    LogPlotPanel* currentPanel() const { return current_; }

    LogPlotPanel* addPanel();
    void removePanel(LogPlotPanel* panel);
    void clearPanels();  // also the x–y panel
    void setCurrentPanel(LogPlotPanel* panel);
    // Plots a channel in the current panel (a new one if there is none).
    void plotChannel(int channel, LogPlotPanel* panel = nullptr);
    void unplotChannel(int channel);
    // Replaces the panels with the preset for these vehicles; returns the traces the recording
    // lacks (shown in the status line too).
    QStringList applyPreset(PlotPreset preset, const QList<int>& vehicles);
    // Every panel's data is on screen (no fetch outstanding).
    bool dataCurrent() const;
    // The statistics shown are those of the current window, series and traces.
    bool statsCurrent() const;
    // What the statistics are asked for now (the current panel, the visible window).
    StatsRequest statsRequest() const;
    // The same, after the statistics view's trace choice was given the series' labels (the
    // traces A and B it names may change with them).
    StatsRequest labelledStatsRequest();

    // Quiet time after the last view change before the statistics are recomputed: a drag or a
    // wheel spin asks once when it rests, not per frame.
    static constexpr int kStatsDebounce_ms = 150;

public Q_SLOTS:
    // Recomputes the statistics now, on this thread (headless use, tests); the live update
    // does the same off the GUI thread.
    void computeStats();

Q_SIGNALS:
    void status(const QString& message);
    void currentPanelChanged(LogPlotPanel* panel);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    LogSeriesSpec seriesFor(const LogChannelDesc& c) const;
    void syncTree();
    void scheduleStats();
    void submitStats();
    void showStats(const StatsResult& result);

    std::shared_ptr<const LogDataSource> source_;
    LogTimeModel* time_ = nullptr;
    LogFetcher* fetcher_ = nullptr;
    ChannelTree* tree_ = nullptr;
    QSplitter* plots_ = nullptr;
    LogStatsView* stats_ = nullptr;
    LogStatsWorker* stats_worker_ = nullptr;
    QTimer* stats_timer_ = nullptr;
    std::optional<StatsRequest> stats_asked_;  // the last request submitted
    uint64_t stats_shown_ = 0;                 // generation on screen
    QList<LogPlotPanel*> panels_;
    LogXYPanel* xy_ = nullptr;
    LogPlotPanel* current_ = nullptr;
    QList<LogVehicleDesc> vehicles_;
    QList<LogChannelDesc> channels_;
    QList<PlotEvent> events_;
};

}  // namespace ns::widgets
