#include "widgets/top_view/top_view.hpp"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace ns::widgets {
namespace {

constexpr double kMarginPx = 28.0;
constexpr double kVehicleRadiusPx = 9.0;
constexpr double kSetpointRadiusPx = 7.0;
constexpr double kTrailMinStep_m = 0.01;  // trail points closer than this are merged

}  // namespace

TopView::TopView(QWidget* parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void TopView::setArea(const QRectF& bounds_m) {
    if (bounds_m.width() <= 0.0 || bounds_m.height() <= 0.0) {
        return;
    }
    area_ = bounds_m.normalized();
    update();
}

void TopView::setGridSpacing(double spacing_m) {
    if (spacing_m > 0.0) {
        grid_m_ = spacing_m;
        update();
    }
}

void TopView::setTrailPoints(int points) {
    trail_points_ = std::max(0, points);
    for (Entry& e : vehicles_) {
        while (static_cast<int>(e.trail.size()) > trail_points_) {
            e.trail.pop_front();
        }
    }
    update();
}

void TopView::appendTrail(Entry& e) {
    if (!e.v.position_valid || trail_points_ == 0) {
        return;
    }
    const QPointF p = e.v.position_m;
    if (!e.trail.empty()) {
        const QPointF d = p - e.trail.back();
        if (std::hypot(d.x(), d.y()) < kTrailMinStep_m) {
            return;
        }
    }
    e.trail.push_back(p);
    while (static_cast<int>(e.trail.size()) > trail_points_) {
        e.trail.pop_front();
    }
}

void TopView::setVehicles(const QList<TopViewVehicle>& vehicles) {
    QHash<int, Entry> next;
    QList<int> order;
    for (const TopViewVehicle& v : vehicles) {
        Entry e;
        const auto it = vehicles_.constFind(v.id);
        if (it != vehicles_.constEnd()) {
            e.trail = it->trail;
        }
        e.v = v;
        appendTrail(e);
        next.insert(v.id, e);
        order << v.id;
    }
    vehicles_ = std::move(next);
    order_ = order;
    const int before = static_cast<int>(selected_.size());
    for (auto it = selected_.begin(); it != selected_.end();) {
        it = vehicles_.contains(*it) ? std::next(it) : selected_.erase(it);
    }
    if (before != static_cast<int>(selected_.size())) {
        emitSelection();
    }
    update();
}

void TopView::updateVehicle(const TopViewVehicle& vehicle) {
    auto it = vehicles_.find(vehicle.id);
    if (it == vehicles_.end()) {
        it = vehicles_.insert(vehicle.id, Entry{});
        order_ << vehicle.id;
    }
    // While the operator drags this vehicle's setpoint, the drag owns the drawn setpoint.
    it->v = vehicle;
    appendTrail(*it);
    update();
}

void TopView::removeVehicle(int id) {
    if (vehicles_.remove(id) == 0) {
        return;
    }
    order_.removeAll(id);
    if (selected_.remove(id)) {
        emitSelection();
    }
    if (press_id_ == id) {
        press_hit_ = Hit::None;
        dragging_ = false;
    }
    update();
}

QList<int> TopView::vehicleIds() const {
    return order_;
}

const TopViewVehicle* TopView::vehicle(int id) const {
    const auto it = vehicles_.constFind(id);
    return it == vehicles_.constEnd() ? nullptr : &it->v;
}

QList<QPointF> TopView::trail(int id) const {
    const auto it = vehicles_.constFind(id);
    if (it == vehicles_.constEnd()) {
        return {};
    }
    return QList<QPointF>(it->trail.begin(), it->trail.end());
}

QList<int> TopView::selectedIds() const {
    QList<int> ids(selected_.begin(), selected_.end());
    std::sort(ids.begin(), ids.end());
    return ids;
}

void TopView::setSelectedIds(const QList<int>& ids) {
    QSet<int> next;
    for (int id : ids) {
        if (vehicles_.contains(id)) {
            next.insert(id);
        }
    }
    if (next == selected_) {
        return;
    }
    selected_ = next;
    emitSelection();
    update();
}

void TopView::emitSelection() {
    Q_EMIT selectionChanged(selectedIds());
}

double TopView::scale() const {
    const double sx = (width() - 2.0 * kMarginPx) / area_.width();
    const double sy = (height() - 2.0 * kMarginPx) / area_.height();
    return std::max(1e-6, std::min(sx, sy)) * zoom_;
}

QPointF TopView::worldToWidget(const QPointF& world_m) const {
    const double s = scale();
    const QPointF c = viewCentre_m();
    return {width() / 2.0 + (world_m.x() - c.x()) * s, height() / 2.0 - (world_m.y() - c.y()) * s};
}

QPointF TopView::widgetToWorld(const QPointF& widget_px) const {
    const double s = scale();
    const QPointF c = viewCentre_m();
    return {c.x() + (widget_px.x() - width() / 2.0) / s,
            c.y() - (widget_px.y() - height() / 2.0) / s};
}

QPointF TopView::clampToArea(const QPointF& world_m) const {
    return {std::clamp(world_m.x(), area_.left(), area_.right()),
            std::clamp(world_m.y(), area_.top(), area_.bottom())};
}

TopView::Hit TopView::hitTest(const QPointF& px, int& id) const {
    const auto near = [&px](const QPointF& q, double r) {
        const QPointF d = q - px;
        return d.x() * d.x() + d.y() * d.y() <= r * r;
    };
    // Topmost first (drawn last), setpoints before bodies so a setpoint under a hovering
    // vehicle can still be grabbed when the vehicle sits elsewhere.
    for (auto it = order_.crbegin(); it != order_.crend(); ++it) {
        const TopViewVehicle& v = vehicles_[*it].v;
        if (v.has_setpoint && near(worldToWidget(v.setpoint_m), kSetpointRadiusPx)) {
            const bool on_body =
                v.position_valid && near(worldToWidget(v.position_m), kVehicleRadiusPx);
            if (!on_body) {
                id = v.id;
                return Hit::Setpoint;
            }
        }
    }
    for (auto it = order_.crbegin(); it != order_.crend(); ++it) {
        const TopViewVehicle& v = vehicles_[*it].v;
        if (v.position_valid && near(worldToWidget(v.position_m), kVehicleRadiusPx)) {
            id = v.id;
            return Hit::Vehicle;
        }
    }
    return Hit::None;
}

void TopView::mousePressEvent(QMouseEvent* event) {
    setFocus(Qt::MouseFocusReason);
    press_px_ = event->position();
    pan_last_px_ = event->position();
    panning_ = false;
    if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
        pan_press_ = true;
        event->accept();
        return;
    }
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    int id = 0;
    press_hit_ = hitTest(event->position(), id);
    press_id_ = id;
    dragging_ = false;
    // Empty space: a click clears the selection on release, a drag pans.
    pan_press_ = press_hit_ == Hit::None;
    event->accept();
}

void TopView::mouseMoveEvent(QMouseEvent* event) {
    if (pan_press_ && (event->buttons() & (Qt::LeftButton | Qt::MiddleButton | Qt::RightButton))) {
        const QPointF d = event->position() - press_px_;
        if (!panning_ && std::hypot(d.x(), d.y()) >= QApplication::startDragDistance()) {
            panning_ = true;
        }
        if (panning_) {
            panBy(event->position() - pan_last_px_);
            pan_last_px_ = event->position();
        }
        event->accept();
        return;
    }
    if (press_hit_ == Hit::None || !(event->buttons() & Qt::LeftButton)) {
        return;
    }
    const QPointF d = event->position() - press_px_;
    if (!dragging_ && std::hypot(d.x(), d.y()) >= QApplication::startDragDistance()) {
        dragging_ = true;
    }
    if (dragging_) {
        drag_world_m_ = clampToArea(widgetToWorld(event->position()));
        update();
    }
    event->accept();
}

void TopView::mouseReleaseEvent(QMouseEvent* event) {
    if (pan_press_) {
        const bool clicked = !panning_ && event->button() == Qt::LeftButton;
        pan_press_ = false;
        panning_ = false;
        if (clicked && !(event->modifiers() & Qt::ControlModifier) && !selected_.isEmpty()) {
            selected_.clear();
            emitSelection();
            update();
        }
        event->accept();
        return;
    }
    if (event->button() != Qt::LeftButton || press_hit_ == Hit::None) {
        QWidget::mouseReleaseEvent(event);
        return;
    }
    const int id = press_id_;
    const bool was_drag = dragging_;
    press_hit_ = Hit::None;
    dragging_ = false;
    if (!vehicles_.contains(id)) {
        return;
    }
    if (was_drag) {
        const QPointF target = clampToArea(widgetToWorld(event->position()));
        // Show the request at once; the station's next update confirms or replaces it.
        Entry& e = vehicles_[id];
        if (!e.v.has_setpoint) {
            e.v.setpoint_altitude_m = e.v.altitude_m;
        }
        e.v.has_setpoint = true;
        e.v.setpoint_m = target;
        update();
        Q_EMIT goToRequested(id, target.x(), target.y());
    } else {
        if (event->modifiers() & Qt::ControlModifier) {
            if (!selected_.remove(id)) {
                selected_.insert(id);
            }
        } else {
            selected_ = {id};
        }
        update();
        Q_EMIT vehicleClicked(id);
        emitSelection();
    }
    event->accept();
}

void TopView::keyPressEvent(QKeyEvent* event) {
    if (navigationKey(event)) {
        return;
    }
    if (event->key() == Qt::Key_Escape && dragging_) {
        press_hit_ = Hit::None;
        dragging_ = false;
        update();
        event->accept();
        return;
    }
    QWidget::keyPressEvent(event);
}

void TopView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Window));
    p.setRenderHint(QPainter::Antialiasing, true);
    const QPointF tl = worldToWidget(QPointF(area_.left(), area_.bottom()));
    const QPointF br = worldToWidget(QPointF(area_.right(), area_.top()));
    const QRectF area_px(tl, br);
    p.fillRect(area_px, QColor(250, 250, 250));
    paintGrid(p, area_px);
    paintPreview(p);
    for (int id : order_) {
        paintVehicle(p, id);
    }
}

void TopView::setPreviewPaths(const QList<TopViewPath>& paths) {
    preview_ = paths;
    update();
}

void TopView::paintPreview(QPainter& p) const {
    QPen pen(QColor(230, 120, 0), 1.5, Qt::DashLine);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    for (const TopViewPath& path : preview_) {
        QPolygonF px;
        for (const QPointF& w : path.points_m) {
            px << worldToWidget(w);
        }
        p.drawPolyline(px);
    }
}

// Grid, the world axes a little darker, labelled along the bottom and left edges; the frame.
void TopView::paintGrid(QPainter& p, const QRectF& area_px) const {
    paintGridLines(p, area_px, area_.left(), area_.right(), true);
    paintGridLines(p, area_px, area_.top(), area_.bottom(), false);
    const QFontMetrics fm = p.fontMetrics();
    p.setPen(QPen(QColor(90, 90, 90), 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawRect(area_px);
    p.drawText(QPointF(area_px.right() - fm.horizontalAdvance("x [m]"), area_px.bottom() - 4),
               QStringLiteral("x [m]"));
    p.drawText(QPointF(area_px.left() + 4, area_px.top() + fm.ascent() + 2),
               QStringLiteral("y [m]"));
}

void TopView::paintGridLines(QPainter& p, const QRectF& area_px, double lo_m, double hi_m,
                             bool vertical) const {
    const QFontMetrics fm = p.fontMetrics();
    const double step_m = gridStep_m();
    const double first = std::ceil(lo_m / step_m - 1e-9) * step_m;
    for (double g = first; g <= hi_m + 1e-9; g += step_m) {
        const bool axis = std::abs(g) < 1e-9;
        p.setPen(QPen(axis ? QColor(150, 150, 150) : QColor(222, 222, 222), axis ? 1.5 : 1.0));
        const QString label = QString::number(g, 'g', 3);
        if (vertical) {
            const double x = worldToWidget(QPointF(g, 0.0)).x();
            p.drawLine(QPointF(x, area_px.top()), QPointF(x, area_px.bottom()));
            p.setPen(QColor(110, 110, 110));
            // Zoomed in, the area's edge may be off the widget: the labels stay in sight.
            const double base = std::min(area_px.bottom(), height() - kMarginPx);
            p.drawText(QPointF(x - fm.horizontalAdvance(label) / 2.0, base + fm.ascent() + 2),
                       label);
        } else {
            const double y = worldToWidget(QPointF(0.0, g)).y();
            p.drawLine(QPointF(area_px.left(), y), QPointF(area_px.right(), y));
            p.setPen(QColor(110, 110, 110));
            const double edge = std::max(area_px.left(), kMarginPx);
            p.drawText(QPointF(edge - fm.horizontalAdvance(label) - 3, y + fm.ascent() / 2.0 - 1),
                       label);
        }
    }
}

// One vehicle: its trail, its setpoint (or the drag in progress) and the vehicle itself on top.
void TopView::paintVehicle(QPainter& p, int id) const {
    const auto it = vehicles_.constFind(id);
    if (it == vehicles_.constEnd()) {
        return;  // order_ and vehicles_ hold the same ids; a reference, not a copy of the trail
    }
    const Entry& e = *it;
    const bool selected = selected_.contains(id);
    const QColor accent = selected ? QColor(0, 90, 200) : QColor(70, 70, 70);
    paintTrail(p, e.trail, accent);
    paintSetpoint(p, id, e.v, accent);
    if (e.v.position_valid) {
        paintMarker(p, e.v, selected, accent);
    }
}

void TopView::paintTrail(QPainter& p, const std::deque<QPointF>& trail,
                         const QColor& accent) const {
    if (trail.size() < 2) {
        return;
    }
    QPainterPath path(worldToWidget(trail.front()));
    for (std::size_t i = 1; i < trail.size(); ++i) {
        path.lineTo(worldToWidget(trail[i]));
    }
    QColor c = accent;
    c.setAlpha(90);
    p.setPen(QPen(c, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
}

void TopView::paintSetpoint(QPainter& p, int id, const TopViewVehicle& v,
                            const QColor& accent) const {
    const bool dragging_this = dragging_ && press_id_ == id;
    if (!v.has_setpoint && !dragging_this) {
        return;
    }
    const QPointF sp_world = dragging_this ? drag_world_m_ : v.setpoint_m;
    const QPointF sp = worldToWidget(sp_world);
    if (v.position_valid) {
        p.setPen(QPen(accent, 1.0, Qt::DashLine));
        p.drawLine(worldToWidget(v.position_m), sp);
    }
    p.setPen(QPen(dragging_this ? QColor(0, 140, 0) : accent, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(sp, kSetpointRadiusPx, kSetpointRadiusPx);
    p.drawLine(sp - QPointF(kSetpointRadiusPx, 0), sp + QPointF(kSetpointRadiusPx, 0));
    p.drawLine(sp - QPointF(0, kSetpointRadiusPx), sp + QPointF(0, kSetpointRadiusPx));
    if (dragging_this) {
        const QString t = QStringLiteral("go to %1, %2")
                              .arg(sp_world.x(), 0, 'f', 2)
                              .arg(sp_world.y(), 0, 'f', 2);
        const QFontMetrics fm = p.fontMetrics();
        p.drawText(sp + QPointF(kSetpointRadiusPx + 3, kSetpointRadiusPx + fm.ascent()), t);
    }
}

// The vehicle's disc in its severity colour, the name above and the altitude below it.
void TopView::paintMarker(QPainter& p, const TopViewVehicle& v, bool selected,
                          const QColor& accent) const {
    const QPointF c = worldToWidget(v.position_m);
    p.setPen(QPen(accent, selected ? 3.0 : 1.5));
    p.setBrush(severityColor(v.severity));
    p.drawEllipse(c, kVehicleRadiusPx, kVehicleRadiusPx);
    const QString name = v.name.isEmpty() ? QStringLiteral("cf%1").arg(v.id) : v.name;
    // Name above and altitude below, each centred: side-by-side labels of neighbours
    // a formation spacing apart ran into each other.
    const QString altitude = QStringLiteral("%1 m").arg(v.altitude_m, 0, 'f', 2);
    p.setPen(accent);
    const QFontMetricsF nfm(p.font());
    p.drawText(c + QPointF(-nfm.horizontalAdvance(name) / 2.0, -kVehicleRadiusPx - 3), name);
    const QFont normal = p.font();
    QFont small = normal;
    if (normal.pointSizeF() > 0) {
        small.setPointSizeF(normal.pointSizeF() * 0.8);
    } else {
        small.setPixelSize(std::max(8, normal.pixelSize() * 4 / 5));
    }
    p.setFont(small);
    const QFontMetricsF afm(small);
    p.drawText(
        c + QPointF(-afm.horizontalAdvance(altitude) / 2.0, kVehicleRadiusPx + 2 + afm.ascent()),
        altitude);
    p.setFont(normal);
}

}  // namespace ns::widgets
