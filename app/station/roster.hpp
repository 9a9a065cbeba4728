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
//   rigidBody / rigid_body             Motive's rigid-body name (NatNet model definitions)
//   enabled                            false: listed, never connected
//   name                               v1 only (default "cf<id>")
// Crazyswarm2's robot_types and all sections are honoured as its server applies them
// (crazyflie/src/crazyflie_server.cpp in IMRCLab/crazyswarm2; docs/station.md, "The roster"):
//   firmware_params   {group: {name: value}} in all, robot_types.<type> and robots.<name>,
//                     merged per parameter with all < robot_type < robot; written at connect
//                     (v1 entries' firmwareParams likewise)
//   battery           robot_types.<type>.battery.voltage_warning / voltage_critical (V): the
//                     swarm table's battery warning and critical levels for that type
//   reference_frame   all < robot_type < robot, kept for display (poses are always the mocap
//                     frame here)
//   type              must name an entry of robot_types when the file has that section
// Other Crazyswarm keys (fileversion, firmware_logging, motion_capture tracking/marker/
// dynamics of a type, big_quad, connection, all.broadcasts) are accepted and not used; they
// stay in the file when the roster editor saves it (rosterToYaml). Any other key of a robot
// is an error naming its line and the closest known key.
// A bad file raises RosterError naming the line and the field.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/math/types.hpp"

namespace ns::station {

class RosterError : public std::runtime_error {
public:
    RosterError(const std::string& what, int line, std::string field, int vehicle = -1)
        : std::runtime_error(what), line_(line), field_(std::move(field)), vehicle_(vehicle) {}
    int line() const { return line_; }  // 1-based; 0 when the error is not tied to a line
    const std::string& field() const { return field_; }
    // validateRoster(): index of the entry at fault (of a clash, the later one); -1 when none.
    int vehicle() const { return vehicle_; }

private:
    int line_;
    std::string field_;
    int vehicle_;
};

inline constexpr float kDefaultMass_kg = 0.034f;  // paper section 4

// At most this many entries (enabled or not). A radio channel tells vehicles apart by the low
// address byte (packed poses carry only that byte), so 256 per channel is the hard ceiling;
// nanoswarm-sim serve stops at 250 for the same reason, and the station keeps one link (and,
// for UDP, one receive thread) per vehicle. A 1 000-entry file is a mistake, not a swarm.
inline constexpr std::size_t kMaxRosterVehicles = 250;
// Vehicle names: 1..32 characters of [A-Za-z0-9_.-], beginning with a letter, digit or '_'.
// That covers Crazyswarm's "cf<id>" and ROS 2 node names (Crazyswarm2 names its nodes after
// them); a name is a table cell, a plot legend and a log column, never free text.
inline constexpr std::size_t kMaxVehicleNameLength = 32;
// Why `name` is not a vehicle name; nothing when it is one.
std::optional<std::string> vehicleNameProblem(std::string_view name);
// `text` fit for a message: control and non-ASCII bytes as \xNN, cut after 40 characters.
std::string printableText(std::string_view text);
// The same vehicle behind two spellings of a URI: udp hosts compared as addresses (localhost,
// every 127.x.y.z, 0.0.0.0, ::1 and ::ffff:127.x are this machine; "127.1" = "127.0.0.1"),
// radio URIs by channel, data rate and address (the dongle does not matter: every dongle on
// the channel reaches the same Crazyflie; flags do not change who answers), usb:// by index.
// Nothing for a URI that does not parse.
std::optional<std::string> endpointKey(std::string_view uri);

// One firmware parameter the roster sets at connect, with the level that set it: "all",
// "robot_types.<type>" or "robots.<name>" (v1: "crazyflies[<i>]").
struct FirmwareParamSetting {
    std::string name;  // "group.name"
    double value = 0.0;
    std::string origin;
    friend bool operator==(const FirmwareParamSetting&, const FirmwareParamSetting&) = default;
};

// Crazyswarm2's robot_types.<type>.battery: below warning_V the vehicle should land soon, below
// critical_V now (Crazyswarm2's chooser.py colours its battery readings with them).
struct BatteryThresholds {
    float warning_V = 3.8f;
    float critical_V = 3.7f;
    friend bool operator==(const BatteryThresholds&, const BatteryThresholds&) = default;
};

struct VehicleSpec {
    std::string name;
    std::string uri;
    int32_t mocap_id = 0;
    ns::Vec3 initial_position_m = ns::Vec3::Zero();
    ns::Quat q_bm = ns::Quat::Identity();
    bool has_marker_calibration = false;  // false: leave the vehicle's own q_bm params alone
    float mass_kg = kDefaultMass_kg;
    bool has_mass = false;  // false: leave veh.mass alone
    bool enabled = true;
    std::string type;
    // Motive's name of the vehicle's rigid body (`rigid_body` / `rigidBody` in the file); empty:
    // matched by mocap_id alone. With a name the NatNet client renumbers that body to mocap_id.
    std::string rigid_body;
    // Its VRPN tracker (`vrpn`: "Tracker0" on the motion_capture server, or
    // "Tracker0@host[:port]"); empty: the rigid_body, else the name. `vrpn_sensor`: the sensor
    // of that tracker (QTM serves every body as a sensor of one tracker; Motive and Vicon
    // Tracker one tracker per body, sensor 0). docs/mocap-vrpn.md.
    std::string vrpn;
    int32_t vrpn_sensor = 0;
    // Resolved from all, robot_types.<type> and the robot's own entry (see above), sorted by
    // name. The roster editor does not edit them; saving keeps them in the file as they were.
    std::vector<FirmwareParamSetting> firmware_params;
    std::optional<BatteryThresholds> battery;  // none: the table's defaults
    std::string reference_frame;               // empty: not given ("world" in Crazyswarm2)
    // Its entry's key in the loaded file (robots: the name; v1: "cf<id>" or its name), so a
    // save writes the edits into that entry and keeps the keys the station does not use.
    // Empty: not from a file (added in the editor, built in code).
    std::string source_key;
    // The firmware_params value set for `param` ("group.name"), if any.
    const FirmwareParamSetting* firmwareParam(std::string_view param) const;
};

// The roster's `motion_capture:` section (also spelt `mocap:`): where the OptiTrack Motive PC
// is and how it streams (docs/mocap-natnet.md). Key names follow Crazyswarm2's
// motion_capture.yaml / libmotioncapture where they have one:
//   type: optitrack                 NatNet (also `natnet`), or `vrpn` (docs/mocap-vrpn.md)
//   hostname: 192.168.1.10          the Motive PC (IPv4, no DNS): the only sender heard
//   interface_ip: 192.168.1.20      this machine's address on the mocap network (0.0.0.0: any)
//   transmission: multicast         or unicast (Motive's Streaming "Transmission Type")
//   multicast_group: 239.255.42.99  (also multicast_address)
//   port_command: 1510, port_data: 1511
//   up_axis: z                      or y (Motive's Streaming "Up Axis"; y is turned to z once)
//   length_unit: m                  or cm, mm; or `scale`: the factor from stream units to m
//   port_vrpn: 3883                 the VRPN server's TCP port (type vrpn; hostname is the server)
// A roster without the section gets these defaults with hostname 127.0.0.1 (a Motive or
// simulator on this machine).
struct MocapSettings {
    std::string type = "optitrack";
    std::string server_address = "127.0.0.1";
    std::string local_address = "0.0.0.0";
    bool multicast = true;
    std::string multicast_group = "239.255.42.99";
    uint16_t command_port = 1510;
    uint16_t data_port = 1511;
    uint16_t vrpn_port = 3883;
    bool y_up = false;   // the stream is Y-up (Motive's default); false: Z-up
    double scale = 1.0;  // stream length unit to metres
    friend bool operator==(const MocapSettings&, const MocapSettings&) = default;
};

struct Roster {
    std::vector<VehicleSpec> vehicles;
    std::optional<MocapSettings> mocap;  // nullopt: the file has no motion_capture section
    // The text of the file it was loaded from (empty: built in code). rosterToYaml() writes the
    // roster's changes into this document, so sections and keys it does not use survive a save.
    std::string document_yaml;

    const VehicleSpec* find(std::string_view name) const;
    std::vector<const VehicleSpec*> enabled() const;
};

// `source` names the file in messages ("crazyflies.yaml:7: ...").
Roster parseRoster(const std::string& yaml_text, const std::string& source = "roster");
Roster loadRoster(const std::filesystem::path& path);

// Checks that can fail on a roster built in code as well: at most kMaxRosterVehicles entries,
// names (vehicleNameProblem), unique names, endpoints (endpointKey) and mocap ids, parseable
// URIs, distinct packed ids (low address byte) on each radio channel, sane masses. Throws
// RosterError (line 0, vehicle() = the entry at fault). An empty roster passes: the engine may
// run without vehicles; a file or a save with none is refused (parseRoster, saveRoster).
void validateRoster(const Roster& roster);

// The roster as a Crazyswarm2-style crazyflies.yaml that parseRoster() reads back equal. A
// roster loaded from a file (document_yaml) is written as that document with only what changed
// since the load rewritten: each vehicle's entry keeps every key it had (firmware_params,
// firmware_logging, ...), unchanged fields keep their spelling, and the other top-level
// sections (robot_types, all, fileversion, motion_capture) stay. A new vehicle gets a fresh
// entry (`robots:` map, snake_case keys, q_bm as [w, x, y, z] and mass only when set).
// Comments are not preserved, and a v1 (`crazyflies:` list) file is written in the robots
// layout.
std::string rosterToYaml(const Roster& roster);
// validateRoster() and at least one vehicle first (throws RosterError), then writes a temporary
// file beside `path` and renames it over, so a failed save leaves the old file whole. Throws
// RosterError (line 0, field "file") when the file cannot be written. Returns the text written
// (the document a later save of the same roster builds on).
std::string saveRoster(const Roster& roster, const std::filesystem::path& path);

// Crazyswarm's URI for v1 entries.
std::string crazyswarmUri(int id, int channel);

}  // namespace ns::station
