#include "widgets/log_viewer/log_chart_view.hpp"

#include <QChart>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QRubberBand>
#include <QWheelEvent>
#include <cmath>

namespace ns::widgets {
namespace {
constexpr double kWheelZoomPerNotch = 0.8;
constexpr double kKeyPanFraction = 0.1;
constexpr int kClickSlop_px = 3;
}  // namespace

LogChartView::LogChartView(QChart* chart, LogTimeModel* time, QWidget* parent)
    : QChartView(chart, parent), time_(time) {
    setRubberBand(QChartView::NoRubberBand);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
}

double LogChartView::timeAt(double x_px) const {
    const QRectF area = chart()->plotArea();
    const QPointF scene = mapToScene(QPoint(static_cast<int>(x_px), 0));
    const double w = area.width() > 0 ? (scene.x() - area.left()) / area.width() : 0.0;
    return time_->viewStart() + w * time_->viewSpan();
}

double LogChartView::xOf(double t_s) const {
    const QRectF area = chart()->plotArea();
    return area.left() + (t_s - time_->viewStart()) / time_->viewSpan() * area.width();
}

void LogChartView::wheelEvent(QWheelEvent* e) {
    const double notches = e->angleDelta().y() / 120.0;
    if (notches == 0.0) {
        return;
    }
    time_->zoom(std::pow(kWheelZoomPerNotch, notches), timeAt(e->position().x()));
    e->accept();
}

void LogChartView::mousePressEvent(QMouseEvent* e) {
    press_ = e->pos();
    press_t0_ = time_->viewStart();
    press_t1_ = time_->viewEnd();
    moved_ = false;
    const bool band = e->button() == Qt::RightButton ||
                      (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier));
    if (band) {
        drag_ = Drag::Band;
        if (band_ == nullptr) {
            band_ = new QRubberBand(QRubberBand::Rectangle, viewport());
        }
        band_->setGeometry(QRect(press_, QSize(1, viewport()->height())));
        band_->show();
    } else if (e->button() == Qt::LeftButton) {
        drag_ = Drag::Pan;
        setCursor(Qt::ClosedHandCursor);
    }
    e->accept();
}

void LogChartView::mouseMoveEvent(QMouseEvent* e) {
    if (std::abs(e->pos().x() - press_.x()) > kClickSlop_px) {
        moved_ = true;
    }
    if (drag_ == Drag::Pan && moved_) {
        const double area_w = std::max(1.0, chart()->plotArea().width());
        const double dt = -(e->pos().x() - press_.x()) / area_w * (press_t1_ - press_t0_);
        time_->setView(press_t0_ + dt, press_t1_ + dt);
    } else if (drag_ == Drag::Band) {
        band_->setGeometry(QRect(QPoint(std::min(press_.x(), e->pos().x()), 0),
                                 QPoint(std::max(press_.x(), e->pos().x()), viewport()->height())));
    }
    e->accept();
}

void LogChartView::mouseReleaseEvent(QMouseEvent* e) {
    if (drag_ == Drag::Band) {
        band_->hide();
        if (moved_) {
            time_->setView(timeAt(press_.x()), timeAt(e->pos().x()));
        }
    } else if (drag_ == Drag::Pan && !moved_) {
        time_->setCursor(timeAt(e->pos().x()));
    }
    unsetCursor();
    drag_ = Drag::None;
    e->accept();
}

void LogChartView::keyPressEvent(QKeyEvent* e) {
    const double mid = 0.5 * (time_->viewStart() + time_->viewEnd());
    switch (e->key()) {
        case Qt::Key_Left:
            time_->pan(-kKeyPanFraction);
            break;
        case Qt::Key_Right:
            time_->pan(kKeyPanFraction);
            break;
        case Qt::Key_Plus:
        case Qt::Key_Equal:
        case Qt::Key_Up:
            time_->zoom(kWheelZoomPerNotch, mid);
            break;
        case Qt::Key_Minus:
        case Qt::Key_Down:
            time_->zoom(1.0 / kWheelZoomPerNotch, mid);
            break;
        case Qt::Key_Home:
            time_->showAll();
            break;
        default:
            QChartView::keyPressEvent(e);
            return;
    }
    e->accept();
}

}  // namespace ns::widgets
