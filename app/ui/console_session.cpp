#include "app/ui/console_session.hpp"

#include <QCoreApplication>
#include <QStandardPaths>
#include <QString>
#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <set>

#include "app/recorder/log_reader.hpp"
#include "app/sim/serve_engine.hpp"
#include "app/station/mocap_replay.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/roster.hpp"
#include "app/station/vrpn_client.hpp"
#include "app/ui/plot_variables.hpp"
#include "radio/air/emulated_air.hpp"
#include "radio/crazyradio_usb.hpp"
#include "radio/emulated_dongle.hpp"
#include "radio/uri.hpp"

namespace ns::ui {

namespace {

// An operator-facing sentence of the session (the window title, the problem banner) in the
// console's language; the arguments (file names, exception texts) as they are.
std::string sessionText(const char* source, const std::vector<std::string>& args) {
    QString text = QCoreApplication::translate("ns::ui::ConsoleSession", source);
    for (const std::string& a : args) {
        text = text.arg(QString::fromStdString(a));
    }
    return text.toStdString();
}
using Steady = std::chrono::steady_clock;

constexpr uint8_t kSupervisorPort = 9;
constexpr uint8_t kLocalizationPort = 6;

// Supervisor ch 1 cmd 0x03, or the legacy localization generic type 3.
bool isEmergencyStop(const ns::radio::AirPacket& p) {
    if (p.size < 2) {
        return false;
    }
    const uint8_t port = p.bytes[0] >> 4;
    const uint8_t channel = p.bytes[0] & 0x03;
    return channel == 1 && p.bytes[1] == 0x03 &&
           (port == kSupervisorPort || port == kLocalizationPort);
}

ns::station::MocapFrame toMocapFrame(const ns::sim::natnet::Frame& f) {
    ns::station::MocapFrame out;
    out.frame_number = static_cast<uint64_t>(f.number);
    out.timestamp_s = f.timestamp_s;
    if (f.transmit_us >= f.exposure_us) {
        out.latency_s = static_cast<double>(f.transmit_us - f.exposure_us) * 1e-6;
    }
    out.bodies.reserve(f.bodies.size());
    for (const auto& b : f.bodies) {
        ns::station::RigidBodyPose p;
        p.id = b.id;
        p.position_m = ns::Vec3(b.x, b.y, b.z);
        // A body the cameras lost comes as zeros (Motive's way): no rotation to normalise.
        p.q_mv = b.tracked ? ns::Quat(b.qw, b.qx, b.qy, b.qz) : ns::Quat::Identity();
        p.tracked = b.tracked;
        p.mean_error_m = b.mean_error_m;
        out.bodies.push_back(p);
    }
    return out;
}

// Past four vehicles on one Crazyradio the plots' log blocks (the presets' 20 variables every
// 20 ms: four packets per vehicle) no longer fit the downlink next to the setpoints; the
// vehicles' queues then fill and the status block arrives seconds late, so the table would show
// what they did long ago. Measured on the built-in swarm: 8 vehicles lose their status at 20 and
// 40 ms and keep it at 60 ms, so each vehicle on the busiest channel costs 8 ms of period.
uint16_t telemetryPeriodFor(std::size_t busiest_channel, uint16_t asked_ms) {
    constexpr std::size_t kFullRateVehicles = 4;
    constexpr std::size_t kPerVehicle_ms = 8;
    if (busiest_channel <= kFullRateVehicles) {
        return asked_ms;
    }
    return static_cast<uint16_t>(std::max<std::size_t>(asked_ms, kPerVehicle_ms * busiest_channel));
}

std::filesystem::path defaultCacheDir() {
    const QString base = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
    if (base.isEmpty()) {
        return std::filesystem::temp_directory_path() / "nanoswarm-toc";
    }
    return std::filesystem::path(base.toStdString()) / "toc";
}
}  // namespace

// A listener on the broadcast pipe of the simulated swarm's channel: it hears every broadcast
// the dongle puts on the air (and never acks), so the time an e-stop left the host can be
// measured without touching the radio code.
class EstopSniffer final : public ns::radio::EmulatedRadioPeer {
public:
    std::optional<ns::radio::AirPacket> onAirPacket(const ns::radio::AirPacket& packet,
                                                    const ns::radio::AirInfo&) override {
        if (armed_.load() && isEmergencyStop(packet)) {
            std::lock_guard lock(mutex_);
            if (!seen_) {
                seen_ = Steady::now();
            }
        }
        return std::nullopt;
    }
    void arm() {
        std::lock_guard lock(mutex_);
        seen_.reset();
        armed_ = true;
    }
    std::optional<Steady::time_point> seen() const {
        std::lock_guard lock(mutex_);
        return seen_;
    }

private:
    std::atomic<bool> armed_{false};
    mutable std::mutex mutex_;
    std::optional<Steady::time_point> seen_;
};

ConsoleSession::ConsoleSession(SessionOptions options) : options_(std::move(options)) {
    if (options_.toc_cache_dir.empty()) {
        options_.toc_cache_dir = defaultCacheDir();
    }
    if (options_.telemetry_variables.empty() && options_.plot_telemetry) {
        options_.telemetry_variables = presetTelemetryVariables();
    }
    if (!options_.mocap_replay.empty()) {
        openReplay();
        return;
    }
    if (options_.roster.empty()) {
        openSimulated(std::clamp(options_.sim_vehicles, 1, 32), {});
        return;
    }
    std::optional<ns::station::Roster> roster;
    try {
        roster = ns::station::loadRoster(options_.roster);
    } catch (const ns::station::RosterError& e) {
        problem_ =
            sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                          "Could not load the swarm file %1 (line %2, field "
                                          "'%3'): %4\nRunning the built-in simulated swarm "
                                          "instead."),
                        {options_.roster.string(), std::to_string(e.line()), e.field(), e.what()});
    } catch (const std::exception& e) {
        problem_ = sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                                 "Could not load the swarm file %1: %2\nRunning "
                                                 "the built-in simulated swarm instead."),
                               {options_.roster.string(), e.what()});
    }
    if (!roster) {
        openSimulated(std::clamp(options_.sim_vehicles, 1, 32), {});
        return;
    }
    roster_file_ = options_.roster;
    try {
        openReal(*roster);
        return;
    } catch (const ns::radio::CrazyradioError& e) {
        problem_ = sessionText(
            QT_TRANSLATE_NOOP("ns::ui::ConsoleSession", "Cannot open the Crazyradio for %1: %2"),
            {options_.roster.string(), e.what()});
        if (problem_.find("udev") == std::string::npos) {
            // libusb itself failed (no USB in a container, ...): the rule is the usual fix.
            problem_ += sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                                      "\nIf a Crazyradio is plugged in, check "
                                                      "`lsusb` and the udev rule:\n%1"),
                                    {ns::radio::udevHint()});
        }
    } catch (const std::exception& e) {
        problem_ = sessionText(
            QT_TRANSLATE_NOOP("ns::ui::ConsoleSession", "Cannot reach the swarm of %1: %2"),
            {options_.roster.string(), e.what()});
    }
    // The real swarm is out of reach (no dongle, no permission, a socket): fly its vehicles in
    // the simulator meanwhile, under their roster names, so the operator can still rehearse.
    station_.reset();
    mocap_.reset();
    roster_.reset();
    mocap_settings_.reset();
    std::vector<ns::station::VehicleSpec> stand_ins;
    for (const auto* v : roster->enabled()) {
        stand_ins.push_back(*v);
    }
    const int n = std::max<int>(1, static_cast<int>(stand_ins.size()));
    problem_ += sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                              "\nSimulating the roster's %1 vehicle(s) instead."),
                            {std::to_string(n)});
    openSimulated(std::min(n, 32), stand_ins);
}

ConsoleSession::~ConsoleSession() {
    stop();
}

void ConsoleSession::stop() {
    if (stopped_) {
        return;
    }
    stopped_ = true;
    if (sim_) {
        sim_->stop();  // no more frames into the mocap input
    }
    if (mocap_) {
        mocap_->stop();
    }
    if (station_) {
        station_->stop();
    }
}

ns::station::StationConfig ConsoleSession::baseConfig() const {
    ns::station::StationConfig c;
    c.toc_cache_dir = options_.toc_cache_dir;
    c.telemetry_variables = options_.telemetry_variables;
    c.telemetry_period_ms = options_.telemetry_period_ms;
    // A variable the plots log fast (the position) also serves the status; logging it twice
    // would only cost air time. The event counters ride with the status (they only grow).
    std::erase_if(c.status_variables, [&](const std::string& v) {
        return std::find(c.telemetry_variables.begin(), c.telemetry_variables.end(), v) !=
               c.telemetry_variables.end();
    });
    for (const auto& v : eventCounterVariables()) {
        c.status_variables.push_back(v);
    }
    return c;
}

void ConsoleSession::openSimulated(int vehicles,
                                   const std::vector<ns::station::VehicleSpec>& stand_ins) {
    ns::sim::ServeConfig sc;
    sc.vehicles = vehicles;
    sc.udp_base_port = 0;       // in-process only: no sockets a second instance would fight for
    sc.natnet.enabled = false;  // frames reach the station through the hook below
    sc.spacing_m = options_.spacing_m;
    sim_ = std::make_unique<ns::sim::ServeEngine>(sc);

    ns::radio::EmulatedDongleConfig dc;
    dc.model = ns::radio::DongleModel::Crazyradio2;
    dc.real_time = true;  // the console should see real radio pacing
    emulated_ = std::make_shared<ns::radio::EmulatedDongle>(sim_->air(), dc);

    sniffer_ = std::make_shared<EstopSniffer>();
    ns::radio::PeerTuning tune;
    tune.channel = sim_->channel(0);
    tune.address = 0xE7E7E7E7FEull;  // no vehicle has it; only the broadcast pipe matters
    tune.listen_broadcast = true;
    sim_->air()->addPeer(sniffer_, tune);

    ns::station::StationConfig c = baseConfig();
    for (std::size_t i = 0; i < sim_->vehicleCount(); ++i) {
        ns::station::VehicleSpec v;
        v.name = "cf" + std::to_string(i + 1);
        if (i < stand_ins.size()) {
            // The roster's settings fly along; the address and start are the simulator's.
            const ns::station::VehicleSpec& r = stand_ins[i];
            v.name = r.name;
            v.type = r.type;
            v.firmware_params = r.firmware_params;
            v.battery = r.battery;
            v.reference_frame = r.reference_frame;
        }
        v.uri = sim_->radioUri(i);
        v.mocap_id = static_cast<int32_t>(sim_->radioAddress(i) & 0xFFu);
        v.initial_position_m =
            ns::sim::serveStartPosition(static_cast<int>(i), vehicles, options_.spacing_m)
                .cast<float>();
        c.roster.vehicles.push_back(v);
    }
    c.dongles = {emulated_};
    c.telemetry_period_ms = telemetryPeriodFor(sim_->vehicleCount(), c.telemetry_period_ms);
    station_ = std::make_unique<ns::station::Station>(c);

    auto push = std::make_unique<ns::station::PushMocapSource>("simulator");
    ns::station::PushMocapSource* source = push.get();
    mocap_ = std::move(push);
    station_->attachMocap(*mocap_);
    mocap_->start();
    sim_->onMocapFrame(
        [source](const ns::sim::natnet::Frame& f) { source->publish(toMocapFrame(f)); });
    sim_->start();
    station_->start();
    description_ = sessionText(
        QT_TRANSLATE_NOOP("ns::ui::ConsoleSession", "built-in simulated swarm, %1 vehicles"),
        {std::to_string(vehicles)});
    if (options_.auto_connect) {
        station_->connectVehicles();  // links come up by themselves; the result is in the table
    }
}

ns::station::MocapSettings natNetSettings(const ns::station::Roster& roster,
                                          const SessionOptions& o) {
    ns::station::MocapSettings m = roster.mocap.value_or(ns::station::MocapSettings{});
    if (o.natnet_server) {
        m.server_address = *o.natnet_server;
    }
    if (o.natnet_local) {
        m.local_address = *o.natnet_local;
    }
    if (o.natnet_unicast) {
        m.multicast = false;
    }
    if (o.natnet_y_up) {
        m.y_up = *o.natnet_y_up;
    }
    return m;
}

namespace {

// The roster's motion capture: VRPN (docs/mocap-vrpn.md) when its section says `type: vrpn`,
// else NatNet with `settings`; either is a MocapSource, so the station does not care which.
std::unique_ptr<ns::station::MocapSource> mocapFor(const ns::station::Roster& roster,
                                                   const ns::station::MocapSettings& settings) {
    if (settings.type == "vrpn") {
        ns::station::Roster r = roster;
        r.mocap = settings;
        return std::make_unique<ns::station::VrpnClient>(ns::station::vrpnConfig(r));
    }
    ns::station::NatNetClientConfig nc = ns::station::natNetConfig(settings);
    for (const auto* v : roster.enabled()) {
        if (!v->rigid_body.empty()) {
            nc.rigid_bodies.push_back({v->rigid_body, v->mocap_id});
        }
    }
    return std::make_unique<ns::station::NatNetClient>(nc);
}

}  // namespace

void ConsoleSession::openReal(const ns::station::Roster& roster) {
    ns::station::StationConfig c = baseConfig();
    c.roster = roster;
    // One Crazyradio per radio channel in use (the swarm radio gives each channel a dongle).
    std::set<int> channels;
    std::map<int, std::size_t> per_channel;
    for (const auto* v : roster.enabled()) {
        const ns::radio::Uri uri = ns::radio::parseUri(v->uri);
        if (uri.isRadio()) {
            channels.insert(uri.channel);
            ++per_channel[uri.channel];
        }
    }
    std::size_t busiest = 0;
    for (const auto& [channel, n] : per_channel) {
        busiest = std::max(busiest, n);
    }
    c.telemetry_period_ms = telemetryPeriodFor(busiest, c.telemetry_period_ms);
    for (std::size_t k = 0; k < channels.size(); ++k) {
        c.dongles.push_back(ns::radio::CrazyradioUsb::open(static_cast<unsigned>(k)));
    }
    station_ = std::make_unique<ns::station::Station>(c);
    roster_ = roster;
    // The command line's --natnet-* options are NatNet's; a VRPN section is taken as it is.
    const bool vrpn = roster.mocap && roster.mocap->type == "vrpn";
    mocap_settings_ = vrpn ? *roster.mocap : natNetSettings(roster, options_);
    mocap_ = mocapFor(roster, *mocap_settings_);
    station_->attachMocap(*mocap_);
    try {
        mocap_->start();
    } catch (const std::exception& e) {
        // The radio side still works (connect, parameters); without poses nobody may take off.
        problem_ = sessionText(
            QT_TRANSLATE_NOOP("ns::ui::ConsoleSession", "Motion capture (%1) is not running: %2"),
            {mocap_->name(), e.what()});
    }
    station_->start();
    description_ =
        sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession", "%1, %2 vehicles"),
                    {options_.roster.filename().string(), std::to_string(roster.enabled().size())});
}

std::filesystem::path ConsoleSession::liveRosterFile() const {
    return roster_ ? options_.roster : std::filesystem::path();
}

std::string ConsoleSession::restartMocap(const ns::station::MocapSettings& settings) {
    if (!roster_ || !station_ || stopped_) {
        return sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                             "Only a real swarm's motion capture can be changed."),
                           {});
    }
    if (mocap_) {
        mocap_->stop();  // its thread is gone before the next source talks to the station
    }
    mocap_settings_ = settings;
    roster_->mocap = settings;
    mocap_ = mocapFor(*roster_, settings);
    station_->attachMocap(*mocap_);
    try {
        mocap_->start();
    } catch (const std::exception& e) {
        return sessionText(
            QT_TRANSLATE_NOOP("ns::ui::ConsoleSession", "Motion capture (%1) is not running: %2"),
            {mocap_->name(), e.what()});
    }
    return {};
}

ns::station::Roster ConsoleSession::replayRoster() const {
    if (!options_.roster.empty()) {
        return ns::station::loadRoster(options_.roster);
    }
    const ns::rec::LogReader log(options_.mocap_replay.string());
    return ns::station::rosterOfLog(log);
}

// No radio is opened: the vehicles' links go to an emulated dongle on an air nobody listens
// on, the engine forwards no pose (StationConfig::poses_replayed) and refuses every command
// that would reach a vehicle, so a recording can never fly anything.
void ConsoleSession::openReplay() {
    ns::station::Roster roster;
    try {
        roster = replayRoster();
    } catch (const std::exception& e) {
        problem_ = sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                                 "Cannot replay %1: %2\nRunning the built-in "
                                                 "simulated swarm instead."),
                               {options_.mocap_replay.string(), e.what()});
        openSimulated(std::clamp(options_.sim_vehicles, 1, 32), {});
        return;
    }
    ns::station::StationConfig c = baseConfig();
    c.roster = roster;
    c.poses_replayed = true;
    ns::radio::EmulatedDongleConfig dc;
    dc.real_time = true;
    c.dongles = {std::make_shared<ns::radio::EmulatedDongle>(
        std::make_shared<ns::radio::EmulatedAir>(), dc)};
    station_ = std::make_unique<ns::station::Station>(c);
    ns::station::ReplayConfig rc;
    rc.log = options_.mocap_replay;
    rc.speed = options_.replay_speed;
    mocap_ = std::make_unique<ns::station::ReplayMocapSource>(rc);
    station_->attachMocap(*mocap_);
    const std::string log_name = options_.mocap_replay.filename().string();
    problem_ = sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                             "Replaying the motion capture of %1: the poses are "
                                             "from a recording. No radio is open, nothing is "
                                             "sent to the vehicles, and take-off is refused."),
                           {log_name});
    try {
        mocap_->start();
    } catch (const std::exception& e) {
        problem_ += '\n';
        problem_ += e.what();
    }
    station_->start();
    description_ =
        sessionText(QT_TRANSLATE_NOOP("ns::ui::ConsoleSession",
                                      "replay of %1, %2 vehicles (poses from a recording)"),
                    {log_name, std::to_string(roster.enabled().size())});
}

void ConsoleSession::armEstopProbe() {
    if (sniffer_) {
        sniffer_->arm();
    }
}

std::optional<std::chrono::steady_clock::time_point> ConsoleSession::estopSeen() const {
    return sniffer_ ? sniffer_->seen() : std::nullopt;
}

}  // namespace ns::ui
