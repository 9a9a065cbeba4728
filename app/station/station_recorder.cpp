#include "app/station/station_recorder.hpp"

#include "app/station/mocap_replay.hpp"

#include <QStandardPaths>
#include <QString>

#include <chrono>
#include <ctime>
#include <system_error>
#include <unordered_map>

#include "core/catalog/catalog.hpp"
#include "core/flight/state_machine.hpp"

namespace ns::station {

namespace {

using ns::rec::ChannelKind;

double toSeconds(Nanos t) {
    return std::chrono::duration<double>(t).count();
}

std::string dateTimeName(int attempt) {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%d_%H-%M-%S", &tm);
    std::string name = buf;
    if (attempt > 0) {
        name += '_';
        name += std::to_string(attempt + 1);
    }
    name += ".nslog";
    return name;
}

// The firmware's event counters (log group `event`) and the event kind each one means.
const char* counterKind(const std::string& variable) {
    if (variable == "event.landing") {
        return "landing";
    }
    if (variable == "event.collision") {
        return "collision";
    }
    if (variable == "event.estop") {
        return "estop";
    }
    if (variable == "event.poseLost") {
        return "note";
    }
    return nullptr;
}

}  // namespace

std::filesystem::path defaultRecordingsFolder() {
    const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return std::filesystem::path(base.toStdString()) / "recordings";
}

struct StationRecorder::Session {
    std::unique_ptr<ns::rec::LogWriter> writer;
    Nanos t0{0};
    bool automatic = false;
    std::vector<int> vehicle_ids;        // by station index
    std::map<int32_t, int> by_mocap_id;  // mocap rigid body → writer vehicle
    std::map<std::string, int> by_name;  // vehicle name → writer vehicle
    std::vector<VehicleTrack> tracks;    // by station index
    std::vector<bool> has_event_counters;  // firmware event.* seen: they give the events
    std::vector<std::unordered_map<std::string, int>> telemetry_channels;  // by station index
    uint64_t last_event_sequence = 0;  // the newest event written (or older than the recording)
};

StationRecorder::StationRecorder(StationEngine& engine, RecorderConfig config)
    : engine_(engine), config_(std::move(config)) {
    if (config_.folder.empty()) {
        config_.folder = defaultRecordingsFolder();
    }
    telemetry_token_ =
        engine_.telemetry().subscribe([this](const TelemetryHub::Batch& b) { onTelemetry(b); });
    auto tap = std::make_shared<StationEngine::RecordingTap>();
    tap->mocap = [this](const MocapFrame& f) { onMocap(f); };
    tap->raw_mocap = [this](const MocapFrame& f) { onRawMocap(f); };
    tap->param = [this](const std::string& v, const std::string& p, double x) { onParam(v, p, x); };
    engine_.setRecordingTap(std::move(tap));
}

StationRecorder::~StationRecorder() {
    bool gone = false;
    {
        std::lock_guard lock(mutex_);
        gone = engine_gone_;
    }
    if (!gone) {
        engine_.setRecordingTap(nullptr);
        engine_.telemetry().unsubscribe(telemetry_token_);
    }
    {
        std::lock_guard lock(mutex_);
        stopLocked();
    }
    waitClosed();
}

double StationRecorder::t(Nanos station) const {
    return toSeconds(station - session_->t0);
}

bool StationRecorder::start() {
    std::lock_guard lock(mutex_);
    suppress_auto_ = false;
    if (session_) {
        session_->automatic = false;  // a manual start takes over a running auto recording
        return true;
    }
    return startLocked(false);
}

bool StationRecorder::startLocked(bool automatic) {
    if (engine_gone_) {
        last_.error = "the station has stopped";
        return false;
    }
    std::error_code ec;
    std::filesystem::create_directories(config_.folder, ec);
    if (ec) {
        last_.error = "cannot create the recordings folder '" + config_.folder.string() +
                      "': " + ec.message();
        return false;
    }
    std::filesystem::path path;
    for (int attempt = 0; attempt < 100; ++attempt) {
        path = config_.folder / dateTimeName(attempt);
        if (!std::filesystem::exists(path, ec)) {
            break;
        }
    }
    ns::rec::WriterOptions wo;
    wo.application = "nanoswarm";
    wo.source = "station";
    wo.commit_interval_s = config_.commit_interval_s;
    std::string err;
    auto writer = ns::rec::LogWriter::create(path.string(), wo, &err);
    if (!writer) {
        last_.error = err;
        return false;
    }
    auto s = std::make_unique<Session>();
    s->writer = std::move(writer);
    s->t0 = engine_.now();
    s->automatic = automatic;
    if (const auto before = engine_.events(); !before.empty()) {
        s->last_event_sequence = before.back().sequence;
    }
    const auto& roster = engine_.config().roster;
    const auto names = engine_.vehicleNames();
    for (const std::string& name : names) {
        ns::rec::VehicleInfo info;
        info.name = name;
        if (const VehicleSpec* spec = roster.find(name)) {
            info.uri = spec->uri;
            info.mocap_id = spec->mocap_id;
        }
        const int id = s->writer->addVehicle(info);
        s->vehicle_ids.push_back(id);
        s->by_name[name] = id;
        if (info.mocap_id) {
            s->by_mocap_id[*info.mocap_id] = id;
        }
    }
    s->tracks.resize(names.size());
    s->has_event_counters.assign(names.size(), false);
    s->telemetry_channels.resize(names.size());
    s->writer->event(0.0, -1, "note", automatic ? "recording started (auto)" : "recording started");
    last_ = RecorderInfo{};
    last_.recording = true;
    last_.automatic = automatic;
    last_.file = path.string();
    session_ = std::move(s);
    return true;
}

void StationRecorder::stop() {
    std::lock_guard lock(mutex_);
    if (session_ && session_->automatic) {
        // Respected until every vehicle has landed; then auto-record arms again.
        suppress_auto_ = true;
    }
    stopLocked();
}

void StationRecorder::stopLocked() {
    if (!session_) {
        return;
    }
    auto s = std::move(session_);
    session_.reset();
    const double end = toSeconds(engineNow() - s->t0);
    s->writer->event(end, -1, "note", "recording stopped");
    const auto st = s->writer->stats();
    last_.recording = false;
    last_.elapsed_s = end;
    last_.samples = st.samples_queued;
    if (!s->writer->ok()) {
        last_.error = s->writer->error();
    }
    // The final commit runs on its own thread: whoever stops (the engine's thread on an auto
    // stop) does not wait for the disk.
    closers_.emplace_back([w = std::move(s->writer), end]() mutable { w->close(end); });
}

void StationRecorder::detachEngine() {
    std::lock_guard lock(mutex_);
    engine_gone_ = true;
}

Nanos StationRecorder::engineNow() const {
    return engine_gone_ ? last_now_ : engine_.now();
}

void StationRecorder::waitClosed() {
    std::vector<std::thread> closers;
    {
        std::lock_guard lock(mutex_);
        closers.swap(closers_);
    }
    for (auto& c : closers) {
        c.join();
    }
}

void StationRecorder::flush() {
    std::lock_guard lock(mutex_);
    if (session_) {
        session_->writer->flush();
    }
}

void StationRecorder::setAutoRecord(bool on) {
    std::lock_guard lock(mutex_);
    config_.auto_record = on;
}

bool StationRecorder::autoRecord() const {
    std::lock_guard lock(mutex_);
    return config_.auto_record;
}

void StationRecorder::setAutoStopAfter(double seconds) {
    std::lock_guard lock(mutex_);
    config_.auto_stop_after_s = seconds;
}

RecorderInfo StationRecorder::info() const {
    std::lock_guard lock(mutex_);
    RecorderInfo i = last_;
    if (session_) {
        i.recording = true;
        i.automatic = session_->automatic;
        i.elapsed_s = toSeconds(engineNow() - session_->t0);
        const auto st = session_->writer->stats();
        i.samples = st.samples_queued;
        if (!session_->writer->ok()) {
            i.error = session_->writer->error();
        }
    }
    return i;
}

int StationRecorder::vehicleId(const std::string& name) const {
    const auto it = session_->by_name.find(name);
    return it == session_->by_name.end() ? -1 : it->second;
}

void StationRecorder::onTelemetry(const TelemetryHub::Batch& batch) {
    std::lock_guard lock(mutex_);
    if (!session_) {
        return;
    }
    Session& s = *session_;
    const double t0 = toSeconds(s.t0);
    std::vector<ns::rec::LogWriter::Sample> out;
    out.reserve(batch.size());
    for (const TelemetrySample& x : batch) {
        if (x.vehicle >= s.vehicle_ids.size()) {
            continue;
        }
        const int vid = s.vehicle_ids[x.vehicle];
        const double t_s = x.station_time_s - t0;
        auto& known = s.telemetry_channels[x.vehicle];
        auto it = known.find(x.variable);
        if (it == known.end()) {
            // Units from the catalog (the same description the vehicle's TOC comes from).
            const ns::catalog::LogVarSpec* d = ns::catalog::findLogVarSpec(x.variable.c_str());
            it = known
                     .emplace(x.variable,
                              s.writer->channel(vid, ns::rec::telemetryChannelName(x.variable),
                                                d ? d->unit : "", ChannelKind::Telemetry))
                     .first;
        }
        out.push_back({it->second, t_s, x.value});
        // The firmware's own event counters: an increase is a detection, at the vehicle's time.
        if (const char* kind = counterKind(x.variable)) {
            s.has_event_counters[x.vehicle] = true;
            auto& seen = s.tracks[x.vehicle].event_counters;
            const auto it = seen.find(x.variable);
            if (it != seen.end() && x.value > it->second) {
                s.writer->event(t_s, vid, kind,
                                std::string(kind) == "note" ? "pose lost" : "detected on board");
            }
            seen[x.variable] = x.value;
        }
    }
    s.writer->samples(out);
}

void StationRecorder::onMocap(const MocapFrame& frame) {
    std::lock_guard lock(mutex_);
    if (!session_) {
        return;
    }
    Session& s = *session_;
    const double t_s = t(frame.received);
    static const char* names[] = {"mocap.x",  "mocap.y",  "mocap.z", "mocap.qw",
                                  "mocap.qx", "mocap.qy", "mocap.qz"};
    for (const RigidBodyPose& b : frame.bodies) {
        const auto it = s.by_mocap_id.find(b.id);
        if (it == s.by_mocap_id.end() || !b.tracked) {
            continue;
        }
        const double v[] = {b.position_m.x(), b.position_m.y(), b.position_m.z(), b.q_mv.w(),
                            b.q_mv.x(),       b.q_mv.y(),       b.q_mv.z()};
        for (int i = 0; i < 7; ++i) {
            const int ch =
                s.writer->channel(it->second, names[i], i < 3 ? "m" : "", ChannelKind::Mocap);
            s.writer->sample(ch, t_s, v[i]);
        }
    }
}

void StationRecorder::onRawMocap(const MocapFrame& frame) {
    std::lock_guard lock(mutex_);
    if (session_) {
        session_->writer->mocapFrame(recordedMocapFrame(frame, t(frame.received)));
    }
}

void StationRecorder::onParam(const std::string& vehicle, const std::string& param, double value) {
    std::lock_guard lock(mutex_);
    if (!session_) {
        return;
    }
    const int vid = vehicleId(vehicle);
    if (vid >= 0) {
        session_->writer->param(t(engineNow()), vid, param, value);
    }
}

void StationRecorder::trackStatus(const VehicleStatus& st, VehicleTrack& tr, double now_s,
                                  bool first) {
    Session& s = *session_;
    const int vid = s.vehicle_ids[st.index];
    auto& w = *s.writer;
    const bool counters = s.has_event_counters[st.index];
    if (!tr.mode || *tr.mode != st.mode) {
        w.event(now_s, vid, "mode", toString(st.mode));
        if (st.mode == PilotMode::TakingOff) {
            w.event(now_s, vid, "takeoff", "");
        } else if (st.mode == PilotMode::Stopped && !first) {
            w.event(now_s, vid, "estop", "");
        } else if (st.mode == PilotMode::LinkLost && !first) {
            w.event(now_s, vid, "link_lost", "in the air");
        }
        tr.mode = st.mode;
    }
    if (st.flight_state && (!tr.fsm || *tr.fsm != *st.flight_state)) {
        const ns::FlightState f = *st.flight_state;
        w.event(now_s, vid, "mode", std::string("fsm ") + ns::flightStateName(f));
        // Without the firmware's event counters the state machine tells the detections.
        if (!counters && tr.fsm) {
            if (f == ns::FlightState::Landed && ns::isAirborne(*tr.fsm)) {
                w.event(now_s, vid, "landing", "fsm landed");
            } else if (f == ns::FlightState::CollisionReaction) {
                w.event(now_s, vid, "collision", "fsm collision reaction");
            } else if (f == ns::FlightState::Emergency) {
                w.event(now_s, vid, "estop", "fsm emergency");
            }
        }
        tr.fsm = f;
    }
    if (!tr.link || *tr.link != st.link) {
        if (tr.link && st.link == ns::radio::LinkState::Lost) {
            w.event(now_s, vid, "link_lost", "");
        } else if (tr.link && st.link == ns::radio::LinkState::Connected) {
            w.event(now_s, vid, "link_up", "");
        }
        tr.link = st.link;
    }
    if (st.setpoints_sent != tr.setpoints_sent || (first && st.streaming)) {
        tr.setpoints_sent = st.setpoints_sent;
        if (st.streaming) {
            static const char* names[] = {
                "setpoint.x",  "setpoint.y",  "setpoint.z",  "setpoint.vx", "setpoint.vy",
                "setpoint.vz", "setpoint.ax", "setpoint.ay", "setpoint.az", "setpoint.yaw"};
            static const char* units[] = {"m",   "m",     "m",     "m/s",   "m/s",
                                          "m/s", "m/s^2", "m/s^2", "m/s^2", "rad"};
            const auto& p = st.setpoint;
            const double v[] = {p.p.x(), p.p.y(), p.p.z(), p.v.x(), p.v.y(),
                                p.v.z(), p.a.x(), p.a.y(), p.a.z(), p.yaw_rad};
            for (int i = 0; i < 10; ++i) {
                w.sample(w.channel(vid, names[i], units[i], ChannelKind::Setpoint), now_s, v[i]);
            }
        }
    }
    trackMocapHealth(st, tr, now_s);
    if (st.mode == PilotMode::Manual) {
        const ns::Sticks k = engine_.sticks();
        static const char* names[] = {"gamepad.x", "gamepad.y", "gamepad.z", "gamepad.yaw"};
        const double v[] = {k.x, k.y, k.z, k.yaw};
        for (int i = 0; i < 4; ++i) {
            w.sample(w.channel(vid, names[i], "", ChannelKind::Gamepad), now_s, v[i]);
        }
    }
}

void StationRecorder::trackMocapHealth(const VehicleStatus& st, VehicleTrack& tr, double now_s) {
    if (!st.has_pose) {
        return;  // never seen: nothing to say yet
    }
    Session& s = *session_;
    const int vid = s.vehicle_ids[st.index];
    auto& w = *s.writer;
    if (tr.mocap_lost && *tr.mocap_lost != st.mocap_lost) {
        w.event(now_s, vid, "note", st.mocap_lost ? "mocap: lost" : "mocap: tracked again");
    }
    tr.mocap_lost = st.mocap_lost;
    const auto sample = [&](const char* name, const char* unit, double value) {
        w.sample(w.channel(vid, name, unit, ChannelKind::Mocap), now_s, value);
    };
    sample("mocap.tracked", "", st.mocap_lost ? 0.0 : 1.0);
    sample("mocap.rate", "Hz", st.mocap.rate_hz);
    if (st.mocap_age_s) {
        sample("mocap.age", "ms", *st.mocap_age_s * 1e3);
    }
    if (st.mocap.latency_ms) {
        sample("mocap.latency", "ms", *st.mocap.latency_ms);
    }
}

void StationRecorder::onTick() {
    {
        std::lock_guard lock(mutex_);
        if (engine_gone_) {
            return;
        }
    }
    const auto status = engine_.status();
    const Nanos now = engine_.now();
    const double now_abs = toSeconds(now);
    std::lock_guard lock(mutex_);
    last_now_ = now;

    bool anyFlying = false;
    for (const auto& s : status) {
        anyFlying = anyFlying || inTheAir(s);
    }
    if (anyFlying) {
        all_landed_since_s_.reset();
    } else if (!all_landed_since_s_) {
        all_landed_since_s_ = now_abs;
    }
    if (!anyFlying) {
        suppress_auto_ = false;
    }
    if (!session_ && config_.auto_record && anyFlying && !suppress_auto_) {
        startLocked(true);
    }
    if (session_ && session_->automatic && all_landed_since_s_ &&
        now_abs - *all_landed_since_s_ >= config_.auto_stop_after_s) {
        stopLocked();
    }
    if (!session_) {
        return;
    }
    Session& s = *session_;
    const double now_s = t(now);
    for (const auto& st : status) {
        if (st.index < s.tracks.size()) {
            const bool first = !s.tracks[st.index].mode.has_value();
            trackStatus(st, s.tracks[st.index], now_s, first);
        }
    }
    // The station's own messages (connect, hand-overs, ...) as notes, the commands it refused
    // and the vehicles' console lines, each under its kind. By sequence, not time: the events of
    // one tick share a time.
    for (const StationEvent& e : engine_.events()) {
        if (e.sequence <= s.last_event_sequence) {
            continue;
        }
        s.last_event_sequence = e.sequence;
        s.writer->event(t(e.time), e.vehicle.empty() ? -1 : vehicleId(e.vehicle),
                        recordedKind(e.kind), e.text);
    }
}

}  // namespace ns::station
