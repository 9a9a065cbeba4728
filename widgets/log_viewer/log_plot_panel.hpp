#pragma once
// One plot of a recording against the shared time axis (LogTimeModel): wheel zooms around the
// mouse, a drag pans, Shift+drag (or a right-button drag) zooms to the band, a click puts the
// time cursor; ←/→ pan, +/− zoom, Home shows all. Every panel on the same model follows.
// Data comes through a LogFetcher (level of detail off the GUI thread). Below the chart a table
// lists each series with its value at the cursor and its scale and offset (editable).
// While the view moves (drag, wheel, keys) the lines are drawn 1 px wide without antialiasing —
// the raster engine's fast path, several times cheaper than a 1.5 px antialiased stroke — and
// redrawn in full quality once the view has rested for kSettle_ms. The traces are drawn by one
// item of our own (widgets/plot_model/trace_item.hpp, the live docks' too), not by Qt Charts'
// series.
#include <QColor>
#include <QList>
#include <QPen>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>

#include "widgets/log_viewer/log_data.hpp"
#include "widgets/log_viewer/log_fetcher.hpp"
#include "widgets/log_viewer/log_stats.hpp"
#include "widgets/log_viewer/log_time_model.hpp"
#include "widgets/plot_model/event_markers.hpp"
#include "widgets/plot_model/time_series.hpp"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QValueAxis;
class QLineSeries;
class QGraphicsLineItem;
class QTableWidget;
class QTableWidgetItem;
class QLabel;
class QTimer;
QT_END_NAMESPACE

namespace ns::widgets {

class LogChartView;
class TraceItem;

struct LogSeriesSpec {
    int channel = 0;
    int vehicle = 0;
    QString label;  // legend text
    QString unit;   // after the transform
    QColor color;   // invalid: next palette colour
    bool right_axis = false;
    SeriesTransform transform;
};

class LogPlotPanel : public QWidget {
    Q_OBJECT
public:
    LogPlotPanel(LogTimeModel* time, LogFetcher* fetcher, QWidget* parent = nullptr);
    ~LogPlotPanel() override;

    void setTitle(const QString& title);
    QString title() const;
    // The quantities on the two axes ("attitude"); the titles add the series' units
    // ("attitude [deg]") and follow as series come and go.
    void setAxisTitles(const QString& left, const QString& right);
    QString axisTitle(bool right) const;
    void addSeries(const LogSeriesSpec& spec);
    bool hasSeries(int channel) const;
    void removeSeries(int channel);
    void clearSeries();
    QList<LogSeriesSpec> seriesSpecs() const;
    void setTransform(int channel, const SeriesTransform& t);
    void setEvents(const QList<PlotEvent>& events);
    int visibleMarkerCount() const { return markers_->shown(); }
    void setReadoutVisible(bool visible);

    // The shown value (transform applied) of a series at the cursor: the last stored sample at
    // or before it, if not older than 5 s.
    std::optional<double> valueAt(int channel, double t_s) const;
    // Exact samples of a series over the visible window, transform applied.
    QList<QPointF> visibleSamples(int channel) const;

    QChart* chart() const { return chart_; }
    QChartView* chartView() const;
    // The shown points (transform applied) and pen of a series; the chart's legend entry is a
    // separate, empty series — the traces are drawn by one TraceItem.
    QLineSeries* series(int channel) const;
    QTableWidget* readoutTable() const { return table_; }
    QPair<double, double> yRange(bool right = false) const;
    bool dataCurrent() const {
        return !fetch_pending_ && shown_generation_ == requested_generation_;
    }
    double lastFetch_s() const { return last_fetch_s_; }
    const FetchRequest& lastRequest() const { return last_request_; }
    // The view moved less than kSettle_ms ago: lines are drawn in the fast style.
    bool moving() const { return moving_; }
    static constexpr int kSettle_ms = 250;
    // GUI-thread time of the last fetch result's delivery (points handed to the chart, axes).
    double lastApply_s() const { return last_apply_s_; }
    // The chart as drawn now (export to PNG, headless figures).
    QImage renderImage() const;

public Q_SLOTS:
    void refetch();  // now, for the current window

Q_SIGNALS:
    void dataShown();  // a fetch result is on screen
    void seriesChanged();

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    struct Series {
        LogSeriesSpec spec;
        QLineSeries* line = nullptr;  // in the chart, for the legend; holds no points
        QLineSeries* data = nullptr;  // not in the chart: the shown points and pen (series())
        TimeSeries raw;               // as fetched, untransformed
        QList<QPointF> shown;         // transform applied, as drawn
        bool exact = false;
        std::optional<double> at_cursor;  // stored value at the cursor (the readout), untransformed
        QPen pen;                         // the full-quality pen, kept while moving
    };
    void buildChart();
    void buildOverlays();  // the trace item, the event markers, the cursor line
    void buildTable();
    void buildTimers();
    void onCursor();
    void onPlotArea();
    void onTableEdit(QTableWidgetItem* item);
    Series* find(int channel);
    const Series* find(int channel) const;
    void onView(double t0_s, double t1_s);
    void scheduleFetch();
    void apply(const FetchResult& r);
    void applyPoints(Series& s);
    void rescaleY();
    void rescaleY(bool keep_if_fits);
    void syncTraces();  // the trace item draws what the series hold
    void holdPaint();   // until the detail of a new view is in, at most kHoldPaint_ms
    void releasePaint();
    void updateCursor();
    void updateMarkers();
    void updateReadout();             // formats the cached values at the cursor
    void readCursorValue(Series& s);  // from the source, at the cursor
    void enterMotion();
    void leaveMotion();
    void rebuildTable();
    void refreshAxisTitles();
    int plotColumns() const;
    bool usesRightAxis() const;

    LogTimeModel* time_;
    LogFetcher* fetcher_;
    QChart* chart_ = nullptr;
    LogChartView* view_ = nullptr;
    QValueAxis* x_axis_ = nullptr;
    QValueAxis* left_axis_ = nullptr;
    QValueAxis* right_axis_ = nullptr;
    QTableWidget* table_ = nullptr;
    QTimer* fetch_timer_ = nullptr;
    QTimer* settle_timer_ = nullptr;
    QTimer* hold_timer_ = nullptr;
    TraceItem* traces_ = nullptr;
    QGraphicsLineItem* cursor_line_ = nullptr;
    std::vector<std::unique_ptr<Series>> series_;
    QList<PlotEvent> events_;
    std::unique_ptr<EventMarkers> markers_;
    int palette_ = 0;
    uint64_t requested_generation_ = 0;
    uint64_t shown_generation_ = 0;
    double last_fetch_s_ = 0.0;
    double last_apply_s_ = 0.0;
    bool filling_table_ = false;
    bool fetch_pending_ = false;  // a fetch is scheduled but not asked yet
    bool moving_ = false;
    bool paint_held_ = false;
    int fetched_columns_ = 0;  // plotColumns() of the last request
    FetchRequest last_request_;
    QString left_quantity_;
    QString right_quantity_;
};

}  // namespace ns::widgets
