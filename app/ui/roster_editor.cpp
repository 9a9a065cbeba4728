#include "app/ui/roster_editor.hpp"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "app/ui/roster_table_model.hpp"

namespace ns::ui {

QString describeRosterError(const ns::station::RosterError& e) {
    QString text = QString::fromStdString(e.what());
    if (e.line() > 0 && !e.field().empty()) {
        text += QLatin1Char('\n') +
                QCoreApplication::translate("ns::ui::RosterEditor", "Line %1, field %2.")
                    .arg(e.line())
                    .arg(QString::fromStdString(e.field()));
    } else if (e.line() > 0) {
        text += QLatin1Char('\n') +
                QCoreApplication::translate("ns::ui::RosterEditor", "Line %1.").arg(e.line());
    } else if (!e.field().empty()) {
        text += QLatin1Char('\n') + QCoreApplication::translate("ns::ui::RosterEditor", "Field %1.")
                                        .arg(QString::fromStdString(e.field()));
    }
    return text;
}

RosterEditor::RosterEditor(QWidget* parent) : QDialog(parent) {
    setModal(false);
    resize(960, 420);
    model_ = new RosterTableModel(this);
    table_ = new QTableView(this);
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectItems);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();

    error_ = new QLabel(this);
    error_->setWordWrap(true);
    error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    error_->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; font-weight: bold; }"));
    error_->hide();
    notice_ = new QLabel(
        tr("The running station keeps the roster it was started with. An edited roster takes "
           "effect on the next start: save it and run nanoswarm --roster FILE."),
        this);
    notice_->setWordWrap(true);

    auto* add = new QPushButton(tr("Add vehicle"), this);
    auto* dup = new QPushButton(tr("Duplicate"), this);
    auto* remove = new QPushButton(tr("Remove"), this);
    auto* check = new QPushButton(tr("Check"), this);
    auto* open = new QPushButton(tr("Open…"), this);
    auto* save = new QPushButton(tr("Save as…"), this);
    auto* close = new QPushButton(tr("Close"), this);
    auto* row = new QHBoxLayout;
    row->addWidget(add);
    row->addWidget(dup);
    row->addWidget(remove);
    row->addWidget(check);
    row->addStretch(1);
    row->addWidget(open);
    row->addWidget(save);
    row->addWidget(close);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addWidget(error_);
    layout->addWidget(notice_);
    layout->addLayout(row);

    connect(add, &QPushButton::clicked, this, [this] { table_->selectRow(model_->addVehicle()); });
    connect(dup, &QPushButton::clicked, this, [this] {
        const QModelIndex i = table_->currentIndex();
        if (i.isValid()) {
            table_->selectRow(model_->duplicateVehicle(i.row()));
        }
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        const QModelIndex i = table_->currentIndex();
        if (i.isValid()) {
            model_->removeVehicle(i.row());
        }
    });
    connect(check, &QPushButton::clicked, this, [this] {
        if (validate()) {
            showError(QString());
            error_->setStyleSheet(QStringLiteral("QLabel { color: #2e7d32; }"));
            error_->setText(tr("The roster is valid."));
            error_->show();
        }
    });
    connect(open, &QPushButton::clicked, this, &RosterEditor::openDialog);
    connect(save, &QPushButton::clicked, this, &RosterEditor::saveAsDialog);
    connect(close, &QPushButton::clicked, this, &QDialog::hide);
    connect(model_, &RosterTableModel::editRejected, this, [this](int r, int, const QString& why) {
        const QString name = model_->index(r, RosterTableModel::NameColumn).data().toString();
        showError(tr("%1: not changed — %2").arg(name, why));
    });
    connect(model_, &RosterTableModel::rosterEdited, this, [this] {
        clearError();
        updateTitle();
    });
    updateTitle();
}

void RosterEditor::setRoster(const ns::station::Roster& roster, const QString& source) {
    model_->setRoster(roster);
    path_ = source;
    table_->resizeColumnsToContents();
    clearError();
    updateTitle();
}

ns::station::Roster RosterEditor::roster() const {
    return model_->roster();
}

bool RosterEditor::openFile(const QString& path) {
    try {
        const ns::station::Roster r = ns::station::loadRoster(path.toStdString());
        setRoster(r, path);
        return true;
    } catch (const ns::station::RosterError& e) {
        showError(tr("Not loaded: %1").arg(describeRosterError(e)));
    } catch (const std::exception& e) {
        // yaml-cpp or the file system beyond what the loader turns into RosterError.
        showError(tr("Not loaded: %1: %2").arg(path, QString::fromUtf8(e.what())));
    }
    return false;
}

bool RosterEditor::saveTo(const QString& path) {
    if (!validate()) {
        return false;
    }
    try {
        const std::string text = ns::station::saveRoster(model_->roster(), path.toStdString());
        // Edit on from what is in the file now (its robot types resolved again, the next save
        // building on this document).
        model_->setRoster(ns::station::parseRoster(text, path.toStdString()));
    } catch (const ns::station::RosterError& e) {
        showError(tr("Not saved: %1").arg(describeRosterError(e)));
        return false;
    }
    path_ = path;
    model_->setModified(false);
    clearError();
    updateTitle();
    return true;
}

bool RosterEditor::validate() {
    const auto problem = model_->validate();
    if (!problem) {
        return true;
    }
    showError(problem->message);
    if (problem->cell) {
        table_->setCurrentIndex(model_->index(problem->cell->row, problem->cell->column));
    }
    return false;
}

void RosterEditor::openDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open roster"), QFileInfo(path_).absolutePath(), tr("Roster (*.yaml *.yml)"));
    if (!path.isEmpty()) {
        openFile(path);
    }
}

void RosterEditor::saveAsDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save roster as"), path_.isEmpty() ? QStringLiteral("crazyflies.yaml") : path_,
        tr("Roster (*.yaml *.yml)"));
    if (!path.isEmpty()) {
        saveTo(path);
    }
}

void RosterEditor::showError(const QString& text) {
    error_->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; font-weight: bold; }"));
    error_->setText(text);
    error_->setVisible(!text.isEmpty());
}

void RosterEditor::clearError() {
    showError(QString());
}

QString RosterEditor::errorText() const {
    return error_->isHidden() ? QString() : error_->text();
}

QString RosterEditor::noticeText() const {
    return notice_->text();
}

void RosterEditor::updateTitle() {
    const QString file = path_.isEmpty() ? tr("untitled roster") : QFileInfo(path_).fileName();
    setWindowTitle(
        tr("Roster — %1%2").arg(file, model_->modified() ? QStringLiteral(" *") : QString()));
}

}  // namespace ns::ui
