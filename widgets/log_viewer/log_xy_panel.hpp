#pragma once
// An x–y track (figs. 18, 22) over the visible time window of the shared LogTimeModel: the x
// channel's samples paired with the y channel interpolated at their times. Both axes get the
// same span so a circle looks like one. The tracks are drawn by the trace item the time plots
// use (widgets/plot_model/trace_item.hpp); the chart's series carry the legend.
#include <QColor>
#include <QList>
#include <QString>
#include <QWidget>

#include "widgets/log_viewer/log_fetcher.hpp"
#include "widgets/log_viewer/log_time_model.hpp"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
class QTimer;
QT_END_NAMESPACE

namespace ns::widgets {

class TraceItem;

struct LogXYTrack {
    int x_channel = 0;
    int y_channel = 0;
    QString label;
    QColor color;
};

class LogXYPanel : public QWidget {
    Q_OBJECT
public:
    LogXYPanel(LogTimeModel* time, LogFetcher* fetcher, QWidget* parent = nullptr);
    ~LogXYPanel() override;

    void setTitle(const QString& title);
    void setAxisTitles(const QString& x, const QString& y);
    void setTracks(const QList<LogXYTrack>& tracks);
    const QList<LogXYTrack>& tracks() const { return tracks_; }
    // The drawn points and pen of a track (not in the chart); nullptr if there is none.
    QLineSeries* series(int index) const;
    QChart* chart() const { return chart_; }
    QChartView* chartView() const { return view_; }
    bool dataCurrent() const {
        return !fetch_pending_ && shown_generation_ == requested_generation_;
    }
    QImage renderImage() const;

public Q_SLOTS:
    void refetch();

Q_SIGNALS:
    void dataShown();

private:
    void apply(const FetchResult& r);
    void drawTracks();
    LogTimeModel* time_;
    LogFetcher* fetcher_;
    QChart* chart_ = nullptr;
    QChartView* view_ = nullptr;
    QValueAxis* x_axis_ = nullptr;
    QValueAxis* y_axis_ = nullptr;
    QTimer* fetch_timer_ = nullptr;
    QList<LogXYTrack> tracks_;
    QList<QLineSeries*> lines_;  // in the chart, for the legend; hold no points
    QList<QLineSeries*> data_;   // not in the chart: the drawn points and pen
    TraceItem* trace_item_ = nullptr;
    uint64_t requested_generation_ = 0;
    uint64_t shown_generation_ = 0;
    bool fetch_pending_ = false;
};

}  // namespace ns::widgets
