// Space and Esc are the E-STOP wherever the focus is (app/ui/estop_keys.hpp): in every dock of
// the console, in the Go-to dialog's spin boxes, in the roster editor's table and cell editor,
// in the modal file dialog it opens, in the parameter browser's filter and the tuning dock's spin
// boxes, in the motion-capture settings' fields and buttons. Each key press puts one e-stop
// broadcast on the emulated air, and no widget acts on the key as well: no text gets a space, no
// dialog is accepted or closed, no default button fires.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QTableView>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <string>
#include <vector>

#include "app/ui/main_window.hpp"
#include "app/ui/mocap_settings_dialog.hpp"
#include "app/ui/roster_editor.hpp"
#include "app/ui/roster_table_model.hpp"
#include "console_fixture.hpp"

namespace {

using console::Console;
using console::waitFor;

// Presses `key` on `target` (given the focus first) and checks that exactly one e-stop was
// requested and that its broadcast reached the radio.
class EStopProbe {
public:
    explicit EStopProbe(Console& c) : c_(c) {
        QObject::connect(c.window.get(), &ns::ui::MainWindow::estopRequested,
                         [this] { ++requests_; });
    }

    void press(QWidget* target, Qt::Key key, const std::string& where) {
        ASSERT_NE(target, nullptr) << where;
        const std::string what = where + (key == Qt::Key_Space ? " / Space" : " / Esc");
        QApplication::setActiveWindow(target->window());
        target->setFocus(Qt::OtherFocusReason);
        EXPECT_EQ(QApplication::focusWidget(), target) << what << ": the focus did not move there";
        const int before = requests_;
        c_.session().armEstopProbe();
        QTest::keyClick(target, key);
        EXPECT_EQ(requests_ - before, 1) << what << ": e-stops requested";
        EXPECT_TRUE(waitFor([&] { return c_.session().estopSeen().has_value(); }, 1000))
            << what << ": no e-stop packet reached the radio";
        ++presses_;
    }
    void both(QWidget* target, const std::string& where) {
        press(target, Qt::Key_Space, where);
        press(target, Qt::Key_Escape, where);
    }
    int presses() const { return presses_; }

private:
    Console& c_;
    int requests_ = 0;
    int presses_ = 0;
};

template <typename W>
W* firstShown(QWidget* root) {
    for (W* w : root->findChildren<W*>()) {
        // A widget with a focus proxy (a combo box's line edit) is reached through its owner.
        if (w->isVisible() && w->isEnabled() && w->focusPolicy() != Qt::NoFocus &&
            w->focusProxy() == nullptr) {
            return w;
        }
    }
    return nullptr;
}

TEST(EStopEverywhere, SpaceAndEscStopTheSwarmFromEveryDockAndItsFields) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EStopProbe probe(c);
    const auto docks = c.window->findChildren<QDockWidget*>();
    ASSERT_GE(docks.size(), 4);  // gamepad, parameters, tuning, two calibrations, a plot
    // The event log (and the vehicle console it becomes) is one of them.
    EXPECT_TRUE(std::any_of(docks.begin(), docks.end(), [](const QDockWidget* d) {
        return d->objectName() == QStringLiteral("eventLog");
    }));
    for (QDockWidget* dock : docks) {
        dock->show();
        dock->raise();
        QTest::qWait(20);
        const std::string name = dock->objectName().toStdString();
        int fields = 0;
        if (auto* edit = firstShown<QLineEdit>(dock)) {
            const QString text = edit->text();
            probe.both(edit, name + " line edit");
            EXPECT_EQ(edit->text(), text) << name << ": the key was typed";
            ++fields;
        }
        if (auto* spin = firstShown<QAbstractSpinBox>(dock)) {
            const QString text = spin->text();
            probe.both(spin, name + " spin box");
            EXPECT_EQ(spin->text(), text) << name << ": the key was typed";
            ++fields;
        }
        if (auto* button = firstShown<QAbstractButton>(dock)) {
            probe.both(button, name + " button");
            ++fields;
        }
        if (auto* view = firstShown<QAbstractItemView>(dock)) {
            probe.both(view, name + " view");
            ++fields;
        }
        EXPECT_GT(fields, 0) << name << ": nothing to put the focus on";
    }
    std::printf("e-stop keys pressed in %lld docks: %d\n", static_cast<long long>(docks.size()),
                probe.presses());
}

TEST(EStopEverywhere, TheParameterFilterAndTheTuningSpinBoxesTakeNoSpace) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EStopProbe probe(c);
    auto* params = c.window->findChild<QDockWidget*>(QStringLiteral("ParametersDock"));
    ASSERT_NE(params, nullptr);
    params->show();
    params->raise();
    auto* filter = firstShown<QLineEdit>(params);
    ASSERT_NE(filter, nullptr);
    filter->setText(QStringLiteral("posCtl"));
    probe.both(filter, "parameter filter");
    EXPECT_EQ(filter->text(), QStringLiteral("posCtl"));

    auto* tuning = c.window->findChild<QDockWidget*>(QStringLiteral("TuningDock"));
    ASSERT_NE(tuning, nullptr);
    tuning->show();
    tuning->raise();
    QTest::qWait(20);
    const auto spins = tuning->findChildren<QDoubleSpinBox*>();
    ASSERT_FALSE(spins.isEmpty());
    for (QDoubleSpinBox* spin : spins) {
        if (spin->isVisible() && spin->isEnabled()) {
            const double value = spin->value();
            probe.both(spin, "tuning spin box " + spin->objectName().toStdString());
            EXPECT_EQ(spin->value(), value);
            break;
        }
    }
}

TEST(EStopEverywhere, TheGoToDialogStopsOnSpaceAndEscAndIsNeitherAcceptedNorClosed) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EStopProbe probe(c);
    c.window->selectNext();  // one vehicle: the go-to dialog needs one
    c.window->goToDialog();  // returns at once: the dialog is not modal
    auto* dlg = c.window->findChild<QDialog*>(QStringLiteral("goToDialog"));
    ASSERT_NE(dlg, nullptr) << "no go-to dialog";
    ASSERT_TRUE(waitFor([&] { return dlg->isVisible(); }, 1000));
    int accepted = 0;
    QObject::connect(dlg, &QDialog::accepted, [&] { ++accepted; });
    const auto spins = dlg->findChildren<QDoubleSpinBox*>();
    ASSERT_EQ(spins.size(), 4);  // x, y, z, yaw
    for (QDoubleSpinBox* spin : spins) {
        if (!spin->isEnabled()) {
            continue;  // the yaw box until "Turn to yaw" is ticked
        }
        const double value = spin->value();
        probe.both(spin, "go-to spin box");
        EXPECT_EQ(spin->value(), value);
    }
    for (QAbstractButton* b : dlg->findChildren<QAbstractButton*>()) {
        probe.both(b, "go-to button " + b->text().toStdString());
    }
    EXPECT_TRUE(dlg->isVisible()) << "Space or Esc closed the go-to dialog";
    EXPECT_EQ(accepted, 0) << "Space confirmed the go-to";

    // The tool bar's button is not blocked by the dialog either.
    const int before = probe.presses();
    c.session().armEstopProbe();
    QTest::mouseClick(c.window->estopButton(), Qt::LeftButton);
    EXPECT_TRUE(waitFor([&] { return c.session().estopSeen().has_value(); }, 1000))
        << "the E-STOP button did nothing with the go-to dialog open";
    EXPECT_EQ(probe.presses(), before);
    dlg->reject();
    EXPECT_EQ(accepted, 0);
}

TEST(EStopEverywhere, TheRosterEditorAndItsModalFileDialogStopOnSpaceAndEsc) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EStopProbe probe(c);
    auto* editor = c.window->findChild<ns::ui::RosterEditor*>(QStringLiteral("rosterEditor"));
    ASSERT_NE(editor, nullptr);
    editor->setRoster(c.window->station().engine().config().roster);
    editor->show();
    ASSERT_TRUE(waitFor([&] { return editor->isVisible(); }, 1000));
    probe.both(editor->table(), "roster table");
    for (QAbstractButton* b : editor->findChildren<QAbstractButton*>()) {
        if (b->isVisible()) {
            probe.both(b, "roster editor button " + b->text().toStdString());
        }
    }
    EXPECT_TRUE(editor->isVisible()) << "Space or Esc closed the roster editor";

    // A cell being edited: its line editor gets no space.
    const QModelIndex cell = editor->model()->index(0, ns::ui::RosterTableModel::NameColumn);
    editor->table()->setCurrentIndex(cell);
    editor->table()->edit(cell);
    QTest::qWait(20);
    auto* cell_edit = editor->table()->findChild<QLineEdit*>();
    ASSERT_NE(cell_edit, nullptr) << "no cell editor";
    const QString name = cell_edit->text();
    probe.both(cell_edit, "roster cell editor");
    EXPECT_EQ(cell_edit->text(), name);

    // The modal file dialog (Open…): its exec() runs until this timer has pressed the keys.
    bool seen_dialog = false;
    QTimer::singleShot(0, [&] {
        waitFor([] { return qobject_cast<QFileDialog*>(QApplication::activeModalWidget()); }, 5000);
        if (auto* fd = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
            seen_dialog = true;
            QTest::qWait(50);
            probe.both(firstShown<QLineEdit>(fd), "file dialog name field");
            EXPECT_TRUE(fd->isVisible()) << "Esc closed the file dialog";
            fd->reject();
        }
    });
    editor->openDialog();
    EXPECT_TRUE(seen_dialog) << "the file dialog did not open";
}

TEST(EStopEverywhere, TheMotionCaptureDialogStopsOnSpaceAndEscAndStaysOpen) {
    Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    EStopProbe probe(c);
    auto* dlg =
        c.window->findChild<ns::ui::MocapSettingsDialog*>(QStringLiteral("mocapSettingsDialog"));
    ASSERT_NE(dlg, nullptr);
    auto* open = c.window->findChild<QAction*>(QStringLiteral("mocapSettingsAction"));
    ASSERT_NE(open, nullptr) << "no Tools > Motion capture...";
    open->trigger();
    ASSERT_TRUE(waitFor([&] { return dlg->isVisible(); }, 1000));
    int closed = 0;
    QObject::connect(dlg, &QDialog::finished, [&] { ++closed; });
    auto* edit = firstShown<QLineEdit>(dlg);
    ASSERT_NE(edit, nullptr);
    const QString text = edit->text();
    probe.both(edit, "mocap settings line edit");
    EXPECT_EQ(edit->text(), text);
    auto* spin = firstShown<QAbstractSpinBox>(dlg);
    ASSERT_NE(spin, nullptr);
    const QString value = spin->text();
    probe.both(spin, "mocap settings spin box");
    EXPECT_EQ(spin->text(), value);
    for (QAbstractButton* b : dlg->findChildren<QAbstractButton*>()) {
        if (b->isVisible() && b->isEnabled()) {
            probe.both(b, "mocap settings button " + b->text().toStdString());
        }
    }
    EXPECT_TRUE(dlg->isVisible()) << "Space or Esc closed the motion-capture dialog";
    EXPECT_EQ(closed, 0);
    dlg->reject();
}

}  // namespace
