#include "app/station/mocap_source.hpp"

#include <chrono>

namespace ns::station {

Clock steadyClock() {
    return [] {
        return std::chrono::duration_cast<Nanos>(
            std::chrono::steady_clock::now().time_since_epoch());
    };
}

const RigidBodyPose* MocapFrame::find(int32_t id) const {
    for (const RigidBodyPose& b : bodies) {
        if (b.id == id) {
            return &b;
        }
    }
    return nullptr;
}

void MocapSource::setFrameHandler(FrameHandler handler) {
    std::lock_guard lock(mutex_);
    handler_ = std::move(handler);
}

void MocapSource::setClock(Clock clock) {
    std::lock_guard lock(mutex_);
    clock_ = std::move(clock);
}

Nanos MocapSource::now() const {
    Clock c;
    {
        std::lock_guard lock(mutex_);
        c = clock_;
    }
    return c();
}

MocapStats MocapSource::stats() const {
    const Nanos t = now();
    std::lock_guard lock(mutex_);
    MocapStats s = stats_;
    if (last_) {
        s.last_frame_age = t - *last_;
    }
    return s;
}

void MocapSource::deliver(const MocapFrame& frame) {
    FrameHandler handler;
    {
        std::lock_guard lock(mutex_);
        ++stats_.frames;
        if (last_number_ && frame.frame_number > *last_number_ + 1) {
            stats_.dropped += frame.frame_number - *last_number_ - 1;
        }
        last_number_ = frame.frame_number;
        if (last_) {
            const double dt = std::chrono::duration<double>(frame.received - *last_).count();
            if (dt >= 0.0) {
                // Mean interval over ~20 frames (a mean of 1/dt would explode on frames that
                // arrive in a burst); steady enough to display, quick to follow a rate change.
                mean_interval_s_ = mean_interval_s_ <= 0.0
                                       ? dt
                                       : mean_interval_s_ + (dt - mean_interval_s_) / 20.0;
                stats_.rate_hz = mean_interval_s_ > 0.0 ? 1.0 / mean_interval_s_ : 0.0;
            }
        }
        last_ = frame.received;
        handler = handler_;
    }
    if (handler) {
        handler(frame);
    }
}

void MocapSource::countMalformed(const std::string& why) {
    std::lock_guard lock(mutex_);
    ++stats_.malformed;
    stats_.last_error = why;
}

void MocapSource::countIgnored() {
    std::lock_guard lock(mutex_);
    ++stats_.ignored;
}

void MocapSource::countRepeated() {
    std::lock_guard lock(mutex_);
    ++stats_.repeated;
}

void MocapSource::countBackwards() {
    std::lock_guard lock(mutex_);
    ++stats_.backwards;
}

void MocapSource::setError(const std::string& why) {
    std::lock_guard lock(mutex_);
    stats_.last_error = why;
}

// --- MocapTracker -------------------------------------------------------------------------------

MocapTracker::MocapTracker(Nanos lost_after) : lost_after_(lost_after) {}

void MocapTracker::update(const MocapFrame& frame) {
    std::lock_guard lock(mutex_);
    for (const RigidBodyPose& p : frame.bodies) {
        Body& b = bodies_[p.id];
        if (p.tracked) {
            if (b.ever_tracked) {
                noteTrackedInterval(b, p, frame.received);
            }
            b.pose = p;
            b.seen = frame.received;
            b.latency_s = frame.latency_s;
            b.ever_tracked = true;
            b.lost = false;
        } else if (!b.lost) {
            b.lost = true;
            ++b.lost_events;
        }
    }
}

void MocapTracker::noteTrackedInterval(Body& b, const RigidBodyPose& p, Nanos received) {
    const double dt_s = std::chrono::duration<double>(received - b.seen).count();
    if (dt_s <= 0.0) {
        return;
    }
    // The mean interval, not a mean of 1/dt, which explodes on poses that arrive in a burst.
    b.interval_s = b.interval_s <= 0.0 ? dt_s : b.interval_s + (dt_s - b.interval_s) / 20.0;
    b.rate_hz = 1.0 / b.interval_s;
    const float reach_m = kJump_m + kJumpSpeed_m_s * static_cast<float>(dt_s);
    if ((p.position_m - b.pose.position_m).norm() > reach_m) {
        ++b.jumps;
    }
}

std::optional<MocapTracker::Body> MocapTracker::body(int32_t id, Nanos now) const {
    std::lock_guard lock(mutex_);
    auto it = bodies_.find(id);
    if (it == bodies_.end()) {
        return std::nullopt;
    }
    Body b = it->second;
    if (!b.lost && now - b.seen > lost_after_) {
        b.lost = true;  // silently gone: Motive stops listing a body it cannot see
    }
    return b;
}

std::optional<Nanos> MocapTracker::age(int32_t id, Nanos now) const {
    std::lock_guard lock(mutex_);
    auto it = bodies_.find(id);
    if (it == bodies_.end() || !it->second.ever_tracked) {
        return std::nullopt;
    }
    return now - it->second.seen;
}

bool MocapTracker::lost(int32_t id, Nanos now) const {
    const auto b = body(id, now);
    return !b || b->lost;
}

// --- PushMocapSource ----------------------------------------------------------------------------

PushMocapSource::PushMocapSource(std::string name) : name_(std::move(name)) {}

void PushMocapSource::start() {
    std::lock_guard lock(run_mutex_);
    running_ = true;
}

void PushMocapSource::stop() {
    std::lock_guard lock(run_mutex_);
    running_ = false;
}

bool PushMocapSource::running() const {
    std::lock_guard lock(run_mutex_);
    return running_;
}

void PushMocapSource::publish(MocapFrame frame) {
    if (!running()) {
        return;
    }
    if (frame.received == Nanos{0}) {
        frame.received = now();
    }
    deliver(frame);
}

}  // namespace ns::station
