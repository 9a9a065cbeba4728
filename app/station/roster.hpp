#pragma once
// The swarm model's static part: which vehicles there are, how to reach them, which rigid body
// the motion capture tracks them as, where they start, their marker calibration q_bm and
// nominal mass. Loaded from a Crazyswarm-style crazyflies.yaml, either layout:
//
//   Crazyswarm (v1)                          Crazyswarm2
//   crazyflies:                              robots:
//     - id: 1                                  cf1:
//       channel: 80                              enabled: true
//       initialPosition: [0.0, 0.0, 0.0]         uri: radio://0/80/2M/E7E7E7E701
//       type: default                            initial_position: [0.0, 0.0, 0.0]
//                                                type: cf21
//
// v1 builds the URI as Crazyswarm does, radio://0/<channel>/2M/E7E7E7E7<id as 2 hex digits>,
// unless `uri` is given. Both layouts accept the station's additions (camelCase or snake_case):
//   mocapId / mocap_id                 rigid-body id in the mocap stream (default: v1 `id`, or
//                                      the low address byte)
//   markerCalibration / marker_calibration
//                                      q_bm as {roll, pitch, yaw} in rad or [w, x, y, z]
//   mass / nominal_mass                kg (default 0.034, the paper's vehicle)
//   enabled                            false: listed, never connected
//   name                               v1 only (default "cf<id>")
// A bad file raises RosterError naming the line and the field.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/math/types.hpp"

namespace station {

class RosterError : public std::runtime_error {
public:
    RosterError(const std::string& what, int line, std::string field)
        : std::runtime_error(what), line_(line), field_(std::move(field)) {}
    int line() const { return line_; }  // 1-based; 0 when the error is not tied to a line
    const std::string& field() const { return field_; }

private:
    int line_;
    std::string field_;
};

inline constexpr float kDefaultMass_kg = 0.034f;  // paper section 4

struct VehicleSpec {
    std::string name;
    std::string uri;
    int32_t mocapId = 0;
    ns::Vec3 initialPosition_m = ns::Vec3::Zero();
    ns::Quat q_bm = ns::Quat::Identity();
    bool hasMarkerCalibration = false;  // false: leave the vehicle's own q_bm params alone
    float mass_kg = kDefaultMass_kg;
    bool hasMass = false;  // false: leave veh.mass alone
    bool enabled = true;
    std::string type;
};

struct Roster {
    std::vector<VehicleSpec> vehicles;

    const VehicleSpec* find(std::string_view name) const;
    std::vector<const VehicleSpec*> enabled() const;
};

// `source` names the file in messages ("crazyflies.yaml:7: ...").
Roster parseRoster(const std::string& yaml_text, const std::string& source = "roster");
Roster loadRoster(const std::filesystem::path& path);

// Checks that can fail on a roster built in code as well: unique names, URIs and mocap ids,
// parseable URIs, distinct packed ids (low address byte) on each radio channel, sane masses.
// Throws RosterError (line 0).
void validateRoster(const Roster& roster);

// The roster as a Crazyswarm2-style crazyflies.yaml (`robots:` map, snake_case keys; every
// field written out, q_bm as [w, x, y, z] and mass only when set) that parseRoster() reads back
// equal. Comments and the v1 layout of a loaded file are not preserved.
std::string rosterToYaml(const Roster& roster);
// validateRoster() first (throws RosterError), then writes a temporary file beside `path` and
// renames it over, so a failed save leaves the old file whole. Throws RosterError (line 0,
// field "file") when the file cannot be written.
void saveRoster(const Roster& roster, const std::filesystem::path& path);

// Crazyswarm's URI for v1 entries.
std::string crazyswarmUri(int id, int channel);

}  // namespace station
