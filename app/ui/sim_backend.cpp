#include "app/ui/sim_backend.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/station/formation.hpp"
#include "app/station/trajectory.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/supervisor.hpp"
#include "radio/emulated_air.hpp"

namespace nsui {

namespace {
using Steady = std::chrono::steady_clock;

constexpr uint8_t kSupervisorPort = 9;
constexpr uint8_t kLocalizationPort = 6;

// Supervisor ch 1 cmd 0x03, or the legacy localization generic type 3.
bool isEmergencyStop(const radio::AirPacket& p) {
    if (p.size < 2) {
        return false;
    }
    const uint8_t port = p.bytes[0] >> 4;
    const uint8_t channel = p.bytes[0] & 0x03;
    return channel == 1 && p.bytes[1] == 0x03 &&
           (port == kSupervisorPort || port == kLocalizationPort);
}

ns::widgets::LinkHealth health(radio::LinkState s) {
    switch (s) {
        case radio::LinkState::Connecting:
            return ns::widgets::LinkHealth::Connecting;
        case radio::LinkState::Connected:
            return ns::widgets::LinkHealth::Connected;
        case radio::LinkState::Lost:
            return ns::widgets::LinkHealth::Lost;
        case radio::LinkState::Disconnected:
            break;
    }
    return ns::widgets::LinkHealth::Disconnected;
}
}  // namespace

// A listener on the broadcast pipe of the swarm's channel: it hears every broadcast the dongle
// puts on the air (and never acks), so the time an e-stop left the host can be measured without
// touching the radio code.
class EstopSniffer final : public radio::EmulatedRadioPeer {
public:
    std::optional<radio::AirPacket> onAirPacket(const radio::AirPacket& packet,
                                                const radio::AirInfo&) override {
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

SimBackend::SimBackend(SimBackendConfig config) : config_(std::move(config)) {
    ns::sitl::ServeConfig sc;
    sc.vehicles = std::max(1, config_.vehicles);
    sc.udp_base_port = 0;       // in-process only: no sockets a second instance would fight for
    sc.natnet.enabled = false;  // poses go to the radio through the hook below
    sc.spacing_m = config_.spacing_m;
    engine_ = std::make_unique<ns::sitl::ServeEngine>(sc);

    radio::EmulatedDongleConfig dc;
    dc.realTime = true;  // the GUI should see real radio pacing
    dongle_ = std::make_shared<radio::EmulatedDongle>(engine_->air(), dc);
    radio_ =
        std::make_unique<radio::SwarmRadio>(std::vector<std::shared_ptr<radio::Dongle>>{dongle_});

    sniffer_ = std::make_shared<EstopSniffer>();
    radio::PeerTuning tune;
    tune.channel = engine_->channel(0);
    tune.address = 0xE7E7E7E7FEull;  // no vehicle has it; only the broadcast pipe matters
    tune.listenBroadcast = true;
    engine_->air()->addPeer(sniffer_, tune);

    for (std::size_t i = 0; i < engine_->vehicleCount(); ++i) {
        Vehicle v;
        v.name = i < config_.names.size() ? config_.names[i] : "cf" + std::to_string(i + 1);
        v.mocapId = static_cast<uint8_t>(engine_->radioAddress(i) & 0xFF);
        v.ref = radio_->addVehicle(engine_->radioUri(i), v.mocapId);
        vehicles_.push_back(v);
    }
    engine_->onMocapFrame([this](const ns::sitl::natnet::Frame& f) { onMocap(f); });
    engine_->start();
    radio_->start();
}

SimBackend::~SimBackend() {
    radio_->stop();
    engine_->stop();
}

void SimBackend::onMocap(const ns::sitl::natnet::Frame& frame) {
    std::vector<radio::MocapPose> poses;
    poses.reserve(frame.bodies.size());
    for (const auto& b : frame.bodies) {
        if (!b.tracked) {
            continue;
        }
        radio::MocapPose p;
        p.id = static_cast<uint8_t>(b.id);
        p.x_m = b.x;
        p.y_m = b.y;
        p.z_m = b.z;
        p.q = ns::crtp::WireQuat{b.qx, b.qy, b.qz, b.qw};
        poses.push_back(p);
    }
    radio_->submitPoses(poses);
    const auto now = Steady::now();
    std::lock_guard lock(mutex_);
    for (auto& v : vehicles_) {
        for (const auto& p : poses) {
            if (p.id == v.mocapId) {
                v.lastPose = now;
            }
        }
    }
    frameTimes_.push_back(now);
    std::erase_if(frameTimes_,
                  [&](Steady::time_point t) { return now - t > std::chrono::seconds(1); });
}

SwarmSnapshot SimBackend::snapshot() const {
    SwarmSnapshot s;
    const auto sims = engine_->snapshots();
    s.time_s = engine_->time_s();
    const auto now = Steady::now();
    std::lock_guard lock(mutex_);
    s.mocap_rate_hz = static_cast<double>(frameTimes_.size());
    for (std::size_t i = 0; i < vehicles_.size() && i < sims.size(); ++i) {
        const Vehicle& v = vehicles_[i];
        const auto& sim = sims[i];
        auto& sched = radio_->scheduler(v.ref.scheduler);
        const auto stats = sched.vehicleStats(v.ref.id);
        VehicleView out;
        auto& st = out.status;
        st.id = static_cast<int>(i + 1);
        st.name = QString::fromStdString(v.name);
        st.flight_state_known = true;
        st.flight_state = sim.state;
        st.supervisor_known = true;
        st.supervisor = sim.supervisor_bits;
        st.link = health(stats.state);
        st.battery_V = sim.vbat_V;
        if (stats.link.transfers > 0) {
            st.link_quality_pct = static_cast<float>(stats.link.linkQuality_pct);
            st.latency_ms = static_cast<float>(stats.link.latency_s * 1e3);
        }
        if (v.lastPose != Steady::time_point{}) {
            st.mocap_age_ms = std::chrono::duration<float, std::milli>(now - v.lastPose).count();
        }
        st.armed = (sim.supervisor_bits & ns::crtp::supervisor_bits::kIsArmed) != 0;
        st.position_valid = true;
        st.position_m = sim.position_m.cast<float>();
        out.has_setpoint = v.hasSetpoint;
        out.setpoint_m = v.setpoint_m;
        s.vehicles.push_back(out);
    }
    return s;
}

std::string SimBackend::description() const {
    return "built-in simulated swarm, " + std::to_string(vehicles_.size()) + " vehicles";
}

std::vector<std::size_t> SimBackend::resolve(const std::vector<int>& ids,
                                             std::string& error) const {
    std::vector<std::size_t> out;
    if (ids.empty()) {
        for (std::size_t i = 0; i < vehicles_.size(); ++i) {
            out.push_back(i);
        }
        return out;
    }
    for (int id : ids) {
        if (id < 1 || static_cast<std::size_t>(id) > vehicles_.size()) {
            error = "no vehicle with id " + std::to_string(id);
            return {};
        }
        out.push_back(static_cast<std::size_t>(id - 1));
    }
    return out;
}

bool SimBackend::everyone(const std::vector<std::size_t>& which) const {
    return which.size() == vehicles_.size();
}

void SimBackend::sendTo(std::size_t i, const ns::crtp::Packet& p) {
    const auto& ref = vehicles_[i].ref;
    radio_->scheduler(ref.scheduler).sendRequest(ref.id, p, radio::Priority::High);
}

CommandResult SimBackend::connect(const std::vector<int>& ids) {
    std::string error;
    if (resolve(ids, error).empty()) {
        return CommandResult::fail(error);
    }
    // The simulated vehicles are on the scheduler from the start; their links come up by
    // themselves with the first polls.
    return {true, "links are up (simulated swarm)"};
}

CommandResult SimBackend::takeoff(const std::vector<int>& ids, float height_m) {
    std::string error;
    const auto which = resolve(ids, error);
    if (which.empty()) {
        return CommandResult::fail(error);
    }
    const auto sims = engine_->snapshots();
    const float duration_s = std::max(1.5f, height_m / 0.4f);
    if (everyone(which)) {
        radio_->takeoffAll(height_m, duration_s);
    } else {
        ns::crtp::HlTakeoffLand2 m;
        m.height_m = height_m;
        m.use_current_yaw = true;
        m.duration_s = duration_s;
        for (std::size_t i : which) {
            sendTo(i, ns::crtp::encodeHlTakeoff2(m));
        }
    }
    std::lock_guard lock(mutex_);
    for (std::size_t i : which) {
        vehicles_[i].hasSetpoint = true;
        vehicles_[i].setpoint_m = sims[i].position_m.cast<float>();
        vehicles_[i].setpoint_m.z() = height_m;
    }
    return {true, "take-off to " + std::to_string(height_m).substr(0, 4) + " m"};
}

CommandResult SimBackend::land(const std::vector<int>& ids) {
    std::string error;
    const auto which = resolve(ids, error);
    if (which.empty()) {
        return CommandResult::fail(error);
    }
    const auto sims = engine_->snapshots();
    if (everyone(which)) {
        radio_->landAll(0.0f, 2.5f);
    } else {
        ns::crtp::HlTakeoffLand2 m;
        m.height_m = 0.0f;
        m.use_current_yaw = true;
        m.duration_s = 2.5f;
        for (std::size_t i : which) {
            sendTo(i, ns::crtp::encodeHlLand2(m));
        }
    }
    std::lock_guard lock(mutex_);
    for (std::size_t i : which) {
        vehicles_[i].hasSetpoint = true;
        vehicles_[i].setpoint_m = sims[i].position_m.cast<float>();
        vehicles_[i].setpoint_m.z() = 0.0f;
    }
    return {true, "landing"};
}

CommandResult SimBackend::moveTo(const std::vector<std::size_t>& which,
                                 const std::vector<ns::Vec3>& targets) {
    const auto sims = engine_->snapshots();
    for (std::size_t i : which) {
        if (sims[i].state != ns::FlightState::Flying) {
            return CommandResult::fail(vehicles_[i].name + " is not flying; take off first");
        }
    }
    // Every move lasts as long as the longest one, so all paths are straight lines travelled
    // in step — the plan the separation check sees is the plan the vehicles fly.
    double longest_m = 0.0;
    for (std::size_t k = 0; k < which.size(); ++k) {
        longest_m = std::max(
            longest_m,
            static_cast<double>((targets[k] - sims[which[k]].position_m.cast<float>()).norm()));
    }
    const double duration_s = std::max(1.0, longest_m / config_.goToSpeed_m_s);
    std::vector<station::PlannedPath> paths;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
        station::PlannedPath path;
        path.vehicle = vehicles_[i].name;
        path.trajectory = station::Trajectory(0.0);
        const ns::Vec3 from = sims[i].position_m.cast<float>();
        const auto it = std::find(which.begin(), which.end(), i);
        if (it == which.end()) {
            path.trajectory.append(station::Segment::hold(from, 0.0f));
            path.trajectory.append(station::Segment::plan(
                station::Segment::hold(from, 0.0f).sample(0.0), from, 0.0f, duration_s));
        } else {
            station::TrajectoryPoint start;
            start.p = from;
            path.trajectory.append(station::Segment::plan(
                start, targets[static_cast<std::size_t>(it - which.begin())], 0.0f, duration_s));
        }
        paths.push_back(std::move(path));
    }
    if (auto conflict = station::checkSeparation(paths, config_.minSeparation_m)) {
        return CommandResult::fail("refused: " + conflict->message());
    }
    for (std::size_t k = 0; k < which.size(); ++k) {
        ns::crtp::HlGoTo g;
        g.x_m = targets[k].x();
        g.y_m = targets[k].y();
        g.z_m = targets[k].z();
        g.duration_s = static_cast<float>(duration_s);
        sendTo(which[k], ns::crtp::encodeHlGoTo2(g));
    }
    std::lock_guard lock(mutex_);
    for (std::size_t k = 0; k < which.size(); ++k) {
        vehicles_[which[k]].hasSetpoint = true;
        vehicles_[which[k]].setpoint_m = targets[k];
    }
    std::ostringstream msg;
    msg << "moving " << which.size() << " vehicle(s), " << duration_s << " s";
    return {true, msg.str()};
}

CommandResult SimBackend::goTo(int id, const ns::Vec3& target_m) {
    std::string error;
    const auto which = resolve({id}, error);
    if (which.empty()) {
        return CommandResult::fail(error);
    }
    return moveTo(which, {target_m});
}

CommandResult SimBackend::formation(const std::vector<int>& ids, FormationKind kind,
                                    float height_m) {
    std::string error;
    const auto which = resolve(ids, error);
    if (which.empty()) {
        return CommandResult::fail(error);
    }
    const auto sims = engine_->snapshots();
    station::FormationSpec spec;
    spec.shape = kind == FormationKind::Grid ? station::FormationShape::Grid
                                             : station::FormationShape::Circle;
    ns::Vec3 centre = ns::Vec3::Zero();
    std::vector<ns::Vec3> starts;
    for (std::size_t i : which) {
        starts.push_back(sims[i].position_m.cast<float>());
        centre += starts.back();
    }
    centre /= static_cast<float>(which.size());
    spec.center_m = ns::Vec3(centre.x(), centre.y(), height_m);
    spec.spacing_m = 0.6f;
    const auto targets = station::formationTargets(spec, which.size());
    const auto assign = station::assignTargets(starts, targets);
    std::vector<ns::Vec3> mine;
    for (std::size_t k = 0; k < which.size(); ++k) {
        mine.push_back(targets[assign[k]]);
    }
    return moveTo(which, mine);
}

CommandResult SimBackend::emergencyStop(const std::vector<int>& ids) {
    std::string error;
    const auto which = resolve(ids, error);
    if (which.empty()) {
        return CommandResult::fail(error);
    }
    if (everyone(which)) {
        radio_->emergencyStopAll();
    } else {
        for (std::size_t i : which) {
            const auto& ref = vehicles_[i].ref;
            radio_->scheduler(ref.scheduler).emergencyStop(ref.id);
        }
    }
    std::lock_guard lock(mutex_);
    for (std::size_t i : which) {
        vehicles_[i].hasSetpoint = false;
    }
    return {true, "E-STOP sent"};
}

void SimBackend::armEstopProbe() {
    sniffer_->arm();
}

std::optional<std::chrono::steady_clock::time_point> SimBackend::estopSeen() const {
    return sniffer_->seen();
}

}  // namespace nsui
