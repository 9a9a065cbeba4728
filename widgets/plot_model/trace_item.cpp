#include "widgets/plot_model/trace_item.hpp"

#include <QChart>
#include <QPainter>
#include <QPolygonF>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace ns::widgets {
namespace {

// Far outside the plot a coordinate is clamped: the clip hides it, the rasterizer stays exact.
constexpr double kMaxOffset_px = 1e6;
constexpr qsizetype kRun = 8;  // points per drawn polyline

}  // namespace

TraceItem::TraceItem(QChart* chart, const QValueAxis* x_axis)
    : QGraphicsItem(chart), chart_(chart), x_axis_(x_axis) {
    setFlag(QGraphicsItem::ItemClipsToShape, false);
    setAcceptedMouseButtons(Qt::NoButton);
}

void TraceItem::setTraces(std::vector<Trace> traces) {
    traces_ = std::move(traces);
    changed();
}

void TraceItem::changed() {
    const QRectF a = chart_->plotArea();
    if (a != area_) {
        prepareGeometryChange();
        area_ = a;
    }
    update();
}

QRectF TraceItem::boundingRect() const {
    return area_;
}

void TraceItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    const QRectF area = chart_->plotArea();
    if (area.isEmpty() || !(x_axis_->max() > x_axis_->min())) {
        return;
    }
    painter->save();
    painter->setClipRect(area);
    painter->setBrush(Qt::NoBrush);
    for (const auto& t : traces_) {
        paintTrace(painter, t, area);
    }
    painter->restore();
}

void TraceItem::paintTrace(QPainter* painter, const Trace& t, const QRectF& area) const {
    if (t.points.isEmpty() || t.y_axis == nullptr) {
        return;
    }
    const double x0 = x_axis_->min();
    const double x1 = x_axis_->max();
    const double y0 = t.y_axis->min();
    const double y1 = t.y_axis->max();
    if (!(y1 > y0)) {
        return;
    }
    const double sx = area.width() / (x1 - x0);
    const double sy = area.height() / (y1 - y0);
    auto first = t.points.begin();
    auto last = t.points.end();
    if (t.x_ordered) {
        // The points in view and one on each side, so the line runs to the plot's edges.
        first = std::lower_bound(t.points.begin(), t.points.end(), x0,
                                 [](const QPointF& p, double x) { return p.x() < x; });
        if (first != t.points.begin()) {
            --first;
        }
        last = std::upper_bound(first, t.points.end(), x1,
                                [](double x, const QPointF& p) { return x < p.x(); });
        if (last != t.points.end()) {
            ++last;
        }
    }
    painter->setPen(t.pen);
    // A wide or antialiased pen strokes a polyline into one outline, and the outline of a long
    // zigzag (an envelope) takes the rasterizer seconds to fill: short runs then. A 1 px aliased
    // pen draws line by line anyway (the live docks, the viewer's fast style while moving).
    const bool fast_pen = t.pen.widthF() <= 1.0 && !painter->testRenderHint(QPainter::Antialiasing);
    QPolygonF poly;
    const auto flush = [&] {
        if (poly.size() == 1) {
            painter->drawPoint(poly.front());
        }
        const qsizetype run = fast_pen ? poly.size() : kRun;
        for (qsizetype i = 0; i + 1 < poly.size(); i += run - 1) {
            const qsizetype n = std::min<qsizetype>(run, poly.size() - i);
            painter->drawPolyline(poly.constData() + i, static_cast<int>(n));
        }
        poly.clear();
    };
    poly.reserve(last - first);
    for (auto it = first; it != last; ++it) {
        // A NaN or infinite sample (a sensor fault, a damaged value) is a gap in the line: the
        // rasterizer is not handed coordinates it cannot place.
        if (!std::isfinite(it->x()) || !std::isfinite(it->y())) {
            flush();
            continue;
        }
        const double x = std::clamp(area.left() + (it->x() - x0) * sx, area.left() - kMaxOffset_px,
                                    area.right() + kMaxOffset_px);
        const double y = std::clamp(area.bottom() - (it->y() - y0) * sy, area.top() - kMaxOffset_px,
                                    area.bottom() + kMaxOffset_px);
        poly.append(QPointF(x, y));
    }
    flush();
}

}  // namespace ns::widgets
