#pragma once
// The sample store behind every live plot. Producers (the station engine's thread, a simulator)
// push (vehicle, variable, time, value) from any thread into a locked queue; the GUI thread
// drains it into one fixed-capacity ring (a TimeSeries, the store the log viewer uses too) per
// (vehicle, variable) once per frame, so the rings
// themselves are only ever touched by the GUI thread and drawing never waits on a producer.
// Variable names are the firmware's log names ("group.name", firmware/telemetry.cpp).
#include <QHash>
#include <QList>
#include <QObject>
#include <QString>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "core/math/types.hpp"
#include "widgets/plot_model/plot_event.hpp"
#include "widgets/plot_model/time_series.hpp"

namespace ns::widgets {

struct TraceKey {
    int vehicle = 0;
    QString variable;
    friend bool operator==(const TraceKey& a, const TraceKey& b) {
        return a.vehicle == b.vehicle && a.variable == b.variable;
    }
};
inline size_t qHash(const TraceKey& k, size_t seed = 0) {
    return ::qHash(k.variable, seed) ^ (static_cast<size_t>(k.vehicle) * 0x9E3779B97F4A7C15ull);
}

struct TraceSample {
    int vehicle = 0;
    QString variable;
    double time_s = 0.0;  // station time
    double value = 0.0;
};

class TelemetryModel : public QObject {
    Q_OBJECT
public:
    struct Config {
        double history_s = 60.0;  // how far back every ring reaches at rate_hz
        double rate_hz = 100.0;   // telemetry rate the rings are sized for
        std::size_t max_events = 512;
        std::size_t max_pending = 1 << 20;  // queued samples beyond this are dropped (GUI stalled)
    };

    explicit TelemetryModel(QObject* parent = nullptr);
    explicit TelemetryModel(const Config& config, QObject* parent = nullptr);
    ~TelemetryModel() override;

    // --- any thread ---
    void push(int vehicle, const QString& variable, double time_s, double value);
    void push(const TraceSample& sample);
    void push(const std::vector<TraceSample>& samples);
    // Euler angles from a quaternion (ZYX, rad) as <group>.roll/.pitch/.yaw, for links that log
    // only the attitude quaternions (the paper's figures plot Euler angles of q_bi and q_di).
    void pushAttitude(int vehicle, const QString& group, double time_s, const Quat& q);
    void pushEvent(const PlotEvent& event);
    std::uint64_t droppedSamples() const;

    // --- GUI thread ---
    // Moves the queued samples into the rings. Counters "event.landing", "event.collision" and
    // "event.estop" (they only grow) become events when they step up. Emits updated() if
    // anything arrived.
    void drain();
    const TimeSeries* ring(int vehicle, const QString& variable) const;
    const TimeSeries* ring(const TraceKey& key) const { return ring(key.vehicle, key.variable); }
    QList<TraceKey> keys() const;
    const std::deque<PlotEvent>& events() const { return events_; }
    // Newest sample time over every ring; empty if there is none.
    std::optional<double> latestTime() const;
    std::size_t ringCapacity() const { return capacity_; }
    void clear();

Q_SIGNALS:
    void updated();

private:
    TimeSeries& ringFor(const TraceKey& key);
    void takeSample(const TraceSample& s);

    Config config_;
    std::size_t capacity_;

    mutable std::mutex mutex_;
    std::vector<TraceSample> pending_;
    std::vector<PlotEvent> pending_events_;
    std::uint64_t dropped_ = 0;

    std::vector<TraceSample> draining_;  // swapped with pending_, keeps its allocation
    QHash<TraceKey, std::shared_ptr<TimeSeries>> rings_;
    QHash<TraceKey, double> last_counter_;
    std::deque<PlotEvent> events_;
    bool have_latest_ = false;
    double latest_s_ = 0.0;
};

}  // namespace ns::widgets
