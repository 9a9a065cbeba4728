#pragma once
// Reads a flight log (.nslog, docs/log-format.md) for the offline viewer. Plain C++ over
// libsqlite3, no Qt. The file is opened read-only: a live recording (WAL being written) and a
// file left by a SIGKILL (WAL not checkpointed) both read, SQLite replays the WAL on open.
//
// A truncated or damaged file opens too: its rows are then read from its pages (log_salvage.hpp)
// and recovery() / recoveryReport() say what was read and what was lost; a chunk or event at a
// time beyond ±kMaxLogTime_s (log_limits.hpp) is skipped and counted (docs/log-format.md).
//
// overview() answers from the chunk rows alone (per-chunk min/max), so a plot of an hour of data
// never decodes a blob; samples() decodes the blobs of the requested range. A chunk whose blob
// does not hold 8·n bytes is skipped by both and counted once (damagedChunksSeen()).
//
// The chunk rows of a channel (not their blobs) are read into memory at its first overview() or
// sampleCount() and only their tail is asked for again later (a live file grows): the file has
// no index that covers them, so every query would otherwise visit one table page per chunk —
// a pan over a 30 min window cost 6 × 3600 page visits per frame.
//
// All methods are safe to call from several threads (one mutex around the connection), so the
// viewer can query from a worker thread while the GUI reads the listings it copied at open.
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/recorder/mocap_frames.hpp"

struct sqlite3;

namespace ns::rec {

class PageSalvager;

// Thrown by LogReader's constructor; what() is a sentence for the user.
class LogReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The version this build writes, and the oldest one it reads (docs/log-format.md, "Versions").
inline constexpr int kLogFormatVersion = 2;
inline constexpr int kOldestLogFormatVersion = 1;

// True when `path` is an SQLite file whose meta table has a format_version: a flight log of any
// version, which a new recording may replace (`nanoswarm-sim --record`); anything else — a text
// file, another database, a file too damaged to tell — is not.
bool isFlightLog(const std::string& path);

struct LogVehicle {
    int id = 0;
    std::string name;
    std::string uri;
    std::optional<int> mocap_id;
};

struct LogChannel {
    int id = 0;
    int vehicle_id = 0;
    std::string name;  // "stateEstimate.x"
    std::string unit;
    std::string kind;  // telemetry | mocap | setpoint | gamepad
    // First and last sample time from the first and last chunk (NaN for a channel without data).
    double t0_s = std::numeric_limits<double>::quiet_NaN();
    double t1_s = std::numeric_limits<double>::quiet_NaN();
};

struct LogEvent {
    double t_s = 0.0;
    std::optional<int> vehicle_id;  // empty: the whole station
    std::string kind;
    std::string text;
};

struct LogParamChange {
    double t_s = 0.0;
    int vehicle_id = 0;
    std::string name;
    double value = 0.0;
};

struct LogSample {
    double t_s = 0.0;
    double value = 0.0;
};

// One bucket of an overview: min/max over the chunks that overlap [t0_s, t1_s). A chunk that
// straddles buckets counts in each, so the envelope never misses an extreme.
struct OverviewBucket {
    double t0_s = 0.0;
    double t1_s = 0.0;
    double vmin = std::numeric_limits<double>::quiet_NaN();
    double vmax = std::numeric_limits<double>::quiet_NaN();
    int64_t n = 0;  // samples in the overlapping chunks; 0 = no data in this bucket
};

struct Overview {
    std::vector<OverviewBucket> buckets;
    int64_t samples = 0;  // sum of n over the chunks that overlap [t0, t1]
    int64_t chunks = 0;   // readable chunks that overlap [t0, t1]: fewer than buckets means the
                          // envelope is coarser than asked, and samples() is the better answer
};

// What a damaged file still gave (LogReader::recovery()); all zero for an intact file.
struct LogRecovery {
    // The file did not open whole (a truncated or damaged file): its rows were read from its
    // table-leaf pages (log_salvage.hpp), and everything below comes from what could be read.
    bool recovered = false;
    bool truncated = false;      // the file is shorter than its header says
    int64_t file_bytes = 0;      // truncated: the file's size ...
    int64_t expected_bytes = 0;  // ... and the size its header gives (page count x page size)
    int64_t chunks_read = 0;     // recovered: chunk rows read
    int64_t samples_read = 0;    // recovered: samples in the intact chunk rows read
    // recovered: chunk / event / parameter rows known lost in damaged pages (the rowids missing
    // below the largest one found; rows lost after it are not known, so not counted)
    int64_t chunks_lost = 0;
    int64_t events_lost = 0;
    int64_t params_lost = 0;
    // Chunks and events whose time lies beyond ±kMaxLogTime_s (log_limits.hpp): skipped, so no
    // impossible time widens the range the viewer and the export walk. A chunk whose end alone
    // is impossible is found when it is read and counted with the damaged chunks instead.
    int64_t chunks_out_of_range = 0;
    int64_t events_out_of_range = 0;
};

struct LogTimeRange {
    double t0_s = 0.0;
    double t1_s = 0.0;
    bool empty() const { return !(t1_s >= t0_s); }
};

class LogReader {
public:
    // Throws LogReadError with a clear message: missing file, not SQLite, not a nanoswarm log
    // (no meta.format_version), or a version this build does not read (newer than
    // kLogFormatVersion, older than kOldestLogFormatVersion).
    explicit LogReader(const std::string& path);
    ~LogReader();
    LogReader(const LogReader&) = delete;
    LogReader& operator=(const LogReader&) = delete;

    const std::string& path() const { return path_; }
    const std::map<std::string, std::string>& meta() const { return meta_; }
    std::string metaValue(const std::string& key) const;
    // end_t_s is written on a clean close; absent after a crash.
    bool closedCleanly() const { return meta_.count("end_t_s") != 0; }

    const std::vector<LogVehicle>& vehicles() const { return vehicles_; }
    const std::vector<LogChannel>& channels() const { return channels_; }
    const LogChannel* channel(int channel_id) const;
    const LogChannel* findChannel(int vehicle_id, const std::string& name) const;
    const std::vector<LogEvent>& events() const { return events_; }
    std::vector<LogParamChange> params() const;
    LogTimeRange timeRange() const { return range_; }

    // `buckets` equal buckets over [t0_s, t1_s], from the chunk rows only.
    Overview overview(int channel_id, double t0_s, double t1_s, int buckets) const;
    // Every sample with t0_s ≤ t ≤ t1_s, in time order, decoded from the blobs.
    std::vector<LogSample> samples(int channel_id, double t0_s, double t1_s) const;
    // Sum of n over the chunks that overlap [t0_s, t1_s] (chunk rows only): the level-of-detail
    // decision without reading blobs.
    int64_t sampleCount(int channel_id, double t0_s, double t1_s) const;

    // The earliest time ≥ t_s at which the channel has an intact chunk (t_s itself when one
    // spans it), from the chunk rows; empty when no data follows. A walk over a time range
    // jumps over empty stretches with it instead of stepping through them.
    std::optional<double> nextDataTime(int channel_id, double t_s) const;

    // --- raw motion-capture frames (table mocap_frames, mocap_frames.hpp; format 2) -----------
    // None in a version-1 log or a nanoswarm-sim recording.
    int64_t mocapFrameCount() const;
    // Up to `max` frames whose row comes after `after_row` (0: from the first), in the order
    // they arrived; `row` of the last one is where the next call goes on. A frame whose bodies
    // blob is damaged, or whose times are impossible, is skipped and counted
    // (damagedFramesSeen()). A damaged page is worked around as for chunks (the rows read from
    // the pages).
    std::vector<RecordedMocapFrame> mocapFrames(int64_t after_row, std::size_t max) const;
    int64_t damagedFramesSeen() const;

    // Damaged chunks met so far by overview()/samples() (each counted once).
    int64_t damagedChunksSeen() const;
    // Counts every damaged chunk in the file (a full scan of the chunk rows; seconds on a big
    // file, so call it off the GUI thread). Also adds them to damagedChunksSeen().
    int64_t scanDamagedChunks() const;
    // "3 damaged chunks skipped", or empty when none were seen.
    std::string damageReport() const;
    // What a damaged file still gave and what was lost (filled at open, or when a query first
    // meets a damaged page: then every chunk row is read again row by row).
    LogRecovery recovery() const;
    // One line for the user, e.g. "damaged file (truncated to 5.2 MB of 5.7 MB): recovered 22033
    // chunks (442003 samples); the end of the recording is missing; 2 damaged chunks skipped" —
    // the recovery, the impossible times and damageReport(); empty when all is well.
    std::string recoveryReport() const;

private:
    struct Stmt;
    struct ChunkRow {
        int64_t id = 0;
        double t0_s = 0.0;
        double t1_s = 0.0;
        double vmin = 0.0;
        double vmax = 0.0;
        int32_t n = 0;        // ≤ 512 by the format; a larger one is damaged (intact = false)
        bool intact = false;  // n > 0 and the blob holds 8·n bytes
    };
    struct ChunkIndex {
        std::vector<ChunkRow> rows;           // in t0_s order, as the file's index walks them
        std::vector<int64_t> ids_at_last_t0;  // rows sharing the last t0_s (the tail re-reads it)
    };
    // The channel's chunk rows, read or extended by their tail (a recovered file: the rows read
    // at open). Caller holds mutex_.
    const ChunkIndex& chunkIndex(int channel_id) const;
    // samples() one blob at a time from the held rows: a damaged blob costs only its chunk.
    void samplesByRow(int channel_id, double t0_s, double t1_s, std::vector<LogSample>& out) const;
    void openConnection(bool recovery);
    void checkMeta() const;
    // Reads the rows of every table-leaf page of the file (log_salvage.hpp): the chunk rows into
    // chunk_index_ (replacing what it held) and, with `listings`, meta (if SQLite could not read
    // it), vehicles, channels, events and params. Counts into recovery_, sets
    // recovery_.recovered. Caller holds mutex_ (or is the constructor).
    void salvage(bool listings) const;
    // salvage()'s chunk rows (with their channel) into chunk_index_, counted; the rows of a
    // channel not in `channel_ids` and out-of-range ones skipped.
    void indexSalvagedChunks(std::vector<std::pair<int, ChunkRow>>& rows,
                             const std::set<int64_t>& channel_ids) const;
    void adoptSalvagedListings();  // the constructor: salvage(true)'s listings become the log's
    void noteTruncation();
    // The rows forEachChunk would hand out for [t0_s, t1_s], as a half-open index range.
    static std::pair<size_t, size_t> rowsInRange(const ChunkIndex& ix, double t0_s, double t1_s);
    // The chunk rows of one channel that may hold samples in [t0_s, t1_s], each handed to `row`;
    // a corrupt page mid-way ends the walk with what was read before it (returns false then).
    // Caller holds mutex_.
    template <class Row>
    bool forEachChunk(int channel_id, double t0_s, double t1_s, bool with_data, Row&& row) const;
    void loadMeta();
    void loadListings();
    // loadListings's steps.
    void loadVehicles();
    void loadChannels();
    void loadChannelRanges();  // each channel's first and last time, and the log's
    void loadEvents();
    // mocapFrames() through SQLite (may throw the damage error) or from the salvaged rows.
    void framesFromSql(int64_t after_row, std::size_t max,
                       std::vector<RecordedMocapFrame>& out) const;
    void framesFromPages(int64_t after_row, std::size_t max,
                         std::vector<RecordedMocapFrame>& out) const;

    std::string path_;
    sqlite3* db_ = nullptr;
    mutable std::mutex mutex_;
    mutable std::set<int64_t> damaged_;
    mutable std::map<int, ChunkIndex> chunk_index_;
    std::map<std::string, std::string> meta_;
    std::vector<LogVehicle> vehicles_;
    std::vector<LogChannel> channels_;
    std::map<int, size_t> channel_index_;
    std::vector<LogEvent> events_;
    LogTimeRange range_;
    mutable LogRecovery recovery_;  // guarded by mutex_ after the constructor
    // A recovered file: the page reader and where each chunk row was found (page, cell).
    mutable std::unique_ptr<PageSalvager> salvager_;
    mutable std::map<int64_t, std::pair<uint32_t, uint16_t>> chunk_at_;
    mutable std::vector<LogParamChange> salvaged_params_;
    mutable std::map<std::string, std::string> salvaged_meta_;
    mutable std::vector<LogVehicle> salvaged_vehicles_;
    mutable std::vector<LogChannel> salvaged_channels_;
    mutable std::vector<LogEvent> salvaged_events_;
    bool frames_table_ = false;  // the file has a mocap_frames table (SQLite could read it)
    // A recovered file: where each mocap frame row was found (page, cell), by rowid.
    mutable std::map<int64_t, std::pair<uint32_t, uint16_t>> frame_at_;
    mutable int64_t damaged_frames_ = 0;
};

}  // namespace ns::rec
