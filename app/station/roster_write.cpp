// rosterToYaml and saveRoster (roster.hpp): a roster loaded from a file is written back as that
// file's document with only the roster's changes in it, so the keys and sections the station
// does not use (Crazyswarm2's firmware_logging, robot_types, all, ...) survive an edit.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>

#include "app/station/roster.hpp"
#include "app/station/roster_file.hpp"

namespace ns::station {
namespace {

// Shortest text that reads back as the same float.
std::string floatText(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    if (s.find_first_of(".eEn") == std::string::npos) {
        s += ".0";  // stays a float to a reader that guesses types
    }
    return s;
}

std::string doubleText(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

YAML::Node floatList(std::initializer_list<float> values) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (float v : values) {
        n.push_back(floatText(v));
    }
    n.SetStyle(YAML::EmitterStyle::Flow);
    return n;
}

// Looked up through a const node: yaml-cpp's non-const operator[] adds the key it looks for.
bool hasKey(const YAML::Node& m, const char* key) {
    return m[key].IsDefined();
}

// `value` under the spelling of `keys` the entry already uses (else the first), the other
// spellings removed: an edit keeps the file's camelCase or snake_case.
template <class T>
void setKey(YAML::Node& m, std::initializer_list<const char*> keys, const T& value) {
    std::string use = *keys.begin();
    for (const char* k : keys) {
        if (hasKey(m, k)) {
            use = k;
            break;
        }
    }
    for (const char* k : keys) {
        if (k != use && hasKey(m, k)) {
            m.remove(k);
        }
    }
    m[use] = value;
}

void removeKeys(YAML::Node& m, std::initializer_list<const char*> keys) {
    for (const char* k : keys) {
        if (hasKey(m, k)) {
            m.remove(k);
        }
    }
}

template <class T>
void setOrRemove(YAML::Node& m, std::initializer_list<const char*> keys, bool set, const T& value) {
    if (set) {
        setKey(m, keys, value);
    } else {
        removeKeys(m, keys);
    }
}

// The vehicle's own firmware_params (not those of `all` or its type) as {group: {name: v}}.
YAML::Node ownFirmwareParams(const VehicleSpec& v) {
    YAML::Node groups(YAML::NodeType::Map);
    for (const FirmwareParamSetting& p : v.firmware_params) {
        if (p.origin == "all" || p.origin.rfind("robot_types.", 0) == 0) {
            continue;
        }
        const auto dot = p.name.find('.');
        groups[p.name.substr(0, dot)][p.name.substr(dot + 1)] = doubleText(p.value);
    }
    return groups;
}

// Every field of a vehicle the station knows, into a fresh entry (the layout of a new file).
YAML::Node freshEntry(const VehicleSpec& v) {
    YAML::Node m(YAML::NodeType::Map);
    m["enabled"] = v.enabled;
    m["uri"] = v.uri;
    m["mocap_id"] = v.mocap_id;
    const ns::Vec3& p = v.initial_position_m;
    m["initial_position"] = floatList({p.x(), p.y(), p.z()});
    if (v.has_marker_calibration) {
        m["marker_calibration"] = floatList({v.q_bm.w(), v.q_bm.x(), v.q_bm.y(), v.q_bm.z()});
    }
    if (v.has_mass) {
        m["mass"] = floatText(v.mass_kg);
    }
    if (!v.type.empty()) {
        m["type"] = v.type;
    }
    if (!v.rigid_body.empty()) {
        m["rigid_body"] = v.rigid_body;
    }
    if (!v.vrpn.empty()) {
        m["vrpn"] = v.vrpn;
    }
    if (v.vrpn_sensor != 0) {
        m["vrpn_sensor"] = v.vrpn_sensor;
    }
    if (const YAML::Node own = ownFirmwareParams(v); own.size() > 0) {
        m["firmware_params"] = own;
    }
    return m;
}

// The fields of `v` that differ from `was` (the vehicle as loaded) into its loaded entry `m`;
// everything else in `m` stays as the file had it.
void editEntry(YAML::Node& m, const VehicleSpec& v, const VehicleSpec& was) {
    if (v.enabled != was.enabled) {
        setKey(m, {"enabled"}, v.enabled);
    }
    if (v.uri != was.uri) {
        setKey(m, {"uri"}, v.uri);
    }
    // Without the key the id follows the URI's low byte: a new URI needs the id written.
    if (v.mocap_id != was.mocap_id ||
        (v.uri != was.uri && !hasKey(m, "mocap_id") && !hasKey(m, "mocapId"))) {
        setKey(m, {"mocap_id", "mocapId"}, v.mocap_id);
    }
    if (v.initial_position_m != was.initial_position_m) {
        const ns::Vec3& p = v.initial_position_m;
        setKey(m, {"initial_position", "initialPosition"}, floatList({p.x(), p.y(), p.z()}));
    }
    if (v.has_marker_calibration != was.has_marker_calibration ||
        v.q_bm.coeffs() != was.q_bm.coeffs()) {
        setOrRemove(m, {"marker_calibration", "markerCalibration"}, v.has_marker_calibration,
                    floatList({v.q_bm.w(), v.q_bm.x(), v.q_bm.y(), v.q_bm.z()}));
    }
    if (v.has_mass != was.has_mass || v.mass_kg != was.mass_kg) {
        setOrRemove(m, {"mass", "nominal_mass", "nominalMass"}, v.has_mass, floatText(v.mass_kg));
    }
    if (v.type != was.type) {
        setOrRemove(m, {"type"}, !v.type.empty(), v.type);
    }
    if (v.rigid_body != was.rigid_body) {
        setOrRemove(m, {"rigid_body", "rigidBody"}, !v.rigid_body.empty(), v.rigid_body);
    }
    if (v.vrpn != was.vrpn) {
        setOrRemove(m, {"vrpn"}, !v.vrpn.empty(), v.vrpn);
    }
    if (v.vrpn_sensor != was.vrpn_sensor) {
        setOrRemove(m, {"vrpn_sensor", "vrpnSensor"}, v.vrpn_sensor != 0, v.vrpn_sensor);
    }
}

YAML::Node mocapNode(const MocapSettings& m) {
    YAML::Node n(YAML::NodeType::Map);
    n["type"] = m.type;
    n["hostname"] = m.server_address;
    n["interface_ip"] = m.local_address;
    n["transmission"] = m.multicast ? "multicast" : "unicast";
    n["multicast_group"] = m.multicast_group;
    n["port_command"] = m.command_port;
    n["port_data"] = m.data_port;
    n["port_vrpn"] = m.vrpn_port;
    n["up_axis"] = m.y_up ? "y" : "z";
    n["scale"] = m.scale;
    return n;
}

// The document a roster was loaded from and the roster it gave; none for a roster built in
// code, or a document that no longer loads (then everything is written fresh).
struct LoadedDocument {
    YAML::Node root;
    std::optional<Roster> roster;
};

LoadedDocument loadedDocument(const std::string& text) {
    LoadedDocument d;
    if (!text.empty()) {
        try {
            d.roster = parseRoster(text, "loaded");
            d.root = YAML::Load(text);
        } catch (const std::exception&) {
            d.roster.reset();
        }
    }
    if (!d.roster || !d.root.IsMap()) {
        d.root = YAML::Node(YAML::NodeType::Map);
        d.roster.reset();
    }
    return d;
}

}  // namespace

std::string rosterToYaml(const Roster& roster) {
    LoadedDocument doc = loadedDocument(roster.document_yaml);
    const YAML::Node& croot = doc.root;
    // A v1 list's entries have other keys (id, channel): they are written fresh.
    const bool v1 = croot["crazyflies"].IsDefined();
    std::map<std::string, YAML::Node> entries;  // source key -> its loaded entry
    if (const YAML::Node robots = croot["robots"]; robots && robots.IsMap()) {
        for (auto it = robots.begin(); it != robots.end(); ++it) {
            entries.emplace(it->first.Scalar(), it->second);
        }
    }
    YAML::Node robots(YAML::NodeType::Map);
    for (const VehicleSpec& v : roster.vehicles) {
        const VehicleSpec* was = doc.roster && !v1 && entries.count(v.source_key)
                                     ? doc.roster->find(v.source_key)
                                     : nullptr;
        if (was == nullptr) {
            robots[v.name] = freshEntry(v);
            continue;
        }
        YAML::Node m = YAML::Clone(entries.at(v.source_key));
        editEntry(m, v, *was);
        robots[v.name] = m;
    }
    if (v1) {
        doc.root.remove("crazyflies");
    }
    doc.root["robots"] = robots;
    if (!doc.roster || roster.mocap != doc.roster->mocap) {
        removeKeys(doc.root, {"motion_capture", "mocap"});
        if (roster.mocap) {
            doc.root["motion_capture"] = mocapNode(*roster.mocap);
        }
    }
    YAML::Emitter out;
    out << doc.root;
    return std::string(out.c_str()) + "\n";
}

void replaceRosterFile(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.flush();
        if (!f) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw RosterError(path.string() + ": cannot write the file", 0, "file");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw RosterError(path.string() + ": cannot replace the file: " + ec.message(), 0, "file");
    }
}

std::string saveRoster(const Roster& roster, const std::filesystem::path& path) {
    validateRoster(roster);
    if (roster.vehicles.empty()) {
        // parseRoster() refuses a file without vehicles; never write one.
        throw RosterError("roster: no vehicles to save", 0, "");
    }
    const std::string text = rosterToYaml(roster);
    // What is written must load: an edit can break a rule only the whole file knows (a type
    // that robot_types does not define). The error names the line of the new text.
    parseRoster(text, path.string());
    replaceRosterFile(path, text);
    return text;
}

}  // namespace ns::station
