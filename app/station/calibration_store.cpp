#include "app/station/calibration_store.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace ns::station {

void saveFrameCorrection(const std::filesystem::path& path, const ns::Quat& q_in) {
    const ns::Quat q = q_in.normalized();
    if (!q.coeffs().allFinite()) {
        throw std::runtime_error("frame correction: not a rotation");
    }
    const double tilt_deg =
        2.0 *
        std::atan2(static_cast<double>(q.vec().norm()), std::fabs(static_cast<double>(q.w()))) *
        180.0 / 3.14159265358979;
    YAML::Emitter out;
    out << YAML::Comment("nanoswarm: rotation applied to every mocap frame (I_V onto gravity)");
    out << YAML::BeginMap;
    out << YAML::Key << "frame_correction" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << static_cast<double>(q.w()) << static_cast<double>(q.x()) << static_cast<double>(q.y())
        << static_cast<double>(q.z()) << YAML::EndSeq;
    out << YAML::Key << "tilt_deg" << YAML::Value << tilt_deg;
    out << YAML::EndMap;
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream f(tmp, std::ios::trunc);
        f << out.c_str() << "\n";
        if (!f) {
            throw std::runtime_error("frame correction: cannot write " + tmp.string());
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error("frame correction: cannot replace " + path.string());
    }
}

std::optional<ns::Quat> loadFrameCorrection(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        return std::nullopt;
    }
    const std::string where = path.string();
    YAML::Node root;
    try {
        root = YAML::LoadFile(where);
    } catch (const YAML::Exception& e) {
        throw std::runtime_error(where + ": not YAML: " + e.what());
    }
    const YAML::Node q = root.IsMap() ? root["frame_correction"] : YAML::Node();
    if (!q || !q.IsSequence() || q.size() != 4) {
        throw std::runtime_error(where + ": frame_correction must be [w, x, y, z]");
    }
    double c[4];
    for (std::size_t i = 0; i < 4; ++i) {
        try {
            c[i] = q[i].as<double>();
        } catch (const YAML::Exception&) {
            throw std::runtime_error(where + ": frame_correction[" + std::to_string(i) +
                                     "] is not a number");
        }
        if (!std::isfinite(c[i])) {
            throw std::runtime_error(where + ": frame_correction is not finite");
        }
    }
    const double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    if (std::fabs(n - 1.0) > 1e-3) {
        throw std::runtime_error(where + ": frame_correction is not a unit quaternion");
    }
    return ns::Quat(static_cast<float>(c[0] / n), static_cast<float>(c[1] / n),
                    static_cast<float>(c[2] / n), static_cast<float>(c[3] / n));
}

std::filesystem::path frameCorrectionPathFor(const std::filesystem::path& roster) {
    std::filesystem::path p = roster.parent_path() / roster.stem();
    p += ".mocap-alignment.yaml";
    return p;
}

}  // namespace ns::station
