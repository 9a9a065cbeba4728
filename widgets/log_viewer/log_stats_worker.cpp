#include "widgets/log_viewer/log_stats_worker.hpp"

#include <QMetaObject>
#include <algorithm>
#include <chrono>
#include <cmath>

namespace ns::widgets {

QList<QPointF> readSliced(const LogDataSource& source, int channel, double t0_s, double t1_s,
                          const std::function<bool()>& cancelled, bool* aborted) {
    *aborted = false;
    // The chunk rows say how many samples the window holds without decoding any.
    const int64_t estimate = source.overview(channel, t0_s, t1_s, 1).samples;
    const int slices = static_cast<int>(
        std::clamp<int64_t>((estimate + kStatsSliceSamples - 1) / kStatsSliceSamples, 1, 10000));
    QList<QPointF> out;
    out.reserve(static_cast<qsizetype>(std::max<int64_t>(estimate, 0)));
    const double w = (t1_s - t0_s) / slices;
    for (int i = 0; i < slices; ++i) {
        if (cancelled && cancelled()) {
            *aborted = true;
            return {};
        }
        const double a = t0_s + i * w;
        const bool last = i + 1 == slices;
        const double b = last ? t1_s : t0_s + (i + 1) * w;
        const QList<QPointF> part = source.samples(channel, a, b);
        for (const auto& p : part) {
            // Slices share their boundary instant; it belongs to the later one.
            if (last || p.x() < b) {
                out.append(p);
            }
        }
    }
    return out;
}

std::optional<StatsResult> computeRangeStats(const LogDataSource& source,
                                             const StatsRequest& request,
                                             const std::function<bool()>& cancelled) {
    const auto start = std::chrono::steady_clock::now();
    StatsResult r;
    r.request = request;
    QList<QList<QPointF>> shown;
    for (const auto& s : request.series) {
        bool aborted = false;
        QList<QPointF> v =
            readSliced(source, s.channel, request.t0_s, request.t1_s, cancelled, &aborted);
        if (aborted) {
            return std::nullopt;
        }
        if (s.transform.scale != 1.0 || s.transform.offset != 0.0) {
            for (auto& p : v) {
                p.setY(s.transform.apply(p.y()));
            }
        }
        r.stats.append(computeStats(v));
        shown.append(std::move(v));
    }
    const int a = request.trace_a;
    const int b = request.trace_b;
    if (a >= 0 && b >= 0 && a < shown.size() && b < shown.size()) {
        r.rmse = rmseBetween(shown[a], shown[b]);
    }
    r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

LogStatsWorker::LogStatsWorker(std::shared_ptr<const LogDataSource> source, QObject* parent)
    : QObject(parent), source_(std::move(source)) {
    thread_ = std::thread([this] { run(); });
}

LogStatsWorker::~LogStatsWorker() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        latest_ = latest_.load() + 1;
        pending_.reset();
    }
    wake_.notify_all();
    thread_.join();
}

uint64_t LogStatsWorker::submit(const StatsRequest& request) {
    uint64_t g = 0;
    {
        std::lock_guard lock(mutex_);
        g = latest_.load() + 1;
        latest_ = g;  // a running job sees it and stops at its next slice
        pending_ = request;
        pending_generation_ = g;
    }
    wake_.notify_all();
    return g;
}

void LogStatsWorker::discard() {
    std::lock_guard lock(mutex_);
    latest_ = latest_.load() + 1;
    pending_.reset();
}

bool LogStatsWorker::idle() const {
    std::lock_guard lock(mutex_);
    return !pending_ && !busy_;
}

void LogStatsWorker::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
        if (stop_) {
            return;
        }
        const StatsRequest request = std::move(*pending_);
        const uint64_t generation = pending_generation_;
        pending_.reset();
        busy_ = true;
        lock.unlock();
        // The destructor bumps latest_ too, so this also stops a job at shutdown.
        auto result =
            computeRangeStats(*source_, request, [&] { return latest_.load() != generation; });
        lock.lock();
        busy_ = false;
        if (result && !stop_ && latest_.load() == generation) {
            result->generation = generation;
            // Queued to this object: dropped if it is destroyed first. A newer request made
            // meanwhile is checked again on arrival.
            QMetaObject::invokeMethod(
                this,
                [this, r = std::move(*result)] {
                    if (r.generation == latest_.load()) {
                        Q_EMIT computed(r);
                    }
                },
                Qt::QueuedConnection);
        }
    }
}

}  // namespace ns::widgets
