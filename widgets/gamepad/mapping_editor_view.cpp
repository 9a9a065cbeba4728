#include "widgets/gamepad/mapping_editor_view.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

namespace ns::widgets {

MappingEditorView::MappingEditorView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    table_ = new QTableView(this);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::SelectedClicked);
    prompt_ = new QLabel(this);
    prompt_->setWordWrap(true);
    prompt_->setStyleSheet(QStringLiteral("QLabel { background: #fff3c4; padding: 6px; }"));
    prompt_->hide();
    conflicts_ = new QLabel(this);
    conflicts_->setWordWrap(true);
    conflicts_->setStyleSheet(QStringLiteral("QLabel { color: #a05a00; }"));
    conflicts_->hide();
    message_ = new QLabel(this);
    message_->setWordWrap(true);

    bind_ = new QPushButton(tr("Bind…"), this);
    bind_->setToolTip(tr("Then press a button or move an axis on the gamepad"));
    clear_ = new QPushButton(tr("Clear"), this);
    auto* defaults = new QPushButton(tr("Defaults"), this);
    auto* reload = new QPushButton(tr("Reload"), this);
    auto* save = new QPushButton(tr("Save"), this);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(bind_);
    buttons->addWidget(clear_);
    buttons->addStretch(1);
    buttons->addWidget(defaults);
    buttons->addWidget(reload);
    buttons->addWidget(save);

    layout->addWidget(table_, 1);
    layout->addWidget(prompt_);
    layout->addLayout(buttons);
    layout->addWidget(conflicts_);
    layout->addWidget(message_);

    connect(bind_, &QPushButton::clicked, this, &MappingEditorView::onBindClicked);
    connect(clear_, &QPushButton::clicked, this, [this] {
        if (currentRow() >= 0) {
            Q_EMIT clearRequested(currentRow());
        }
    });
    connect(defaults, &QPushButton::clicked, this, &MappingEditorView::defaultsRequested);
    connect(reload, &QPushButton::clicked, this, &MappingEditorView::reloadRequested);
    connect(save, &QPushButton::clicked, this, &MappingEditorView::saveRequested);
}

void MappingEditorView::setModel(QAbstractItemModel* model) {
    table_->setModel(model);
    table_->resizeColumnsToContents();
}

int MappingEditorView::currentRow() const {
    const QModelIndex i = table_->currentIndex();
    return i.isValid() ? i.row() : -1;
}

void MappingEditorView::selectRow(int row) {
    table_->selectRow(row);
}

void MappingEditorView::onBindClicked() {
    if (capturing_) {
        Q_EMIT cancelCaptureRequested();
        return;
    }
    const int row = currentRow();
    if (row < 0) {
        setMessage(tr("Select an action first, then Bind."));
        return;
    }
    Q_EMIT bindRequested(row);
}

void MappingEditorView::showCapturing(const QString& action) {
    capturing_ = true;
    prompt_->setText(tr("Press a button or move an axis on the gamepad for “%1”… (Cancel stops; "
                        "the e-stop button stays the e-stop)")
                         .arg(action));
    prompt_->show();
    bind_->setText(tr("Cancel"));
    clear_->setEnabled(false);
}

void MappingEditorView::showCaptureResult(bool, const QString& message) {
    capturing_ = false;
    prompt_->hide();
    bind_->setText(tr("Bind…"));
    clear_->setEnabled(true);
    setMessage(message);
}

void MappingEditorView::setConflictText(const QString& text) {
    conflicts_->setText(text);
    conflicts_->setVisible(!text.isEmpty());
}

void MappingEditorView::setMessage(const QString& text) {
    message_->setText(text);
}

}  // namespace ns::widgets
