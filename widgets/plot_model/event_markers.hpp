#pragma once
// The event markers of a plot: a vertical line across the plot area and a label beside it per
// event in view, styled by the event table (plot_event.hpp). The items are made on demand,
// reused from frame to frame and hidden when unused, so a moving view creates nothing.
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
    // After placing markers 0 … shown − 1: hides the others.
    void finish(int shown);
    void hideAll() { finish(0); }
    int shown() const { return shown_; }

private:
    struct Marker {
        QGraphicsLineItem* line = nullptr;
        QGraphicsSimpleTextItem* text = nullptr;
    };
    QGraphicsItem* parent_;
    double z_;
    std::vector<Marker> markers_;
    int shown_ = 0;
};

}  // namespace ns::widgets
