// File menu entries for the roster editor (roster_editor.hpp).
#include <QAction>
#include <QMenu>

#include "app/ui/main_window.hpp"
#include "app/ui/roster_editor.hpp"
#include "app/ui/roster_table_model.hpp"

namespace ns::ui {

void installRosterEditor(MainWindow& window) {
    auto* editor = new RosterEditor(&window);
    editor->setObjectName(QStringLiteral("rosterEditor"));
    QMenu* file = window.fileMenu();
    QAction* first = file->actions().isEmpty() ? nullptr : file->actions().constFirst();
    auto* open =
        new QAction(QCoreApplication::translate("ns::ui::RosterEditor", "Open roster…"), &window);
    auto* edit =
        new QAction(QCoreApplication::translate("ns::ui::RosterEditor", "Edit roster…"), &window);
    auto* save = new QAction(QCoreApplication::translate("ns::ui::RosterEditor", "Save roster as…"),
                             &window);
    open->setObjectName(QStringLiteral("openRosterAction"));
    edit->setObjectName(QStringLiteral("editRosterAction"));
    save->setObjectName(QStringLiteral("saveRosterAction"));
    file->insertActions(first, {open, edit, save});
    if (first != nullptr) {
        file->insertSeparator(first);
    }
    // The roster the session was started with: its file when there is one (also while the
    // simulator stands in for an unreachable swarm; the station then runs stand-ins with other
    // addresses, which must never be saved over the lab's file), else the built-in swarm's.
    const auto running = [&window, editor] {
        if (editor->model()->rowCount() != 0 || !editor->currentPath().isEmpty()) {
            return;
        }
        const std::filesystem::path& file = window.session().rosterFile();
        if (file.empty() || !editor->openFile(QString::fromStdString(file.string()))) {
            editor->setRoster(window.station().engine().config().roster);
        }
    };
    QObject::connect(open, &QAction::triggered, editor, [editor] {
        editor->show();
        editor->raise();
        editor->openDialog();
    });
    QObject::connect(edit, &QAction::triggered, editor, [editor, running] {
        running();
        editor->show();
        editor->raise();
    });
    QObject::connect(save, &QAction::triggered, editor, [editor, running] {
        running();
        editor->show();
        editor->saveAsDialog();
    });
}

}  // namespace ns::ui
