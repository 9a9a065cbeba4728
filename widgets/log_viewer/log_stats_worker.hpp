#pragma once
// Statistics of the visible range off the GUI thread. The viewer submits a request whenever the
// window, the panel's series or the chosen traces change (debounced by the caller); a newer
// request replaces one not started yet and makes a running one stop at its next slice, and only
// the newest request's result is delivered. Reads go through the same thread-safe LogDataSource
// as the fetch thread's, in slices of a bounded size so the two interleave on the reader's lock.
#include <QList>
#include <QObject>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "widgets/log_viewer/log_data.hpp"
#include "widgets/log_viewer/log_stats.hpp"

namespace ns::widgets {

struct StatsSeries {
    int channel = 0;
    QString label;
    SeriesTransform transform;  // statistics of the shown values
    bool operator==(const StatsSeries& o) const {
        return channel == o.channel && label == o.label && transform.scale == o.transform.scale &&
               transform.offset == o.transform.offset;
    }
};

struct StatsRequest {
    double t0_s = 0.0;
    double t1_s = 1.0;
    QList<StatsSeries> series;
    int trace_a = -1;  // indices into series for the RMSE (A − B); -1: none
    int trace_b = -1;
    bool operator==(const StatsRequest& o) const = default;
};

struct StatsResult {
    uint64_t generation = 0;
    StatsRequest request;
    QList<SeriesStats> stats;  // one per request.series
    std::optional<RmseResult> rmse;
    double elapsed_s = 0.0;
};

// The samples of one channel in [t0_s, t1_s] (both ends included, like LogDataSource::samples),
// read in slices of about kStatsSliceSamples; empty with *aborted set when cancelled() turns
// true between slices.
inline constexpr int64_t kStatsSliceSamples = 20000;
QList<QPointF> readSliced(const LogDataSource& source, int channel, double t0_s, double t1_s,
                          const std::function<bool()>& cancelled, bool* aborted);

// The rule itself, synchronous: exact n/mean/min/max/RMS of every series and the RMSE between
// traces A and B (B interpolated at A's sample times). Empty when cancelled.
std::optional<StatsResult> computeRangeStats(const LogDataSource& source,
                                             const StatsRequest& request,
                                             const std::function<bool()>& cancelled = {});

class LogStatsWorker : public QObject {
    Q_OBJECT
public:
    explicit LogStatsWorker(std::shared_ptr<const LogDataSource> source, QObject* parent = nullptr);
    ~LogStatsWorker() override;

    // Queues the request (replacing a pending one); returns its generation.
    uint64_t submit(const StatsRequest& request);
    // Drops whatever is pending or running: nothing submitted so far will be delivered.
    void discard();
    uint64_t latest() const { return latest_.load(); }
    // Nothing pending or running.
    bool idle() const;

Q_SIGNALS:
    // On this object's thread; only for the latest submitted request.
    void computed(const ns::widgets::StatsResult& result);

private:
    void run();

    std::shared_ptr<const LogDataSource> source_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<StatsRequest> pending_;
    uint64_t pending_generation_ = 0;
    bool busy_ = false;
    bool stop_ = false;
    std::atomic<uint64_t> latest_{0};
    std::thread thread_;
};

}  // namespace ns::widgets
