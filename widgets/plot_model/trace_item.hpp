#pragma once
// Draws a plot's traces into the chart's plot area as one graphics item, for the live docks
// (widgets/plot) and the log viewer alike: each trace is a polyline mapped from (x, value)
// through the chart's axes at paint time. Qt Charts would lay out and stroke every series' whole
// path (QPainterPathStroker, for its hover shape) at every axis or point change; here a frame or
// a pan costs only the mapping of the points in view and the drawing. The chart's own
// QLineSeries stay for the legend and hold no points.
#include <QGraphicsItem>
#include <QList>
#include <QPen>
#include <QPointF>
#include <vector>

QT_BEGIN_NAMESPACE
class QChart;
class QValueAxis;
QT_END_NAMESPACE

namespace ns::widgets {

class TraceItem : public QGraphicsItem {
public:
    struct Trace {
        QList<QPointF> points;  // shown values
        QPen pen;
        const QValueAxis* y_axis = nullptr;
        // x increases along the points (a time trace): only the points in view are mapped. An
        // x–y track is drawn whole.
        bool x_ordered = true;
    };

    TraceItem(QChart* chart, const QValueAxis* x_axis);

    // Index-stable: a panel keeps one trace per series in its order.
    void setTraces(std::vector<Trace> traces);
    std::vector<Trace>& traces() { return traces_; }
    void changed();  // after editing traces() or a range change: repaint

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    void paintTrace(QPainter* painter, const Trace& t, const QRectF& area) const;

    QChart* chart_;
    const QValueAxis* x_axis_;
    std::vector<Trace> traces_;
    QRectF area_;
};

}  // namespace ns::widgets
