#include "widgets/log_viewer/channel_tree.hpp"

#include <QHeaderView>
#include <QLineEdit>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <map>

namespace ns::widgets {
namespace {
constexpr int kChannelRole = Qt::UserRole + 1;
constexpr int kMinTreeWidth_px = 220;  // "stateEstimate.vx", its unit and kind side by side
}

ChannelTree::ChannelTree(QWidget* parent) : QWidget(parent) {
    filter_ = new QLineEdit(this);
    filter_->setPlaceholderText(tr("Filter channels"));
    filter_->setClearButtonEnabled(true);
    tree_ = new QTreeWidget(this);
    tree_->setColumnCount(3);
    tree_->setHeaderLabels({tr("Channel"), tr("Unit"), tr("Kind")});
    // The channel's name gets the room: unit and kind are short and sized to their text (with
    // the default 100 px each the name column opened 30 px wide in a 260 px tree).
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    tree_->header()->setStretchLastSection(false);
    tree_->header()->setMinimumSectionSize(24);
    setMinimumWidth(kMinTreeWidth_px);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(filter_);
    layout->addWidget(tree_);
    connect(filter_, &QLineEdit::textChanged, this, &ChannelTree::setFilter);
    connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int column) {
        if (quiet_ || column != 0 || !it->data(0, kChannelRole).isValid()) {
            return;
        }
        Q_EMIT channelToggled(it->data(0, kChannelRole).toInt(), it->checkState(0) == Qt::Checked);
    });
}

void ChannelTree::setChannels(const QList<LogVehicleDesc>& vehicles,
                              const QList<LogChannelDesc>& channels) {
    quiet_ = true;
    tree_->clear();
    std::map<int, QTreeWidgetItem*> by_vehicle;
    for (const auto& v : vehicles) {
        auto* top = new QTreeWidgetItem(tree_, {v.name});
        top->setFlags(Qt::ItemIsEnabled);
        by_vehicle[v.id] = top;
    }
    for (const auto& c : channels) {
        QTreeWidgetItem*& top = by_vehicle[c.vehicle];
        if (top == nullptr) {
            top = new QTreeWidgetItem(
                tree_,
                {c.vehicle_name.isEmpty() ? tr("vehicle %1").arg(c.vehicle) : c.vehicle_name});
            top->setFlags(Qt::ItemIsEnabled);
        }
        auto* it = new QTreeWidgetItem(top, {c.name, c.unit, c.kind});
        it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        it->setCheckState(0, Qt::Unchecked);
        it->setData(0, kChannelRole, c.id);
    }
    tree_->sortItems(0, Qt::AscendingOrder);
    if (tree_->topLevelItemCount() <= 4) {
        tree_->expandAll();
    }
    quiet_ = false;
    setFilter(filter_->text());
}

void ChannelTree::setFilter(const QString& text) {
    if (filter_->text() != text) {
        filter_->setText(text);  // comes back here through textChanged
        return;
    }
    const QString needle = text.trimmed();
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* top = tree_->topLevelItem(i);
        const bool vehicle_match =
            !needle.isEmpty() && top->text(0).contains(needle, Qt::CaseInsensitive);
        int shown = 0;
        for (int k = 0; k < top->childCount(); ++k) {
            QTreeWidgetItem* c = top->child(k);
            const bool show = needle.isEmpty() || vehicle_match ||
                              c->text(0).contains(needle, Qt::CaseInsensitive);
            c->setHidden(!show);
            shown += show ? 1 : 0;
        }
        top->setHidden(shown == 0 && top->childCount() > 0);
        if (!needle.isEmpty() && shown > 0) {
            top->setExpanded(true);
        }
    }
}

QTreeWidgetItem* ChannelTree::item(int channel) const {
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* top = tree_->topLevelItem(i);
        for (int k = 0; k < top->childCount(); ++k) {
            if (top->child(k)->data(0, kChannelRole).toInt() == channel) {
                return top->child(k);
            }
        }
    }
    return nullptr;
}

void ChannelTree::setChecked(int channel, bool checked) {
    if (QTreeWidgetItem* it = item(channel)) {
        quiet_ = true;
        it->setCheckState(0, checked ? Qt::Checked : Qt::Unchecked);
        quiet_ = false;
    }
}

bool ChannelTree::isChecked(int channel) const {
    const QTreeWidgetItem* it = item(channel);
    return it != nullptr && it->checkState(0) == Qt::Checked;
}

int ChannelTree::visibleChannelCount() const {
    int n = 0;
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
        const QTreeWidgetItem* top = tree_->topLevelItem(i);
        for (int k = 0; k < top->childCount(); ++k) {
            n += (!top->isHidden() && !top->child(k)->isHidden()) ? 1 : 0;
        }
    }
    return n;
}

}  // namespace ns::widgets
