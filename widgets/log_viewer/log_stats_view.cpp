#include "widgets/log_viewer/log_stats_view.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace ns::widgets {
namespace {
QString num(double v) {
    return QString::number(v, 'g', 5);
}
}  // namespace

LogStatsView::LogStatsView(QWidget* parent) : QWidget(parent) {
    range_ = new QLabel(this);
    compute_ = new QPushButton(tr("Compute for the visible range"), this);
    table_ = new QTableWidget(0, 5, this);
    table_->setHorizontalHeaderLabels({tr("Series"), tr("n"), tr("Mean"), tr("Min"), tr("Max")});
    table_->verticalHeader()->setVisible(false);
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
    layout->addWidget(compute_);
    layout->addWidget(range_);
    layout->addWidget(table_, 1);
    layout->addLayout(form);
    connect(compute_, &QPushButton::clicked, this, &LogStatsView::computeRequested);
    connect(a_, &QComboBox::currentIndexChanged, this, [this] { updateRmse(); });
    connect(b_, &QComboBox::currentIndexChanged, this, [this] { updateRmse(); });
}

void LogStatsView::setSeries(const QList<NamedSamples>& series, double t0_s, double t1_s) {
    const QString old_a = a_->currentText();
    const QString old_b = b_->currentText();
    series_ = series;
    stats_.clear();
    range_->setText(tr("%1 s … %2 s").arg(num(t0_s), num(t1_s)));
    table_->setRowCount(static_cast<int>(series_.size()));
    filling_ = true;
    a_->clear();
    b_->clear();
    for (int i = 0; i < series_.size(); ++i) {
        const SeriesStats s = computeStats(series_[i].samples);
        stats_.append(s);
        const QStringList cells = {
            series_[i].label, QString::number(s.n), s.n ? num(s.mean) : QStringLiteral("—"),
            s.n ? num(s.min) : QStringLiteral("—"), s.n ? num(s.max) : QStringLiteral("—")};
        for (int c = 0; c < cells.size(); ++c) {
            table_->setItem(i, c, new QTableWidgetItem(cells[c]));
        }
        a_->addItem(series_[i].label);
        b_->addItem(series_[i].label);
    }
    const int ia = a_->findText(old_a);
    const int ib = b_->findText(old_b);
    a_->setCurrentIndex(ia >= 0 ? ia : 0);
    b_->setCurrentIndex(ib >= 0 ? ib : std::min(1, static_cast<int>(series_.size()) - 1));
    filling_ = false;
    updateRmse();
}

void LogStatsView::setTraces(int a, int b) {
    filling_ = true;
    a_->setCurrentIndex(a);
    b_->setCurrentIndex(b);
    filling_ = false;
    updateRmse();
}

SeriesStats LogStatsView::stats(int index) const {
    return index >= 0 && index < stats_.size() ? stats_[index] : SeriesStats{};
}

QString LogStatsView::rmseText() const {
    return rmse_label_->text();
}

void LogStatsView::updateRmse() {
    if (filling_) {
        return;
    }
    rmse_.reset();
    const int a = a_->currentIndex();
    const int b = b_->currentIndex();
    if (a >= 0 && b >= 0 && a < series_.size() && b < series_.size()) {
        rmse_ = rmseBetween(series_[a].samples, series_[b].samples);
    }
    rmse_label_->setText(rmse_ ? tr("%1 (%2 pairs)").arg(num(rmse_->rmse)).arg(rmse_->pairs)
                               : tr("— (the traces do not overlap)"));
}

}  // namespace ns::widgets
