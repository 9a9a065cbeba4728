#pragma once
// The roster editor: a crazyflies.yaml (app/station/roster) as a table — open, edit, check,
// save. A file that does not load leaves the editor as it was and says which line and field is
// wrong; nothing here can stop the application. The running Station keeps the roster it was
// started with (its engine is built from it), so the editor says that an edited roster takes
// effect when nanoswarm is next started with the file, instead of pretending otherwise.
#include <QDialog>
#include <QString>

#include <functional>

#include "app/station/roster.hpp"

class QLabel;
class QTableView;

namespace ns::ui {

class MainWindow;
class RosterTableModel;

class RosterEditor : public QDialog {
    Q_OBJECT
public:
    explicit RosterEditor(QWidget* parent = nullptr);

    void setRoster(const ns::station::Roster& roster, const QString& source = QString());
    ns::station::Roster roster() const;

    // False (the editor unchanged, errorText() naming line and field) if the file is bad.
    bool openFile(const QString& path);
    // Validates first; false (and why) if the roster is invalid or cannot be written.
    bool saveTo(const QString& path);
    // validateRoster(); false selects the cell at fault and shows why.
    bool validate();

    QString errorText() const;
    QString noticeText() const;
    QString currentPath() const { return path_; }
    RosterTableModel* model() const { return model_; }
    QTableView* table() const { return table_; }

public Q_SLOTS:
    void openDialog();
    void saveAsDialog();

private:
    void showError(const QString& text);
    void clearError();
    void updateTitle();

    RosterTableModel* model_ = nullptr;
    QTableView* table_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* notice_ = nullptr;
    QString path_;
};

// A RosterError as the operator reads it: the message, then "line N, field F" when known.
QString describeRosterError(const ns::station::RosterError& e);

// File → Open roster… / Edit roster… / Save roster as…, on one editor owned by the window.
// Edit starts from the roster the window's Station runs.
void installRosterEditor(MainWindow& window);

}  // namespace ns::ui
