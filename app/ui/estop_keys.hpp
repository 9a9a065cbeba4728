#pragma once
// Space and Esc are the E-STOP in every window of the console: the main window, its docks, the
// log viewers it opens and every dialog, modal ones included (the Go-to dialog, the roster
// editor and its file dialogs, message boxes). A QShortcut cannot do that: Qt does not fire an
// application shortcut while a modal dialog is open, and a focused text field, spin box or
// button takes Space (and a dialog Esc) for itself before any shortcut sees it. So this filter
// sits on the application object, in front of every widget, and claims both keys: their
// ShortcutOverride (so no widget or shortcut takes them), their key press (which fires the stop
// once; auto-repeat is swallowed) and their release (a button clicks on Space's release).
//
// The price, on purpose: Space cannot be typed into any text field of the console (roster names,
// the parameter filter, file names) and Esc no longer closes dialogs or menus; Cancel and the
// window's close button do. Bitcraze's cfclient and QGroundControl give the emergency stop a
// key of the same kind.
#include <QObject>

#include <functional>

class QEvent;
class QKeyEvent;

namespace ns::ui {

class EStopKeyFilter : public QObject {
    Q_OBJECT
public:
    // Installs itself on the application; `estop` runs on the GUI thread at each key press.
    explicit EStopKeyFilter(std::function<void()> estop, QObject* parent = nullptr);
    ~EStopKeyFilter() override;

    // Space or Esc, with any modifiers: in an emergency a held Shift must not matter.
    static bool isEStopKey(const QKeyEvent& e);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    std::function<void()> estop_;
};

}  // namespace ns::ui
