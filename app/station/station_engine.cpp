#include "app/station/station_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "app/station/station_internal.hpp"
#include "core/calib/marker_calibration.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace ns::station {

namespace {
constexpr std::size_t kEventHistory = 200;
}  // namespace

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
    std::ostringstream o;
    o << toString(stage);
    switch (stage) {
        case ConnectStage::ParamToc:
            o << " " << paramReceived << "/" << paramTotal;
            break;
        case ConnectStage::LogToc:
            o << " " << logReceived << "/" << logTotal;
            break;
        case ConnectStage::LogBlocks:
            o << " " << blocksStarted << "/" << blocks;
            break;
        case ConnectStage::Failed:
            o << ": " << error;
            break;
        default:
            break;
    }
    return o.str();
}

const char* toString(PilotMode m) {
    switch (m) {
        case PilotMode::Grounded:
            return "grounded";
        case PilotMode::TakingOff:
            return "taking off";
        case PilotMode::Hovering:
            return "hovering";
        case PilotMode::Moving:
            return "moving";
        case PilotMode::Landing:
            return "landing";
        case PilotMode::Touchdown:
            return "touchdown";
        case PilotMode::Manual:
            return "manual";
        case PilotMode::Stopped:
            return "stopped";
        case PilotMode::LinkLost:
            return "link lost";
    }
    return "?";
}

bool flying(PilotMode m) {
    return m == PilotMode::Hovering || m == PilotMode::Moving || m == PilotMode::Landing ||
           m == PilotMode::Manual;
}

void PoseSink::forward(const MocapFrame& frame) {
    bodies_.clear();
    for (const RigidBodyPose& b : frame.bodies) {
        ns::radio::MocapBody m;
        m.bodyId = b.id;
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
      tracker_(std::chrono::duration_cast<Nanos>(
          std::chrono::duration<double>(config_.mocapLostAfter_s))) {
    validateRoster(config_.roster);
    if (config_.clock) {
        clock_ = config_.clock;
    } else if (!config_.dongles.empty() && config_.dongles.front()) {
        std::shared_ptr<ns::radio::Dongle> d = config_.dongles.front();
        clock_ = [d] { return d->now(); };
    } else {
        clock_ = steadyClock();
    }
    pilot_ = ns::ManualPilot(config_.manual);

    bool any_radio = false;
    for (const VehicleSpec& s : config_.roster.vehicles) {
        any_radio = any_radio || (s.enabled && ns::radio::parseUri(s.uri).isRadio());
    }
    if (any_radio) {
        if (config_.dongles.empty()) {
            throw std::invalid_argument("station: the roster has radio:// vehicles but no dongle");
        }
        radio_ = std::make_unique<ns::radio::SwarmRadio>(config_.dongles, config_.scheduler);
    }
    poses_ = std::make_unique<PoseSink>(radio_.get());

    for (std::size_t i = 0; i < config_.roster.vehicles.size(); ++i) {
        auto v = std::make_unique<Vehicle>();
        v->index = i;
        v->spec = config_.roster.vehicles[i];
        v->groundZ_m = v->spec.initialPosition_m.z();
        const ns::radio::Uri uri = ns::radio::parseUri(v->spec.uri);
        v->isRadio = uri.isRadio();
        v->packedId = ns::crtp::packedIdFromAddress(uri.address);
        if (v->spec.enabled) {
            if (v->isRadio) {
                v->ref = radio_->addVehicle(v->spec.uri);
                v->connection = &radio_->link(v->ref);
                ns::radio::MocapForwarder::Assignment a;
                a.bodyId = v->spec.mocapId;
                a.packedId = v->packedId;
                if (config_.applyMarkerCalibration && v->spec.hasMarkerCalibration) {
                    a.q_bm = v->spec.q_bm;
                }
                poses_->forwarder().assign(a);
            } else if (uri.scheme == ns::radio::UriScheme::Udp) {
                v->udp = ns::radio::UdpConnection::open(uri);
                v->connection = v->udp.get();
                PoseSink::UdpTarget t;
                t.body = v->spec.mocapId;
                if (config_.applyMarkerCalibration && v->spec.hasMarkerCalibration) {
                    t.q_bm = v->spec.q_bm;
                }
                t.connection = v->connection;
                poses_->addUdp(t);
            } else {
                throw std::invalid_argument("station: " + v->spec.name + ": " + v->spec.uri +
                                            " is not supported (radio:// or udp://)");
            }
            ns::radio::ParamClientConfig pc;
            pc.cacheDir = config_.tocCacheDir;
            pc.requests = config_.requests;
            pc.clock = clock_;
            ns::radio::LogClientConfig lc;
            lc.cacheDir = config_.tocCacheDir;
            lc.requests = config_.requests;
            lc.clock = clock_;
            v->params = std::make_unique<ns::radio::ParamClient>(*v->connection, pc);
            v->logs = std::make_unique<ns::radio::LogClient>(*v->connection, lc);
            v->console = std::make_unique<ns::radio::ConsoleClient>();
            v->router = std::make_unique<ns::radio::CrtpRouter>(*v->connection);
            v->router->add(*v->params);
            v->router->add(*v->logs);
            v->router->add(*v->console);
            Vehicle* raw = v.get();
            v->console->setLineHandler([this, raw](const std::string& line) {
                post([this, raw, line] { event(raw, "console: " + line); });
            });
        }
        vehicles_.push_back(std::move(v));
    }
    if (radio_) {
        for (std::size_t s = 0; s < radio_->schedulerCount(); ++s) {
            radio_->scheduler(s).setStateHandler([this, s](ns::radio::SwarmScheduler::VehicleId id,
                                                           ns::radio::LinkState state,
                                                           const std::string& reason) {
                post([this, s, id, state, reason] {
                    for (auto& v : vehicles_) {
                        if (v->isRadio && v->connection != nullptr && v->ref.scheduler == s &&
                            v->ref.id == id) {
                            onLinkState(*v, state, reason);
                        }
                    }
                });
            });
        }
        if (config_.radioThreads) {
            radio_->start();
        }
    }
    publishStatus();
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
        std::lock_guard lock(inboxMutex_);
        inbox_.push_back(std::move(work));
        wake = wake_;
    }
    if (wake) {
        wake();
    }
}

void StationEngine::setWakeHandler(std::function<void()> wake) {
    std::lock_guard lock(inboxMutex_);
    wake_ = std::move(wake);
}

void StationEngine::drainPosted() {
    for (int round = 0; round < 8; ++round) {  // work may post more work
        std::vector<std::function<void()>> work;
        {
            std::lock_guard lock(inboxMutex_);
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
    onEvent_ = std::move(handler);
}

void StationEngine::event(const Vehicle* v, const std::string& text) {
    StationEvent e{now(), v ? v->spec.name : std::string(), text};
    {
        std::lock_guard lock(statusMutex_);
        events_.push_back(e);
        while (events_.size() > kEventHistory) {
            events_.pop_front();
        }
    }
    if (onEvent_) {
        onEvent_(e);
    }
}

std::vector<StationEvent> StationEngine::events() const {
    std::lock_guard lock(statusMutex_);
    return {events_.begin(), events_.end()};
}

std::vector<std::string> StationEngine::vehicleNames() const {
    std::vector<std::string> out;
    for (const auto& v : vehicles_) {
        out.push_back(v->spec.name);
    }
    return out;
}

StationEngine::Vehicle* StationEngine::find(const std::string& name) {
    for (auto& v : vehicles_) {
        if (v->spec.name == name) {
            return v.get();
        }
    }
    return nullptr;
}

CommandResult StationEngine::select(const std::vector<std::string>& names,
                                    std::vector<Vehicle*>& out) {
    out.clear();
    if (names.empty()) {
        for (auto& v : vehicles_) {
            if (v->spec.enabled) {
                out.push_back(v.get());
            }
        }
        if (out.empty()) {
            return CommandResult::fail("no enabled vehicle in the roster");
        }
        return {};
    }
    std::set<std::string> seen;
    for (const std::string& n : names) {
        Vehicle* v = find(n);
        if (v == nullptr) {
            return CommandResult::fail(n + ": no such vehicle in the roster");
        }
        if (!v->spec.enabled) {
            return CommandResult::fail(n + ": disabled in the roster");
        }
        if (seen.insert(n).second) {
            out.push_back(v);
        }
    }
    return {};
}

std::optional<ns::Vec3> StationEngine::mocapPosition(const Vehicle& v) const {
    const auto b = tracker_.body(v.spec.mocapId, now());
    if (!b || b->lost) {
        return std::nullopt;
    }
    return b->pose.position_m;
}

TrajectoryPoint StationEngine::currentSetpoint(const Vehicle& v, double t) const {
    if (v.mode == PilotMode::Manual) {
        return v.lastSetpoint;
    }
    if (!v.plan.empty()) {
        return v.plan.sample(t);
    }
    return v.lastSetpoint;
}

// --- mocap
// ----------------------------------------------------------------------------------------

void StationEngine::attachMocap(MocapSource& source) {
    source.setClock(clock_);
    source.setFrameHandler([this](const MocapFrame& f) { onMocapFrame(f); });
}

void StationEngine::onMocapFrame(const MocapFrame& raw) {
    const MocapFrame frame = calibrateFrame(raw);  // frame alignment, observers
    tracker_.update(frame);
    if (const auto tap = recordingTap(); tap && tap->mocap) {
        tap->mocap(frame);
    }
    poses_->forward(frame);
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
        if (!v->isRadio) {
            v->link = v->connection->state();
        } else if (radio_) {
            const ns::radio::LinkState s = radio_->state(v->ref);
            if (s != v->link) {
                onLinkState(*v, s, "");
            }
        }
        v->router->tick();
        advanceConnect(*v);
        advanceFlight(*v, t);
    }
    advanceStepTest(t);
    lastTick_s_ = t;
    publishStatus();
}

void StationEngine::publishStatus() {
    std::vector<VehicleStatus> out;
    const Nanos n = now();
    for (const auto& v : vehicles_) {
        VehicleStatus s;
        s.index = v->index;
        s.name = v->spec.name;
        s.uri = v->spec.uri;
        s.enabled = v->spec.enabled;
        s.connect = v->progress;
        s.mode = v->mode;
        s.streaming = v->streaming;
        s.setpoint = v->lastSetpoint;
        s.setpointsSent = v->setpointsSent;
        if (v->connection != nullptr) {
            s.link = v->isRadio && radio_ ? radio_->state(v->ref) : v->connection->state();
            const ns::radio::LinkStats ls = v->connection->stats();
            s.linkQuality_pct = ls.linkQuality_pct;
            s.latency_ms = ls.latency_s * 1e3;
            s.packetLoss = ls.packetLoss;
        }
        const double t = toSeconds(n);
        s.flightState = v->flightState(t);
        if (auto b = v->value("pm.vbat", t)) {
            s.battery_V = static_cast<float>(*b);
        }
        if (auto b = v->value("supervisor.info", t)) {
            s.supervisorInfo = static_cast<uint16_t>(*b);
        }
        if (auto b = v->value("cmdrWdt.state", t)) {
            s.watchdogState = static_cast<int>(*b);
        }
        const auto x = v->value("stateEstimate.x", t), y = v->value("stateEstimate.y", t),
                   z = v->value("stateEstimate.z", t);
        if (x && y && z) {
            s.estimate_m =
                ns::Vec3(static_cast<float>(*x), static_cast<float>(*y), static_cast<float>(*z));
        }
        if (const auto b = tracker_.body(v->spec.mocapId, n)) {
            s.hasPose = true;
            s.mocapLost = b->lost;
            s.position_m = b->pose.position_m;
            s.q_bv = config_.applyMarkerCalibration && v->spec.hasMarkerCalibration
                         ? ns::applyMarkerCalibration(b->pose.q_mv, v->spec.q_bm)
                         : b->pose.q_mv;
            if (const auto age = tracker_.age(v->spec.mocapId, n)) {
                s.mocapAge_s = toSeconds(*age);
            }
        }
        out.push_back(std::move(s));
    }
    std::lock_guard lock(statusMutex_);
    status_ = std::move(out);
}

std::vector<VehicleStatus> StationEngine::status() const {
    std::lock_guard lock(statusMutex_);
    return status_;
}

std::optional<VehicleStatus> StationEngine::status(const std::string& name) const {
    std::lock_guard lock(statusMutex_);
    for (const VehicleStatus& s : status_) {
        if (s.name == name) {
            return s;
        }
    }
    return std::nullopt;
}

}  // namespace ns::station
