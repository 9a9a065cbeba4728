#include "app/ui/log_config_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "app/ui/plot_variables.hpp"
#include "core/catalog/catalog.hpp"
#include "core/crtp/log.hpp"
#include "radio/log_client.hpp"

namespace ns::ui {
namespace {

enum Column { kColName, kColType, kColUnit, kColText, kColCount };
// Rates a log block can run at on the vehicle's 10 ms log tick; 100 Hz is the fastest the
// station allows beside the status and setpoints (app/station/station_calibration.cpp).
constexpr int kRates_hz[] = {10, 20, 25, 50, 100};
constexpr int kDefaultRate_hz = 50;

QString descriptionOf(const QString& variable) {
    const QByteArray name = variable.toLatin1();
    const auto* d = ns::catalog::findLogVarSpec(name.constData());
    return d != nullptr && d->description != nullptr ? QString::fromUtf8(d->description)
                                                     : QString();
}

}  // namespace

QString logTypeName(uint8_t type) {
    switch (static_cast<ns::crtp::LogType>(type)) {
        case ns::crtp::LogType::Uint8:
            return QStringLiteral("uint8");
        case ns::crtp::LogType::Uint16:
            return QStringLiteral("uint16");
        case ns::crtp::LogType::Uint32:
            return QStringLiteral("uint32");
        case ns::crtp::LogType::Int8:
            return QStringLiteral("int8");
        case ns::crtp::LogType::Int16:
            return QStringLiteral("int16");
        case ns::crtp::LogType::Int32:
            return QStringLiteral("int32");
        case ns::crtp::LogType::Float:
            return QStringLiteral("float");
        case ns::crtp::LogType::Fp16:
            return QStringLiteral("fp16");
    }
    return QStringLiteral("?");
}

int logBlocksFor(const QList<LogTocItem>& toc, const QStringList& variables) {
    std::vector<std::size_t> sizes;
    for (const QString& v : variables) {
        for (const auto& item : toc) {
            if (item.name == v) {
                sizes.push_back(ns::crtp::logTypeSize(item.type));
                break;
            }
        }
    }
    if (sizes.empty()) {
        return 0;
    }
    return static_cast<int>(ns::radio::planLogBlocks(sizes).size());
}

LogConfigDialog::LogConfigDialog(const QList<LogTocItem>& toc,
                                 const QList<QPair<int, QString>>& vehicles,
                                 const QList<int>& checked, QWidget* parent)
    : QDialog(parent), toc_(toc) {
    setWindowTitle(tr("Plot log variables"));
    search_ = new QLineEdit(this);
    search_->setPlaceholderText(tr("Search variables (name, unit or description)"));
    search_->setClearButtonEnabled(true);
    list_ = new QTreeWidget(this);
    buildList();
    vehicles_ = new QListWidget(this);
    for (const auto& [id, name] : vehicles) {
        auto* it = new QListWidgetItem(name, vehicles_);
        it->setData(Qt::UserRole, id);
        it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        it->setCheckState(checked.contains(id) ? Qt::Checked : Qt::Unchecked);
    }
    blocks_ = new QLabel(this);
    blocks_->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(search_);
    layout->addWidget(list_, 1);
    layout->addWidget(buildOptions());
    layout->addWidget(blocks_);
    layout->addWidget(buttons);
    connect(search_, &QLineEdit::textChanged, this, &LogConfigDialog::setFilter);
    connect(list_, &QTreeWidget::itemChanged, this, [this] { updateBlocks(); });
    connect(vehicles_, &QListWidget::itemChanged, this, [this] { updateBlocks(); });
    resize(720, 560);
    updateBlocks();
}

void LogConfigDialog::buildList() {
    list_->setColumnCount(kColCount);
    list_->setHeaderLabels({tr("Variable"), tr("Type"), tr("Unit"), tr("Description")});
    list_->setRootIsDecorated(false);
    list_->header()->setSectionResizeMode(kColName, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(kColType, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(kColUnit, QHeaderView::ResizeToContents);
    list_->header()->setStretchLastSection(true);
    for (const auto& item : toc_) {
        auto* it = new QTreeWidgetItem(list_, {item.name, logTypeName(item.type),
                                               firmwareUnit(item.name), descriptionOf(item.name)});
        it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
        it->setCheckState(kColName, Qt::Unchecked);
        it->setToolTip(kColText, it->text(kColText));
    }
}

QWidget* LogConfigDialog::buildOptions() {
    auto* box = new QWidget(this);
    auto* form = new QFormLayout(box);
    form->setContentsMargins(0, 0, 0, 0);
    rate_ = new QComboBox(box);
    for (int hz : kRates_hz) {
        rate_->addItem(tr("%1 Hz").arg(hz), hz);
    }
    rate_->setCurrentIndex(rate_->findData(kDefaultRate_hz));
    connect(rate_, &QComboBox::currentIndexChanged, this, [this] { updateBlocks(); });
    vehicles_->setMaximumHeight(90);
    form->addRow(tr("Rate"), rate_);
    form->addRow(tr("Vehicles"), vehicles_);
    return box;
}

void LogConfigDialog::setFilter(const QString& text) {
    if (search_->text() != text) {
        search_->setText(text);  // comes back here through textChanged
        return;
    }
    const QString needle = text.trimmed();
    for (int i = 0; i < list_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* it = list_->topLevelItem(i);
        bool match = needle.isEmpty();
        for (int c = 0; c < kColCount && !match; ++c) {
            match = it->text(c).contains(needle, Qt::CaseInsensitive);
        }
        it->setHidden(!match);
    }
}

int LogConfigDialog::visibleVariableCount() const {
    int n = 0;
    for (int i = 0; i < list_->topLevelItemCount(); ++i) {
        n += list_->topLevelItem(i)->isHidden() ? 0 : 1;
    }
    return n;
}

void LogConfigDialog::setChosen(const QStringList& variables) {
    for (int i = 0; i < list_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* it = list_->topLevelItem(i);
        it->setCheckState(kColName,
                          variables.contains(it->text(kColName)) ? Qt::Checked : Qt::Unchecked);
    }
}

LogConfigChoice LogConfigDialog::choice() const {
    LogConfigChoice c;
    for (int i = 0; i < list_->topLevelItemCount(); ++i) {
        const QTreeWidgetItem* it = list_->topLevelItem(i);
        if (it->checkState(kColName) == Qt::Checked) {
            c.variables << it->text(kColName);
        }
    }
    for (int i = 0; i < vehicles_->count(); ++i) {
        const QListWidgetItem* it = vehicles_->item(i);
        if (it->checkState() == Qt::Checked) {
            c.vehicles << it->data(Qt::UserRole).toInt();
        }
    }
    c.rate_hz = rate_->currentData().toDouble();
    return c;
}

QString LogConfigDialog::blocksText() const {
    return blocks_->text();
}

void LogConfigDialog::updateBlocks() {
    const LogConfigChoice c = choice();
    if (c.variables.isEmpty()) {
        blocks_->setText(tr("Tick the variables to plot."));
        return;
    }
    const int blocks = logBlocksFor(toc_, c.variables);
    if (blocks == 0) {
        blocks_->setText(tr("A variable is larger than a log block can carry."));
        return;
    }
    blocks_->setText(tr("Log blocks per vehicle: %1 (%2 variables at %3 Hz; vehicles: %4).")
                         .arg(blocks)
                         .arg(c.variables.size())
                         .arg(c.rate_hz)
                         .arg(c.vehicles.size()));
}

}  // namespace ns::ui
