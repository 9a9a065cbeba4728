#include "app/station/mocap_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "app/recorder/log_reader.hpp"

namespace ns::station {
namespace {

constexpr std::size_t kFramesPerRead = 500;
constexpr double kMinSpeed = 0.01;
constexpr double kMaxSpeed = 100.0;

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", s);
    return buf;
}

}  // namespace

ns::rec::RecordedMocapFrame recordedMocapFrame(const MocapFrame& frame, double t_s) {
    ns::rec::RecordedMocapFrame out;
    out.t_s = t_s;
    out.frame_number = frame.frame_number;
    out.source_t_s = frame.timestamp_s;
    out.latency_s = frame.latency_s;
    out.bodies.reserve(frame.bodies.size());
    for (const RigidBodyPose& p : frame.bodies) {
        ns::rec::RecordedBody b;
        b.id = p.id;
        b.tracked = p.tracked;
        b.position_m[0] = p.position_m.x();
        b.position_m[1] = p.position_m.y();
        b.position_m[2] = p.position_m.z();
        b.q_mv[0] = p.q_mv.w();
        b.q_mv[1] = p.q_mv.x();
        b.q_mv[2] = p.q_mv.y();
        b.q_mv[3] = p.q_mv.z();
        b.mean_error_m = p.mean_error_m;
        out.bodies.push_back(b);
    }
    return out;
}

MocapFrame replayedMocapFrame(const ns::rec::RecordedMocapFrame& frame) {
    MocapFrame out;
    out.frame_number = frame.frame_number;
    out.timestamp_s = frame.source_t_s;
    out.latency_s = frame.latency_s;
    out.bodies.reserve(frame.bodies.size());
    for (const ns::rec::RecordedBody& b : frame.bodies) {
        RigidBodyPose p;
        p.id = b.id;
        p.tracked = b.tracked;
        p.position_m = ns::Vec3(b.position_m[0], b.position_m[1], b.position_m[2]);
        p.q_mv = ns::Quat(b.q_mv[0], b.q_mv[1], b.q_mv[2], b.q_mv[3]);
        p.mean_error_m = b.mean_error_m;
        out.bodies.push_back(p);
    }
    return out;
}

Roster rosterOfLog(const ns::rec::LogReader& log) {
    Roster r;
    for (const ns::rec::LogVehicle& v : log.vehicles()) {
        VehicleSpec s;
        s.name = v.name;
        s.mocap_id = v.mocap_id.value_or(v.id + 1);
        // A log of nanoswarm-sim names no URI: Crazyswarm's for the body id, never dialled
        // (a replay opens no radio, docs/station.md).
        s.uri = v.uri.empty() ? crazyswarmUri(s.mocap_id, 80) : v.uri;
        r.vehicles.push_back(s);
    }
    validateRoster(r);
    return r;
}

ReplayMocapSource::ReplayMocapSource(ReplayConfig config) : config_(std::move(config)) {
    config_.speed =
        std::clamp(std::isfinite(config_.speed) ? config_.speed : 1.0, kMinSpeed, kMaxSpeed);
}

ReplayMocapSource::~ReplayMocapSource() {
    stop();
}

std::string ReplayMocapSource::name() const {
    std::string n = "replay of " + config_.log.filename().string();
    if (config_.speed != 1.0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " at %gx", config_.speed);
        n += buf;
    }
    return n;
}

void ReplayMocapSource::start() {
    stop();
    try {
        log_ = std::make_unique<ns::rec::LogReader>(config_.log.string());
    } catch (const ns::rec::LogReadError& e) {
        throw std::runtime_error(std::string("replay: ") + e.what());
    }
    frames_in_log_ = log_->mocapFrameCount();
    if (frames_in_log_ == 0) {
        throw std::runtime_error("replay: '" + config_.log.string() +
                                 "' holds no raw mocap frames (recorded before log format 2, or "
                                 "by nanoswarm-sim)");
    }
    {
        std::lock_guard lock(wait_mutex_);
        stopping_ = false;
    }
    finished_ = false;
    replayed_ = 0;
    running_ = true;
    thread_ = std::thread([this] { loop(); });
}

void ReplayMocapSource::stop() {
    {
        std::lock_guard lock(wait_mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) {
        thread_.join();
    }
    running_ = false;
}

bool ReplayMocapSource::waitUntil(std::chrono::steady_clock::time_point due) {
    std::unique_lock lock(wait_mutex_);
    return !wake_.wait_until(lock, due, [this] { return stopping_; });
}

void ReplayMocapSource::loop() {
    using Steady = std::chrono::steady_clock;
    const Steady::time_point wall0 = Steady::now();
    std::optional<double> t_first_s;
    double t_last_s = 0.0;
    int64_t after = 0;
    for (;;) {
        const std::vector<ns::rec::RecordedMocapFrame> frames =
            log_->mocapFrames(after, kFramesPerRead);
        if (frames.empty()) {
            break;
        }
        for (const ns::rec::RecordedMocapFrame& f : frames) {
            t_first_s = t_first_s.value_or(f.t_s);
            // Recorded arrival times are the pace; a frame stamped before its predecessor (a
            // clock step while recording) goes at once.
            const double offset_s = std::max(0.0, f.t_s - *t_first_s) / config_.speed;
            const auto due = wall0 + std::chrono::duration_cast<Steady::duration>(
                                         std::chrono::duration<double>(offset_s));
            if (!waitUntil(due)) {
                return;  // stop(): running_ is cleared there
            }
            MocapFrame m = replayedMocapFrame(f);
            m.received = now();
            deliver(m);
            ++replayed_;
            t_last_s = f.t_s;
        }
        after = frames.back().row;
    }
    const double span_s = t_first_s ? t_last_s - *t_first_s : 0.0;
    setError("replay: end of the recording (" + std::to_string(replayed_.load()) + " frames, " +
             seconds(span_s) + " s)");
    finished_ = true;
    running_ = false;
}

}  // namespace ns::station
