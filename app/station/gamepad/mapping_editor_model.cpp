#include "app/station/gamepad/mapping_editor_model.hpp"

#include <QCoreApplication>

namespace ns::station {

namespace {

QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString inputText(const Binding& b) {
    if (!b.source.bound()) {
        return QStringLiteral("—");
    }
    QString t = qs(b.source.name());
    if (b.invert) {
        t += QCoreApplication::translate("ns::station::MappingEditorModel", " (inverted)");
    }
    return t;
}

}  // namespace

QString actionText(GamepadAction a) {
    // The labels are string literals, so data() is terminated.
    return QCoreApplication::translate("ns::station::GamepadAction", actionLabel(a).data());
}

MappingEditorModel::MappingEditorModel(QObject* parent) : QAbstractTableModel(parent) {}

void MappingEditorModel::setMapping(const ActionMapping& m) {
    beginResetModel();
    capture_.cancel();
    mapping_ = m;
    endResetModel();
    Q_EMIT mappingChanged();
}

void MappingEditorModel::rowChanged(int row) {
    Q_EMIT dataChanged(index(row, 0), index(row, ColumnCount - 1));
    Q_EMIT mappingChanged();
}

void MappingEditorModel::startCapture(int row, const GamepadState& baseline) {
    if (row < 0 || row >= kGamepadActionCount) {
        return;
    }
    const int old = captureRow();
    capture_.start(actionAt(row), baseline);
    if (old >= 0 && old != row) {
        Q_EMIT dataChanged(index(old, InputColumn), index(old, InputColumn));
    }
    Q_EMIT dataChanged(index(row, InputColumn), index(row, InputColumn));
    Q_EMIT captureStarted(row);
}

void MappingEditorModel::cancelCapture() {
    const int row = captureRow();
    if (row < 0) {
        return;
    }
    capture_.cancel();
    Q_EMIT dataChanged(index(row, InputColumn), index(row, InputColumn));
    Q_EMIT captureFinished(row, false, tr("cancelled"));
}

int MappingEditorModel::captureRow() const {
    const auto a = capture_.action();
    return a ? static_cast<int>(*a) : -1;
}

bool MappingEditorModel::feed(const GamepadState& s) {
    const int row = captureRow();
    if (row < 0) {
        return false;
    }
    const auto got = capture_.feed(s);
    if (!got) {
        return false;
    }
    QString message;
    const bool ok = bind(row, *got, &message);
    if (!ok) {
        Q_EMIT dataChanged(index(row, InputColumn), index(row, InputColumn));
    }
    Q_EMIT captureFinished(row, ok, message);
    return true;
}

bool MappingEditorModel::bind(int row, const CapturedInput& input, QString* message) {
    if (row < 0 || row >= kGamepadActionCount) {
        return false;
    }
    const GamepadAction action = actionAt(row);
    const Binding& estop = mapping_.binding(GamepadAction::EStop);
    if (action != GamepadAction::EStop && estop.source == input.source) {
        if (message != nullptr) {
            *message = tr("%1 is the e-stop input; pick another for %2")
                           .arg(qs(input.source.name()), actionText(action));
        }
        return false;
    }
    QStringList freed;
    for (int i = 0; i < kGamepadActionCount; ++i) {
        Binding& other = mapping_.binding(actionAt(i));
        if (i != row && input.source.bound() && other.source == input.source) {
            other.source = InputSource{};  // one input, one action: the old use is dropped
            freed << actionText(actionAt(i));
            rowChanged(i);
        }
    }
    Binding& b = mapping_.binding(action);
    b.source = input.source;
    b.invert = input.invert;
    rowChanged(row);
    if (message != nullptr) {
        *message = tr("%1 → %2").arg(actionText(action), inputText(b));
        if (!freed.isEmpty()) {
            *message += tr("; now unbound: %1").arg(freed.join(QStringLiteral(", ")));
        }
    }
    return true;
}

bool MappingEditorModel::clearBinding(int row, QString* message) {
    if (row < 0 || row >= kGamepadActionCount) {
        return false;
    }
    if (actionAt(row) == GamepadAction::EStop) {
        if (message != nullptr) {
            *message = tr("the e-stop must stay bound; bind it to another input instead");
        }
        return false;
    }
    mapping_.binding(actionAt(row)).source = InputSource{};
    rowChanged(row);
    return true;
}

bool MappingEditorModel::load(const QString& path, QString* error) {
    std::string why;
    const auto m = ActionMapping::load(path.toStdString(), &why);
    if (!m) {
        if (error != nullptr) {
            *error = QString::fromStdString(why);
        }
        return false;
    }
    setMapping(*m);
    return true;
}

bool MappingEditorModel::save(const QString& path, QString* error) const {
    std::string why;
    if (!mapping_.save(path.toStdString(), &why)) {
        if (error != nullptr) {
            *error = QString::fromStdString(why);
        }
        return false;
    }
    return true;
}

QString MappingEditorModel::conflictText() const {
    QStringList lines;
    for (const auto& [a, b] : mapping_.conflicts()) {
        lines << tr("%1 and %2 share %3")
                     .arg(actionText(a), actionText(b), qs(mapping_.binding(a).source.name()));
    }
    return lines.join(QLatin1Char('\n'));
}

int MappingEditorModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kGamepadActionCount;
}

int MappingEditorModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant MappingEditorModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= kGamepadActionCount) {
        return {};
    }
    const GamepadAction a = actionAt(index.row());
    const Binding& b = mapping_.binding(a);
    const bool stick = isStickAction(a);
    switch (index.column()) {
        case ActionColumn:
            if (role == Qt::DisplayRole) {
                return actionText(a);
            }
            break;
        case InputColumn:
            if (role == Qt::DisplayRole) {
                if (captureRow() == index.row()) {
                    return stick ? tr("move the stick the positive way…") : tr("press a button…");
                }
                return inputText(b);
            }
            if (role == Qt::EditRole) {
                return qs(b.source.name());
            }
            break;
        case InvertColumn:
            if (role == Qt::CheckStateRole) {
                return b.invert ? Qt::Checked : Qt::Unchecked;
            }
            break;
        case DeadbandColumn:
            if (stick && (role == Qt::DisplayRole || role == Qt::EditRole)) {
                return static_cast<double>(b.deadband);
            }
            break;
        case ExpoColumn:
            if (stick && (role == Qt::DisplayRole || role == Qt::EditRole)) {
                return static_cast<double>(b.expo);
            }
            break;
        default:
            break;
    }
    return {};
}

QVariant MappingEditorModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case ActionColumn:
            return tr("Action");
        case InputColumn:
            return tr("Input");
        case InvertColumn:
            return tr("Invert");
        case DeadbandColumn:
            return tr("Deadband");
        case ExpoColumn:
            return tr("Expo");
        default:
            return {};
    }
}

Qt::ItemFlags MappingEditorModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    const bool stick = isStickAction(actionAt(index.row()));
    if (index.column() == InvertColumn) {
        f |= Qt::ItemIsUserCheckable;
    } else if (index.column() == InputColumn ||
               (stick && (index.column() == DeadbandColumn || index.column() == ExpoColumn))) {
        f |= Qt::ItemIsEditable;
    }
    return f;
}

bool MappingEditorModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.row() >= kGamepadActionCount) {
        return false;
    }
    const int row = index.row();
    const GamepadAction a = actionAt(row);
    Binding& b = mapping_.binding(a);
    if (index.column() == InvertColumn && role == Qt::CheckStateRole) {
        b.invert = value.toInt() == Qt::Checked;
        rowChanged(row);
        return true;
    }
    if (role != Qt::EditRole) {
        return false;
    }
    if (index.column() == InputColumn) {
        const auto src = InputSource::fromName(value.toString().trimmed().toStdString());
        if (!src) {
            return false;
        }
        if (!src->bound()) {
            return clearBinding(row);
        }
        return bind(row, CapturedInput{*src, b.invert});
    }
    if (!isStickAction(a)) {
        return false;
    }
    bool ok = false;
    const float v = static_cast<float>(value.toDouble(&ok));
    if (!ok) {
        return false;
    }
    Binding candidate = b;
    if (index.column() == DeadbandColumn) {
        candidate.deadband = v;
    } else if (index.column() == ExpoColumn) {
        candidate.expo = v;
    } else {
        return false;
    }
    ActionMapping trial = mapping_;
    trial.setBinding(a, candidate);
    if (!trial.validate().empty()) {
        return false;  // out of range: the view keeps the old value
    }
    b = candidate;
    rowChanged(row);
    return true;
}

}  // namespace ns::station
