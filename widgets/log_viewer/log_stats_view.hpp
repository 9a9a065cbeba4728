#pragma once
// Statistics of the series of one panel over the visible window: n, mean, min, max, RMS per
// series, and the RMSE between two chosen traces (B interpolated at A's sample times).
#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <optional>

#include "widgets/log_viewer/log_stats.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QTableWidget;
class QPushButton;
QT_END_NAMESPACE

namespace ns::widgets {

struct NamedSamples {
    QString label;
    QList<QPointF> samples;  // shown values (transform applied)
};

class LogStatsView : public QWidget {
    Q_OBJECT
public:
    explicit LogStatsView(QWidget* parent = nullptr);

    void setSeries(const QList<NamedSamples>& series, double t0_s, double t1_s);
    void setTraces(int a, int b);  // indices into the series for the RMSE
    std::optional<RmseResult> rmse() const { return rmse_; }
    SeriesStats stats(int index) const;
    QString rmseText() const;
    QTableWidget* table() const { return table_; }
    QPushButton* computeButton() const { return compute_; }

Q_SIGNALS:
    void computeRequested();

private:
    void updateRmse();
    QList<NamedSamples> series_;
    QList<SeriesStats> stats_;
    std::optional<RmseResult> rmse_;
    QLabel* range_ = nullptr;
    QTableWidget* table_ = nullptr;
    QComboBox* a_ = nullptr;
    QComboBox* b_ = nullptr;
    QLabel* rmse_label_ = nullptr;
    QPushButton* compute_ = nullptr;
    bool filling_ = false;
};

}  // namespace ns::widgets
