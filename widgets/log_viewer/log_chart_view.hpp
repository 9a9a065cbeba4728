#pragma once
// The mouse and keyboard of a log plot: they move the shared LogTimeModel, never the chart's
// own axes (the panels redraw from the model, so all of them follow).
#include <QChartView>
#include <QPoint>
#include <functional>

#include "widgets/log_viewer/log_time_model.hpp"

QT_BEGIN_NAMESPACE
class QRubberBand;
QT_END_NAMESPACE

namespace ns::widgets {

class LogChartView : public QChartView {
public:
    LogChartView(QChart* chart, LogTimeModel* time, QWidget* parent = nullptr);

    // The time under a viewport x coordinate (from the plot area and the model's window).
    double timeAt(double x_px) const;
    double xOf(double t_s) const;

protected:
    void wheelEvent(QWheelEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    enum class Drag : uint8_t { None, Pan, Band };
    LogTimeModel* time_;
    QRubberBand* band_ = nullptr;
    Drag drag_ = Drag::None;
    QPoint press_;
    double press_t0_ = 0.0;
    double press_t1_ = 0.0;
    bool moved_ = false;
};

}  // namespace ns::widgets
