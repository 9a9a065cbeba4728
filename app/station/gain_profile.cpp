#include "app/station/gain_profile.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace ns::station {

namespace {

constexpr const char* kFormat = "nanoswarm-gain-profile";
constexpr int kVersion = 1;

int lineOf(const YAML::Node& n) {
    return n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw GainProfileError(path.string() + ": cannot be opened");
    }
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) {
        throw GainProfileError(path.string() + ": read error");
    }
    return s.str();
}

}  // namespace

std::string GainProfileLoad::describeIssues() const {
    std::string out;
    for (const GainProfileIssue& i : issues) {
        if (!out.empty()) {
            out += "\n";
        }
        out += (i.line > 0 ? "line " + std::to_string(i.line) + ": " : std::string()) + i.message;
    }
    return out;
}

std::string gainProfileToYaml(const GainProfile& profile) {
    YAML::Emitter out;
    out.SetDoublePrecision(9);  // a float survives the round trip
    out << YAML::BeginMap;
    out << YAML::Key << "format" << YAML::Value << kFormat;
    out << YAML::Key << "version" << YAML::Value << kVersion;
    out << YAML::Key << "name" << YAML::Value << profile.name;
    if (!profile.description.empty()) {
        out << YAML::Key << "description" << YAML::Value << profile.description;
    }
    out << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
    for (const auto& [name, value] : profile.values) {
        out << YAML::Key << name << YAML::Value << value;
    }
    out << YAML::EndMap << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

void saveGainProfile(const GainProfile& profile, const std::filesystem::path& path) {
    const std::string text = gainProfileToYaml(profile);
    // Written beside and renamed, so a crash mid-save leaves the old profile intact.
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) {
            throw GainProfileError(path.string() + ": cannot be written");
        }
        f << text;
        f.flush();
        if (!f) {
            throw GainProfileError(path.string() + ": write error");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw GainProfileError(path.string() + ": cannot be written (" + ec.message() + ")");
    }
}

GainProfileLoad gainProfileFromYaml(const std::string& text, const ParamCatalog& catalog) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw GainProfileError("not valid YAML: " + std::string(e.what()));
    }
    if (!root.IsMap()) {
        throw GainProfileError("not a gain profile (expected a map with `params`)");
    }
    if (const YAML::Node f = root["format"]; f && (!f.IsScalar() || f.Scalar() != kFormat)) {
        throw GainProfileError("line " + std::to_string(lineOf(f)) + ": format is not " + kFormat);
    }
    if (const YAML::Node v = root["version"]) {
        int version = 0;
        try {
            version = v.as<int>();
        } catch (const YAML::Exception&) {
            version = -1;
        }
        if (version != kVersion) {
            throw GainProfileError("line " + std::to_string(lineOf(v)) + ": unsupported version " +
                                   (v.IsScalar() ? v.Scalar() : std::string("?")));
        }
    }
    const YAML::Node params = root["params"];
    if (!params || !params.IsMap()) {
        throw GainProfileError("not a gain profile: `params` (a map of group.name: value) is " +
                               std::string(params ? "not a map" : "missing"));
    }
    GainProfileLoad r;
    if (const YAML::Node n = root["name"]; n && n.IsScalar()) {
        r.profile.name = n.Scalar();
    }
    if (const YAML::Node d = root["description"]; d && d.IsScalar()) {
        r.profile.description = d.Scalar();
    }
    for (const auto& kv : params) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
        const int line = lineOf(kv.first);
        const auto issue = [&](const std::string& why) {
            r.issues.push_back({key, line, key + ": " + why});
        };
        const CatalogParam* e = catalog.find(key);
        if (e == nullptr) {
            issue("no such parameter");
            continue;
        }
        if (!kv.second.IsScalar()) {
            issue("the value is not a number");
            continue;
        }
        double value = 0.0;
        const std::string& s = kv.second.Scalar();
        if (e->integer && (s == "true" || s == "false")) {
            value = s == "true" ? 1.0 : 0.0;
        } else {
            try {
                value = kv.second.as<double>();
            } catch (const YAML::Exception&) {
                issue("`" + s + "` is not a number");
                continue;
            }
        }
        if (const auto why = catalog.checkWrite(key, value)) {
            r.issues.push_back({key, line, *why});
            continue;
        }
        r.profile.values.emplace_back(key, value);
    }
    return r;
}

GainProfileLoad loadGainProfile(const std::filesystem::path& path, const ParamCatalog& catalog) {
    const std::string text = readText(path);
    try {
        return gainProfileFromYaml(text, catalog);
    } catch (const GainProfileError& e) {
        throw GainProfileError(path.string() + ": " + e.what());
    }
}

}  // namespace ns::station
