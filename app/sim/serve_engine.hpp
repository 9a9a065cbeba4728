#pragma once
// `nanoswarm-sim serve`, also embeddable in-process (integration tests, the GUI's built-in
// swarm): N simulated Crazyflies, each reachable
//   (1) through the emulated Crazyradio: a radio peer per vehicle on a shared
//   ns::radio::EmulatedAir,
//       address base_address + i (E7E7E7E701, E7E7E7E702, ... as Crazyswarm numbers cf1, cf2),
//       channel channels[i % channels.size()], 2 Mbit/s — a station attaches with
//       ns::radio::EmulatedDongle(engine.air()) and opens radio://0/80/2M/E7E7E7E701;
//   (2) over UDP at bind_address:(udp_base_port + i) with cflib's framing, one owner per link
//       (udp_server.hpp: the first client until it goes quiet or away; others are dropped).
// Motion capture is published as NatNet (natnet.hpp), rigid body id = vehicle index + 1 = the
// low address byte = the packed-pose id. Vehicles start on the ground in a grid `spacing_m`
// apart. In real time the simulation runs on its own thread, paced to the wall clock, lockstep
// inside every 1 ms tick; without start() the caller steps it (deterministic tests).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/sim/natnet.hpp"
#include "app/sim/serve_vehicle.hpp"
#include "app/sim/udp_server.hpp"
#include "app/sim/vrpn_server.hpp"
#include "radio/air/emulated_air.hpp"

namespace ns::sim {

class VehicleRadioPeer;

struct ServeConfig {
    int vehicles = 1;
    // UDP: 0 disables it; `udp_ephemeral` binds every socket to a free port instead (tests).
    std::uint16_t udp_base_port = 19850;
    bool udp_ephemeral = false;
    std::string bind_address = "127.0.0.1";
    // A UDP link's owner may be replaced by another sender after this long without a datagram.
    double udp_owner_timeout_s = 3.0;
    // Emulated radio. Vehicle i listens on channels[i % size].
    bool radio = true;
    std::vector<std::uint8_t> channels{80};
    ns::radio::DataRate data_rate = ns::radio::DataRate::k2M;
    std::uint64_t base_address = 0xE7E7E7E701ull;
    std::shared_ptr<ns::radio::EmulatedAir> air;  // null: the engine makes its own
    // Simulation.
    std::uint64_t seed = 1;
    double spacing_m = 0.5;
    WorldParams world = serveWorldParams();
    // Per-vehicle changes to `world` (e.g. a different marker misalignment each), if set.
    std::function<void(int index, WorldParams&)> vehicle_world;
    fw::FlightParams flight = fw::defaultFlightParams();
    BatteryParams battery{};
    // Feed mocap straight into each estimator (no station needed). The `serve` command turns it
    // on unless told --mocap-pose; in-process rigs that relay poses as a station leave it off.
    bool onboard_pose = false;
    bool direct_is_radio = false;  // lockstep tests: injected packets behave like radio traffic
    // Motion capture out.
    NatNetConfig natnet{};
    // And as VRPN trackers "cf<id>" on a TCP port of bind_address (vrpn_server.hpp).
    VrpnServeConfig vrpn{};
};

// A socket of the engine and where it is bound (getsockname), for checks that nothing listens
// beyond the bind address.
struct ServeSocket {
    std::string role;  // "udp vehicle 0", "natnet data", "natnet command"
    std::string address;
    std::uint16_t port = 0;
};

struct SimVehicleSnapshot {
    double time_s = 0.0;
    Vec3d position_m = Vec3d::Zero();  // truth, mocap frame I_V
    Quatd q_bv = Quatd::Identity();
    FlightState state = FlightState::Idle;
    bool motors_on = false;
    bool in_contact = false;
    std::uint16_t supervisor_bits = 0;
    float vbat_V = 0.0f;
    float current_A = 0.0f;
};

struct ServeStats {
    std::uint64_t ticks = 0;
    std::uint64_t overruns = 0;  // wall-clock time the simulation could not keep up with (ms)
    std::uint64_t natnet_frames = 0;
    std::uint64_t udp_in = 0, udp_out = 0;
    std::uint64_t udp_foreign = 0;          // datagrams from others than a link's owner, dropped
    std::uint64_t radio_downlink_full = 0;  // times the nRF downlink queue was full
};

class ServeEngine {
public:
    // Sets up vehicles, radio peers, UDP sockets and the NatNet emitter; throws
    // std::runtime_error (e.g. a port in use) or std::invalid_argument (bad config).
    explicit ServeEngine(ServeConfig config);
    ~ServeEngine();
    ServeEngine(const ServeEngine&) = delete;
    ServeEngine& operator=(const ServeEngine&) = delete;

    // Real time on a background thread / stop it (idempotent).
    void start();
    void stop();
    bool running() const { return running_.load(); }
    // Lockstep: advance `ticks` ms of simulation on the caller's thread (not while running).
    void step(int ticks = 1);
    void runFor(double seconds) { step(static_cast<int>(seconds * 1000.0 + 0.5)); }

    std::shared_ptr<ns::radio::EmulatedAir> air() const { return air_; }
    std::size_t vehicleCount() const { return vehicles_.size(); }
    std::uint64_t radioAddress(std::size_t i) const;
    std::uint8_t channel(std::size_t i) const;
    std::uint16_t udpPort(std::size_t i) const;
    std::string radioUri(std::size_t i) const;  // radio://0/<ch>/2M/<address>
    std::string udpUri(std::size_t i) const;    // udp://<bind>:<port>
    std::uint16_t natnetCommandPort() const;
    std::uint16_t vrpnPort() const;  // 0 without the VRPN server
    // Vehicle i's UDP link: its owner and what was dropped (nullopt without UDP).
    std::optional<UdpLinkStatus> udpLink(std::size_t i) const;
    std::vector<ServeSocket> sockets() const;
    double time_s() const;

    SimVehicleSnapshot snapshot(std::size_t i) const;
    std::vector<SimVehicleSnapshot> snapshots() const;
    ServeStats stats() const;
    // Runs `f` on a vehicle between two ticks (the simulation thread is held meanwhile).
    void withVehicle(std::size_t i, const std::function<void(SimVehicle&)>& f);
    // Direct transport: inject uplink packets, collect what the vehicle sends back.
    void post(std::size_t i, const crtp::Packet& p, bool broadcast = false);
    std::vector<crtp::Packet> takeDirect(std::size_t i);
    void reboot(std::size_t i);
    // Vehicle i's radio beyond reach (fault tests, the console's rehearsals): every frame to and
    // from it is lost on the air, as when it flies out of range or its radio dies. Its flight
    // stack runs on and its watchdogs act; false gives it back the air.
    void setRadioCut(std::size_t i, bool cut);
    // Vehicle i's body unseen by the cameras for duration_s (SimVehicle::occlude).
    void occlude(std::size_t i, double duration_s);
    // Called on the simulation thread for every NatNet frame (besides sending it).
    void onMocapFrame(std::function<void(const natnet::Frame&)> f);

private:
    void openMocapOutputs(int n);
    void tickLocked();
    void drainLocked(std::size_t i);
    void noteUdpOwnerLocked(std::size_t i);
    void loop();

    ServeConfig config_;
    std::shared_ptr<ns::radio::EmulatedAir> air_;
    std::vector<std::unique_ptr<SimVehicle>> vehicles_;
    std::vector<std::shared_ptr<VehicleRadioPeer>> peers_;
    std::vector<ns::radio::EmulatedAir::PeerId> peer_ids_;
    std::vector<std::vector<crtp::Packet>> direct_;
    std::unique_ptr<UdpServer> udp_;
    std::vector<std::uint64_t> udp_owner_changes_;  // as last seen by the simulation thread
    std::unique_ptr<NatNetEmitter> natnet_;
    std::unique_ptr<VrpnTrackerServer> vrpn_;
    std::function<void(const natnet::Frame&)> mocap_hook_;
    std::int32_t natnet_frame_ = 0;

    mutable std::mutex mutex_;
    std::atomic<bool> running_{false};
    std::thread thread_;
    std::chrono::steady_clock::time_point wall_start_{};
    ServeStats stats_;
};

// A NatNet frame's timestamps from a pose captured at capture_s and sent at due_s (sim time,
// rounded to the µs of the stream's clock), where Motive stamps them.
void stampNatNetFrame(natnet::Frame& frame, double capture_s, double due_s);

// Grid position of vehicle i of n, spacing apart, rows along x.
Vec3d serveStartPosition(int i, int n, double spacing_m);

// `serve`'s options as a config; nullopt for --help. Throws std::invalid_argument.
std::optional<ServeConfig> parseServeArgs(const std::vector<std::string>& args);
// What `serve` prints before it runs: the vehicles' URIs, the pose mode, where NatNet goes.
std::vector<std::string> serveStartupLines(const ServeConfig& config, const ServeEngine& engine);

// serve's status lines while it runs: UDP link owners that changed and datagrams dropped since
// the last poll (nothing when nothing happened).
class ServeStatusReporter {
public:
    std::vector<std::string> poll(const ServeEngine& engine);

private:
    std::vector<UdpLinkStatus> seen_;
};

// The CLI: parses `serve` options, runs until SIGINT/SIGTERM. Returns the exit status; throws
// std::invalid_argument for bad options (the caller prints it and exits 2).
int serveMain(const std::vector<std::string>& args);
extern const char* kServeUsage;

}  // namespace ns::sim
