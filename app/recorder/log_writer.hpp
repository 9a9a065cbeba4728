#pragma once
// The flight-log writer (docs/log-format.md): one SQLite file per recording in WAL mode.
//
// Producers (any thread) only append to an in-memory queue under a short mutex and never touch
// the disk; the writer's own thread takes the queue, cuts samples into chunks and inserts
// everything in one transaction per batch, at least every `commit_interval_s`. A process
// killed mid-recording therefore loses at most the last batch, and the file still opens.
//
// Errors on the writer thread (disk full, I/O error) are recorded and readable through
// error(); the failing batch is rolled back (what was committed stays) and later batches are
// tried again. A producer is never blocked by the disk and never sees an exception.
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "app/recorder/mocap_frames.hpp"

namespace ns::rec {

// Truth: the simulator's ground truth (nanoswarm-sim --record only).
enum class ChannelKind : uint8_t { Telemetry, Mocap, Setpoint, Gamepad, Truth };
const char* toString(ChannelKind k);

// The channel name of a firmware log variable: as received, except in the groups the recorder
// fills itself (setpoint, mocap, gamepad, truth), which get the prefix "fw." — the firmware's
// own `setpoint.x` (what the vehicle received) becomes `fw.setpoint.x`, so it cannot collide
// with the `setpoint.x` the station commanded (docs/log-format.md).
std::string telemetryChannelName(std::string_view variable);

struct VehicleInfo {
    std::string name;
    std::string uri;
    std::optional<int> mocap_id;
};

struct WriterOptions {
    double commit_interval_s = 0.5;       // a batch is committed at least this often
    std::size_t max_chunk_samples = 512;  // docs/log-format.md: ≤ 512 samples ...
    double max_chunk_span_s = 0.5;        // ... and ≤ 0.5 s per chunk
    // Beyond this many queued samples (the disk cannot keep up) new samples are dropped and
    // counted instead of growing memory without bound. 24 bytes each.
    std::size_t max_queued_samples = std::size_t{1} << 22;
    std::string application = "nanoswarm";
    std::string source = "station";     // "station" | "sim"
    std::optional<double> start_unix_s;  // default: the wall clock at create()
    // SQLite's PRAGMA max_page_count: caps the file (a full disk, in tests). Default: no cap.
    std::optional<uint64_t> max_page_count;
    // Commit on log time too: a producer whose log time (the latest t_s handed in) runs more
    // than this ahead of what is committed hands the queue over and waits until it is
    // committed, so a crash loses at most this much log time (plus one sample period). For a
    // producer without a real-time duty that runs far faster than the wall clock (nanoswarm-sim,
    // up to 300x: the wall-time interval alone left tens of simulated seconds uncommitted); it
    // runs then no faster than the disk commits. The station's producers never wait on the
    // disk (and their log time is the wall clock). Unset: never wait.
    std::optional<double> max_uncommitted_log_s;
};

struct WriterStats {
    uint64_t samples_queued = 0;     // accepted by sample()
    uint64_t samples_committed = 0;  // in committed chunks
    uint64_t samples_dropped = 0;    // queue full, failed batch, or after close
    // non-finite value, time not finite or beyond ±kMaxLogTime_s (log_limits.hpp), unknown
    // channel, older than the channel's last sample
    uint64_t samples_rejected = 0;
    uint64_t chunks_committed = 0;
    uint64_t events_committed = 0;
    uint64_t params_committed = 0;
    // Raw mocap frames (mocapFrame()): committed; dropped (queue full, failed batch, after
    // close); rejected (not plausibleRecordedFrame()).
    uint64_t frames_committed = 0;
    uint64_t frames_dropped = 0;
    uint64_t frames_rejected = 0;
    uint64_t commits = 0;
    uint64_t failed_commits = 0;
};

class LogWriter {
public:
    // Creates (replacing an existing file) `path` and starts the writer thread. Returns null and
    // sets `error` to a one-line reason when the file cannot be created.
    // (`nanoswarm-sim --record` creates a temporary file and moveTo()s it into place.)
    static std::unique_ptr<LogWriter> create(const std::string& path, WriterOptions options,
                                             std::string* error = nullptr);
    ~LogWriter();  // close()
    LogWriter(const LogWriter&) = delete;
    LogWriter& operator=(const LogWriter&) = delete;

    // --- any thread, never waits on the disk ---------------------------------------------------
    // Returns the vehicle id (0, 1, … in call order).
    int addVehicle(const VehicleInfo& info);
    // The channel's id; the same (vehicle, name) returns the same id. -1 for an unknown vehicle.
    int channel(int vehicle, std::string_view name, std::string_view unit, ChannelKind kind);
    // Samples of one channel must come in non-decreasing time; an older one is rejected.
    void sample(int channel, double t_s, double value);
    struct Sample {
        int channel;
        double t_s;
        double value;
    };
    // Many samples under one lock (a telemetry frame, a tick of a scenario).
    void samples(std::span<const Sample> batch);
    // An event or parameter change at a time beyond ±kMaxLogTime_s (log_limits.hpp) is dropped.
    // vehicle < 0: the whole station. kind: takeoff | landing | collision | estop | link_lost |
    // link_up | mode | note (docs/log-format.md).
    void event(double t_s, int vehicle, std::string_view kind, std::string_view text = {});
    void param(double t_s, int vehicle, std::string_view name, double value);
    // One raw motion-capture frame as the source gave it (table mocap_frames, mocap_frames.hpp),
    // at its arrival time frame.t_s; frames are kept in the order they are handed in.
    void mocapFrame(RecordedMocapFrame frame);
    void setMeta(std::string_view key, std::string_view value);

    // Blocks until everything queued so far is committed (tests, clean hand-over).
    void flush();
    // Commits what is queued, closes the file, renames it to `path` (replacing what is there,
    // with any stale -wal/-shm of it) and reopens it there; recording goes on. Closing first
    // matters: SQLite names the WAL after the path it opened, so a file renamed while open
    // would lose its WAL on a crash. Same folder (a rename, atomic). False with `error` set if
    // the rename fails (recording goes on in the old file) or the file does not reopen.
    // Call from the one producer thread; path() changes.
    bool moveTo(const std::string& path, std::string* error = nullptr);
    // Commits what is queued, writes meta.end_t_s (default: the latest time seen) and closes.
    // Later calls to the producer functions are ignored.
    void close(std::optional<double> end_t_s = std::nullopt);

    bool ok() const;            // no error so far
    std::string error() const;  // the first error, empty if none
    WriterStats stats() const;
    const std::string& path() const { return path_; }
    double latestTime_s() const;  // the latest t_s passed to sample()/event()/param()

private:
    struct Db;
    struct SampleRec {
        uint32_t channel;
        double t_s;
        double value;
    };
    struct EventRec {
        double t_s;
        int vehicle;
        std::string kind, text;
    };
    struct ParamRec {
        double t_s;
        int vehicle;
        std::string name;
        double value;
    };
    struct ChannelRec {
        int id, vehicle;
        std::string name, unit;
        ChannelKind kind;
    };
    struct VehicleRec {
        int id;
        VehicleInfo info;
    };
    struct Batch {
        std::vector<VehicleRec> vehicles;
        std::vector<ChannelRec> channels;
        std::vector<std::pair<std::string, std::string>> meta;
        std::vector<SampleRec> samples;
        std::vector<EventRec> events;
        std::vector<ParamRec> params;
        std::vector<RecordedMocapFrame> frames;
        bool empty() const;
    };
    struct OpenChunk;

    LogWriter(std::string path, WriterOptions options);
    // Opens db_ at `path` (WAL, synchronous=NORMAL, the page cap, the statements); `fresh`:
    // also the schema and the first meta rows. Empty on success, else the reason.
    std::string openDb(const std::string& path, bool fresh);
    std::string reopenAt(const std::string& target);  // writer thread: moveTo()'s work
    void run();
    void writeBatch(Batch& batch, bool closeChunks);
    // writeBatch's steps (writer thread). Each bool is false when SQLite failed.
    struct BatchTally;  // samples, chunks and rejections of one batch
    bool writeBatchRows(Batch& batch, bool closeChunks, BatchTally& tally);
    bool writeDefinitions(const Batch& batch);  // vehicles, channels, meta
    bool appendSamples(std::vector<SampleRec>& samples, BatchTally& tally);
    bool emitChunk(int channel, OpenChunk& c, BatchTally& tally);
    bool writeEventsAndParams(const Batch& batch);
    bool writeMocapFrames(const Batch& batch);
    void rollBackBatch(Batch& batch);
    void countBatch(const Batch& batch, bool ok, const BatchTally& tally);
    void fail(const std::string& what);
    // Caller holds `lock` (on mutex_); may wait on it (max_uncommitted_log_s).
    void noteTime(double t_s, std::unique_lock<std::mutex>& lock);
    void sampleLocked(int channel, double t_s, double value, std::unique_lock<std::mutex>& lock);
    std::size_t earlyCommit() const;  // queued samples that wake the writer before its time

    std::string path_;
    WriterOptions options_;
    std::unique_ptr<Db> db_;

    mutable std::mutex mutex_;  // guards everything below
    std::condition_variable wake_;
    std::condition_variable flushed_;
    Batch queue_;
    bool closing_ = false;
    bool closed_ = false;
    uint64_t enqueued_seq_ = 0;   // batches handed in (bumped by flush())
    uint64_t committed_seq_ = 0;  // batches written
    bool flush_requested_ = false;
    std::optional<double> end_time_s_;
    double latest_s_ = 0.0;
    bool any_time_ = false;
    // Every sample, event and param older than this is committed (max_uncommitted_log_s).
    double committed_before_s_ = -INFINITY;
    bool log_commit_asked_ = false;       // a commit asked for on log time, not yet taken
    std::optional<std::string> move_to_;  // moveTo(): the target, for the writer thread
    std::string move_error_;
    std::map<std::pair<int, std::string>, int, std::less<>> channel_ids_;
    std::vector<int> channel_vehicle_;
    int vehicles_ = 0;
    std::string error_;
    WriterStats stats_;

    // Writer thread only.
    std::vector<std::unique_ptr<OpenChunk>> chunks_;  // by channel id
    Batch retry_;  // vehicles, channels and meta of a failed batch: written with the next one

    std::thread thread_;
};

}  // namespace ns::rec
