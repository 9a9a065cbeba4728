#include "widgets/plot/telemetry_model.hpp"

#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns::widgets {

TelemetryModel::TelemetryModel(QObject* parent) : TelemetryModel(Config{}, parent) {}

TelemetryModel::TelemetryModel(const Config& config, QObject* parent)
    : QObject(parent),
      config_(config),
      capacity_(static_cast<std::size_t>(std::ceil(config.history_s * config.rate_hz)) + 1) {}

TelemetryModel::~TelemetryModel() = default;

void TelemetryModel::push(int vehicle, const QString& variable, double time_s, double value) {
    push(TraceSample{vehicle, variable, time_s, value});
}

void TelemetryModel::push(const TraceSample& sample) {
    std::lock_guard lock(mutex_);
    if (pending_.size() >= config_.max_pending) {
        ++dropped_;
        return;
    }
    pending_.push_back(sample);
}

void TelemetryModel::push(const std::vector<TraceSample>& samples) {
    std::lock_guard lock(mutex_);
    for (const TraceSample& s : samples) {
        if (pending_.size() >= config_.max_pending) {
            ++dropped_;
            continue;
        }
        pending_.push_back(s);
    }
}

void TelemetryModel::pushAttitude(int vehicle, const QString& group, double time_s, const Quat& q) {
    const Vec3 rpy = quatToEuler(q.normalized());
    static const QString kRoll = QStringLiteral(".roll");
    static const QString kPitch = QStringLiteral(".pitch");
    static const QString kYaw = QStringLiteral(".yaw");
    std::lock_guard lock(mutex_);
    if (pending_.size() + 3 > config_.max_pending) {
        dropped_ += 3;
        return;
    }
    pending_.push_back({vehicle, group + kRoll, time_s, rpy.x()});
    pending_.push_back({vehicle, group + kPitch, time_s, rpy.y()});
    pending_.push_back({vehicle, group + kYaw, time_s, rpy.z()});
}

void TelemetryModel::pushEvent(const PlotEvent& event) {
    std::lock_guard lock(mutex_);
    pending_events_.push_back(event);
}

std::uint64_t TelemetryModel::droppedSamples() const {
    std::lock_guard lock(mutex_);
    return dropped_;
}

TimeSeries& TelemetryModel::ringFor(const TraceKey& key) {
    auto it = rings_.find(key);
    if (it == rings_.end()) {
        it = rings_.insert(key, std::make_shared<TimeSeries>(capacity_));
    }
    return **it;
}

namespace {

// The firmware's event counters (log group `event`) that become plot events.
std::optional<EventKind> counterEventKind(const QString& variable) {
    static const QString kGroup = QStringLiteral("event.");
    if (!variable.startsWith(kGroup)) {
        return std::nullopt;
    }
    // The counter's name is the kind the recorder writes for it (event.estop → "estop").
    const EventKind kind = eventKindFromString(QStringView(variable).mid(kGroup.size()));
    if (kind == EventKind::Landing || kind == EventKind::Collision ||
        kind == EventKind::EmergencyStop) {
        return kind;
    }
    return std::nullopt;
}

}  // namespace

void TelemetryModel::takeSample(const TraceSample& s) {
    const TraceKey key{s.vehicle, s.variable};
    ringFor(key).push(s.time_s, s.value);
    if (!have_latest_ || s.time_s > latest_s_) {
        latest_s_ = s.time_s;
        have_latest_ = true;
    }
    const std::optional<EventKind> kind = counterEventKind(s.variable);
    if (!kind) {
        return;
    }
    // The first value is history from before we listened; only a step up is an event.
    auto it = last_counter_.find(key);
    if (it != last_counter_.end() && s.value > *it) {
        events_.push_back(PlotEvent{s.time_s, s.vehicle, *kind, {}, {}, {}});
    }
    last_counter_.insert(key, s.value);
}

void TelemetryModel::drain() {
    std::vector<PlotEvent> new_events;
    {
        std::lock_guard lock(mutex_);
        draining_.swap(pending_);
        new_events.swap(pending_events_);
    }
    if (draining_.empty() && new_events.empty()) {
        return;
    }
    for (const TraceSample& s : draining_) {
        takeSample(s);
    }
    draining_.clear();
    for (const PlotEvent& e : new_events) {
        events_.push_back(e);
    }
    while (events_.size() > config_.max_events) {
        events_.pop_front();
    }
    Q_EMIT updated();
}

const TimeSeries* TelemetryModel::ring(int vehicle, const QString& variable) const {
    const auto it = rings_.constFind(TraceKey{vehicle, variable});
    return it == rings_.constEnd() ? nullptr : it->get();
}

QList<TraceKey> TelemetryModel::keys() const {
    return rings_.keys();
}

std::optional<double> TelemetryModel::latestTime() const {
    return have_latest_ ? std::optional<double>(latest_s_) : std::nullopt;
}

void TelemetryModel::clear() {
    {
        std::lock_guard lock(mutex_);
        pending_.clear();
        pending_events_.clear();
    }
    for (auto& r : rings_) {
        r->clear();
    }
    events_.clear();
    last_counter_.clear();
    have_latest_ = false;
    Q_EMIT updated();
}

}  // namespace ns::widgets
