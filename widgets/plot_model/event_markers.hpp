#pragma once
// The event markers of a plot: a vertical line across the plot area and a label beside it per
// event in view, styled by the event table (plot_event.hpp). The items are made on demand,
// reused from frame to frame and hidden when unused, so a moving view creates nothing.
//
// Labels never print over each other: in finish() they are laid out left to right into a few
// lanes under the top of the plot area, each label in the first lane where it fits after the
// label before it. A label that fits in no lane joins the cluster of the label it would overlap
// in the last lane, which then reads "collision cf2 +2" and lists every event in its tooltip.
#include <QList>
#include <QRectF>
#include <vector>

#include "widgets/plot_model/plot_event.hpp"

QT_BEGIN_NAMESPACE
class QGraphicsItem;
class QGraphicsLineItem;
class QGraphicsSimpleTextItem;
QT_END_NAMESPACE

namespace ns::widgets {

class EventMarkers {
public:
    // Markers are children of `parent` (the chart) at z value `z`.
    EventMarkers(QGraphicsItem* parent, double z);

    // Shows marker `index` for `event` at x (in the parent's coordinates) across `area`.
    void place(int index, const PlotEvent& event, double x, const QRectF& area);
    // After placing markers 0 … shown − 1: lays their labels out in lanes, hides the others.
    void finish(int shown);
    void hideAll() { finish(0); }
    int shown() const { return shown_; }
    // The labels on screen (in the parent's coordinates), for tests and hit checks.
    QList<QRectF> visibleLabelRects() const;
    static constexpr int kLanes = 3;

private:
    struct Marker {
        QGraphicsLineItem* line = nullptr;
        QGraphicsSimpleTextItem* text = nullptr;
        double x = 0.0;
        QString label;
        QString tooltip;
    };
    void layOutLabels(int shown);

    QGraphicsItem* parent_;
    double z_;
    std::vector<Marker> markers_;
    QRectF area_;
    int shown_ = 0;
};

}  // namespace ns::widgets
