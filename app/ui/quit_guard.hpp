#pragma once
// Quitting the console (File → Quit, Ctrl+Q, the window's close button) while vehicles are in
// the air asks first: "N vehicles are airborne" with Land all, E-STOP and Cancel. Land all lands
// everyone and closes the window once they are down (or after kLandTimeout_ms: a vehicle that
// never reports its touch-down must not keep the console open for ever, and its own link-loss
// watchdog lands it once the station is gone); E-STOP stops everyone and closes at once; Cancel
// keeps the console running. With nothing airborne the window closes at once.
//
// The question is window-modal and non-blocking (QMessageBox::open), so the close event returns
// and a test can answer it. Runs without an operator (--screenshot, app/ui/screenshot_run.cpp)
// switch the guard off.
#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QTimer>

namespace ns::ui {

class MainWindow;

class QuitGuard : public QObject {
    Q_OBJECT
public:
    static constexpr int kLandTimeout_ms = 30000;

    explicit QuitGuard(MainWindow& window);

    // From the window's closeEvent: true, the window may close now; false, the question is
    // open (or a landing is under way) and the guard closes the window itself when done.
    bool mayClose();
    void setEnabled(bool on) { enabled_ = on; }
    // The open question, for tests; null when none is shown.
    QMessageBox* question() const { return question_; }
    bool landingBeforeQuit() const { return landing_ != nullptr; }

private:
    int airborne() const;
    void ask(int airborne);
    void landThenClose();
    void closeNow();

    MainWindow& window_;
    bool enabled_ = true;
    bool cleared_ = false;
    QPointer<QMessageBox> question_;
    QPointer<QTimer> landing_;
};

}  // namespace ns::ui
