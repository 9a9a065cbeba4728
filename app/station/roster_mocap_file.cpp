#include "app/station/roster_mocap_file.hpp"

#include "app/station/roster_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace ns::station {
namespace {

// Crazyswarm2's length_unit for the three scales it names; any other factor as `scale`.
std::optional<const char*> lengthUnit(double scale) {
    if (scale == 1.0) {
        return "m";
    }
    if (scale == 0.01) {
        return "cm";
    }
    if (scale == 0.001) {
        return "mm";
    }
    return std::nullopt;
}

void setLength(YAML::Node& m, double scale) {
    const auto unit = lengthUnit(scale);
    if (unit && !m["scale"]) {
        m["length_unit"] = *unit;
        return;
    }
    m.remove("length_unit");
    m["scale"] = scale;
}

void setSection(YAML::Node& m, const MocapSettings& s) {
    m["type"] = s.type;
    m["hostname"] = s.server_address;
    m["interface_ip"] = s.local_address;
    m["transmission"] = s.multicast ? "multicast" : "unicast";
    m[m["multicast_address"] ? "multicast_address" : "multicast_group"] = s.multicast_group;
    m["port_command"] = s.command_port;
    m["port_data"] = s.data_port;
    m["port_vrpn"] = s.vrpn_port;
    m["up_axis"] = s.y_up ? "y" : "z";
    setLength(m, s.scale);
}

}  // namespace

std::string withMocapSettings(const std::string& yaml_text, const MocapSettings& settings,
                              const std::string& source) {
    parseRoster(yaml_text, source);  // a file that does not load is not edited
    YAML::Node root = YAML::Load(yaml_text);
    const char* key = root["mocap"] && !root["motion_capture"] ? "mocap" : "motion_capture";
    YAML::Node section = root[key];
    if (!section.IsMap()) {
        section = YAML::Node(YAML::NodeType::Map);
    }
    setSection(section, settings);
    root[key] = section;
    YAML::Emitter out;
    out << root;
    std::string text = std::string(out.c_str()) + "\n";
    parseRoster(text, source);  // what is written loads, or nothing is written
    return text;
}

void saveMocapSettings(const std::filesystem::path& path, const MocapSettings& settings) {
    std::string text;
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            throw RosterError(path.string() + ": cannot open the file", 0, "file");
        }
        std::ostringstream buf;
        buf << in.rdbuf();
        text = withMocapSettings(buf.str(), settings, path.string());
    }
    replaceRosterFile(path, text);
}

}  // namespace ns::station
