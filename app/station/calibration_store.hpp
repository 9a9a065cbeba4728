#pragma once
// The mocap frame correction (frame alignment, docs/calibration.md) on disk: the roster has no
// place for a station-wide rotation, so it lives in a small YAML file of its own, by default
// beside the roster (frameCorrectionPathFor).
//
//   # nanoswarm: rotation applied to every mocap frame (I_V onto gravity)
//   frame_correction: [w, x, y, z]
//   tilt_deg: 0.5
#include <filesystem>
#include <optional>

#include "core/math/types.hpp"

namespace ns::station {

// Writes a temporary file and renames it over `path`. Throws std::runtime_error on failure.
void saveFrameCorrection(const std::filesystem::path& path, const ns::Quat& q);
// nullopt when the file does not exist; throws std::runtime_error naming the file and the problem
// for a file that exists but is not a unit quaternion in this format.
std::optional<ns::Quat> loadFrameCorrection(const std::filesystem::path& path);
// <roster stem>.mocap-alignment.yaml beside the roster.
std::filesystem::path frameCorrectionPathFor(const std::filesystem::path& roster);

}  // namespace ns::station
