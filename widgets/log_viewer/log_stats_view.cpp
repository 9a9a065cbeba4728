#include "widgets/log_viewer/log_stats_view.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/plot_model/number_format.hpp"

namespace ns::widgets {
namespace {
QString num(double v) {
    return QString::number(v, 'g', 5);
}
// A statistic of a series, to a thousandth of its range: no "-4.06e-44" for a zero mean.
QString statNum(double v, const SeriesStats& s) {
    return formatPlotValue(v, s.max - s.min);
}
}  // namespace

LogStatsView::LogStatsView(QWidget* parent) : QWidget(parent) {
    range_ = new QLabel(this);
    range_->setWordWrap(true);
    table_ = new QTableWidget(0, 5, this);
    table_->setHorizontalHeaderLabels({tr("Series"), tr("n"), tr("Mean"), tr("Min"), tr("Max")});
    table_->verticalHeader()->setVisible(false);
    // The numbers are short: they get what they need, the series name the rest.
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    a_ = new QComboBox(this);
    b_ = new QComboBox(this);
    rmse_label_ = new QLabel(this);
    rmse_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* form = new QFormLayout();
    form->addRow(tr("Trace A"), a_);
    form->addRow(tr("Trace B"), b_);
    form->addRow(tr("RMSE (A − B)"), rmse_label_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(range_);
    layout->addWidget(table_, 1);
    layout->addLayout(form);
    const auto changed = [this] {
        if (!filling_) {
            Q_EMIT tracesChanged(traceA(), traceB());
        }
    };
    connect(a_, &QComboBox::currentIndexChanged, this, changed);
    connect(b_, &QComboBox::currentIndexChanged, this, changed);
    range_->setText(tr("Statistics follow the visible range."));
}

void LogStatsView::setSeriesLabels(const QStringList& labels) {
    if (labels == labels_) {
        return;
    }
    const QString old_a = a_->currentText();
    const QString old_b = b_->currentText();
    labels_ = labels;
    filling_ = true;
    a_->clear();
    b_->clear();
    a_->addItems(labels);
    b_->addItems(labels);
    const int ia = a_->findText(old_a);
    const int ib = b_->findText(old_b);
    a_->setCurrentIndex(ia >= 0 ? ia : 0);
    b_->setCurrentIndex(ib >= 0 ? ib : std::min(1, static_cast<int>(labels.size()) - 1));
    filling_ = false;
}

void LogStatsView::setTraces(int a, int b) {
    const bool change = a != traceA() || b != traceB();
    filling_ = true;
    a_->setCurrentIndex(a);
    b_->setCurrentIndex(b);
    filling_ = false;
    if (change) {
        Q_EMIT tracesChanged(traceA(), traceB());
    }
}

int LogStatsView::traceA() const {
    return a_->currentIndex();
}

int LogStatsView::traceB() const {
    return b_->currentIndex();
}

void LogStatsView::markUpdating() {
    if (updating_) {
        return;
    }
    updating_ = true;
    range_->setText(result_ ? tr("%1 s … %2 s (updating…)")
                                  .arg(num(result_->request.t0_s), num(result_->request.t1_s))
                            : tr("Updating…"));
}

void LogStatsView::showResult(const StatsResult& result) {
    result_ = result;
    updating_ = false;
    const StatsRequest& q = result.request;
    range_->setText(tr("%1 s … %2 s").arg(num(q.t0_s), num(q.t1_s)));
    table_->setRowCount(static_cast<int>(q.series.size()));
    for (int i = 0; i < q.series.size(); ++i) {
        const SeriesStats s = stats(i);
        const QStringList cells = {q.series[i].label, QString::number(s.n),
                                   s.n ? statNum(s.mean, s) : QStringLiteral("—"),
                                   s.n ? statNum(s.min, s) : QStringLiteral("—"),
                                   s.n ? statNum(s.max, s) : QStringLiteral("—")};
        for (int c = 0; c < cells.size(); ++c) {
            table_->setItem(i, c, new QTableWidgetItem(cells[c]));
        }
    }
    rmse_label_->setText(
        result.rmse ? tr("%1 (%2 pairs)").arg(num(result.rmse->rmse)).arg(result.rmse->pairs)
                    : tr("— (the traces do not overlap)"));
}

SeriesStats LogStatsView::stats(int index) const {
    return result_ && index >= 0 && index < result_->stats.size() ? result_->stats[index]
                                                                  : SeriesStats{};
}

QString LogStatsView::rmseText() const {
    return rmse_label_->text();
}

QString LogStatsView::rangeText() const {
    return range_->text();
}

}  // namespace ns::widgets
