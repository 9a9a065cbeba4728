#pragma once
// The mapping editor: a table over any item model (one row per action, editable cells as the
// model allows) and the "press a button to bind" flow — Bind asks the owner to start a capture
// for the current row, the view shows the prompt until the owner reports the result; Cancel
// asks to stop (not Esc: that is the application's e-stop key). The view never reads a gamepad.
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QWidget>

namespace ns::widgets {

class MappingEditorView : public QWidget {
    Q_OBJECT
public:
    explicit MappingEditorView(QWidget* parent = nullptr);

    void setModel(QAbstractItemModel* model);
    int currentRow() const;
    void selectRow(int row);

    // The owner started a capture for `action`: show the prompt.
    void showCapturing(const QString& action);
    // It ended (bound or not): hide the prompt, show `message`.
    void showCaptureResult(bool bound, const QString& message);
    bool capturing() const { return capturing_; }
    void setConflictText(const QString& text);  // empty hides it
    void setMessage(const QString& text);

    QTableView* table() const { return table_; }
    QPushButton* bindButton() const { return bind_; }
    QString promptText() const { return prompt_->isVisible() ? prompt_->text() : QString(); }
    QString messageText() const { return message_->text(); }

Q_SIGNALS:
    void bindRequested(int row);
    void cancelCaptureRequested();
    void clearRequested(int row);
    void defaultsRequested();
    void saveRequested();
    void reloadRequested();

private:
    void onBindClicked();

    QTableView* table_ = nullptr;
    QLabel* prompt_ = nullptr;
    QLabel* conflicts_ = nullptr;
    QLabel* message_ = nullptr;
    QPushButton* bind_ = nullptr;
    QPushButton* clear_ = nullptr;
    bool capturing_ = false;
};

}  // namespace ns::widgets
