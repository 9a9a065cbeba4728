// The top view's pan and zoom (top_view.hpp): a view centre and a zoom over the fixed area.
#include <QKeyEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "widgets/top_view/top_view.hpp"

namespace ns::widgets {
namespace {

// One wheel notch (120 eighths of a degree) zooms by 1.25; a touchpad's small steps scale alike.
constexpr double kZoomPerNotch = 1.25;
constexpr double kMinGridPx = 28.0;   // grid lines closer than this on screen are thinned
constexpr double kMaxGridPx = 140.0;  // ... and further apart are doubled up

}  // namespace

void TopView::zoomBy(double factor, std::optional<QPointF> anchor_px) {
    if (!(factor > 0.0)) {
        return;
    }
    const QPointF anchor = anchor_px.value_or(QPointF(width() / 2.0, height() / 2.0));
    const QPointF world = widgetToWorld(anchor);
    zoom_ = std::clamp(zoom_ * factor, kMinZoom, kMaxZoom);
    // Keep `world` under `anchor`: shift the view centre by what moved.
    pan_m_ += world - widgetToWorld(anchor);
    update();
}

void TopView::panBy(const QPointF& delta_px) {
    const double s = scale();
    // The picture follows the pointer: the view centre moves the other way (y is up).
    pan_m_ += QPointF(-delta_px.x() / s, delta_px.y() / s);
    // Never lose the area altogether: its centre stays within one area of the view centre.
    pan_m_.setX(std::clamp(pan_m_.x(), -area_.width(), area_.width()));
    pan_m_.setY(std::clamp(pan_m_.y(), -area_.height(), area_.height()));
    update();
}

void TopView::resetView() {
    zoom_ = 1.0;
    pan_m_ = QPointF();
    update();
}

double TopView::gridStep_m() const {
    double step = grid_m_;
    const double s = scale();
    while (step * s < kMinGridPx && step < 1e3) {
        step *= 2.0;
    }
    while (step * s > kMaxGridPx && step > 0.05) {
        step /= 2.0;
    }
    return step;
}

void TopView::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0) {
        event->ignore();
        return;
    }
    zoomBy(std::pow(kZoomPerNotch, notches), event->position());
    event->accept();
}

bool TopView::navigationKey(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_Plus:
        case Qt::Key_Equal:
            zoomBy(kZoomPerNotch);
            break;
        case Qt::Key_Minus:
            zoomBy(1.0 / kZoomPerNotch);
            break;
        case Qt::Key_0:
        case Qt::Key_Home:
            resetView();
            break;
        default:
            return false;
    }
    event->accept();
    return true;
}

}  // namespace ns::widgets
