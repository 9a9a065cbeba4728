#pragma once
// What the console runs on: a ns::station::Station (the engine on its own thread) and, for the
// built-in simulated swarm, the world it flies in — the in-process serve engine in real time,
// an emulated Crazyradio on its air, and the simulator's motion-capture frames pushed into the
// station's mocap input. With a roster file it is the real swarm: Crazyradio dongles over USB
// (or udp:// vehicles) and OptiTrack over NatNet.
//
// Operator mistakes never throw out of here: a bad roster file, a missing dongle or a socket
// that cannot be opened leaves a readable problem() and a session that still runs (on the
// simulated swarm when the real one cannot be reached), so the window can say what happened.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/station/mocap_source.hpp"
#include "app/station/station.hpp"

namespace ns::sim {
class ServeEngine;
}
namespace ns::radio {
class EmulatedDongle;
}

namespace ns::ui {

class EstopSniffer;

struct SessionOptions {
    int sim_vehicles = 4;
    std::filesystem::path roster;  // empty: the built-in simulated swarm
    // Where parameter/log TOCs are cached; empty: the user's cache folder.
    std::filesystem::path toc_cache_dir;
    bool auto_connect = true;  // simulated swarm: connect everyone at start
    double spacing_m = 0.6;   // simulated swarm: distance between start positions
    // Log variables for the plots (StationConfig::telemetry_variables) and their period. Empty:
    // every variable of the plot presets (plot_variables.hpp), unless plot_telemetry is false.
    std::vector<std::string> telemetry_variables;
    bool plot_telemetry = true;
    uint16_t telemetry_period_ms = 20;
    // The command line's NatNet settings (--natnet-server, --natnet-local, --natnet-unicast,
    // --natnet-up), over the roster's motion_capture section; a real swarm only.
    std::optional<std::string> natnet_server;
    std::optional<std::string> natnet_local;
    bool natnet_unicast = false;
    std::optional<bool> natnet_y_up;
    // --mocap-replay LOG: the recording's raw mocap frames instead of a live source
    // (app/station/mocap_replay.hpp), at replay_speed times the recorded pace; the vehicles are
    // the roster's, else the log's. No radio is opened and no pose reaches a vehicle.
    std::filesystem::path mocap_replay;
    double replay_speed = 1.0;
};

// The Motive PC's settings for a real swarm: the roster's section (or its defaults), then the
// command line's overrides.
ns::station::MocapSettings natNetSettings(const ns::station::Roster& roster,
                                          const SessionOptions& o);

class ConsoleSession {
public:
    explicit ConsoleSession(SessionOptions options = {});
    ~ConsoleSession();
    ConsoleSession(const ConsoleSession&) = delete;
    ConsoleSession& operator=(const ConsoleSession&) = delete;

    ns::station::Station& station() { return *station_; }
    bool simulated() const { return sim_ != nullptr; }
    ns::sim::ServeEngine* simulator() { return sim_.get(); }
    ns::radio::EmulatedDongle* emulatedDongle() { return emulated_.get(); }
    ns::station::MocapSource* mocap() { return mocap_.get(); }
    // A recording plays the poses (--mocap-replay): nothing flies.
    bool replaying() const { return !options_.mocap_replay.empty() && !sim_; }
    // The live motion capture's settings (a real swarm; nothing for the simulated swarm or a
    // replay): the roster's section with the command line's overrides, or the last restart's.
    std::optional<ns::station::MocapSettings> mocapSettings() const { return mocap_settings_; }
    // The roster file the real swarm runs from (empty for the simulator, also when it stands in
    // for an unreachable swarm, and for a replay): where Tools → Motion capture… saves.
    std::filesystem::path liveRosterFile() const;
    // Stops the running mocap source and starts one with `settings` (NatNet or VRPN by its
    // type) for the same vehicles. Empty on success, else why it did not start (the new source
    // stays attached, stopped, and says so in its stats). A real swarm only.
    std::string restartMocap(const ns::station::MocapSettings& settings);
    // "built-in simulated swarm, 4 vehicles" / "crazyflies.yaml, 6 vehicles"
    const std::string& description() const { return description_; }
    // Empty, or what went wrong while opening and what is running instead (operator-facing).
    const std::string& problem() const { return problem_; }
    const SessionOptions& options() const { return options_; }
    // The roster file this session was started with, when it loaded (even if its swarm is out of
    // reach and the simulator stands in): what File → Edit roster… edits. Empty otherwise.
    const std::filesystem::path& rosterFile() const { return roster_file_; }

    // Simulated swarm only: when the first e-stop broadcast since arm() went on the air
    // (steady clock), to measure key press -> packet latency.
    void armEstopProbe();
    std::optional<std::chrono::steady_clock::time_point> estopSeen() const;

    void stop();  // idempotent; the destructor does it

private:
    ns::station::StationConfig baseConfig() const;
    // `stand_ins`: the roster entries the simulated vehicles take the place of (their names,
    // firmware_params, battery levels); empty: cf1, cf2, ...
    void openSimulated(int vehicles, const std::vector<ns::station::VehicleSpec>& stand_ins);
    void openReal(const ns::station::Roster& roster);
    void openReplay();
    // The roster a replay shows: the --roster file's, else the log's vehicles.
    ns::station::Roster replayRoster() const;

    SessionOptions options_;
    std::unique_ptr<ns::sim::ServeEngine> sim_;
    std::shared_ptr<ns::radio::EmulatedDongle> emulated_;
    std::shared_ptr<EstopSniffer> sniffer_;
    std::unique_ptr<ns::station::MocapSource> mocap_;
    std::optional<ns::station::Roster> roster_;  // a real swarm's, for restartMocap()
    std::optional<ns::station::MocapSettings> mocap_settings_;
    std::unique_ptr<ns::station::Station> station_;
    std::string description_;
    std::string problem_;
    std::filesystem::path roster_file_;
    bool stopped_ = false;
};

}  // namespace ns::ui
