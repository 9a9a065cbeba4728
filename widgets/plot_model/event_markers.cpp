#include "widgets/plot_model/event_markers.hpp"

#include <QBrush>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <algorithm>
#include <array>
#include <numeric>

namespace ns::widgets {
namespace {
constexpr double kLabelGap_px = 6.0;  // free space between two labels in one lane
constexpr double kLabelOffset_px = 3.0;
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
    m.x = x;
    m.label = eventLabel(event);
    m.tooltip = event.text.isEmpty() ? m.label : m.label + QStringLiteral(": ") + event.text;
    m.line->setVisible(true);
    area_ = area;
}

void EventMarkers::layOutLabels(int shown) {
    std::vector<int> order(static_cast<std::size_t>(shown));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [this](int a, int b) {
        return markers_[static_cast<std::size_t>(a)].x < markers_[static_cast<std::size_t>(b)].x;
    });
    std::array<double, kLanes> lane_end;
    lane_end.fill(-1e300);
    std::array<Marker*, kLanes> lane_last{};
    std::array<int, kLanes> lane_extra{};
    for (int i : order) {
        Marker& m = markers_[static_cast<std::size_t>(i)];
        if (m.text->text() != m.label) {
            m.text->setText(m.label);
        }
        // Right of its line; near the plot's right edge, left of it, so it is not cut off.
        const double width = m.text->boundingRect().width();
        double left = m.x + kLabelOffset_px;
        if (left + width > area_.right()) {
            left = std::max(area_.left(), m.x - kLabelOffset_px - width);
        }
        int lane = 0;
        while (lane < kLanes && lane_end[lane] + kLabelGap_px > left) {
            ++lane;
        }
        if (lane == kLanes) {
            // No room: this event joins the cluster of the last lane's label.
            Marker* host = lane_last[kLanes - 1];
            m.text->setVisible(false);
            ++lane_extra[kLanes - 1];
            host->text->setText(host->label + QStringLiteral(" +%1").arg(lane_extra[kLanes - 1]));
            host->text->setToolTip(host->text->toolTip() + QLatin1Char('\n') + m.tooltip);
            lane_end[kLanes - 1] = host->text->mapRectToParent(host->text->boundingRect()).right();
            continue;
        }
        if (m.text->toolTip() != m.tooltip) {
            m.text->setToolTip(m.tooltip);
        }
        // One lane per text line: the font's height, whatever the platform's font is.
        const double row_px = m.text->boundingRect().height() + 1.0;
        m.text->setPos(left, area_.top() + 2 + row_px * lane);
        m.text->setVisible(true);
        lane_end[lane] = left + m.text->boundingRect().width();
        lane_last[lane] = &m;
        lane_extra[lane] = 0;
    }
}

void EventMarkers::finish(int shown) {
    shown = std::clamp(shown, 0, static_cast<int>(markers_.size()));
    layOutLabels(shown);
    for (std::size_t i = static_cast<std::size_t>(shown); i < markers_.size(); ++i) {
        markers_[i].line->setVisible(false);
        markers_[i].text->setVisible(false);
    }
    shown_ = shown;
}

QList<QRectF> EventMarkers::visibleLabelRects() const {
    QList<QRectF> out;
    for (int i = 0; i < shown_; ++i) {
        const Marker& m = markers_[static_cast<std::size_t>(i)];
        if (m.text->isVisible()) {
            out << m.text->mapRectToParent(m.text->boundingRect());
        }
    }
    return out;
}

}  // namespace ns::widgets
