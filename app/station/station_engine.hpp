#pragma once
// The headless ground-station engine: the swarm model (roster + live state of every vehicle),
// connect-all with progress, take-off / land / go-to / formation / e-stop for one vehicle, a set
// or all, the manual pilot wired to one vehicle, motion capture to the vehicles, per-vehicle
// status and telemetry fan-out. No Qt here: `Station` (station.hpp) runs it on its own QThread
// with a 50 Hz timer; a lockstep test calls tick() itself on virtual time.
//
// Threads. Everything except the members marked thread-safe runs on one thread, the engine's.
// Radio work runs on the swarm radio's per-dongle workers (or the caller's pump in lockstep);
// replies from the param/log clients and link-state changes are posted back into the engine's
// inbox and handled at the next tick (or sooner, when a wake handler is set). Mocap frames are
// forwarded to the radio straight from the mocap thread, so a pose never waits for a tick.
//
// Flight. Take-off is the vehicles' own (the high-level commander's TAKEOFF_2: the onboard
// climb of the paper's state machine), broadcast when the whole channel takes off, unicast
// otherwise. From then on the station streams full-state setpoints (position, velocity,
// acceleration, yaw) at 50 Hz from its own minimum-jerk trajectories; every multi-vehicle plan
// passes the separation check first. Landing streams the descent to a hand-over height and then
// gives the touch-down to the vehicle's onboard landing (LAND_2: descent and landing
// detection), so a vehicle never drops. If a link dies, the vehicle's setpoint watchdog holds
// and then lands on its own (docs/station.md has the timings).
//
// Inside. The engine keeps the thread, the inbox, the status and the link handling; the work is
// done by services it owns, each with its own state, sharing a StationContext
// (station_context.hpp): ConnectSequence (station_connect.*), FlightService (station_flight.*,
// whose tick is the pure pilot-mode step of pilot_mode.hpp), StationParamService
// (station_params.*), StepTestService (station_step.*), CalibrationService (station_calibration.*),
// TrajectoryService (station_trajectory.*) and the recorder's RecordingTaps (recording_taps.*). The
// public commands below forward to them (station_services.cpp).
#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/station/formation.hpp"
#include "app/station/mocap_source.hpp"
#include "app/station/param_catalog.hpp"
#include "app/station/pilot_mode.hpp"
#include "app/station/recording_taps.hpp"
#include "app/station/roster.hpp"
#include "app/station/station_messages.hpp"
#include "app/station/step_test.hpp"
#include "app/station/telemetry.hpp"
#include "app/station/trajectory.hpp"
#include "app/station/trajectory_commands.hpp"
#include "core/flight/state_machine.hpp"
#include "core/pilot/manual_pilot.hpp"
#include "radio/dongle.hpp"
#include "radio/log_client.hpp"
#include "radio/param_client.hpp"
#include "radio/swarm_scheduler.hpp"

namespace ns::radio {
struct Uri;
}  // namespace ns::radio

namespace ns::station {

struct StationVehicle;  // the engine's per-vehicle state (station_internal.hpp)

enum class ConnectStage : uint8_t {
    Idle,       // connect not asked for yet
    Link,       // waiting for the first ack
    ParamToc,   // fetching (or loading from the cache) the parameter TOC
    Configure,  // writing the roster's settings (mass, q_bm) to the vehicle
    LogToc,
    LogBlocks,  // creating and starting the status log blocks
    Ready,
    Failed,
};
const char* toString(ConnectStage s);

struct ConnectProgress {
    ConnectStage stage = ConnectStage::Idle;
    bool link_up = false;
    std::size_t param_received = 0, param_total = 0;
    bool param_from_cache = false;
    std::size_t log_received = 0, log_total = 0;
    bool log_from_cache = false;
    std::size_t blocks_started = 0, blocks = 0;
    std::string error;  // Failed: why
    // The roster's firmware_params that could not be set at connect, each "group.name: why"
    // (the vehicle connects anyway: a missing tweak is the operator's call, not a fault).
    std::vector<std::string> config_problems;
    bool ready() const { return stage == ConnectStage::Ready; }
    std::string describe() const;  // englishText(message()): "parameter TOC 12/80"
    StationMessage message() const;
};

// How the motion capture sees one vehicle (docs/station.md, "Mocap health").
struct MocapHealth {
    double rate_hz = 0.0;  // tracked poses per second
    // Exposure to the vehicle: the mocap system's own latency (MocapFrame::latency_s) plus the
    // link's queued-to-acked time (the pose is on board before its ack is back, so this errs
    // long by the ack's flight, well under a millisecond). Nullopt when the source does not
    // tell its latency.
    std::optional<double> latency_ms;
    uint64_t occlusions = 0;  // times the body went from tracked to not tracked
    uint64_t jumps = 0;       // poses further from the last than a vehicle flies
};

struct VehicleStatus {
    std::size_t index = 0;
    std::string name;
    std::string uri;
    bool enabled = true;
    ns::radio::LinkState link = ns::radio::LinkState::Disconnected;
    double link_quality_pct = 0.0;
    double latency_ms = 0.0;
    double packet_loss = 0.0;
    ConnectProgress connect;
    // How old the freshest word from the vehicle is: its status telemetry or a watchdog line on
    // its console (none before the first). The link's last ack, likewise (radio vehicles).
    std::optional<double> report_age_s;
    std::optional<double> ack_age_s;
    bool rebooting = false;  // reboot() sent, the vehicle not connected again yet
    PilotMode mode = PilotMode::Grounded;
    std::optional<ns::FlightState> flight_state;  // the vehicle's state machine (log fsm.state)
    std::optional<float> battery_V;              // pm.vbat
    std::optional<uint16_t> supervisor_info;     // supervisor.info bits
    std::optional<int> watchdog_state;           // cmdrWdt.state: 0 ok, 1 hold, 2 landing
    // The vehicle lost its pose in the air and descends blind (its console said "EVT: pose
    // lost"), until its state machine reports it down (firmware/stabilizer/pose_loss_failsafe).
    bool pose_failsafe = false;
    std::optional<double> mocap_age_s;
    bool mocap_lost = true;
    MocapHealth mocap;
    bool has_pose = false;
    ns::Vec3 position_m = ns::Vec3::Zero();  // mocap, body frame origin
    ns::Quat q_bv = ns::Quat::Identity();    // q_mv with the roster's q_bm applied
    std::optional<ns::Vec3> estimate_m;      // the vehicle's own (stateEstimate.x/y/z)
    bool streaming = false;
    PlannedPoint setpoint;  // what was last streamed
    uint64_t setpoints_sent = 0;
};

// The health figures of a tracked body; `link_latency_ms` the link's queued-to-acked time.
MocapHealth mocapHealth(const MocapTracker::Body& body, double link_latency_ms);

// In the air as far as the station can tell: it streams to the vehicle (or lost its link there),
// or the vehicle's own state machine says so. The recorder's auto-record and the console's quit
// question both count vehicles with this.
bool inTheAir(const VehicleStatus& s);

// `message` is the English (the CLI, logs and tests read it); `what` says the same as an id and
// its arguments, for the console to translate (station_messages.hpp). A success has none.
struct CommandResult {
    bool ok = true;
    std::string message;
    StationMessage what;
    // A text from outside the engine (an exception's), shown as it is.
    static CommandResult fail(std::string why) {
        return {false, why, stationMessage(MessageId::Verbatim, {why})};
    }
    static CommandResult fail(StationMessage why) {
        std::string english = englishText(why);
        return {false, std::move(english), std::move(why)};
    }
};

struct GoToTarget {
    std::string vehicle;
    ns::Vec3 position_m = ns::Vec3::Zero();
    std::optional<float> yaw_rad;  // default: keep the current heading
};

// What an event is: the engine's own (connect steps, take-off, hand-overs), a command it
// refused, or a line from the vehicle's console. The recorder stores it as the kind "note",
// "refusal" or "console".
enum class StationEventKind : uint8_t { Event, Refusal, Console };
const char* recordedKind(StationEventKind kind);

struct StationEvent {
    Nanos time{0};
    std::string vehicle;  // empty: the whole station
    std::string text;     // English: englishText(what)
    StationEventKind kind = StationEventKind::Event;
    StationMessage what;
    uint64_t sequence = 0;  // 1, 2, ... in the order raised: events of one tick share a time
};

struct StationConfig {
    Roster roster;
    // Dongles for radio:// vehicles (one per channel in use; real CrazyradioUsb or emulated).
    std::vector<std::shared_ptr<ns::radio::Dongle>> dongles;
    ns::radio::SwarmSchedulerConfig scheduler;
    // Run the radio's worker threads (real time). False: whoever drives the engine pumps
    // radio()->runUntil() itself (lockstep tests on the emulated dongle's virtual clock).
    bool radio_threads = true;
    // Station clock. Default: the first dongle's (steady_clock for hardware, the virtual clock
    // of an emulated dongle), else steady_clock.
    Clock clock;
    double setpoint_rate_hz = 50.0;       // the paper's ground station streams at 50 Hz
    std::filesystem::path toc_cache_dir;  // empty: no TOC cache on disk
    ns::radio::RequestOptions requests;

    // Status telemetry (each only if the vehicle's log TOC has it), and its period.
    std::vector<std::string> status_variables = {
        "fsm.state",       "pm.vbat",           "stateEstimate.x",
        "stateEstimate.y", "stateEstimate.z",   "supervisor.info",
        "cmdrWdt.state",   "hlCommander.state", "fsm.failsafe"};
    uint16_t status_period_ms = 100;
    // More log variables for the views (same rule), and their period.
    std::vector<std::string> telemetry_variables;
    uint16_t telemetry_period_ms = 20;

    // Flight.
    MotionLimits limits;
    double takeoff_speed_m_s = 0.5;
    double land_speed_m_s = 0.4;
    double land_handover_m = 0.15;  // above the take-off point: the vehicle's landing takes over
    double min_separation_m = 0.3;
    double min_flight_height_m = 0.2;
    // An uploaded trajectory's limits besides the bounds (station_trajectory.cpp): the vehicles
    // refuse one faster than their safety.maxSpeed, and a hard turn is not flown as planned.
    double trajectory_max_speed_m_s = 1.0;
    double trajectory_max_accel_m_s2 = 4.0;
    ns::Vec3 bounds_min_m = ns::Vec3(-50.0f, -50.0f, 0.0f);
    ns::Vec3 bounds_max_m = ns::Vec3(50.0f, 50.0f, 5.0f);
    double takeoff_timeout_s = 4.0;  // beyond the take-off duration
    // The vehicles' cmdrWdt.landTmo: an outage longer than this has ended in a watchdog landing.
    double watchdog_land_s = 2.0;
    // A radio link without an ack for this long counts as lost, whatever the radio's own
    // failure counting says (a stalled radio thread makes no failures to count). The vehicle's
    // own radio timeout (1 s, docs/protocol.md) resets its logging then; shorter, a loaded
    // machine's scheduling hiccups would count as outages.
    double link_silence_s = 1.0;
    // A connected vehicle whose status telemetry is older than this is silent: it may have
    // rebooted or reset its logging; connect() starts it over.
    double report_stale_s = 1.0;
    double touchdown_timeout_s = 6.0;
    double mocap_lost_after_s = 0.1;
    ns::ManualPilot::Config manual;
    // Sticks not refreshed by setSticks() for this long (a stalled GUI, an unplugged pad): the
    // manual pilot holds its point and resumes only once fresh sticks are centred. 0: never.
    double manual_input_timeout_s = 0.5;
    // Where q_bm is applied (docs/station.md): the station composes the roster's q_bm into
    // the poses it sends and, so that it is applied once only, zeroes the vehicle's own
    // calib.qbm* params for those vehicles at connect. The vehicle's on-ground level
    // calibration then only estimates what is left over.
    bool apply_marker_calibration = true;
    bool write_mass = true;  // roster `mass` -> veh.mass at connect
    // The mocap is a recording played back (mocap_replay.hpp, `nanoswarm --mocap-replay`): no
    // pose is forwarded to any vehicle, and every command that would dial, configure or fly one
    // (connect, take-off, go-to, formation, manual, trajectories, parameters, calibration, step
    // tests, reboot) is refused with "replay: poses are from a recording". E-stop, land and
    // hover stay (they refuse by themselves when nothing flies).
    bool poses_replayed = false;
};

class StationEngine {
public:
    // Throws RosterError for a bad roster, std::invalid_argument / std::runtime_error when a
    // vehicle cannot be set up (no dongle for its channel, a UDP socket error).
    explicit StationEngine(StationConfig config);
    ~StationEngine();
    StationEngine(const StationEngine&) = delete;
    StationEngine& operator=(const StationEngine&) = delete;

    // --- the engine's thread -------------------------------------------------------------------
    // Once per setpoint period: handles posted work, advances connects and plans, streams
    // setpoints, refreshes the status.
    void tick();
    // Runs work posted from other threads (tick() does this first).
    void drainPosted();

    // An empty list means every enabled vehicle. Commands check everything first and then act
    // on all vehicles or none; a refusal names the vehicle(s) and the reason.
    CommandResult connect(const std::vector<std::string>& names = {});
    CommandResult takeoff(const std::vector<std::string>& names, float height_m,
                          std::optional<double> duration_s = std::nullopt);
    CommandResult land(const std::vector<std::string>& names = {});
    CommandResult goTo(const std::vector<GoToTarget>& targets,
                       std::optional<double> duration_s = std::nullopt);
    CommandResult formation(const std::vector<std::string>& names, const FormationSpec& spec,
                            std::optional<double> duration_s = std::nullopt);
    CommandResult hover(const std::vector<std::string>& names = {});  // stop where you are
    CommandResult emergencyStop(const std::vector<std::string>& names = {});
    // Restarts each named vehicle as cflib's PowerSwitch.reboot_to_fw() does (the nRF's
    // RESET_INIT then RESET to the firmware, docs/protocol.md "Reboot"), then connects it again:
    // its state is cleared and an e-stop lock gone. Refused for all unless each is on a radio
    // link that answers and is not in the air under the station's control.
    CommandResult reboot(const std::vector<std::string>& names = {});
    // The manual pilot (gamepad) on one flying vehicle; sticks via setSticks().
    CommandResult startManual(const std::string& name);
    CommandResult stopManual();
    void setSticks(const ns::Sticks& sticks);
    // Speeds, yaw rate and stick shaping of the manual pilot (not its bounds, which are the
    // station's); at once and for the next startManual (station_gamepad.cpp).
    void setManualPilotConfig(const ns::ManualPilot::Config& c);
    ns::ManualPilot::Config manualPilotConfig() const;

    using ParamDone = std::function<void(const ns::radio::ParamResult&)>;
    // `done` runs on the engine's thread.
    CommandResult setParam(const std::string& vehicle, const std::string& param, double value,
                           ParamDone done = {});
    CommandResult readParam(const std::string& vehicle, const std::string& param, ParamDone done);
    // Refetch the TOCs (e.g. after a firmware update): with an unchanged CRC the cache answers.
    CommandResult refreshTocs(const std::string& vehicle);

    // --- uploaded trajectories (station_trajectory.cpp, docs/trajectories.md) -------------------
    // The one trajectory the station holds: a Crazyswarm CSV file, or a generated figure-8 /
    // circle lifted to its height. A new one replaces it: what vehicles have defined from the old
    // one does not count for startTrajectory() any more.
    CommandResult loadTrajectory(const std::filesystem::path& file);
    CommandResult generateTrajectory(const TrajectoryGenerateSpec& spec);
    void unloadTrajectory();
    std::optional<HeldTrajectory> heldTrajectory() const;
    // The held trajectory, as flown with `how`, for each named vehicle (empty: every enabled
    // one): the flight bounds with min_flight_height_m, the trajectory speed and acceleration
    // limits and min_separation_m of every pair. Each vehicle flies it shifted by its offset:
    // from `offsets` if given there, else (relative) from where it hovers — a grounded one from
    // above where it stands, at the trajectory's first height — else none.
    TrajectoryCheckReport checkTrajectory(const std::vector<std::string>& names,
                                          const TrajectoryFlightOptions& how,
                                          const std::map<std::string, ns::Vec3>& offsets = {});
    // Writes the held trajectory into each vehicle's trajectory memory and defines it; refused
    // for all unless every one is connected and not uploading or flying one. `progress` (0..1 of
    // the memory write) and `done` (per vehicle: ok, or why not — a full memory, a failed write,
    // no answer) run on the engine's thread.
    using TrajectoryProgress = std::function<void(const std::string& vehicle, double fraction)>;
    using TrajectoryUploaded = std::function<void(const std::string& vehicle, CommandResult)>;
    CommandResult uploadTrajectory(const std::vector<std::string>& names,
                                   TrajectoryProgress progress = {}, TrajectoryUploaded done = {});
    // Flies the held trajectory: refused for all unless each hovers, has defined this trajectory
    // and passes checkTrajectory() from where it is now. One START_TRAJECTORY_2 broadcast on each
    // channel whose enabled vehicles are all named (empty names: every enabled one), a confirmed
    // unicast to the others. Each vehicle is then PilotMode::Trajectory until the end, and hovers
    // where the trajectory ends.
    CommandResult startTrajectory(const std::vector<std::string>& names,
                                  const TrajectoryFlightOptions& how);
    std::vector<TrajectoryVehicleUpload> trajectoryUploads() const;  // every roster entry

    // --- tuning (station_params.cpp, station_step.cpp) -----------------------------------------
    // The vehicle's parameters: its TOC merged with the firmware table (units, limits, defaults)
    // and the last values it told us. nullopt: no such vehicle, or no TOC yet.
    std::optional<ParamCatalog> paramCatalog(const std::string& vehicle);
    // Reads every parameter; `progress` (received, total) and `done` (how many failed) run on
    // the engine's thread.
    CommandResult readAllParams(const std::string& vehicle,
                                std::function<void(std::size_t, std::size_t)> progress,
                                std::function<void(std::size_t failed)> done);
    // setParam() checked against the catalogue first: a read-only, unknown, non-integer or
    // out-of-limits value is refused here and never reaches the radio.
    CommandResult writeParam(const std::string& vehicle, const std::string& param, double value,
                             ParamDone done = {});
    // Every value learnt from any vehicle (read replies, confirmed writes, its pushes), on the
    // engine's thread.
    using ParamUpdateHandler =
        std::function<void(const std::string& vehicle, const std::string& param, double value)>;
    void setParamUpdateHandler(ParamUpdateHandler handler);
    // A setpoint step on one axis of a hovering vehicle and back, scored from the mocap
    // (step_test.hpp); `done` runs on the engine's thread when it ends or is aborted. One at a
    // time; refused unless the vehicle hovers and the stepped point is inside the bounds and
    // keeps the separation.
    using StepTestDone = std::function<void(const StepTestResult&)>;
    CommandResult stepTest(const StepTestRequest& request, StepTestDone done);
    CommandResult cancelStepTest();
    bool stepTestRunning() const;

    // --- calibration (station_calibration.cpp, docs/calibration.md) ---------------------------
    // An extra log block on connected vehicles (the calibration procedures' acc.* and gyro.*);
    // samples go to the telemetry hub like all others. Stopped by stopExtraTelemetry(), gone
    // after a link loss (the vehicle resets its logging). `done` runs on the engine's thread with
    // the vehicle and an empty error once its block runs.
    using TelemetryStarted = std::function<void(const std::string& vehicle, std::string error)>;
    // `owner` keeps blocks of different users apart: the calibration's (""), the live plots'
    // chosen variables ("plots"); a start replaces only the same owner's block.
    CommandResult startExtraTelemetry(const std::vector<std::string>& names,
                                      const std::vector<std::string>& variables, uint16_t period_ms,
                                      TelemetryStarted done = {}, const std::string& owner = {});
    void stopExtraTelemetry(const std::vector<std::string>& names = {},
                            const std::string& owner = {});
    // The vehicle's log TOC as it sent it (name "group.name", the CRTP log type code); empty
    // until it is connected.
    struct LogTocVariable {
        std::string name;
        uint8_t type = 0;
    };
    std::vector<LogTocVariable> logToc(const std::string& vehicle) const;
    // From now on the station applies `q_bm` to this vehicle's poses and status (q_bv = q_mv *
    // q_bm) and, so that it is applied once, writes the vehicle's calib.qbmRoll/Pitch/Yaw = 0
    // (and calib.onGround = 0: its ground level calibration would fold the accelerometer bias
    // into the attitude). Radio vehicles only. `done` after the vehicle confirmed every write.
    CommandResult setMarkerCalibration(const std::string& vehicle, const ns::Quat& q_bm,
                                       std::function<void(CommandResult)> done = {});
    // The calibration procedure's own motion: each named vehicle flies its path (segments
    // timed by the procedure, up to 3.5 m/s², past go-to's limits, starting where it hovers)
    // and then hovers. Refused unless each hovers, stays in the bounds and keeps the separation.
    CommandResult flyCalibrationMotion(const std::vector<PlannedPath>& paths);
    // The roster as the station now flies it (calibrations made since included).
    Roster currentRoster() const;
    // Thread-safe. A rotation applied to every mocap frame, positions and attitudes, before
    // anything else sees it (frame alignment: I_V turned onto gravity). Identity: none.
    void setFrameCorrection(const ns::Quat& q);
    ns::Quat frameCorrection() const;
    // Thread-safe. Sees every (corrected) mocap frame on the mocap thread; empty: none.
    using MocapObserver = std::function<void(const MocapFrame&)>;
    void setMocapObserver(MocapObserver observer);

    using EventHandler = std::function<void(const StationEvent&)>;
    void setEventHandler(EventHandler handler);  // called on the engine's thread

    // --- flight recorder taps (recording_taps.hpp) ----------------------------------------------
    // What the recorder needs beyond status(), events() and telemetry(): every mocap frame as it
    // goes to the vehicles (called on the mocap thread) and every parameter value a vehicle
    // confirmed after setParam() (on the radio's thread). Thread-safe; nullptr removes the tap.
    using RecordingTap = RecordingTaps::Handlers;
    void setRecordingTap(std::shared_ptr<const RecordingTap> tap) { taps_.set(std::move(tap)); }
    ns::Sticks sticks() const;  // thread-safe: the last setSticks()

    // --- thread-safe ---------------------------------------------------------------------------
    Nanos now() const;
    std::vector<VehicleStatus> status() const;  // as of the last tick
    std::optional<VehicleStatus> status(const std::string& name) const;
    std::vector<std::string> vehicleNames() const;  // every roster entry, in order
    std::vector<StationEvent> events() const;       // the last 200
    TelemetryHub& telemetry() { return telemetry_; }
    // The mocap input: every frame of a source attached with attachMocap() comes here.
    void onMocapFrame(const MocapFrame& frame);
    // Sets the source's frame handler and clock to the engine's (the source is not owned).
    void attachMocap(MocapSource& source);
    // Work for the engine's thread; `wake` (if set) is called so the owner can drain soon.
    void post(std::function<void()> work);
    void setWakeHandler(std::function<void()> wake);
    // The swarm radio (lockstep drivers pump it; fault tests reach its dongles).
    ns::radio::SwarmRadio* radio() { return radio_.get(); }
    const StationConfig& config() const { return config_; }

private:
    // Construction (station_engine.cpp).
    static Clock stationClock(const StationConfig& config);
    static bool anyRadioVehicle(const Roster& roster);
    std::unique_ptr<StationVehicle> makeVehicle(std::size_t index);
    void attachRadioLink(StationVehicle& v);
    void attachUdpLink(StationVehicle& v, const ns::radio::Uri& uri);
    void attachClients(StationVehicle& v);  // param, log and console clients on its link
    void makeServices();
    void routeLinkStates();

    void event(const StationVehicle* v, StationMessage what,
               StationEventKind kind = StationEventKind::Event);
    // A refused command is an event too (the console's event log and the recording keep it),
    // on the one vehicle it named, if it named one.
    CommandResult noteRefusal(CommandResult r, const std::vector<std::string>& names = {});
    CommandResult noteRefusal(CommandResult r, const std::string& vehicle);
    static CommandResult replayRefusal();  // config_.poses_replayed: why nothing is done
    void onLinkState(StationVehicle& v, ns::radio::LinkState s, const std::string& reason);
    // The radio's state, or Lost when no ack came for link_silence_s.
    ns::radio::LinkState linkState(const StationVehicle& v, Nanos n) const;
    void noteWatchdogLine(StationVehicle& v, const std::string& line);
    // The pose failsafe is over once a state sample after it says the vehicle is down.
    static void endPoseFailsafe(StationVehicle& v, double now_s);
    double seconds() const;
    void publishStatus();
    VehicleStatus statusOf(const StationVehicle& v, Nanos now) const;

    StationConfig config_;
    Clock clock_;
    std::unique_ptr<ns::radio::SwarmRadio> radio_;
    std::unique_ptr<class PoseSink> poses_;
    std::vector<std::unique_ptr<StationVehicle>> vehicles_;
    TelemetryHub telemetry_;
    MocapTracker tracker_;
    EventHandler on_event_;

    // The services (station_context.hpp): what they share, then each with its own state.
    std::unique_ptr<struct StationContext> context_;
    std::unique_ptr<class ConnectSequence> connect_;
    std::unique_ptr<class FlightService> flight_;
    std::unique_ptr<class StationParamService> params_;
    std::unique_ptr<class StepTestService> steps_;
    std::unique_ptr<class CalibrationService> calibration_;
    std::unique_ptr<class TrajectoryService> trajectory_;

    RecordingTaps taps_;

    mutable std::mutex inbox_mutex_;
    std::vector<std::function<void()>> inbox_;
    std::function<void()> wake_;

    mutable std::mutex status_mutex_;
    std::vector<VehicleStatus> status_;
    std::deque<StationEvent> events_;
    uint64_t event_sequence_ = 0;
};

}  // namespace ns::station
