#pragma once
// Level of detail for log plots, off the GUI thread. A panel asks for its channels over the
// visible window at its pixel width; the fetch thread answers from the chunk summaries when
// the window holds at least one stored chunk per pixel column, and from the exact samples
// (min/max per column if still too many) when it does not — so a zoomed-out hour costs a few
// thousand summary rows and a zoomed-in second shows every sample.
#include <QList>
#include <QObject>
#include <QPointF>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "widgets/log_viewer/log_data.hpp"

namespace ns::widgets {

struct FetchRequest {
    double t0_s = 0.0;
    double t1_s = 1.0;
    int columns = 800;      // min/max buckets of an envelope
    int exact_columns = 0;  // the width the kind of answer is judged at (0: columns): a moving
                            // view asks for fewer buckets, never for fewer exact samples
    QList<int> channels;
    bool exact_only = false;  // x–y tracks need real samples: decoded, then thinned by stride
    int max_points = 6000;    // exact_only: at most this many points per channel
};

struct FetchedTrace {
    int channel = 0;
    QList<QPointF> points;  // time order; min/max pairs per column when !exact
    bool exact = false;     // every stored sample in the window
    int64_t samples = 0;    // stored samples in the window
};

struct FetchResult {
    uint64_t generation = 0;
    FetchRequest request;
    QList<FetchedTrace> traces;
    double elapsed_s = 0.0;
};

// Two points per bucket with data (one if its min equals its max), at the bucket's middle.
QList<QPointF> envelopePoints(const LogEnvelope& e);

// The rule itself, synchronous (also used by the headless renderer and the tests).
FetchedTrace fetchTrace(const LogDataSource& source, int channel, const FetchRequest& request);
FetchResult fetchAll(const LogDataSource& source, const FetchRequest& request);

class LogFetcher : public QObject {
    Q_OBJECT
public:
    explicit LogFetcher(std::shared_ptr<const LogDataSource> source, QObject* parent = nullptr);
    ~LogFetcher() override;

    const LogDataSource& source() const { return *source_; }
    std::shared_ptr<const LogDataSource> sharedSource() const { return source_; }

    // Queues a request for `client`, replacing one of the same client not started yet; the
    // result is delivered on the client's thread (never after cancel(client)). Returns its
    // generation number.
    uint64_t request(QObject* client, const FetchRequest& request,
                     std::function<void(const FetchResult&)> deliver);
    void cancel(QObject* client);
    // Synchronous mode answers inside request() (headless rendering, tests).
    void setSynchronous(bool on) { synchronous_ = on; }
    bool synchronous() const { return synchronous_; }
    bool idle() const;

private:
    struct Job {
        uint64_t generation = 0;
        FetchRequest request;
        std::function<void(const FetchResult&)> deliver;
    };
    void run();

    std::shared_ptr<const LogDataSource> source_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::map<QObject*, Job> pending_;
    QObject* busy_ = nullptr;
    uint64_t next_generation_ = 1;
    bool stop_ = false;
    bool synchronous_ = false;
    std::thread thread_;
};

}  // namespace ns::widgets
