#include "widgets/log_viewer/log_fetcher.hpp"

#include <QMetaObject>
#include <QPointer>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "widgets/plot_model/decimate.hpp"

namespace ns::widgets {
namespace {

// Above this many exact samples per column the exact samples are reduced to min/max per column
// (the picture is the same, Qt Charts strokes far fewer points).
constexpr int kExactPerColumn = 4;

}  // namespace

QList<QPointF> envelopePoints(const LogEnvelope& e) {
    QList<QPointF> out;
    out.reserve(2 * e.buckets.size());
    for (const auto& b : e.buckets) {
        if (b.n <= 0) {
            continue;
        }
        const double mid = 0.5 * (b.t0_s + b.t1_s);
        // Both ends share one x, so either order draws the bucket's bar; starting at the end
        // nearer the previous point keeps the joining stroke short (about half the pixels of
        // always going min → max, and the drawing is pixel-bound on a busy trace).
        const bool max_first =
            !out.isEmpty() && std::abs(out.back().y() - b.vmax) < std::abs(out.back().y() - b.vmin);
        out.append(QPointF(mid, max_first ? b.vmax : b.vmin));
        if (b.vmax != b.vmin) {
            out.append(QPointF(mid, max_first ? b.vmin : b.vmax));
        }
    }
    return out;
}

namespace {

// Min/max per column of exact samples, by the decimation the live plots use.
QList<QPointF> minMaxPerColumn(const QList<QPointF>& samples, double t0, double t1, int columns) {
    DecimateRequest req;
    req.t0_s = t0;
    req.t1_s = t1;
    req.columns = columns;
    req.left_context = false;
    QList<QPointF> out;
    decimateMinMax(samples, req, out);
    return out;
}

}  // namespace

FetchedTrace fetchTrace(const LogDataSource& source, int channel, const FetchRequest& r) {
    FetchedTrace t;
    t.channel = channel;
    const int columns = std::max(1, r.columns);
    if (r.exact_only) {
        QList<QPointF> s = source.samples(channel, r.t0_s, r.t1_s);
        t.samples = s.size();
        t.exact = s.size() <= r.max_points;
        if (!t.exact) {
            const double stride = static_cast<double>(s.size()) / r.max_points;
            QList<QPointF> thin;
            thin.reserve(r.max_points + 1);
            for (int k = 0; k < r.max_points; ++k) {
                thin.append(s[static_cast<qsizetype>(k * stride)]);
            }
            thin.append(s.back());
            s = std::move(thin);
        }
        t.points = std::move(s);
        return t;
    }
    // Which answer (summaries, reduced or exact samples) is judged at exact_columns, so a moving
    // view gets the same kind as the view at rest, only with fewer buckets.
    const int exact_columns = std::max(columns, r.exact_columns);
    const LogEnvelope e = source.overview(channel, r.t0_s, r.t1_s, columns);
    t.samples = e.samples;
    if (e.chunks >= exact_columns) {
        t.points = envelopePoints(e);
        return t;
    }
    // Fewer stored chunks than columns: the summaries would draw blocks, so decode the samples
    // (at most columns × 512 of them).
    QList<QPointF> s = source.samples(channel, r.t0_s, r.t1_s);
    t.samples = s.size();
    if (s.size() > kExactPerColumn * static_cast<qsizetype>(exact_columns)) {
        t.points = minMaxPerColumn(s, r.t0_s, r.t1_s, columns);
    } else {
        t.points = std::move(s);
        t.exact = true;
    }
    return t;
}

FetchResult fetchAll(const LogDataSource& source, const FetchRequest& request) {
    const auto start = std::chrono::steady_clock::now();
    FetchResult out;
    out.request = request;
    for (int ch : request.channels) {
        out.traces.append(fetchTrace(source, ch, request));
    }
    out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

LogFetcher::LogFetcher(std::shared_ptr<const LogDataSource> source, QObject* parent)
    : QObject(parent), source_(std::move(source)) {
    thread_ = std::thread([this] { run(); });
}

LogFetcher::~LogFetcher() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        pending_.clear();
    }
    wake_.notify_all();
    thread_.join();
}

uint64_t LogFetcher::request(QObject* client, const FetchRequest& request,
                             std::function<void(const FetchResult&)> deliver) {
    uint64_t generation = 0;
    {
        std::lock_guard lock(mutex_);
        generation = next_generation_++;
        if (!synchronous_) {
            pending_[client] = Job{generation, request, std::move(deliver)};
        }
    }
    if (synchronous_) {
        FetchResult r = fetchAll(*source_, request);
        r.generation = generation;
        deliver(r);
        return generation;
    }
    wake_.notify_all();
    return generation;
}

void LogFetcher::cancel(QObject* client) {
    std::unique_lock lock(mutex_);
    pending_.erase(client);
    // A job of this client being computed right now must not deliver after we return.
    wake_.wait(lock, [&] { return busy_ != client; });
}

bool LogFetcher::idle() const {
    std::lock_guard lock(mutex_);
    return pending_.empty() && busy_ == nullptr;
}

void LogFetcher::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || !pending_.empty(); });
        if (stop_) {
            return;
        }
        auto it = pending_.begin();
        QObject* client = it->first;
        Job job = std::move(it->second);
        pending_.erase(it);
        busy_ = client;
        lock.unlock();
        FetchResult result = fetchAll(*source_, job.request);
        result.generation = job.generation;
        lock.lock();
        // Still holding the lock: cancel(client) waits for busy_ to clear, so the client is
        // alive while the delivery is queued to it; a queued call to a deleted object is dropped.
        if (!stop_) {
            auto deliver = std::move(job.deliver);
            QMetaObject::invokeMethod(
                client,
                [deliver = std::move(deliver), result = std::move(result)] { deliver(result); },
                Qt::QueuedConnection);
        }
        busy_ = nullptr;
        wake_.notify_all();
    }
}

}  // namespace ns::widgets
