#include "app/ui/roster_table_model.hpp"

#include <QBrush>
#include <QColor>
#include <QLocale>
#include <QStringList>

#include <cmath>
#include <set>

#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace ns::ui {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

QString number(float v, int decimals) {
    return QString::number(static_cast<double>(v), 'f', decimals);
}

// "1.5" or "1,5" in a locale with decimal commas: both are what an operator types.
std::optional<double> parseNumber(QString text) {
    text = text.trimmed();
    bool ok = false;
    double v = text.toDouble(&ok);
    if (!ok) {
        v = QLocale().toDouble(text, &ok);
    }
    if (!ok || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

int columnOfField(const std::string& field) {
    // validateRoster() fields are "<name>.<what>".
    const auto dot = field.rfind('.');
    const std::string what = dot == std::string::npos ? field : field.substr(dot + 1);
    if (what == "uri") {
        return RosterTableModel::UriColumn;
    }
    if (what == "mocapId") {
        return RosterTableModel::MocapIdColumn;
    }
    if (what == "mass") {
        return RosterTableModel::MassColumn;
    }
    if (what == "initialPosition") {
        return RosterTableModel::XColumn;
    }
    return RosterTableModel::NameColumn;
}

}  // namespace

RosterTableModel::RosterTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void RosterTableModel::setRoster(const ns::station::Roster& roster) {
    beginResetModel();
    roster_ = roster;
    modified_ = false;
    endResetModel();
}

int RosterTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(roster_.vehicles.size());
}

int RosterTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant RosterTableModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, o, role);
    }
    switch (section) {
        case EnabledColumn:
            return tr("On");
        case NameColumn:
            return tr("Name");
        case UriColumn:
            return tr("URI");
        case MocapIdColumn:
            return tr("Rigid body");
        case XColumn:
            return tr("x₀ (m)");
        case YColumn:
            return tr("y₀ (m)");
        case ZColumn:
            return tr("z₀ (m)");
        case MarkerColumn:
            return tr("Marker calibration roll, pitch, yaw (°)");
        case MassColumn:
            return tr("Mass (g)");
        case TypeColumn:
            return tr("Type");
        case SettingsColumn:
            return tr("From the file");
        default:
            return {};
    }
}

namespace {

// "battery 3.80 / 3.70 V · 4 firmware_params" (roster.hpp: robot_types, all).
QString settingsText(const ns::station::VehicleSpec& v) {
    QStringList parts;
    if (v.battery) {
        parts << RosterTableModel::tr("battery %1 / %2 V")
                     .arg(static_cast<double>(v.battery->warning_V), 0, 'f', 2)
                     .arg(static_cast<double>(v.battery->critical_V), 0, 'f', 2);
    }
    if (!v.firmware_params.empty()) {
        parts << RosterTableModel::tr("%n firmware_params", nullptr,
                                      static_cast<int>(v.firmware_params.size()));
    }
    return parts.join(QStringLiteral(" · "));
}

QString settingsToolTip(const ns::station::VehicleSpec& v) {
    QStringList lines{RosterTableModel::tr(
        "Set by the file (all < robot type < robot); written at connect, kept on save:")};
    for (const auto& p : v.firmware_params) {
        lines << QStringLiteral("%1 = %2 (%3)")
                     .arg(qs(p.name))
                     .arg(p.value, 0, 'g', 7)
                     .arg(qs(p.origin));
    }
    return lines.join(QLatin1Char('\n'));
}

}  // namespace

QVariant RosterTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const ns::station::VehicleSpec& v = roster_.vehicles[static_cast<std::size_t>(index.row())];
    const int c = index.column();
    if (role == Qt::CheckStateRole && c == EnabledColumn) {
        return v.enabled ? Qt::Checked : Qt::Unchecked;
    }
    if (role == Qt::ForegroundRole && ((c == MarkerColumn && !v.has_marker_calibration) ||
                                       (c == MassColumn && !v.has_mass) || !v.enabled)) {
        return QBrush(QColor(0x80, 0x80, 0x80));  // defaults and disabled rows recede
    }
    if (role == Qt::ToolTipRole) {
        switch (c) {
            case MarkerColumn:
                return v.has_marker_calibration
                           ? tr("q_bm from the roster; the station applies it to the poses")
                           : tr("None: the vehicle's own calibration is used. Type roll, pitch, "
                                "yaw in degrees to set one.");
            case MassColumn:
                return v.has_mass ? tr("Written to the vehicle's veh.mass at connect")
                                  : tr("Empty: the vehicle keeps its own mass parameter");
            case UriColumn:
                return tr("radio://<dongle>/<channel>/<rate>/<address> or udp://host:port");
            case SettingsColumn:
                return settingsToolTip(v);
            default:
                break;
        }
        return {};
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole) {
        return {};
    }
    switch (c) {
        case EnabledColumn:
            return {};
        case NameColumn:
            return qs(v.name);
        case UriColumn:
            return qs(v.uri);
        case MocapIdColumn:
            return v.mocap_id;
        case XColumn:
            return number(v.initial_position_m.x(), 3);
        case YColumn:
            return number(v.initial_position_m.y(), 3);
        case ZColumn:
            return number(v.initial_position_m.z(), 3);
        case MarkerColumn: {
            if (!v.has_marker_calibration) {
                return role == Qt::EditRole ? QString() : tr("none");
            }
            const ns::Vec3 e = ns::quatToEuler(v.q_bm);
            return QStringLiteral("%1, %2, %3")
                .arg(number(ns::radToDeg(e.x()), 2), number(ns::radToDeg(e.y()), 2),
                     number(ns::radToDeg(e.z()), 2));
        }
        case MassColumn:
            if (!v.has_mass) {
                return role == Qt::EditRole ? QString() : tr("(vehicle's)");
            }
            return number(v.mass_kg * 1000.0f, 1);
        case TypeColumn:
            return qs(v.type);
        case SettingsColumn:
            return settingsText(v);
        default:
            return {};
    }
}

Qt::ItemFlags RosterTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == EnabledColumn) {
        return f | Qt::ItemIsUserCheckable;
    }
    if (index.column() == SettingsColumn) {
        return f;  // the file's, edited there
    }
    return f | Qt::ItemIsEditable;
}

// One cell's edit: parsed and range-checked as the roster loader checks it; on refusal `why`
// says what the cell takes and `v` is left as it was.
bool RosterTableModel::setField(ns::station::VehicleSpec& v, int column, const QVariant& value,
                                QString* why) const {
    const QString text = value.toString().trimmed();
    switch (column) {
        case EnabledColumn:
            v.enabled = value.toInt() == Qt::Checked;
            return true;
        case NameColumn:
            return setName(v, text, why);
        case UriColumn:
            return setUri(v, text, why);
        case MocapIdColumn:
            return setMocapId(v, text, why);
        case XColumn:
        case YColumn:
        case ZColumn:
            return setInitialPosition(v, column - XColumn, text, why);
        case MarkerColumn:
            return setMarkerCalibration(v, text, why);
        case MassColumn:
            return setMass(v, text, why);
        case TypeColumn:
            v.type = text.toStdString();
            return true;
        default:
            return false;
    }
}

bool RosterTableModel::setName(ns::station::VehicleSpec& v, const QString& text, QString* why) {
    if (text.isEmpty()) {
        *why = tr("a vehicle needs a name");
        return false;
    }
    // Length and characters as the loader checks them (English, like its errors).
    if (const auto problem = ns::station::vehicleNameProblem(text.toStdString())) {
        *why = qs(*problem);
        return false;
    }
    v.name = text.toStdString();
    return true;
}

bool RosterTableModel::setUri(ns::station::VehicleSpec& v, const QString& text, QString* why) {
    const ns::radio::UriParseResult r = ns::radio::tryParseUri(text.toStdString());
    if (!r.uri) {
        *why = qs(r.error);
        return false;
    }
    v.uri = text.toStdString();
    return true;
}

bool RosterTableModel::setMocapId(ns::station::VehicleSpec& v, const QString& text, QString* why) {
    bool ok = false;
    const qlonglong id = text.toLongLong(&ok);
    if (!ok || id < 0 || id > 0x7FFFFFFF) {
        *why = tr("a rigid-body id is a whole number from 0 to 2147483647");
        return false;
    }
    v.mocap_id = static_cast<int32_t>(id);
    return true;
}

bool RosterTableModel::setInitialPosition(ns::station::VehicleSpec& v, int axis,
                                          const QString& text, QString* why) {
    const auto d = parseNumber(text);
    if (!d || std::fabs(*d) > 1000.0) {
        *why = tr("a position in metres, e.g. 0.5");
        return false;
    }
    v.initial_position_m[axis] = static_cast<float>(*d);
    return true;
}

bool RosterTableModel::setMarkerCalibration(ns::station::VehicleSpec& v, const QString& text,
                                            QString* why) {
    if (text.isEmpty() || text == tr("none")) {
        v.has_marker_calibration = false;
        v.q_bm = ns::Quat::Identity();
        return true;
    }
    const QStringList parts = text.split(QLatin1Char(','), Qt::SkipEmptyParts);
    float rpy[3] = {0.0f, 0.0f, 0.0f};
    if (parts.size() != 3) {
        *why = tr("three angles in degrees: roll, pitch, yaw");
        return false;
    }
    for (int i = 0; i < 3; ++i) {
        const auto d = parseNumber(parts[i]);
        if (!d) {
            *why = tr("three angles in degrees: roll, pitch, yaw");
            return false;
        }
        rpy[i] = ns::degToRad(static_cast<float>(*d));
    }
    if (std::fabs(rpy[0]) > 0.5f || std::fabs(rpy[1]) > 0.5f) {
        // The vehicle's calib.qbmRoll/Pitch stop at ±0.5 rad, as the loader checks.
        *why = tr("roll and pitch must be within ±28.6° (0.5 rad)");
        return false;
    }
    v.q_bm = ns::eulerToQuat(rpy[0], rpy[1], rpy[2]);
    v.has_marker_calibration = true;
    return true;
}

bool RosterTableModel::setMass(ns::station::VehicleSpec& v, const QString& text, QString* why) {
    if (text.isEmpty() || text == tr("(vehicle's)")) {
        v.has_mass = false;
        v.mass_kg = ns::station::kDefaultMass_kg;
        return true;
    }
    const auto g = parseNumber(text);
    if (!g || *g <= 5.0 || *g >= 500.0) {
        *why = tr("mass in grams, between 5 and 500");
        return false;
    }
    v.mass_kg = static_cast<float>(*g / 1000.0);
    v.has_mass = true;
    return true;
}

bool RosterTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.row() >= rowCount()) {
        return false;
    }
    const bool check = index.column() == EnabledColumn && role == Qt::CheckStateRole;
    if (!check && role != Qt::EditRole) {
        return false;
    }
    ns::station::VehicleSpec& v = roster_.vehicles[static_cast<std::size_t>(index.row())];
    ns::station::VehicleSpec edited = v;
    QString why;
    if (!setField(edited, index.column(), value, &why)) {
        Q_EMIT editRejected(index.row(), index.column(), why);
        return false;
    }
    v = edited;
    modified_ = true;
    Q_EMIT dataChanged(this->index(index.row(), 0), this->index(index.row(), ColumnCount - 1));
    Q_EMIT rosterEdited();
    return true;
}

int RosterTableModel::addVehicle() {
    std::set<std::string> names, uris;
    std::set<int32_t> bodies;
    for (const auto& v : roster_.vehicles) {
        names.insert(v.name);
        uris.insert(v.uri);
        bodies.insert(v.mocap_id);
    }
    int channel = 80;
    if (!roster_.vehicles.empty()) {
        const auto r = ns::radio::tryParseUri(roster_.vehicles.back().uri);
        if (r.uri && r.uri->isRadio()) {
            channel = r.uri->channel;
        }
    }
    ns::station::VehicleSpec v;
    for (int id = 1; id < 256; ++id) {
        const std::string uri = ns::station::crazyswarmUri(id, channel);
        if (!names.count("cf" + std::to_string(id)) && !uris.count(uri) && !bodies.count(id)) {
            v.name = "cf" + std::to_string(id);
            v.uri = uri;
            v.mocap_id = id;
            break;
        }
    }
    if (v.name.empty()) {
        v.name = "cf" + std::to_string(roster_.vehicles.size() + 1);
        v.uri = ns::station::crazyswarmUri(0, channel);
    }
    const int row = rowCount();
    beginInsertRows(QModelIndex(), row, row);
    roster_.vehicles.push_back(v);
    endInsertRows();
    modified_ = true;
    Q_EMIT rosterEdited();
    return row;
}

int RosterTableModel::duplicateVehicle(int row) {
    if (row < 0 || row >= rowCount()) {
        return -1;
    }
    const ns::station::VehicleSpec copy = roster_.vehicles[static_cast<std::size_t>(row)];
    const int added = addVehicle();
    ns::station::VehicleSpec& v = roster_.vehicles[static_cast<std::size_t>(added)];
    // A copy keeps the settings, not the identity: name, URI and rigid body are fresh.
    const std::string name = v.name, uri = v.uri;
    const int32_t body = v.mocap_id;
    v = copy;
    v.name = name;
    v.uri = uri;
    v.mocap_id = body;
    Q_EMIT dataChanged(index(added, 0), index(added, ColumnCount - 1));
    return added;
}

void RosterTableModel::removeVehicle(int row) {
    if (row < 0 || row >= rowCount()) {
        return;
    }
    beginRemoveRows(QModelIndex(), row, row);
    roster_.vehicles.erase(roster_.vehicles.begin() + row);
    endRemoveRows();
    modified_ = true;
    Q_EMIT rosterEdited();
}

std::optional<RosterTableModel::Problem> RosterTableModel::validate() const {
    try {
        ns::station::validateRoster(roster_);
    } catch (const ns::station::RosterError& e) {
        Problem p;
        p.message = QString::fromStdString(e.what());
        const std::string& field = e.field();
        if (e.vehicle() >= 0 && e.vehicle() < rowCount()) {
            // The entry at fault (of two clashing rows, the later one).
            p.cell = Cell{e.vehicle(), columnOfField(field)};
            return p;
        }
        for (std::size_t i = 0; i < roster_.vehicles.size(); ++i) {
            const std::string& n = roster_.vehicles[i].name;
            if (field == n || field.rfind(n + ".", 0) == 0) {
                p.cell = Cell{static_cast<int>(i), columnOfField(field)};
            }
        }
        return p;
    }
    return std::nullopt;
}

}  // namespace ns::ui
