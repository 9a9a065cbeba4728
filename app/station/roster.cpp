#include "app/station/roster.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <span>

#include "app/station/vrpn_client.hpp"
#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace ns::station {
namespace {

// Whether `s` is well-formed UTF-8: shortest forms only, no surrogates, at most U+10FFFF.
bool validUtf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const auto b = static_cast<unsigned char>(s[i]);
        const std::size_t n = b < 0x80           ? 1
                              : (b >> 5) == 0x6  ? 2
                              : (b >> 4) == 0xE  ? 3
                              : (b >> 3) == 0x1E ? 4
                                                 : 0;
        if (n == 0 || i + n > s.size()) {
            return false;
        }
        std::uint32_t cp = n == 1 ? b : b & (0x7F >> n);
        for (std::size_t k = 1; k < n; ++k) {
            const auto c = static_cast<unsigned char>(s[i + k]);
            if ((c >> 6) != 0x2) {
                return false;
            }
            cp = (cp << 6) | (c & 0x3F);
        }
        const std::uint32_t shortest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (cp < shortest[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
            return false;
        }
        i += n;
    }
    return true;
}

// Longer strings (a type, a URI, a name) are a broken file, not a setting.
constexpr std::size_t kMaxTextLength = 256;
// A 250-vehicle Crazyswarm2 file with per-robot firmware settings and comments is ~0.3 MB.
constexpr std::size_t kMaxFileBytes = 4u << 20;

// The keys of each level. The ones the station does not use are Crazyswarm's own: accepted so
// a Crazyswarm file loads, and ignored (docs/station.md, "The roster").
constexpr std::string_view kTopKeys[] = {
    "crazyflies", "robots", "fileversion", "robot_types", "all", "motion_capture", "mocap"};
// The motion_capture section (roster.hpp, MocapSettings): Crazyswarm2's motion_capture.yaml
// names (hostname, interface_ip, port_command) plus the NatNet streaming settings.
constexpr std::string_view kMocapKeys[] = {"type",         "hostname",        "interface_ip",
                                           "transmission", "multicast_group", "multicast_address",
                                           "port_command", "port_data",       "up_axis",
                                           "length_unit",  "scale",           "port_vrpn"};
constexpr std::string_view kV1Keys[] = {"id",
                                        "channel",
                                        "initialPosition",
                                        "initial_position",
                                        "name",
                                        "uri",
                                        "type",
                                        "enabled",
                                        "mocapId",
                                        "mocap_id",
                                        "mass",
                                        "nominal_mass",
                                        "nominalMass",
                                        "markerCalibration",
                                        "marker_calibration",
                                        "rigidBody",
                                        "rigid_body",
                                        "firmwareParams",
                                        "vrpn",
                                        "vrpn_sensor",
                                        "vrpnSensor"};
constexpr std::string_view kV2Keys[] = {"uri",
                                        "initial_position",
                                        "initialPosition",
                                        "enabled",
                                        "type",
                                        "mocap_id",
                                        "mocapId",
                                        "mass",
                                        "nominal_mass",
                                        "nominalMass",
                                        "marker_calibration",
                                        "markerCalibration",
                                        "rigid_body",
                                        "rigidBody",
                                        "vrpn",
                                        "vrpn_sensor",
                                        "vrpnSensor",
                                        "firmware_params",
                                        "firmware_logging",
                                        "reference_frame"};
constexpr std::string_view kMarkerKeys[] = {"roll", "pitch", "yaw"};

// Lower case without '_' and '-': initial_position and initialPosition are the same word.
std::string folded(std::string_view s) {
    std::string out;
    for (char c : s) {
        if (c != '_' && c != '-') {
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
    }
    return out;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// "unknown key 'chanel' (did you mean 'channel'?)", or the list of known keys when none is
// close (a typo is at most a third of the word, or two letters).
std::string unknownKeyText(const std::string& key, std::span<const std::string_view> known) {
    std::string best;
    std::size_t best_d = std::numeric_limits<std::size_t>::max();
    const std::string k = folded(key.substr(0, 64));
    for (std::string_view c : known) {
        const std::size_t d = editDistance(k, folded(c));
        if (d < best_d) {
            best_d = d;
            best = std::string(c);
        }
    }
    std::string text = "unknown key '" + printableText(key) + "'";
    if (best_d <= std::max<std::size_t>(2, k.size() / 3)) {
        return text + " (did you mean '" + best + "'?)";
    }
    text += " (known: ";
    for (std::size_t i = 0; i < known.size(); ++i) {
        text += (i ? ", " : "") + std::string(known[i]);
    }
    return text + ")";
}

class Parser {
public:
    explicit Parser(std::string source) : source_(std::move(source)) {}

    static int lineOf(const YAML::Node& at) { return at.IsDefined() ? at.Mark().line + 1 : 0; }

    [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                           const std::string& why) const {
        const int line = lineOf(at);
        std::string where = source_;
        if (line > 0) {
            where += ":" + std::to_string(line);
        }
        throw RosterError(where + ": " + field + ": " + why, line, field);
    }

    // Every key of `map` once, each one of `known` (an empty `known`: any key).
    void checkKeys(const YAML::Node& map, std::span<const std::string_view> known,
                   const std::string& prefix) const {
        std::map<std::string, int> seen;  // key -> line
        for (auto it = map.begin(); it != map.end(); ++it) {
            const YAML::Node k = it->first;
            if (!k.IsScalar()) {
                fail(k, prefix, "a key must be a plain word, not a list or a map");
            }
            const std::string key = k.Scalar();
            const std::string field = (prefix.empty() ? "" : prefix + ".") + printableText(key);
            if (auto [first, fresh] = seen.emplace(key, lineOf(k)); !fresh) {
                fail(k, field, "given twice (first on line " + std::to_string(first->second) + ")");
            }
            if (!known.empty() && std::find(known.begin(), known.end(), key) == known.end()) {
                fail(k, field, unknownKeyText(key, known));
            }
        }
    }

    // The spelling of `keys` that is present; two of them at once are refused (which one
    // would win is not obvious from the file).
    YAML::Node get(const YAML::Node& map, std::initializer_list<const char*> keys,
                   const std::string& prefix, std::string* which = nullptr) const {
        YAML::Node found(YAML::NodeType::Undefined);
        std::string found_key;
        for (const char* k : keys) {
            if (YAML::Node n = map[k]) {
                if (found.IsDefined()) {
                    fail(n, prefix + "." + k, "also given as '" + found_key + "'; keep one");
                }
                found = n;
                found_key = k;
            }
        }
        if (which != nullptr) {
            *which = found_key;
        }
        return found;
    }

    double number(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected a number");
        }
        try {
            const double v = n.as<double>();
            if (!std::isfinite(v)) {
                fail(n, field, "expected a finite number, got '" + printableText(n.Scalar()) + "'");
            }
            return v;
        } catch (const YAML::Exception&) {
            fail(n, field, "expected a number, got '" + printableText(n.Scalar()) + "'");
        }
    }

    long integer(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected an integer");
        }
        try {
            return n.as<long>();
        } catch (const YAML::Exception&) {
            fail(n, field, "expected an integer, got '" + printableText(n.Scalar()) + "'");
        }
    }

    bool boolean(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected true or false");
        }
        try {
            return n.as<bool>();
        } catch (const YAML::Exception&) {
            fail(n, field, "expected true or false, got '" + printableText(n.Scalar()) + "'");
        }
    }

    std::string text(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected a string");
        }
        const std::string& s = n.Scalar();
        if (s.size() > kMaxTextLength) {
            fail(n, field,
                 std::to_string(s.size()) + " characters (at most " +
                     std::to_string(kMaxTextLength) + ")");
        }
        for (char c : s) {
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
                fail(n, field, "contains a control character: '" + printableText(s) + "'");
            }
        }
        if (!validUtf8(s)) {
            // yaml-cpp writes such bytes back as U+FFFD: a roster that loads must save and load
            // as the same text (found by tests/fuzz/fuzz_roster.cpp).
            fail(n, field, "is not valid UTF-8: '" + printableText(s) + "'");
        }
        return s;
    }

    void name(const YAML::Node& n, const std::string& field, const std::string& value) const {
        if (const auto why = vehicleNameProblem(value)) {
            fail(n, field, *why);
        }
    }

    ns::Vec3 vec3(const YAML::Node& n, const std::string& field) const {
        if (!n.IsSequence() || n.size() != 3) {
            fail(n, field, "expected a list of 3 numbers [x, y, z]");
        }
        return ns::Vec3(static_cast<float>(number(n[0], field + "[0]")),
                        static_cast<float>(number(n[1], field + "[1]")),
                        static_cast<float>(number(n[2], field + "[2]")));
    }

    ns::Quat markerCalibration(const YAML::Node& n, const std::string& field) const {
        if (n.IsSequence()) {
            if (n.size() != 4) {
                fail(n, field, "expected [w, x, y, z] or {roll, pitch, yaw}");
            }
            const ns::Quat q(static_cast<float>(number(n[0], field + "[0]")),
                             static_cast<float>(number(n[1], field + "[1]")),
                             static_cast<float>(number(n[2], field + "[2]")),
                             static_cast<float>(number(n[3], field + "[3]")));
            if (std::fabs(q.norm() - 1.0f) > 0.05f) {
                fail(n, field, "quaternion [w, x, y, z] is not of unit length");
            }
            return q.normalized();
        }
        if (n.IsMap()) {
            checkKeys(n, kMarkerKeys, field);
            const auto angle = [&](const char* k) {
                const YAML::Node a = n[k];
                return a ? static_cast<float>(number(a, field + "." + k)) : 0.0f;
            };
            const float roll = angle("roll"), pitch = angle("pitch"), yaw = angle("yaw");
            if (std::fabs(roll) > 0.5f || std::fabs(pitch) > 0.5f) {
                // The vehicle's calib.qbmRoll/Pitch params stop at ±0.5 rad.
                fail(n, field, "roll and pitch must be within ±0.5 rad");
            }
            return ns::eulerToQuat(roll, pitch, yaw);
        }
        fail(n, field, "expected [w, x, y, z] or {roll, pitch, yaw}");
    }

    // --- Crazyswarm2's robot_types and all (roster.hpp)

    // What a robot type gives its robots.
    struct TypeSettings {
        std::vector<FirmwareParamSetting> params;
        std::optional<BatteryThresholds> battery;
        std::string reference_frame;
    };

    // firmware_params: {group: {name: value}}; a value is a number or true/false.
    std::vector<FirmwareParamSetting> firmwareParams(const YAML::Node& n, const std::string& field,
                                                     const std::string& origin) const {
        std::vector<FirmwareParamSetting> out;
        if (n.IsNull()) {
            return out;  // "firmware_params:" with everything under it commented out
        }
        if (!n.IsMap()) {
            fail(n, field, "expected a map of parameter groups ({group: {name: value}})");
        }
        checkKeys(n, {}, field);
        for (auto g = n.begin(); g != n.end(); ++g) {
            const std::string group = text(g->first, field);
            const std::string gfield = field + "." + group;
            if (g->second.IsNull()) {
                continue;
            }
            if (!g->second.IsMap()) {
                fail(g->second, gfield, "expected a map of parameter name to value");
            }
            checkKeys(g->second, {}, gfield);
            for (auto e = g->second.begin(); e != g->second.end(); ++e) {
                const std::string name = text(e->first, gfield);
                if (group.empty() || name.empty() || group.find('.') != std::string::npos ||
                    name.find('.') != std::string::npos) {
                    fail(e->first, gfield, "a parameter is group: {name: value}");
                }
                out.push_back(
                    {group + "." + name, paramValue(e->second, gfield + "." + name), origin});
            }
        }
        return out;
    }

    double paramValue(const YAML::Node& n, const std::string& field) const {
        if (n.IsScalar()) {
            bool b = false;
            if (YAML::convert<bool>::decode(n, b)) {
                return b ? 1.0 : 0.0;
            }
        }
        return number(n, field);
    }

    // `over` replaces the settings of `into` with the same name (the more specific level wins).
    static void mergeParams(std::vector<FirmwareParamSetting>& into,
                            const std::vector<FirmwareParamSetting>& over) {
        for (const FirmwareParamSetting& p : over) {
            auto it = std::find_if(into.begin(), into.end(),
                                   [&](const FirmwareParamSetting& q) { return q.name == p.name; });
            if (it == into.end()) {
                into.push_back(p);
            } else {
                *it = p;
            }
        }
        std::sort(into.begin(), into.end(),
                  [](const auto& a, const auto& b) { return a.name < b.name; });
    }

    BatteryThresholds battery(const YAML::Node& n, const std::string& field) const {
        static constexpr std::string_view kKeys[] = {"voltage_warning", "voltage_critical"};
        if (!n.IsMap()) {
            fail(n, field, "expected voltage_warning and voltage_critical (V)");
        }
        checkKeys(n, kKeys, field);
        const auto volts = [&](const char* key) {
            const YAML::Node v = n[key];
            if (!v) {
                fail(n, field + "." + key, "missing");
            }
            const double x = number(v, field + "." + key);
            if (x < 2.5 || x > 4.5) {
                // A 1S LiPo lives between 3.0 and 4.2 V; anything else is a typo (mV?).
                fail(v, field + "." + key, "a 1S battery voltage in V, 2.5 .. 4.5");
            }
            return static_cast<float>(x);
        };
        BatteryThresholds b{volts("voltage_warning"), volts("voltage_critical")};
        if (b.warning_V < b.critical_V) {
            fail(n["voltage_warning"], field + ".voltage_warning",
                 "is below voltage_critical: warning comes first");
        }
        return b;
    }

    std::string frame(const YAML::Node& m, const std::string& field) const {
        const YAML::Node f = m["reference_frame"];
        return f ? text(f, field + ".reference_frame") : std::string();
    }

    TypeSettings typeSettings(const YAML::Node& m, const std::string& field) const {
        TypeSettings t;
        if (m.IsNull()) {
            return t;
        }
        if (!m.IsMap()) {
            fail(m, field, "expected a map (motion_capture, battery, firmware_params, ...)");
        }
        if (const YAML::Node p = m["firmware_params"]) {
            t.params = firmwareParams(p, field + ".firmware_params", field);
            mergeParams(t.params, {});  // sorted
        }
        if (const YAML::Node b = m["battery"]) {
            t.battery = battery(b, field + ".battery");
        }
        t.reference_frame = frame(m, field);
        return t;
    }

    // The all and robot_types sections, before the robots that use them.
    void sharedSections(const YAML::Node& root) const {
        if (const YAML::Node all = root["all"]; all && !all.IsNull()) {
            all_ = typeSettings(all, "all");
            all_.battery.reset();  // Crazyswarm2 has battery levels per type only
        }
        const YAML::Node types = root["robot_types"];
        if (!types || types.IsNull()) {
            return;
        }
        if (!types.IsMap()) {
            fail(types, "robot_types", "expected a map of type name to settings");
        }
        checkKeys(types, {}, "robot_types");
        has_types_ = true;
        for (auto it = types.begin(); it != types.end(); ++it) {
            const std::string t = text(it->first, "robot_types");
            types_[t] = typeSettings(it->second, "robot_types." + t);
        }
    }

    // all < robot_types.<type> < the robot's own firmware_params and reference_frame.
    void applyShared(const YAML::Node& m, const std::string& prefix, VehicleSpec& v,
                     const char* own_params_key) const {
        v.firmware_params = all_.params;
        v.reference_frame = all_.reference_frame;
        if (!v.type.empty() && has_types_) {
            const auto it = types_.find(v.type);
            if (it == types_.end()) {
                std::string known;
                for (const auto& [name, _] : types_) {
                    known += (known.empty() ? "" : ", ") + name;
                }
                fail(m["type"], prefix + ".type",
                     "'" + printableText(v.type) + "' is not in robot_types (" + known + ")");
            }
            mergeParams(v.firmware_params, it->second.params);
            v.battery = it->second.battery;
            if (!it->second.reference_frame.empty()) {
                v.reference_frame = it->second.reference_frame;
            }
        }
        if (const YAML::Node p = m[own_params_key]) {
            mergeParams(v.firmware_params,
                        firmwareParams(p, prefix + "." + own_params_key, prefix));
        }
        if (const std::string f = frame(m, prefix); !f.empty()) {
            v.reference_frame = f;
        }
    }

    // Station additions shared by both layouts.
    void extras(const YAML::Node& m, const std::string& prefix, VehicleSpec& v,
                bool& has_mocap) const {
        std::string key;
        if (YAML::Node n = get(m, {"mocapId", "mocap_id"}, prefix, &key)) {
            const long id = integer(n, prefix + "." + key);
            if (id < 0 || id > 0x7FFFFFFF) {
                fail(n, prefix + "." + key, "must be a non-negative 32-bit id");
            }
            v.mocap_id = static_cast<int32_t>(id);
            has_mocap = true;
        }
        if (YAML::Node n = get(m, {"markerCalibration", "marker_calibration"}, prefix, &key)) {
            v.q_bm = markerCalibration(n, prefix + "." + key);
            v.has_marker_calibration = true;
        }
        if (YAML::Node n = get(m, {"mass", "nominal_mass", "nominalMass"}, prefix, &key)) {
            const double kg = number(n, prefix + "." + key);
            if (kg < 0.005 || kg > 0.5) {
                fail(n, prefix + "." + key, "mass in kg must be within 0.005 .. 0.5");
            }
            v.mass_kg = static_cast<float>(kg);
            v.has_mass = true;
        }
        if (YAML::Node n = get(m, {"rigid_body", "rigidBody"}, prefix, &key)) {
            v.rigid_body = text(n, prefix + "." + key);
            if (v.rigid_body.empty()) {
                fail(n, prefix + "." + key, "empty; leave the key out to match by mocap_id");
            }
        }
        vrpnExtras(m, prefix, v);
        if (YAML::Node n = m["enabled"]) {
            v.enabled = boolean(n, prefix + ".enabled");
        }
        if (YAML::Node n = m["type"]) {
            v.type = text(n, prefix + ".type");
        }
        if (YAML::Node n = m["uri"]) {
            v.uri = text(n, prefix + ".uri");
            const ns::radio::UriParseResult r = ns::radio::tryParseUri(v.uri);
            if (!r.uri) {
                fail(n, prefix + ".uri", printableText(r.error));
            }
        }
    }

    // The vehicle's VRPN tracker (docs/mocap-vrpn.md): "Tracker0" on the section's server or
    // "Tracker0@host[:port]", and the sensor of that tracker that is this vehicle.
    void vrpnExtras(const YAML::Node& m, const std::string& prefix, VehicleSpec& v) const {
        std::string key;
        if (YAML::Node n = m["vrpn"]) {
            v.vrpn = text(n, prefix + ".vrpn");
            if (!parseVrpnAddress(v.vrpn, "server")) {
                fail(n, prefix + ".vrpn",
                     "'" + printableText(v.vrpn) + "' is not Tracker or Tracker@host[:port]");
            }
        }
        if (YAML::Node n = get(m, {"vrpn_sensor", "vrpnSensor"}, prefix, &key)) {
            const long sensor = integer(n, prefix + "." + key);
            if (sensor < 0 || sensor > 0xFFFF) {
                fail(n, prefix + "." + key, "must be a sensor index 0..65535");
            }
            v.vrpn_sensor = static_cast<int32_t>(sensor);
        }
    }

    static int32_t lowAddressByte(const std::string& uri) {
        const ns::radio::UriParseResult r = ns::radio::tryParseUri(uri);
        if (r.uri && r.uri->isRadio()) {
            return static_cast<int32_t>(r.uri->address & 0xFFu);
        }
        return -1;
    }

    // A list or map of vehicles: not null, not empty, not over the cap.
    void checkCount(const YAML::Node& list, const std::string& field) const {
        if (list.IsNull() || list.size() == 0) {
            fail(list, field,
                 "lists no vehicles (a roster names at least one; without --roster the console "
                 "starts the simulated swarm)");
        }
        if (list.size() > kMaxRosterVehicles) {
            // At the first entry too many.
            YAML::Node extra = list;
            if (list.IsSequence()) {
                extra = list[kMaxRosterVehicles];
            } else {
                auto it = list.begin();
                std::advance(it, static_cast<std::ptrdiff_t>(kMaxRosterVehicles));
                extra = it->first;
            }
            fail(extra, field,
                 std::to_string(list.size()) + " vehicles; a roster holds at most " +
                     std::to_string(kMaxRosterVehicles) + " (docs/station.md)");
        }
    }

    VehicleSpec version1Entry(const YAML::Node& m, const std::string& prefix) const {
        if (!m.IsMap()) {
            fail(m, prefix, "expected a map with id, channel, initialPosition");
        }
        checkKeys(m, kV1Keys, prefix);
        VehicleSpec v;
        const YAML::Node id_node = m["id"];
        if (!id_node) {
            fail(m, prefix + ".id", "missing");
        }
        const long id = integer(id_node, prefix + ".id");
        if (id < 0 || id > 255) {
            fail(id_node, prefix + ".id", "must be 0..255 (the low address byte)");
        }
        long channel = 80;
        if (YAML::Node c = m["channel"]) {
            channel = integer(c, prefix + ".channel");
            if (channel < 0 || channel > 125) {
                fail(c, prefix + ".channel", "must be 0..125");
            }
        }
        std::string key;
        if (YAML::Node p = get(m, {"initialPosition", "initial_position"}, prefix, &key)) {
            v.initial_position_m = vec3(p, prefix + "." + key);
        } else {
            fail(m, prefix + ".initialPosition", "missing");
        }
        v.name = "cf" + std::to_string(id);
        if (YAML::Node n = m["name"]) {
            if (!n.IsScalar()) {
                fail(n, prefix + ".name", "expected a string");
            }
            v.name = n.Scalar();
            name(n, prefix + ".name", v.name);
        }
        v.uri = crazyswarmUri(static_cast<int>(id), static_cast<int>(channel));
        bool has_mocap = false;
        extras(m, prefix, v, has_mocap);
        if (!has_mocap) {
            v.mocap_id = static_cast<int32_t>(id);
        }
        applyShared(m, prefix, v, "firmwareParams");
        v.source_key = v.name;
        return v;
    }

    void version1(const YAML::Node& list, Roster& out) const {
        if (!list.IsNull() && !list.IsSequence()) {
            fail(list, "crazyflies", "expected a list of vehicles");
        }
        checkCount(list, "crazyflies");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const YAML::Node m = list[i];
            out.vehicles.push_back(version1Entry(m, "crazyflies[" + std::to_string(i) + "]"));
            lines_.push_back(lineOf(m));
        }
    }

    VehicleSpec version2Entry(const YAML::Node& key, const YAML::Node& m) const {
        VehicleSpec v;
        v.name = key.IsScalar() ? key.Scalar() : std::string();
        name(key, "robots", v.name);
        const std::string prefix = "robots." + v.name;
        if (!m.IsMap()) {
            fail(m.IsDefined() ? m : key, prefix, "expected a map with uri, initial_position");
        }
        checkKeys(m, kV2Keys, prefix);
        if (!m["uri"]) {
            fail(key, prefix + ".uri", "missing");
        }
        std::string which;
        if (YAML::Node p = get(m, {"initial_position", "initialPosition"}, prefix, &which)) {
            v.initial_position_m = vec3(p, prefix + "." + which);
        } else {
            fail(key, prefix + ".initial_position", "missing");
        }
        bool has_mocap = false;
        extras(m, prefix, v, has_mocap);
        if (!has_mocap) {
            const int32_t low = lowAddressByte(v.uri);
            if (low < 0) {
                fail(m["uri"], prefix + ".mocap_id",
                     "needed for a vehicle without a radio address");
            }
            v.mocap_id = low;
        }
        applyShared(m, prefix, v, "firmware_params");
        v.source_key = v.name;
        return v;
    }

    void version2(const YAML::Node& robots, Roster& out) const {
        if (!robots.IsNull() && !robots.IsMap()) {
            fail(robots, "robots", "expected a map of vehicle name to settings");
        }
        checkCount(robots, "robots");
        checkKeys(robots, {}, "robots");  // a name twice
        for (auto it = robots.begin(); it != robots.end(); ++it) {
            out.vehicles.push_back(version2Entry(it->first, it->second));
            lines_.push_back(lineOf(it->first));
        }
    }

    std::string ipv4(const YAML::Node& n, const std::string& field) const {
        const std::string s = text(n, field);
        in_addr a{};
        if (::inet_pton(AF_INET, s.c_str(), &a) != 1) {
            fail(n, field,
                 "expected an IPv4 address like 192.168.1.10, got '" + printableText(s) +
                     "' (no host names: loading does no DNS)");
        }
        return s;
    }

    uint16_t port(const YAML::Node& n, const std::string& field) const {
        const long p = integer(n, field);
        if (p < 1 || p > 65535) {
            fail(n, field, "must be 1..65535");
        }
        return static_cast<uint16_t>(p);
    }

    // One of `choices` (case ignored), as its index.
    std::size_t choice(const YAML::Node& n, const std::string& field,
                       std::initializer_list<std::string_view> choices) const {
        const std::string s = folded(text(n, field));
        std::string list;
        std::size_t i = 0;
        for (std::string_view c : choices) {
            if (s == c) {
                return i;
            }
            list += (i++ ? ", " : "") + std::string(c);
        }
        fail(n, field, "expected one of " + list + ", got '" + printableText(n.Scalar()) + "'");
    }

    void mocapStream(const YAML::Node& m, MocapSettings& out) const {
        if (YAML::Node t = m["transmission"]) {
            out.multicast = choice(t, "motion_capture.transmission", {"multicast", "unicast"}) == 0;
        }
        std::string key;
        if (YAML::Node g =
                get(m, {"multicast_group", "multicast_address"}, "motion_capture", &key)) {
            out.multicast_group = ipv4(g, "motion_capture." + key);
            in_addr a{};
            ::inet_pton(AF_INET, out.multicast_group.c_str(), &a);
            if (!IN_MULTICAST(ntohl(a.s_addr))) {
                fail(g, "motion_capture." + key, "not a multicast address (224.0.0.0/4)");
            }
        }
        if (YAML::Node u = m["up_axis"]) {
            out.y_up = choice(u, "motion_capture.up_axis", {"z", "y"}) == 1;
        }
        if (YAML::Node l = get(m, {"length_unit", "scale"}, "motion_capture", &key)) {
            if (key == "scale") {
                out.scale = number(l, "motion_capture.scale");
                if (!(out.scale > 0.0) || out.scale > 1000.0) {
                    fail(l, "motion_capture.scale", "must be above 0 and at most 1000");
                }
            } else {
                static constexpr double kUnits[] = {1.0, 0.01, 0.001};
                out.scale = kUnits[choice(l, "motion_capture.length_unit", {"m", "cm", "mm"})];
            }
        }
    }

    MocapSettings mocapSection(const YAML::Node& m, const std::string& key) const {
        if (!m.IsMap()) {
            fail(m, key, "expected a map (hostname, interface_ip, transmission, up_axis, ...)");
        }
        checkKeys(m, kMocapKeys, key);
        MocapSettings out;
        if (YAML::Node t = m["type"]) {
            const std::size_t kind =
                choice(t, "motion_capture.type", {"optitrack", "natnet", "vrpn"});
            out.type = kind == 2 ? "vrpn" : "optitrack";
        }
        if (YAML::Node h = m["hostname"]) {
            out.server_address = ipv4(h, "motion_capture.hostname");
        }
        if (YAML::Node i = m["interface_ip"]) {
            out.local_address = ipv4(i, "motion_capture.interface_ip");
        }
        if (YAML::Node c = m["port_command"]) {
            out.command_port = port(c, "motion_capture.port_command");
        }
        if (YAML::Node d = m["port_data"]) {
            out.data_port = port(d, "motion_capture.port_data");
        }
        if (YAML::Node d = m["port_vrpn"]) {
            out.vrpn_port = port(d, "motion_capture.port_vrpn");
        }
        mocapStream(m, out);
        return out;
    }

    Roster document(const YAML::Node& root) const {
        if (!root.IsMap()) {
            throw RosterError(source_ + ": expected a map with 'crazyflies' or 'robots'", 0, "");
        }
        checkKeys(root, kTopKeys, "");
        const YAML::Node v1 = root["crazyflies"];
        const YAML::Node v2 = root["robots"];
        if (v1 && v2) {
            fail(v2, "robots",
                 "a file is either Crazyswarm ('crazyflies', line " + std::to_string(lineOf(v1)) +
                     ") or Crazyswarm2 ('robots'), not both");
        }
        sharedSections(root);
        Roster out;
        if (v1) {
            version1(v1, out);
        } else if (v2) {
            version2(v2, out);
        } else {
            throw RosterError(source_ +
                                  ": neither 'crazyflies' (Crazyswarm) nor 'robots' "
                                  "(Crazyswarm2) is there",
                              1, "crazyflies");
        }
        const YAML::Node mc = root["motion_capture"];
        const YAML::Node short_mc = root["mocap"];
        if (mc && short_mc) {
            fail(short_mc, "mocap", "also given as 'motion_capture'; keep one");
        }
        if (mc || short_mc) {
            out.mocap = mocapSection(mc ? mc : short_mc, mc ? "motion_capture" : "mocap");
        }
        return out;
    }

    // validateRoster()'s complaint at the line of the entry it is about.
    [[noreturn]] void relocate(const RosterError& e) const {
        const std::string msg = e.what();
        const std::string stripped = msg.rfind("roster: ", 0) == 0 ? msg.substr(8) : msg;
        const int i = e.vehicle();
        if (i >= 0 && static_cast<std::size_t>(i) < lines_.size()) {
            const int line = lines_[static_cast<std::size_t>(i)];
            throw RosterError(source_ + ":" + std::to_string(line) + ": " + stripped, line,
                              e.field(), i);
        }
        throw RosterError(source_ + ": " + stripped, 0, e.field(), i);
    }

    mutable std::vector<int> lines_;  // 1-based line of each entry

private:
    mutable TypeSettings all_;
    mutable std::map<std::string, TypeSettings> types_;
    mutable bool has_types_ = false;

    std::string source_;
};

// Numeric IPv4 in any form inet_aton takes (127.1, 0x7f000001, 2130706433), IPv6, localhost:
// the address, or "loopback" for this machine.
std::string hostKey(std::string host) {
    for (char& c : host) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    while (!host.empty() && host.back() == '.') {
        host.pop_back();
    }
    const auto v4Key = [](uint32_t a) -> std::string {
        if ((a >> 24) == 127u || a == 0u) {
            return "loopback";  // 0.0.0.0 as a destination is this machine too
        }
        return std::to_string(a >> 24) + "." + std::to_string((a >> 16) & 0xFFu) + "." +
               std::to_string((a >> 8) & 0xFFu) + "." + std::to_string(a & 0xFFu);
    };
    if (host == "localhost" ||
        (host.size() > 10 && host.compare(host.size() - 10, 10, ".localhost") == 0)) {
        return "loopback";
    }
    in_addr a4{};
    if (::inet_aton(host.c_str(), &a4) != 0) {
        return v4Key(ntohl(a4.s_addr));
    }
    in6_addr a6{};
    if (::inet_pton(AF_INET6, host.c_str(), &a6) == 1) {
        if (IN6_IS_ADDR_LOOPBACK(&a6) || IN6_IS_ADDR_UNSPECIFIED(&a6)) {
            return "loopback";
        }
        if (IN6_IS_ADDR_V4MAPPED(&a6)) {
            uint32_t v = 0;
            std::memcpy(&v, &a6.s6_addr[12], 4);
            return v4Key(ntohl(v));
        }
        char buf[INET6_ADDRSTRLEN] = {};
        ::inet_ntop(AF_INET6, &a6, buf, sizeof buf);
        return buf;
    }
    return host;  // a name other than localhost: not looked up (no DNS while loading a file)
}

}  // namespace

std::optional<std::string> vehicleNameProblem(std::string_view name) {
    const auto allowed = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
    };
    if (name.empty()) {
        return "a vehicle needs a name";
    }
    if (name.size() > kMaxVehicleNameLength) {
        return "the name '" + printableText(name) + "' is " + std::to_string(name.size()) +
               " characters long (at most " + std::to_string(kMaxVehicleNameLength) + ")";
    }
    for (char c : name) {
        if (static_cast<unsigned char>(c) >= 0x80 || !allowed(c)) {
            return "the name '" + printableText(name) + "' contains '" +
                   printableText(std::string_view(&c, 1)) +
                   "' (names use letters, digits, '_', '.' and '-')";
        }
    }
    if (name.front() == '.' || name.front() == '-') {
        return "the name '" + std::string(name) + "' must begin with a letter, a digit or '_'";
    }
    return std::nullopt;
}

std::string printableText(std::string_view text) {
    constexpr std::size_t kShown = 40;
    std::string out;
    std::size_t i = 0;
    for (; i < text.size() && out.size() < kShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            out += buf;
        }
    }
    if (i < text.size()) {
        out += "... (" + std::to_string(text.size()) + " characters)";
    }
    return out;
}

std::optional<std::string> endpointKey(std::string_view text) {
    const ns::radio::UriParseResult r = ns::radio::tryParseUri(text);
    if (!r.uri) {
        return std::nullopt;
    }
    const ns::radio::Uri& u = *r.uri;
    switch (u.scheme) {
        case ns::radio::UriScheme::Radio:
        case ns::radio::UriScheme::RadioBroadcast: {
            char buf[64];
            std::snprintf(buf, sizeof buf, "radio:%u/%d/%010llX", unsigned{u.channel},
                          static_cast<int>(u.data_rate),
                          static_cast<unsigned long long>(u.address));
            return std::string(buf) + (u.address_wildcard ? "*" : "");
        }
        case ns::radio::UriScheme::Udp:
            return "udp:" + hostKey(u.host) + ":" + std::to_string(u.port);
        case ns::radio::UriScheme::Usb:
            return "usb:" + std::to_string(u.usb_index);
    }
    return std::nullopt;
}

const VehicleSpec* Roster::find(std::string_view name) const {
    for (const VehicleSpec& v : vehicles) {
        if (v.name == name) {
            return &v;
        }
    }
    return nullptr;
}

const FirmwareParamSetting* VehicleSpec::firmwareParam(std::string_view param) const {
    for (const FirmwareParamSetting& p : firmware_params) {
        if (p.name == param) {
            return &p;
        }
    }
    return nullptr;
}

std::vector<const VehicleSpec*> Roster::enabled() const {
    std::vector<const VehicleSpec*> out;
    for (const VehicleSpec& v : vehicles) {
        if (v.enabled) {
            out.push_back(&v);
        }
    }
    return out;
}

std::string crazyswarmUri(int id, int channel) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "radio://0/%d/2M/E7E7E7E7%02X", channel, id & 0xFF);
    return buf;
}

namespace {

// What validateRoster() remembers of the entries before the one it checks.
struct Seen {
    std::set<std::string> names;
    std::map<std::string, std::size_t> endpoints;  // endpointKey -> entry
    std::map<int32_t, std::string> mocap;
    std::map<std::string, std::string> rigid_bodies;    // Motive name -> vehicle
    std::map<std::pair<int, int>, std::string> packed;  // (channel, low byte) -> name
};

void validateEntry(const Roster& roster, std::size_t i, Seen& seen) {
    const VehicleSpec& v = roster.vehicles[i];
    const auto fail = [i](const std::string& field, const std::string& why) {
        throw RosterError("roster: " + field + ": " + why, 0, field, static_cast<int>(i));
    };
    if (const auto why = vehicleNameProblem(v.name)) {
        fail("name", *why);
    }
    if (!seen.names.insert(v.name).second) {
        fail(v.name, "the name is used twice");
    }
    const ns::radio::UriParseResult r = ns::radio::tryParseUri(v.uri);
    if (!r.uri) {
        fail(v.name + ".uri", printableText(r.error));
    }
    if (r.uri->scheme == ns::radio::UriScheme::RadioBroadcast || r.uri->broadcast() ||
        r.uri->address_wildcard) {
        fail(v.name + ".uri", "a broadcast or wildcard URI cannot address one vehicle");
    }
    const std::string key = endpointKey(v.uri).value_or(v.uri);
    if (auto [it, fresh] = seen.endpoints.emplace(key, i); !fresh) {
        const VehicleSpec& first = roster.vehicles[it->second];
        fail(v.name + ".uri", v.uri + " reaches the same vehicle as " + first.name + "'s " +
                                  first.uri + " (docs/station.md, \"The roster\")");
    }
    if (!v.enabled) {
        return;
    }
    if (auto [it, fresh] = seen.mocap.emplace(v.mocap_id, v.name); !fresh) {
        fail(v.name + ".mocapId",
             std::to_string(v.mocap_id) + " is also " + it->second + "'s rigid body");
    }
    if (!v.rigid_body.empty()) {
        if (auto [it, fresh] = seen.rigid_bodies.emplace(v.rigid_body, v.name); !fresh) {
            fail(v.name + ".rigid_body",
                 "'" + printableText(v.rigid_body) + "' is also " + it->second + "'s rigid body");
        }
    }
    if (r.uri->isRadio()) {
        const auto packed = std::make_pair(int{r.uri->channel}, int(r.uri->address & 0xFFu));
        if (auto [it, fresh] = seen.packed.emplace(packed, v.name); !fresh) {
            fail(v.name + ".uri", "same channel and low address byte as " + it->second +
                                      ": packed poses could not tell them apart");
        }
    }
    if (!(v.mass_kg > 0.005f && v.mass_kg < 0.5f)) {
        fail(v.name + ".mass", "out of range");
    }
    if (!v.initial_position_m.allFinite()) {
        fail(v.name + ".initialPosition", "not finite");
    }
}

}  // namespace

void validateRoster(const Roster& roster) {
    if (roster.vehicles.size() > kMaxRosterVehicles) {
        throw RosterError("roster: " + std::to_string(roster.vehicles.size()) +
                              " vehicles; a roster holds at most " +
                              std::to_string(kMaxRosterVehicles),
                          0, "", static_cast<int>(kMaxRosterVehicles));
    }
    Seen seen;
    for (std::size_t i = 0; i < roster.vehicles.size(); ++i) {
        validateEntry(roster, i, seen);
    }
}

Roster parseRoster(const std::string& yaml_text, const std::string& source) {
    if (yaml_text.size() > kMaxFileBytes) {
        throw RosterError(source + ": " + std::to_string(yaml_text.size()) +
                              " bytes; a roster file is at most " +
                              std::to_string(kMaxFileBytes >> 20) + " MiB",
                          0, "");
    }
    YAML::Node root;
    try {
        root = YAML::Load(yaml_text);
    } catch (const YAML::DeepRecursion& e) {
        // yaml-cpp stops at 2000 levels and calls it "bad file".
        throw RosterError(
            source + ":" + std::to_string(e.mark.line + 1) + ": nested more than 2000 levels deep",
            e.mark.line + 1, "");
    } catch (const YAML::ParserException& e) {
        throw RosterError(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg,
                          e.mark.line + 1, "");
    }
    Parser p(source);
    Roster out = p.document(root);
    out.document_yaml = yaml_text;
    try {
        validateRoster(out);
    } catch (const RosterError& e) {
        p.relocate(e);
    }
    return out;
}

Roster loadRoster(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) {
        throw RosterError(path.string() + ": cannot open the file", 0, "");
    }
    // At most one byte past the limit: a huge file (or /dev/zero) is refused, not read whole.
    std::string text(kMaxFileBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return parseRoster(text, path.string());
}

}  // namespace ns::station
