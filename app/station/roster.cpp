#include "app/station/roster.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace station {
namespace {

class Parser {
public:
    explicit Parser(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                           const std::string& why) const {
        const int line = at.IsDefined() ? at.Mark().line + 1 : 0;
        std::string where = source_;
        if (line > 0) {
            where += ":" + std::to_string(line);
        }
        throw RosterError(where + ": " + field + ": " + why, line, field);
    }

    // The first of the spellings that is present.
    static YAML::Node get(const YAML::Node& map, std::initializer_list<const char*> keys,
                          std::string* which = nullptr) {
        for (const char* k : keys) {
            if (YAML::Node n = map[k]) {
                if (which != nullptr) {
                    *which = k;
                }
                return n;
            }
        }
        return YAML::Node(YAML::NodeType::Undefined);
    }

    double number(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected a number");
        }
        try {
            const double v = n.as<double>();
            if (!std::isfinite(v)) {
                fail(n, field, "expected a finite number, got '" + n.Scalar() + "'");
            }
            return v;
        } catch (const YAML::Exception&) {
            fail(n, field, "expected a number, got '" + n.Scalar() + "'");
        }
    }

    long integer(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected an integer");
        }
        try {
            return n.as<long>();
        } catch (const YAML::Exception&) {
            fail(n, field, "expected an integer, got '" + n.Scalar() + "'");
        }
    }

    bool boolean(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected true or false");
        }
        try {
            return n.as<bool>();
        } catch (const YAML::Exception&) {
            fail(n, field, "expected true or false, got '" + n.Scalar() + "'");
        }
    }

    std::string text(const YAML::Node& n, const std::string& field) const {
        if (!n.IsScalar()) {
            fail(n, field, "expected a string");
        }
        return n.Scalar();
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
            for (auto it = n.begin(); it != n.end(); ++it) {
                const std::string k = it->first.Scalar();
                if (k != "roll" && k != "pitch" && k != "yaw") {
                    fail(it->first, field + "." + k, "unknown key (roll, pitch, yaw in rad)");
                }
            }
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

    // Station additions shared by both layouts.
    void extras(const YAML::Node& m, const std::string& prefix, VehicleSpec& v,
                bool& has_mocap) const {
        std::string key;
        if (YAML::Node n = get(m, {"mocapId", "mocap_id"}, &key)) {
            const long id = integer(n, prefix + "." + key);
            if (id < 0 || id > 0x7FFFFFFF) {
                fail(n, prefix + "." + key, "must be a non-negative 32-bit id");
            }
            v.mocapId = static_cast<int32_t>(id);
            has_mocap = true;
        }
        if (YAML::Node n = get(m, {"markerCalibration", "marker_calibration"}, &key)) {
            v.q_bm = markerCalibration(n, prefix + "." + key);
            v.hasMarkerCalibration = true;
        }
        if (YAML::Node n = get(m, {"mass", "nominal_mass", "nominalMass"}, &key)) {
            const double kg = number(n, prefix + "." + key);
            if (kg < 0.005 || kg > 0.5) {
                fail(n, prefix + "." + key, "mass in kg must be within 0.005 .. 0.5");
            }
            v.mass_kg = static_cast<float>(kg);
            v.hasMass = true;
        }
        if (YAML::Node n = m["enabled"]) {
            v.enabled = boolean(n, prefix + ".enabled");
        }
        if (YAML::Node n = m["type"]) {
            v.type = text(n, prefix + ".type");
        }
        if (YAML::Node n = m["uri"]) {
            v.uri = text(n, prefix + ".uri");
            const radio::UriParseResult r = radio::tryParseUri(v.uri);
            if (!r.uri) {
                fail(n, prefix + ".uri", r.error);
            }
        }
    }

    static int32_t lowAddressByte(const std::string& uri) {
        const radio::UriParseResult r = radio::tryParseUri(uri);
        if (r.uri && r.uri->isRadio()) {
            return static_cast<int32_t>(r.uri->address & 0xFFu);
        }
        return -1;
    }

    void version1(const YAML::Node& list, Roster& out) const {
        if (!list.IsSequence()) {
            fail(list, "crazyflies", "expected a list of vehicles");
        }
        for (std::size_t i = 0; i < list.size(); ++i) {
            const YAML::Node m = list[i];
            const std::string prefix = "crazyflies[" + std::to_string(i) + "]";
            if (!m.IsMap()) {
                fail(m, prefix, "expected a map with id, channel, initialPosition");
            }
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
            if (YAML::Node p = get(m, {"initialPosition", "initial_position"}, &key)) {
                v.initialPosition_m = vec3(p, prefix + "." + key);
            } else {
                fail(m, prefix + ".initialPosition", "missing");
            }
            v.name = "cf" + std::to_string(id);
            if (YAML::Node n = m["name"]) {
                v.name = text(n, prefix + ".name");
            }
            v.uri = crazyswarmUri(static_cast<int>(id), static_cast<int>(channel));
            bool has_mocap = false;
            extras(m, prefix, v, has_mocap);
            if (!has_mocap) {
                v.mocapId = static_cast<int32_t>(id);
            }
            out.vehicles.push_back(std::move(v));
            lines_.push_back(m.Mark().line + 1);
        }
    }

    void version2(const YAML::Node& robots, Roster& out) const {
        if (!robots.IsMap()) {
            fail(robots, "robots", "expected a map of vehicle name to settings");
        }
        for (auto it = robots.begin(); it != robots.end(); ++it) {
            const std::string name = it->first.Scalar();
            const YAML::Node m = it->second;
            const std::string prefix = "robots." + name;
            if (!m.IsMap()) {
                fail(m.IsDefined() ? m : it->first, prefix,
                     "expected a map with uri, initial_position");
            }
            VehicleSpec v;
            v.name = name;
            if (!m["uri"]) {
                fail(it->first, prefix + ".uri", "missing");
            }
            std::string key;
            if (YAML::Node p = get(m, {"initial_position", "initialPosition"}, &key)) {
                v.initialPosition_m = vec3(p, prefix + "." + key);
            } else {
                fail(it->first, prefix + ".initial_position", "missing");
            }
            bool has_mocap = false;
            extras(m, prefix, v, has_mocap);
            if (!has_mocap) {
                const int32_t low = lowAddressByte(v.uri);
                if (low < 0) {
                    fail(m["uri"], prefix + ".mocap_id",
                         "needed for a vehicle without a radio address");
                }
                v.mocapId = low;
            }
            out.vehicles.push_back(std::move(v));
            lines_.push_back(it->first.Mark().line + 1);
        }
    }

    mutable std::vector<int> lines_;

private:
    std::string source_;
};

}  // namespace

const VehicleSpec* Roster::find(std::string_view name) const {
    for (const VehicleSpec& v : vehicles) {
        if (v.name == name) {
            return &v;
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

void validateRoster(const Roster& roster) {
    const auto fail = [](const std::string& field, const std::string& why) {
        throw RosterError("roster: " + field + ": " + why, 0, field);
    };
    std::set<std::string> names, uris;
    std::map<int32_t, std::string> mocap;
    std::map<std::pair<int, int>, std::string> packed;  // (channel, low byte) -> name
    for (const VehicleSpec& v : roster.vehicles) {
        if (v.name.empty()) {
            fail("name", "a vehicle has no name");
        }
        if (!names.insert(v.name).second) {
            fail(v.name, "the name is used twice");
        }
        const radio::UriParseResult r = radio::tryParseUri(v.uri);
        if (!r.uri) {
            fail(v.name + ".uri", r.error);
        }
        if (r.uri->scheme == radio::UriScheme::RadioBroadcast || r.uri->broadcast()) {
            fail(v.name + ".uri", "a broadcast URI cannot address one vehicle");
        }
        if (!uris.insert(radio::formatUri(*r.uri)).second) {
            fail(v.name + ".uri", v.uri + " is used by another vehicle");
        }
        if (!v.enabled) {
            continue;
        }
        if (auto [it, fresh] = mocap.emplace(v.mocapId, v.name); !fresh) {
            fail(v.name + ".mocapId",
                 std::to_string(v.mocapId) + " is also " + it->second + "'s rigid body");
        }
        if (r.uri->isRadio()) {
            const auto key = std::make_pair(int{r.uri->channel}, int(r.uri->address & 0xFFu));
            if (auto [it, fresh] = packed.emplace(key, v.name); !fresh) {
                fail(v.name + ".uri", "same channel and low address byte as " + it->second +
                                          ": packed poses could not tell them apart");
            }
        }
        if (!(v.mass_kg > 0.005f && v.mass_kg < 0.5f)) {
            fail(v.name + ".mass", "out of range");
        }
        if (!v.initialPosition_m.allFinite()) {
            fail(v.name + ".initialPosition", "not finite");
        }
    }
}

Roster parseRoster(const std::string& yaml_text, const std::string& source) {
    YAML::Node root;
    try {
        root = YAML::Load(yaml_text);
    } catch (const YAML::ParserException& e) {
        throw RosterError(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg,
                          e.mark.line + 1, "");
    }
    Parser p(source);
    if (!root.IsMap()) {
        throw RosterError(source + ": expected a map with 'crazyflies' or 'robots'", 0, "");
    }
    Roster out;
    if (YAML::Node v1 = root["crazyflies"]) {
        p.version1(v1, out);
    } else if (YAML::Node v2 = root["robots"]) {
        p.version2(v2, out);
    } else {
        throw RosterError(source +
                              ": neither 'crazyflies' (Crazyswarm) nor 'robots' "
                              "(Crazyswarm2) is there",
                          1, "crazyflies");
    }
    try {
        validateRoster(out);
    } catch (const RosterError& e) {
        // Point at the entry the problem is about.
        for (std::size_t i = 0; i < out.vehicles.size(); ++i) {
            const std::string& n = out.vehicles[i].name;
            const bool about = e.field() == n || e.field().rfind(n + ".", 0) == 0;
            if (about && i < p.lines_.size()) {
                const std::string msg = e.what();
                const std::string stripped = msg.rfind("roster: ", 0) == 0 ? msg.substr(8) : msg;
                throw RosterError(source + ":" + std::to_string(p.lines_[i]) + ": " + stripped,
                                  p.lines_[i], e.field());
            }
        }
        throw RosterError(source + ": " + std::string(e.what()).substr(8), 0, e.field());
    }
    return out;
}

Roster loadRoster(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) {
        throw RosterError(path.string() + ": cannot open the file", 0, "");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseRoster(text.str(), path.string());
}

}  // namespace station

namespace station {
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

void floats(YAML::Emitter& out, std::initializer_list<float> values) {
    out << YAML::Flow << YAML::BeginSeq;
    for (float v : values) {
        out << floatText(v);
    }
    out << YAML::EndSeq;
}

}  // namespace

std::string rosterToYaml(const Roster& roster) {
    YAML::Emitter out;
    out << YAML::BeginMap << YAML::Key << "robots" << YAML::Value << YAML::BeginMap;
    for (const VehicleSpec& v : roster.vehicles) {
        out << YAML::Key << v.name << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "enabled" << YAML::Value << v.enabled;
        out << YAML::Key << "uri" << YAML::Value << v.uri;
        out << YAML::Key << "mocap_id" << YAML::Value << v.mocapId;
        out << YAML::Key << "initial_position" << YAML::Value;
        floats(out, {v.initialPosition_m.x(), v.initialPosition_m.y(), v.initialPosition_m.z()});
        if (v.hasMarkerCalibration) {
            out << YAML::Key << "marker_calibration" << YAML::Value;
            floats(out, {v.q_bm.w(), v.q_bm.x(), v.q_bm.y(), v.q_bm.z()});
        }
        if (v.hasMass) {
            out << YAML::Key << "mass" << YAML::Value << floatText(v.mass_kg);
        }
        if (!v.type.empty()) {
            out << YAML::Key << "type" << YAML::Value << v.type;
        }
        out << YAML::EndMap;
    }
    out << YAML::EndMap << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

void saveRoster(const Roster& roster, const std::filesystem::path& path) {
    validateRoster(roster);
    const std::string text = rosterToYaml(roster);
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

}  // namespace station
