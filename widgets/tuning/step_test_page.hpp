#pragma once
// The quick step test: axis, amplitude and hold time, Run (and Cancel while it runs), the
// scores of the step and of the step back in a table, and a small plot of the response.
#include <QWidget>

#include "widgets/tuning/tuning_types.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace ns::widgets {

class StepPlot;

class StepTestPage : public QWidget {
    Q_OBJECT

public:
    explicit StepTestPage(QWidget* parent = nullptr);

    void setVehicle(const QString& name);  // "" = none: Run is disabled
    void setRunning(bool running);
    void setResult(const StepTestView& result);
    void setStatusText(const QString& text);

    QString axis() const;  // "x", "y", "z"
    void setAxis(const QString& axis);
    double amplitude_m() const;
    void setAmplitude_m(double a);
    double hold_s() const;
    QTableWidget* results() { return table_; }
    StepPlot* plot() { return plot_; }
    QPushButton* runButton() { return run_; }
    QString statusText() const;

Q_SIGNALS:
    void runRequested(const QString& axis, double amplitude_m, double hold_s);
    void cancelRequested();

private:
    void updateButtons();

    QString vehicle_;
    bool running_ = false;
    QComboBox* axis_;
    QDoubleSpinBox* amplitude_;
    QDoubleSpinBox* hold_;
    QPushButton* run_;
    QPushButton* cancel_;
    QTableWidget* table_;
    StepPlot* plot_;
    QLabel* status_;
};

}  // namespace ns::widgets
