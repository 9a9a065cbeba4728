#include "widgets/plot_model/event_markers.hpp"

#include <QBrush>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <algorithm>

namespace ns::widgets {
namespace {
// Labels of close events stagger over three rows instead of printing over each other.
constexpr int kLabelRows = 3;
constexpr double kLabelRow_px = 13.0;
}  // namespace

EventMarkers::EventMarkers(QGraphicsItem* parent, double z) : parent_(parent), z_(z) {}

void EventMarkers::place(int index, const PlotEvent& event, double x, const QRectF& area) {
    while (static_cast<int>(markers_.size()) <= index) {
        Marker m;
        m.line = new QGraphicsLineItem(parent_);
        m.text = new QGraphicsSimpleTextItem(parent_);
        m.line->setZValue(z_);
        m.text->setZValue(z_);
        markers_.push_back(m);
    }
    Marker& m = markers_[static_cast<std::size_t>(index)];
    m.line->setPen(eventPen(event.kind));
    m.line->setLine(x, area.top(), x, area.bottom());
    m.text->setBrush(eventStyle(event.kind).color);
    m.text->setText(eventLabel(event));
    m.text->setToolTip(event.text);
    m.text->setPos(x + 3, area.top() + 2 + kLabelRow_px * (index % kLabelRows));
    m.line->setVisible(true);
    m.text->setVisible(true);
}

void EventMarkers::finish(int shown) {
    for (std::size_t i = static_cast<std::size_t>(std::max(0, shown)); i < markers_.size(); ++i) {
        markers_[i].line->setVisible(false);
        markers_[i].text->setVisible(false);
    }
    shown_ = shown;
}

}  // namespace ns::widgets
