#include "widgets/tuning/param_tree_model.hpp"

#include <QFont>
#include <QGuiApplication>
#include <QPalette>

#include <cmath>

namespace ns::widgets {

ParamTreeModel::ParamTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void ParamTreeModel::setParams(const std::vector<TuningParam>& params) {
    beginResetModel();
    rows_.clear();
    groups_.clear();
    group_of_.clear();
    by_name_.clear();
    std::map<QString, int> groupIndex;
    for (const TuningParam& p : params) {
        auto [it, fresh] = groupIndex.emplace(p.group, static_cast<int>(groups_.size()));
        if (fresh) {
            groups_.push_back({p.group, {}});
        }
        const int r = static_cast<int>(rows_.size());
        rows_.push_back({p, false});
        group_of_.push_back(it->second);
        groups_[static_cast<std::size_t>(it->second)].rows.push_back(r);
        by_name_[p.fullName()] = r;
    }
    endResetModel();
}

const TuningParam* ParamTreeModel::param(const QString& fullName) const {
    const auto it = by_name_.find(fullName);
    return it == by_name_.end() ? nullptr : &rows_[static_cast<std::size_t>(it->second)].p;
}

QModelIndex ParamTreeModel::indexOf(const QString& fullName, int column) const {
    const auto it = by_name_.find(fullName);
    if (it == by_name_.end()) {
        return {};
    }
    const int r = it->second;
    const Group& g = groups_[static_cast<std::size_t>(group_of_[static_cast<std::size_t>(r)])];
    int within = 0;
    for (std::size_t k = 0; k < g.rows.size(); ++k) {
        if (g.rows[k] == r) {
            within = static_cast<int>(k);
        }
    }
    return createIndex(within, column, static_cast<quintptr>(r + 1));
}

bool ParamTreeModel::updateValue(const QString& fullName, double value) {
    const auto it = by_name_.find(fullName);
    if (it == by_name_.end()) {
        return false;
    }
    Row& row = rows_[static_cast<std::size_t>(it->second)];
    row.p.value = value;
    row.pending = false;
    Q_EMIT dataChanged(indexOf(fullName, 0), indexOf(fullName, ColumnCount - 1));
    return true;
}

void ParamTreeModel::writeFailed(const QString& fullName) {
    const auto it = by_name_.find(fullName);
    if (it == by_name_.end()) {
        return;
    }
    rows_[static_cast<std::size_t>(it->second)].pending = false;
    Q_EMIT dataChanged(indexOf(fullName, 0), indexOf(fullName, ColumnCount - 1));
}

const ParamTreeModel::Row* ParamTreeModel::rowAt(const QModelIndex& index) const {
    if (!index.isValid() || index.internalId() == 0) {
        return nullptr;
    }
    return &rows_[static_cast<std::size_t>(index.internalId() - 1)];
}

QModelIndex ParamTreeModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column >= ColumnCount) {
        return {};
    }
    if (!parent.isValid()) {
        return row < static_cast<int>(groups_.size()) ? createIndex(row, column, quintptr(0))
                                                      : QModelIndex();
    }
    if (parent.internalId() != 0) {
        return {};
    }
    const Group& g = groups_[static_cast<std::size_t>(parent.row())];
    if (row >= static_cast<int>(g.rows.size())) {
        return {};
    }
    return createIndex(row, column,
                       static_cast<quintptr>(g.rows[static_cast<std::size_t>(row)] + 1));
}

QModelIndex ParamTreeModel::parent(const QModelIndex& child) const {
    if (!child.isValid() || child.internalId() == 0) {
        return {};
    }
    const int g = group_of_[static_cast<std::size_t>(child.internalId() - 1)];
    return createIndex(g, 0, quintptr(0));
}

int ParamTreeModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid()) {
        return static_cast<int>(groups_.size());
    }
    if (parent.internalId() != 0 || parent.column() != 0) {
        return 0;
    }
    return static_cast<int>(groups_[static_cast<std::size_t>(parent.row())].rows.size());
}

int ParamTreeModel::columnCount(const QModelIndex&) const {
    return ColumnCount;
}

QString ParamTreeModel::format(const TuningParam& p, std::optional<double> v) {
    if (!v) {
        return QStringLiteral("—");
    }
    return p.integer ? QString::number(static_cast<qlonglong>(std::llround(*v)))
                     : QString::number(*v, 'g', 7);
}

QString ParamTreeModel::toolTip(const TuningParam& p) {
    QString tip = tr("%1 (%2%3), limits %4 … %5%6")
                      .arg(p.fullName(), p.type, p.read_only ? tr(", read-only") : QString(),
                           QString::number(p.min, 'g', 6), QString::number(p.max, 'g', 6),
                           p.unit.isEmpty() ? QString() : QStringLiteral(" ") + p.unit);
    if (p.roster_value) {
        tip += QLatin1Char('\n') + tr("Set at connect by the roster's firmware_params (%1): %2")
                                       .arg(p.roster_origin, format(p, p.roster_value));
    }
    return tip;
}

QVariant ParamTreeModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) {
        return {};
    }
    const Row* row = rowAt(index);
    if (row == nullptr) {
        const Group& g = groups_[static_cast<std::size_t>(index.row())];
        if ((role == Qt::DisplayRole && index.column() == NameColumn) || role == FullNameRole) {
            return g.name;
        }
        return {};
    }
    const TuningParam& p = row->p;
    switch (role) {
        case Qt::DisplayRole:
            switch (index.column()) {
                case NameColumn:
                    return p.name;
                case ValueColumn:
                    return format(p, p.value);
                case DefaultColumn:
                    return format(p, p.default_value);
                case RosterColumn:
                    return p.roster_value ? QStringLiteral("%1 (%2)").arg(format(p, p.roster_value),
                                                                          p.roster_origin)
                                          : QString();
                case UnitColumn:
                    return p.unit;
                case TypeColumn:
                    return p.type;
                case AccessColumn:
                    return p.read_only ? tr("read-only") : tr("read/write");
            }
            return {};
        case Qt::EditRole:
            if (index.column() == ValueColumn) {
                return p.value ? QVariant(*p.value) : QVariant(p.default_value.value_or(p.min));
            }
            return data(index, Qt::DisplayRole);
        case Qt::ToolTipRole:
            return toolTip(p);
        case Qt::FontRole:
            if (row->pending && index.column() == ValueColumn) {
                QFont f;
                f.setItalic(true);
                return f;
            }
            if (index.column() == ValueColumn && p.value && p.default_value &&
                std::fabs(*p.value - *p.default_value) >
                    1e-6 * std::max(1.0, std::fabs(*p.default_value))) {
                QFont f;
                f.setBold(true);  // differs from the firmware default
                return f;
            }
            return {};
        case Qt::ForegroundRole:
            if (p.read_only) {
                return QGuiApplication::palette().brush(QPalette::Disabled, QPalette::Text);
            }
            return {};
        case FullNameRole:
            return p.fullName();
        case MinRole:
            return p.min;
        case MaxRole:
            return p.max;
        case IntegerRole:
            return p.integer;
        case PendingRole:
            return row->pending;
    }
    return {};
}

bool ParamTreeModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    Row* row = const_cast<Row*>(rowAt(index));
    if (row == nullptr || role != Qt::EditRole || index.column() != ValueColumn) {
        return false;
    }
    const TuningParam& p = row->p;
    bool ok = false;
    const double v = value.toDouble(&ok);
    QString why;
    if (p.read_only) {
        why = tr("%1 is read-only").arg(p.fullName());
    } else if (!ok || !std::isfinite(v)) {
        why = tr("%1: not a number").arg(p.fullName());
    } else if (p.integer && v != std::floor(v)) {
        why = tr("%1 takes whole numbers only").arg(p.fullName());
    } else if (v < p.min || v > p.max) {
        why = tr("%1: %2 is outside %3 … %4")
                  .arg(p.fullName(), QString::number(v, 'g', 7), QString::number(p.min, 'g', 6),
                       QString::number(p.max, 'g', 6));
    }
    if (!why.isEmpty()) {
        Q_EMIT editRejected(p.fullName(), why);
        return false;
    }
    if (p.value && *p.value == v) {
        return true;  // nothing to write
    }
    row->pending = true;
    Q_EMIT dataChanged(index, index);
    Q_EMIT writeRequested(p.fullName(), v);
    return true;
}

Qt::ItemFlags ParamTreeModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    const Row* row = rowAt(index);
    if (row != nullptr && index.column() == ValueColumn && !row->p.read_only) {
        f |= Qt::ItemIsEditable;
    }
    return f;
}

QVariant ParamTreeModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case NameColumn:
            return tr("Parameter");
        case ValueColumn:
            return tr("Value");
        case DefaultColumn:
            return tr("Default");
        case RosterColumn:
            return tr("Roster");
        case UnitColumn:
            return tr("Unit");
        case TypeColumn:
            return tr("Type");
        case AccessColumn:
            return tr("Access");
    }
    return {};
}

}  // namespace ns::widgets
