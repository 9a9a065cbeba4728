#pragma once
// The calibration wizard's pages: instructions → progress (phase, bar, live residual) → result
// (per vehicle: q_bm size, change, residual and confidence in degrees; the frame's tilt,
// observability and confidence) with Accept / Cancel → finished. It shows what it is given and
// asks for actions through signals; the app runs the procedure.
#include <QWidget>

#include "widgets/calibration/calibration_view_data.hpp"

class QHBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTableWidget;

namespace ns::widgets {

class CalibrationWizard : public QWidget {
    Q_OBJECT

public:
    enum class Page { Instructions, Progress, Result, Finished };

    explicit CalibrationWizard(CalibrationKind kind, QWidget* parent = nullptr);

    void setVehicles(const QStringList& names);  // empty: none selected (Start is disabled)
    void showProgress(const CalibrationProgressData& progress);
    void showResult(const CalibrationResultData& result);
    void showFailed(const QString& why);
    void showFinished(bool ok, const QString& message);
    void restart();  // back to the instructions

    CalibrationKind kind() const { return kind_; }
    Page page() const;
    QPushButton* startButton() const { return start_; }
    QPushButton* acceptButton() const { return accept_; }
    QPushButton* cancelButton() const { return cancel_; }
    QPushButton* closeButton() const { return close_; }
    QTableWidget* resultTable() const { return table_; }
    QString phaseText() const;
    QString residualText() const;
    QString finishedText() const;

    static QString phaseName(CalibrationPhase phase);

Q_SIGNALS:
    void startRequested();
    void acceptRequested();
    void cancelRequested();
    void closeRequested();

private:
    // The constructor's steps: each page builds its widgets as children of stack_.
    QWidget* buildInstructionsPage();
    QWidget* buildProgressPage();
    QWidget* buildResultPage();
    QWidget* buildFinishedPage();
    QHBoxLayout* buildCancelRow();
    void connectButtons();
    void setPage(Page p);

    CalibrationKind kind_;
    QStackedWidget* stack_;
    QLabel* instructions_;
    QLabel* vehicles_;
    QPushButton* start_;
    QLabel* phase_;
    QProgressBar* bar_;
    QLabel* residual_;
    QLabel* counts_;
    QTableWidget* table_;
    QLabel* frame_;
    QPushButton* accept_;
    QLabel* finished_;
    QPushButton* close_;
    QPushButton* cancel_;
};

}  // namespace ns::widgets
