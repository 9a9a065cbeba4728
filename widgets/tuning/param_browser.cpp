#include "widgets/tuning/param_browser.hpp"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QStyledItemDelegate>
#include <QTreeView>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace ns::widgets {

namespace {

// The value editor: a spin box that cannot leave the parameter's limits.
class ValueDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                          const QModelIndex& index) const override {
        const double lo = index.data(ParamTreeModel::MinRole).toDouble();
        const double hi = index.data(ParamTreeModel::MaxRole).toDouble();
        constexpr double kIntMax = std::numeric_limits<int>::max();
        if (index.data(ParamTreeModel::IntegerRole).toBool() && lo >= -kIntMax && hi <= kIntMax) {
            auto* s = new QSpinBox(parent);
            s->setRange(static_cast<int>(lo), static_cast<int>(hi));
            return s;
        }
        auto* s = new QDoubleSpinBox(parent);
        s->setDecimals(6);
        s->setRange(lo, hi);
        s->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
        return s;
    }
    void setEditorData(QWidget* editor, const QModelIndex& index) const override {
        const double v = index.data(Qt::EditRole).toDouble();
        if (auto* s = qobject_cast<QSpinBox*>(editor)) {
            s->setValue(static_cast<int>(std::lround(v)));
        } else if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) {
            d->setValue(v);
        }
    }
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override {
        if (auto* s = qobject_cast<QSpinBox*>(editor)) {
            s->interpretText();
            model->setData(index, static_cast<double>(s->value()));
        } else if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) {
            d->interpretText();
            model->setData(index, d->value());
        }
    }
};

}  // namespace

ParamBrowser::ParamBrowser(QWidget* parent)
    : QWidget(parent),
      model_(new ParamTreeModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      view_(new QTreeView(this)),
      filter_(new QLineEdit(this)),
      vehicle_(new QLabel(this)),
      status_(new QLabel(this)),
      read_all_(new QPushButton(tr("Read all"), this)) {
    proxy_->setSourceModel(model_);
    proxy_->setFilterRole(ParamTreeModel::FullNameRole);
    proxy_->setFilterKeyColumn(ParamTreeModel::NameColumn);
    proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    proxy_->setRecursiveFilteringEnabled(true);
    proxy_->setAutoAcceptChildRows(true);
    view_->setModel(proxy_);
    view_->setItemDelegateForColumn(ParamTreeModel::ValueColumn, new ValueDelegate(view_));
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    view_->setUniformRowHeights(true);
    view_->setAlternatingRowColors(true);
    view_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    filter_->setPlaceholderText(tr("Filter (e.g. posCtl or kp)"));
    filter_->setClearButtonEnabled(true);
    read_all_->setToolTip(tr("Read every parameter from the vehicle"));

    auto* top = new QHBoxLayout;
    top->addWidget(vehicle_);
    top->addWidget(filter_, 1);
    top->addWidget(read_all_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addWidget(view_, 1);
    layout->addWidget(status_);

    connect(filter_, &QLineEdit::textChanged, this, [this](const QString& t) {
        proxy_->setFilterFixedString(t);
        if (!t.isEmpty()) {
            view_->expandAll();
        }
    });
    connect(read_all_, &QPushButton::clicked, this, &ParamBrowser::readAllRequested);
    connect(model_, &ParamTreeModel::writeRequested, this, &ParamBrowser::writeRequested);
    connect(model_, &ParamTreeModel::editRejected, this,
            [this](const QString&, const QString& why) { setStatusText(why); });
    setVehicle({});
}

void ParamBrowser::setVehicle(const QString& name) {
    vehicle_->setText(name.isEmpty() ? tr("No vehicle") : name);
    read_all_->setEnabled(!name.isEmpty());
}

void ParamBrowser::setParams(const std::vector<TuningParam>& params) {
    model_->setParams(params);
    if (!filter_->text().isEmpty()) {
        view_->expandAll();
    }
}

void ParamBrowser::writeFailed(const QString& fullName, const QString& why) {
    model_->writeFailed(fullName);
    setStatusText(why);
}

void ParamBrowser::setStatusText(const QString& text) {
    status_->setText(text);
}

QString ParamBrowser::statusText() const {
    return status_->text();
}

void ParamBrowser::setFilterText(const QString& text) {
    filter_->setText(text);
}

int ParamBrowser::visibleParamCount() const {
    int n = 0;
    for (int g = 0; g < proxy_->rowCount(); ++g) {
        n += proxy_->rowCount(proxy_->index(g, 0));
    }
    return n;
}

}  // namespace ns::widgets
