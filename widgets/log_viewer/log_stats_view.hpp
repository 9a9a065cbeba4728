#pragma once
// Statistics of the series of one panel over the visible window: n, mean, min, max per series,
// and the RMSE between two chosen traces (B interpolated at A's sample times). It only shows
// results (LogStatsWorker computes them off the GUI thread) and says when they are being
// brought up to date.
#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>

#include "widgets/log_viewer/log_stats.hpp"
#include "widgets/log_viewer/log_stats_worker.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QTableWidget;
QT_END_NAMESPACE

namespace ns::widgets {

class LogStatsView : public QWidget {
    Q_OBJECT
public:
    explicit LogStatsView(QWidget* parent = nullptr);

    // The series the traces can be chosen from; keeps the chosen ones by name when they stay.
    void setSeriesLabels(const QStringList& labels);
    QStringList seriesLabels() const { return labels_; }
    void setTraces(int a, int b);  // indices into the series for the RMSE
    int traceA() const;
    int traceB() const;

    // What the shown numbers are of is changing (they stay until the new ones arrive).
    void markUpdating();
    bool updating() const { return updating_; }
    void showResult(const StatsResult& result);
    const std::optional<StatsResult>& result() const { return result_; }

    std::optional<RmseResult> rmse() const { return result_ ? result_->rmse : std::nullopt; }
    SeriesStats stats(int index) const;
    QString rmseText() const;
    QString rangeText() const;
    QTableWidget* table() const { return table_; }

Q_SIGNALS:
    void tracesChanged(int a, int b);

private:
    QStringList labels_;
    std::optional<StatsResult> result_;
    QLabel* range_ = nullptr;
    QTableWidget* table_ = nullptr;
    QComboBox* a_ = nullptr;
    QComboBox* b_ = nullptr;
    QLabel* rmse_label_ = nullptr;
    bool filling_ = false;
    bool updating_ = false;
};

}  // namespace ns::widgets
