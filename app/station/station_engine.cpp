#include "app/station/station_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "app/station/station_calibration.hpp"
#include "app/station/station_connect.hpp"
#include "app/station/station_context.hpp"
#include "app/station/station_flight.hpp"
#include "app/station/station_internal.hpp"
#include "app/station/station_params.hpp"
#include "app/station/station_step.hpp"
#include "app/station/station_trajectory.hpp"
#include "core/calib/marker_calibration.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace ns::station {

namespace {
constexpr std::size_t kEventHistory = 200;
}  // namespace

bool inTheAir(const VehicleStatus& s) {
    return flying(s.mode) || s.mode == PilotMode::LinkLost ||
           (s.flight_state && ns::isAirborne(*s.flight_state));
}

std::string joinNames(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) {
        out += (out.empty() ? "" : ", ") + s;
    }
    return out;
}

const char* toString(ConnectStage s) {
    switch (s) {
        case ConnectStage::Idle:
            return "idle";
        case ConnectStage::Link:
            return "waiting for the link";
        case ConnectStage::ParamToc:
            return "parameter TOC";
        case ConnectStage::Configure:
            return "configuring";
        case ConnectStage::LogToc:
            return "log TOC";
        case ConnectStage::LogBlocks:
            return "log blocks";
        case ConnectStage::Ready:
            return "ready";
        case ConnectStage::Failed:
            return "failed";
    }
    return "?";
}

std::string ConnectProgress::describe() const {
    return englishText(message());
}

StationMessage ConnectProgress::message() const {
    auto of = [](std::size_t done, std::size_t total) {
        return std::vector<std::string>{std::to_string(done), std::to_string(total)};
    };
    switch (stage) {
        case ConnectStage::Idle:
            return stationMessage(MessageId::StageIdle);
        case ConnectStage::Link:
            return stationMessage(MessageId::StageLink);
        case ConnectStage::ParamToc:
            return stationMessage(MessageId::StageParamToc, of(param_received, param_total));
        case ConnectStage::Configure:
            return stationMessage(MessageId::StageConfigure);
        case ConnectStage::LogToc:
            return stationMessage(MessageId::StageLogToc, of(log_received, log_total));
        case ConnectStage::LogBlocks:
            return stationMessage(MessageId::StageLogBlocks, of(blocks_started, blocks));
        case ConnectStage::Ready:
            return stationMessage(MessageId::StageReady);
        case ConnectStage::Failed:
            return stationMessage(MessageId::StageFailed, {error});
    }
    return stationMessage(MessageId::Verbatim, {"?"});
}

void PoseSink::forward(const MocapFrame& frame) {
    bodies_.clear();
    for (const RigidBodyPose& b : frame.bodies) {
        ns::radio::MocapBody m;
        m.body_id = b.id;
        m.position_m = b.position_m;
        m.q_mv = b.q_mv;
        m.tracked = b.tracked;
        bodies_.push_back(m);
    }
    forwarder_.forward(bodies_);
    for (const UdpTarget& t : udp_) {
        const RigidBodyPose* b = frame.find(t.body);
        if (b == nullptr || !b->tracked) {
            continue;
        }
        const ns::Quat q = ns::applyMarkerCalibration(b->q_mv, t.q_bm);
        ns::crtp::ExtPose e{b->position_m.x(), b->position_m.y(), b->position_m.z(),
                            ns::crtp::fromQuat(q)};
        t.connection->send(ns::crtp::encodeExtPose(e), ns::radio::Priority::High);
    }
}

// --- construction
// ---------------------------------------------------------------------------------

StationEngine::StationEngine(StationConfig config)
    : config_(std::move(config)),
      clock_(stationClock(config_)),
      tracker_(std::chrono::duration_cast<Nanos>(
          std::chrono::duration<double>(config_.mocap_lost_after_s))) {
    validateRoster(config_.roster);
    if (anyRadioVehicle(config_.roster)) {
        if (config_.dongles.empty()) {
            throw std::invalid_argument("station: the roster has radio:// vehicles but no dongle");
        }
        radio_ = std::make_unique<ns::radio::SwarmRadio>(config_.dongles, config_.scheduler);
    }
    poses_ = std::make_unique<PoseSink>(radio_.get());
    makeServices();
    for (std::size_t i = 0; i < config_.roster.vehicles.size(); ++i) {
        vehicles_.push_back(makeVehicle(i));
    }
    if (radio_) {
        routeLinkStates();
        if (config_.radio_threads) {
            radio_->start();
        }
    }
    publishStatus();
}

Clock StationEngine::stationClock(const StationConfig& config) {
    if (config.clock) {
        return config.clock;
    }
    if (!config.dongles.empty() && config.dongles.front()) {
        std::shared_ptr<ns::radio::Dongle> d = config.dongles.front();
        return [d] { return d->now(); };
    }
    return steadyClock();
}

bool StationEngine::anyRadioVehicle(const Roster& roster) {
    return std::any_of(roster.vehicles.begin(), roster.vehicles.end(), [](const VehicleSpec& s) {
        return s.enabled && ns::radio::parseUri(s.uri).isRadio();
    });
}

std::unique_ptr<StationVehicle> StationEngine::makeVehicle(std::size_t index) {
    auto v = std::make_unique<StationVehicle>();
    v->index = index;
    v->spec = config_.roster.vehicles[index];
    v->ground_z_m = v->spec.initial_position_m.z();
    const ns::radio::Uri uri = ns::radio::parseUri(v->spec.uri);
    v->is_radio = uri.isRadio();
    v->packed_id = ns::crtp::packedIdFromAddress(uri.address);
    if (!v->spec.enabled) {
        return v;
    }
    if (v->is_radio) {
        attachRadioLink(*v);
    } else if (uri.scheme == ns::radio::UriScheme::Udp) {
        attachUdpLink(*v, uri);
    } else {
        throw std::invalid_argument("station: " + v->spec.name + ": " + v->spec.uri +
                                    " is not supported (radio:// or udp://)");
    }
    attachClients(*v);
    return v;
}

void StationEngine::attachRadioLink(StationVehicle& v) {
    v.ref = radio_->addVehicle(v.spec.uri);
    v.connection = &radio_->link(v.ref);
    ns::radio::MocapForwarder::Assignment a;
    a.body_id = v.spec.mocap_id;
    a.packed_id = v.packed_id;
    if (config_.apply_marker_calibration && v.spec.has_marker_calibration) {
        a.q_bm = v.spec.q_bm;
    }
    poses_->forwarder().assign(a);
}

void StationEngine::attachUdpLink(StationVehicle& v, const ns::radio::Uri& uri) {
    v.udp = ns::radio::UdpConnection::open(uri);
    v.connection = v.udp.get();
    PoseSink::UdpTarget t;
    t.body = v.spec.mocap_id;
    if (config_.apply_marker_calibration && v.spec.has_marker_calibration) {
        t.q_bm = v.spec.q_bm;
    }
    t.connection = v.connection;
    poses_->addUdp(t);
}

void StationEngine::attachClients(StationVehicle& v) {
    ns::radio::ParamClientConfig pc;
    pc.cache_dir = config_.toc_cache_dir;
    pc.requests = config_.requests;
    pc.clock = clock_;
    ns::radio::LogClientConfig lc;
    lc.cache_dir = config_.toc_cache_dir;
    lc.requests = config_.requests;
    lc.clock = clock_;
    v.params = std::make_unique<ns::radio::ParamClient>(*v.connection, pc);
    v.logs = std::make_unique<ns::radio::LogClient>(*v.connection, lc);
    v.console = std::make_unique<ns::radio::ConsoleClient>();
    ns::radio::MemoryClientConfig mc;
    mc.clock = clock_;
    v.memory = std::make_unique<ns::radio::MemoryClient>(*v.connection, mc);
    v.uploader = std::make_unique<ns::radio::TrajectoryUploader>(*v.connection, *v.memory,
                                                                 config_.requests, clock_);
    v.router = std::make_unique<ns::radio::CrtpClientRouter>(*v.connection);
    v.router->add(*v.params);
    v.router->add(*v.logs);
    v.router->add(*v.console);
    v.router->add(*v.memory);
    v.router->add(*v.uploader);
    StationVehicle* raw = &v;
    v.console->setLineHandler([this, raw](const std::string& line) {
        post([this, raw, line] {
            noteWatchdogLine(*raw, line);
            event(raw, stationMessage(MessageId::ConsoleLine, {line}), StationEventKind::Console);
        });
    });
}

void StationEngine::noteWatchdogLine(StationVehicle& v, const std::string& line) {
    // The vehicle's own words (firmware/services/commander.cpp) arrive before the next status
    // sample would: count them as its cmdrWdt.state, 1 holding and 2 landing.
    std::optional<double> state;
    if (line.rfind("WDT: landing", 0) == 0) {
        state = 2.0;
    } else if (line.rfind("WDT: ", 0) == 0 && line.find("holding") != std::string::npos) {
        state = 1.0;
    }
    if (state) {
        v.latest["cmdrWdt.state"] = {*state, seconds()};
    }
    // "EVT: pose lost, levelling out and descending" (firmware/crtp_router.cpp): the failsafe
    // flies now. No status variable carries it: one more would split the status block in two
    // packets, too many for eight vehicles on a radio (console_session.cpp, telemetryPeriodFor).
    if (line.rfind("EVT: pose lost", 0) == 0) {
        v.pose_failsafe_s = seconds();
    }
}

void StationEngine::endPoseFailsafe(StationVehicle& v, double now_s) {
    if (!v.pose_failsafe_s) {
        return;
    }
    const auto it = v.latest.find("fsm.state");
    const auto state = v.flightState(now_s);
    if (it != v.latest.end() && it->second.station_s > *v.pose_failsafe_s && state &&
        !ns::isAirborne(*state)) {
        v.pose_failsafe_s.reset();
    }
}

void StationEngine::makeServices() {
    context_ = std::make_unique<StationContext>(StationContext{
        config_, clock_, radio_.get(), *poses_, vehicles_, tracker_, telemetry_,
        [this](std::function<void()> work) { post(std::move(work)); },
        [this](const StationVehicle* v, StationMessage what) { event(v, std::move(what)); }});
    connect_ = std::make_unique<ConnectSequence>(*context_);
    flight_ = std::make_unique<FlightService>(*context_);
    params_ = std::make_unique<StationParamService>(*context_, taps_);
    steps_ = std::make_unique<StepTestService>(*context_, *flight_);
    calibration_ = std::make_unique<CalibrationService>(*context_, *connect_, *params_, *flight_);
    trajectory_ = std::make_unique<TrajectoryService>(*context_, *flight_);
}

void StationEngine::routeLinkStates() {
    // The schedulers report on their worker threads: hop to the engine's.
    for (std::size_t s = 0; s < radio_->schedulerCount(); ++s) {
        radio_->scheduler(s).setStateHandler([this, s](ns::radio::SwarmScheduler::VehicleId id,
                                                       ns::radio::LinkState state,
                                                       const std::string& reason) {
            post([this, s, id, state, reason] {
                for (auto& v : vehicles_) {
                    if (v->is_radio && v->connection != nullptr && v->ref.scheduler == s &&
                        v->ref.id == id) {
                        onLinkState(*v, state, reason);
                    }
                }
            });
        });
    }
}

StationEngine::~StationEngine() {
    if (radio_) {
        radio_->stop();
    }
    // Routers detach from the links before the links (owned by the radio) go.
    for (auto& v : vehicles_) {
        v->router.reset();
    }
}

// --- small helpers
// --------------------------------------------------------------------------------

Nanos StationEngine::now() const {
    return clock_();
}

double StationEngine::seconds() const {
    return toSeconds(now());
}

void StationEngine::post(std::function<void()> work) {
    std::function<void()> wake;
    {
        std::lock_guard lock(inbox_mutex_);
        inbox_.push_back(std::move(work));
        wake = wake_;
    }
    if (wake) {
        wake();
    }
}

void StationEngine::setWakeHandler(std::function<void()> wake) {
    std::lock_guard lock(inbox_mutex_);
    wake_ = std::move(wake);
}

void StationEngine::drainPosted() {
    for (int round = 0; round < 8; ++round) {  // work may post more work
        std::vector<std::function<void()>> work;
        {
            std::lock_guard lock(inbox_mutex_);
            work.swap(inbox_);
        }
        if (work.empty()) {
            return;
        }
        for (auto& w : work) {
            w();
        }
    }
}

void StationEngine::setEventHandler(EventHandler handler) {
    on_event_ = std::move(handler);
}

const char* recordedKind(StationEventKind kind) {
    switch (kind) {
        case StationEventKind::Event:
            return "note";
        case StationEventKind::Refusal:
            return "refusal";
        case StationEventKind::Console:
            return "console";
    }
    return "note";
}

void StationEngine::event(const StationVehicle* v, StationMessage what, StationEventKind kind) {
    StationEvent e;
    e.time = now();
    e.vehicle = v ? v->spec.name : std::string();
    e.text = englishText(what);
    e.kind = kind;
    e.what = std::move(what);
    {
        std::lock_guard lock(status_mutex_);
        e.sequence = ++event_sequence_;
        events_.push_back(e);
        while (events_.size() > kEventHistory) {
            events_.pop_front();
        }
    }
    if (on_event_) {
        on_event_(e);
    }
}

std::vector<StationEvent> StationEngine::events() const {
    std::lock_guard lock(status_mutex_);
    return {events_.begin(), events_.end()};
}

std::vector<std::string> StationEngine::vehicleNames() const {
    std::vector<std::string> out;
    for (const auto& v : vehicles_) {
        out.push_back(v->spec.name);
    }
    return out;
}

// --- mocap
// ----------------------------------------------------------------------------------------

void StationEngine::attachMocap(MocapSource& source) {
    source.setClock(clock_);
    source.setFrameHandler([this](const MocapFrame& f) { onMocapFrame(f); });
}

void StationEngine::onMocapFrame(const MocapFrame& raw) {
    taps_.rawMocap(raw);  // as the source gave it: what a replay plays back
    const MocapFrame frame = calibration_->calibrateFrame(raw);  // frame alignment, observers
    tracker_.update(frame);
    taps_.mocap(frame);
    if (!config_.poses_replayed) {
        poses_->forward(frame);  // a recording never reaches a vehicle (docs/station.md)
    }
}

// --- the tick
// -------------------------------------------------------------------------------------

void StationEngine::tick() {
    drainPosted();
    const double t = seconds();
    for (auto& v : vehicles_) {
        if (!v->spec.enabled) {
            continue;
        }
        if (!v->is_radio) {
            v->link = v->connection->state();
        } else if (radio_) {
            const ns::radio::LinkState s = linkState(*v, now());
            if (s != v->link) {
                onLinkState(*v, s, s == ns::radio::LinkState::Lost ? "no ack" : "");
            }
        }
        v->router->tick();
        endPoseFailsafe(*v, t);
        connect_->advanceReboot(*v);
        connect_->advance(*v);
        trajectory_->advance(*v, t);
        flight_->advance(*v, t);
    }
    steps_->advance(t);  // after the flight: it records what was streamed this tick
    flight_->endTick(t);
    publishStatus();
}

ns::radio::LinkState StationEngine::linkState(const StationVehicle& v, Nanos n) const {
    const ns::radio::LinkState s = radio_->state(v.ref);
    if (s != ns::radio::LinkState::Connected) {
        return s;
    }
    const Nanos last_ack = v.connection->stats().last_ack;
    const double silence_s = toSeconds(n - last_ack);
    return last_ack.count() > 0 && silence_s > config_.link_silence_s ? ns::radio::LinkState::Lost
                                                                      : s;
}

void StationEngine::onLinkState(StationVehicle& v, ns::radio::LinkState s,
                                const std::string& reason) {
    const ns::radio::LinkState before = v.link;
    v.link = s;
    if (s == before) {
        return;
    }
    if (s == ns::radio::LinkState::Lost) {
        event(&v, reason.empty() ? stationMessage(MessageId::LinkLost)
                                 : stationMessage(MessageId::LinkLostBecause, {reason}));
        flight_->onLinkLost(v);
    } else if (s == ns::radio::LinkState::Connected) {
        trajectory_->onLinkUp(v);
        connect_->onLinkUp(v);
    }
}

void StationEngine::publishStatus() {
    std::vector<VehicleStatus> out;
    const Nanos n = now();
    for (const auto& v : vehicles_) {
        out.push_back(statusOf(*v, n));
    }
    std::lock_guard lock(status_mutex_);
    status_ = std::move(out);
}

MocapHealth mocapHealth(const MocapTracker::Body& body, double link_latency_ms) {
    MocapHealth h;
    h.rate_hz = body.lost ? 0.0 : body.rate_hz;
    h.occlusions = body.lost_events;
    h.jumps = body.jumps;
    if (body.latency_s) {
        h.latency_ms = *body.latency_s * 1e3 + link_latency_ms;
    }
    return h;
}

VehicleStatus StationEngine::statusOf(const StationVehicle& v, Nanos n) const {
    VehicleStatus s;
    s.index = v.index;
    s.name = v.spec.name;
    s.uri = v.spec.uri;
    s.enabled = v.spec.enabled;
    s.connect = v.progress;
    s.mode = v.pilot.mode;
    s.streaming = v.streaming;
    s.setpoint = v.last_setpoint;
    s.setpoints_sent = v.setpoints_sent;
    const double t = toSeconds(n);
    if (v.connection != nullptr) {
        s.link = v.is_radio && radio_ ? linkState(v, n) : v.connection->state();
        const ns::radio::LinkStats ls = v.connection->stats();
        // The window holds the last transfers, however old: a lost link has no quality now.
        s.link_quality_pct = s.link == ns::radio::LinkState::Lost ? 0.0 : ls.link_quality_pct;
        s.latency_ms = ls.latency_s * 1e3;
        s.packet_loss = ls.packet_loss;
        if (v.is_radio && ls.last_ack.count() > 0) {
            s.ack_age_s = std::max(0.0, toSeconds(n - ls.last_ack));
        }
    }
    s.report_age_s = v.reportAge_s(t);
    s.rebooting = v.reboot_sent_s.has_value();
    s.flight_state = v.flightState(t);
    if (auto b = v.value("pm.vbat", t)) {
        s.battery_V = static_cast<float>(*b);
    }
    if (auto b = v.value("supervisor.info", t)) {
        s.supervisor_info = static_cast<uint16_t>(*b);
    }
    if (auto b = v.value("cmdrWdt.state", t)) {
        s.watchdog_state = static_cast<int>(*b);
    }
    s.pose_failsafe = v.pose_failsafe_s.has_value();
    const auto x = v.value("stateEstimate.x", t), y = v.value("stateEstimate.y", t),
               z = v.value("stateEstimate.z", t);
    if (x && y && z) {
        s.estimate_m =
            ns::Vec3(static_cast<float>(*x), static_cast<float>(*y), static_cast<float>(*z));
    }
    if (const auto b = tracker_.body(v.spec.mocap_id, n)) {
        s.has_pose = true;
        s.mocap_lost = b->lost;
        s.position_m = b->pose.position_m;
        s.q_bv = config_.apply_marker_calibration && v.spec.has_marker_calibration
                     ? ns::applyMarkerCalibration(b->pose.q_mv, v.spec.q_bm)
                     : b->pose.q_mv;
        if (const auto age = tracker_.age(v.spec.mocap_id, n)) {
            s.mocap_age_s = toSeconds(*age);
        }
        s.mocap = mocapHealth(*b, s.latency_ms);
    }
    return s;
}

std::vector<VehicleStatus> StationEngine::status() const {
    std::lock_guard lock(status_mutex_);
    return status_;
}

std::optional<VehicleStatus> StationEngine::status(const std::string& name) const {
    std::lock_guard lock(status_mutex_);
    for (const VehicleStatus& s : status_) {
        if (s.name == name) {
            return s;
        }
    }
    return std::nullopt;
}

}  // namespace ns::station
