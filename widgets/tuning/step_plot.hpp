#pragma once
// A small plot of one step test: the setpoint (dashed) and the position along the tested axis
// over time. Painted directly: two short polylines need no chart machinery.
#include <QWidget>

#include <utility>
#include <vector>

namespace ns::widgets {

class StepPlot : public QWidget {
    Q_OBJECT

public:
    explicit StepPlot(QWidget* parent = nullptr);
    void setData(std::vector<std::pair<double, double>> position,
                 std::vector<std::pair<double, double>> setpoint);
    void clear();
    bool empty() const { return position_.empty() && setpoint_.empty(); }
    QSize sizeHint() const override { return {360, 160}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<std::pair<double, double>> position_;
    std::vector<std::pair<double, double>> setpoint_;
};

}  // namespace ns::widgets
