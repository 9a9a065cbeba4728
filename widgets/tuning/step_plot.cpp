#include "widgets/tuning/step_plot.hpp"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace ns::widgets {

StepPlot::StepPlot(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(120);
    setAutoFillBackground(true);
}

void StepPlot::setData(std::vector<std::pair<double, double>> position,
                       std::vector<std::pair<double, double>> setpoint) {
    position_ = std::move(position);
    setpoint_ = std::move(setpoint);
    update();
}

void StepPlot::clear() {
    position_.clear();
    setpoint_.clear();
    update();
}

void StepPlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF area = QRectF(rect()).adjusted(44, 8, -8, -20);
    p.setPen(palette().color(QPalette::Mid));
    p.drawRect(area);
    if (empty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(area, Qt::AlignCenter, tr("Run a step test to see the response"));
        return;
    }
    double t0 = 1e300, t1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto* s : {&position_, &setpoint_}) {
        for (const auto& [t, y] : *s) {
            t0 = std::min(t0, t), t1 = std::max(t1, t);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    }
    const double pad = std::max(0.01, 0.08 * (y1 - y0));
    y0 -= pad, y1 += pad;
    if (!(t1 > t0)) {
        t1 = t0 + 1.0;
    }
    const auto map = [&](double t, double y) {
        return QPointF(area.left() + (t - t0) / (t1 - t0) * area.width(),
                       area.bottom() - (y - y0) / (y1 - y0) * area.height());
    };
    const auto draw = [&](const std::vector<std::pair<double, double>>& s, const QPen& pen) {
        if (s.empty()) {
            return;
        }
        QPainterPath path(map(s.front().first, s.front().second));
        for (const auto& [t, y] : s) {
            path.lineTo(map(t, y));
        }
        p.setPen(pen);
        p.drawPath(path);
    };
    draw(setpoint_, QPen(palette().color(QPalette::Text), 1.0, Qt::DashLine));
    draw(position_, QPen(QColor(0x1f, 0x77, 0xb4), 1.6));
    p.setPen(palette().color(QPalette::Text));
    const QFontMetrics fm(font());
    p.drawText(QRectF(0, area.top() - 2, 42, fm.height()), Qt::AlignRight,
               QString::number(y1, 'f', 2));
    p.drawText(QRectF(0, area.bottom() - fm.height() + 2, 42, fm.height()), Qt::AlignRight,
               QString::number(y0, 'f', 2));
    p.drawText(QRectF(area.left(), area.bottom() + 2, area.width(), fm.height()), Qt::AlignRight,
               tr("%1 s").arg(t1, 0, 'f', 1));
}

}  // namespace ns::widgets
