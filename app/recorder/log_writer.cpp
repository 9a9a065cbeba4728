#include "app/recorder/log_writer.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <utility>

#include "app/recorder/log_limits.hpp"

namespace ns::rec {

const char* toString(ChannelKind k) {
    switch (k) {
        case ChannelKind::Telemetry:
            return "telemetry";
        case ChannelKind::Mocap:
            return "mocap";
        case ChannelKind::Setpoint:
            return "setpoint";
        case ChannelKind::Gamepad:
            return "gamepad";
        case ChannelKind::Truth:
            return "truth";
    }
    return "telemetry";
}

std::string telemetryChannelName(std::string_view variable) {
    const std::string_view group = variable.substr(0, variable.find('.'));
    if (group == "setpoint" || group == "mocap" || group == "gamepad" || group == "truth") {
        return "fw." + std::string(variable);
    }
    return std::string(variable);
}

namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE meta     (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE vehicles (id INTEGER PRIMARY KEY, name TEXT NOT NULL, uri TEXT, mocap_id INTEGER);
CREATE TABLE channels (id INTEGER PRIMARY KEY, vehicle_id INTEGER NOT NULL, name TEXT NOT NULL,
                       unit TEXT NOT NULL DEFAULT '', kind TEXT NOT NULL,
                       UNIQUE (vehicle_id, name));
CREATE TABLE chunks   (id INTEGER PRIMARY KEY, channel_id INTEGER NOT NULL,
                       t0_s REAL NOT NULL, t1_s REAL NOT NULL, n INTEGER NOT NULL,
                       vmin REAL NOT NULL, vmax REAL NOT NULL, data BLOB NOT NULL);
CREATE INDEX chunks_by_channel_time ON chunks (channel_id, t0_s);
CREATE TABLE events   (id INTEGER PRIMARY KEY, t_s REAL NOT NULL, vehicle_id INTEGER,
                       kind TEXT NOT NULL, text TEXT NOT NULL DEFAULT '');
CREATE INDEX events_by_time ON events (t_s);
CREATE TABLE params   (id INTEGER PRIMARY KEY, t_s REAL NOT NULL, vehicle_id INTEGER NOT NULL,
                       name TEXT NOT NULL, value REAL NOT NULL);
CREATE TABLE mocap_frames (id INTEGER PRIMARY KEY, t_s REAL NOT NULL,
                       frame_number INTEGER NOT NULL, source_t_s REAL NOT NULL, latency_s REAL,
                       bodies BLOB NOT NULL);
)sql";

// Early commit: a burst this large is written before the interval is up, so a batch (and the
// memory it holds) stays bounded at high rates.
constexpr std::size_t kEarlyCommitSamples = 1u << 16;

std::string formatDouble(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

void putFloatLe(std::vector<unsigned char>& out, float f) {
    const auto u = std::bit_cast<uint32_t>(f);
    out.push_back(static_cast<unsigned char>(u));
    out.push_back(static_cast<unsigned char>(u >> 8));
    out.push_back(static_cast<unsigned char>(u >> 16));
    out.push_back(static_cast<unsigned char>(u >> 24));
}

}  // namespace

struct LogWriter::Db {
    sqlite3* db = nullptr;
    sqlite3_stmt* ins_vehicle = nullptr;
    sqlite3_stmt* ins_channel = nullptr;
    sqlite3_stmt* ins_meta = nullptr;
    sqlite3_stmt* ins_chunk = nullptr;
    sqlite3_stmt* ins_event = nullptr;
    sqlite3_stmt* ins_param = nullptr;
    sqlite3_stmt* ins_frame = nullptr;

    ~Db() {
        for (auto* s :
             {ins_vehicle, ins_channel, ins_meta, ins_chunk, ins_event, ins_param, ins_frame}) {
            sqlite3_finalize(s);
        }
        sqlite3_close(db);
    }
    std::string message() const { return db ? sqlite3_errmsg(db) : "out of memory"; }
    bool exec(const char* sql) { return sqlite3_exec(db, sql, nullptr, nullptr, nullptr) == 0; }
    bool prepare(const char* sql, sqlite3_stmt** s) {
        return sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, s, nullptr) == SQLITE_OK;
    }
    // Runs a bound statement to completion and resets it.
    bool step(sqlite3_stmt* s) {
        const int rc = sqlite3_step(s);
        sqlite3_reset(s);
        sqlite3_clear_bindings(s);
        return rc == SQLITE_DONE;
    }
};

struct LogWriter::OpenChunk {
    double t0_s = 0.0, t1_s = 0.0;
    double vmin = 0.0, vmax = 0.0;
    double last_s = -INFINITY;  // across chunks: the ordering check
    std::size_t n = 0;
    std::vector<unsigned char> data;
};

bool LogWriter::Batch::empty() const {
    return vehicles.empty() && channels.empty() && meta.empty() && samples.empty() &&
           events.empty() && params.empty() && frames.empty();
}

LogWriter::LogWriter(std::string path, WriterOptions options)
    : path_(std::move(path)), options_(std::move(options)) {}

std::unique_ptr<LogWriter> LogWriter::create(const std::string& path, WriterOptions options,
                                             std::string* error) {
    auto failWith = [&](const std::string& why) -> std::unique_ptr<LogWriter> {
        if (error) {
            *error = "cannot create flight log '" + path + "': " + why;
        }
        return nullptr;
    };
    if (path.empty()) {
        return failWith("empty path");
    }
    if (!(options.commit_interval_s > 0.0) || options.max_chunk_samples == 0 ||
        !(options.max_chunk_span_s > 0.0)) {
        return failWith("invalid writer options");
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        return failWith("is a directory");
    }
    // A new recording replaces an old file of that name, including a stale WAL of its own.
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
        std::filesystem::remove(path + suffix, ec);
        if (ec) {
            return failWith(ec.message());
        }
    }

    std::unique_ptr<LogWriter> w(new LogWriter(path, std::move(options)));
    if (const std::string why = w->openDb(path, true); !why.empty()) {
        return failWith(why);
    }
    w->thread_ = std::thread([p = w.get()] { p->run(); });
    return w;
}

std::string LogWriter::openDb(const std::string& path, bool fresh) {
    db_ = std::make_unique<Db>();
    Db& d = *db_;
    const int flags =
        SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX | (fresh ? SQLITE_OPEN_CREATE : 0);
    if (sqlite3_open_v2(path.c_str(), &d.db, flags, nullptr) != SQLITE_OK) {
        return d.message();
    }
    sqlite3_extended_result_codes(d.db, 1);
    // WAL + synchronous=NORMAL: a commit is in the WAL (in the OS) when it returns, so a killed
    // process loses nothing committed; only a power cut may lose the last commits.
    sqlite3_stmt* mode = nullptr;
    if (sqlite3_prepare_v2(d.db, "PRAGMA journal_mode=WAL", -1, &mode, nullptr) != SQLITE_OK) {
        return d.message();
    }
    std::string journal;
    if (sqlite3_step(mode) == SQLITE_ROW) {
        journal = reinterpret_cast<const char*>(sqlite3_column_text(mode, 0));
    }
    sqlite3_finalize(mode);
    if (journal != "wal") {
        return journal.empty() ? d.message() : "WAL mode refused (" + journal + ")";
    }
    if (!d.exec("PRAGMA synchronous=NORMAL")) {
        return d.message();
    }
    if (options_.max_page_count) {
        const std::string pragma =
            "PRAGMA max_page_count=" + std::to_string(*options_.max_page_count);
        if (!d.exec(pragma.c_str())) {
            return d.message();
        }
    }
    if (fresh && (!d.exec("BEGIN") || !d.exec(kSchema))) {
        return d.message();
    }
    if (!d.prepare("INSERT INTO vehicles (id, name, uri, mocap_id) VALUES (?,?,?,?)",
                   &d.ins_vehicle) ||
        !d.prepare("INSERT INTO channels (id, vehicle_id, name, unit, kind) VALUES (?,?,?,?,?)",
                   &d.ins_channel) ||
        !d.prepare("INSERT OR REPLACE INTO meta (key, value) VALUES (?,?)", &d.ins_meta) ||
        !d.prepare("INSERT INTO chunks (channel_id, t0_s, t1_s, n, vmin, vmax, data) "
                   "VALUES (?,?,?,?,?,?,?)",
                   &d.ins_chunk) ||
        !d.prepare("INSERT INTO events (t_s, vehicle_id, kind, text) VALUES (?,?,?,?)",
                   &d.ins_event) ||
        !d.prepare("INSERT INTO params (t_s, vehicle_id, name, value) VALUES (?,?,?,?)",
                   &d.ins_param) ||
        !d.prepare("INSERT INTO mocap_frames (t_s, frame_number, source_t_s, latency_s, bodies) "
                   "VALUES (?,?,?,?,?)",
                   &d.ins_frame)) {
        return d.message();
    }
    if (!fresh) {
        return {};
    }
    const double start = options_.start_unix_s.value_or(
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
    const std::pair<std::string, std::string> meta[] = {
        {"format_version", "2"},
        {"application", options_.application},
        {"source", options_.source},
        {"start_unix_s", formatDouble(start)},
    };
    for (const auto& [k, v] : meta) {
        sqlite3_bind_text(d.ins_meta, 1, k.c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_bind_text(d.ins_meta, 2, v.c_str(), -1, SQLITE_TRANSIENT);
        if (!d.step(d.ins_meta)) {
            return d.message();
        }
    }
    return d.exec("COMMIT") ? std::string() : d.message();
}

std::string LogWriter::reopenAt(const std::string& target) {
    const std::string from = path_;
    // The last connection closing checkpoints the WAL into the file and deletes it, so the
    // renamed file holds everything committed.
    db_.reset();
    std::error_code ec;
    std::string why;
    if (std::filesystem::exists(from + "-wal", ec)) {
        why = "its write-ahead log was not checkpointed";
    } else {
        // Stale WAL/SHM files of the replaced file would be replayed onto this one.
        for (const char* suffix : {"-wal", "-shm", "-journal"}) {
            std::filesystem::remove(target + suffix, ec);
        }
        std::filesystem::rename(from, target, ec);
        if (ec) {
            why = "cannot move '" + from + "' to '" + target + "': " + ec.message();
        }
    }
    const std::string at = why.empty() ? target : from;
    if (const std::string open = openDb(at, false); !open.empty()) {
        why += (why.empty() ? "" : "; ") + ("cannot reopen '" + at + "': " + open);
        db_.reset();
    }
    std::lock_guard lock(mutex_);
    path_ = at;
    return why;
}

bool LogWriter::moveTo(const std::string& path, std::string* error) {
    std::unique_lock lock(mutex_);
    if (closed_ || !db_) {
        if (error) {
            *error = "flight log '" + path_ + "' is closed";
        }
        return false;
    }
    move_to_ = path;
    const uint64_t target = ++enqueued_seq_;
    flush_requested_ = true;
    wake_.notify_one();
    flushed_.wait(lock, [&] { return committed_seq_ >= target; });
    if (!move_error_.empty() && error) {
        *error = move_error_;
    }
    const bool ok = move_error_.empty();
    move_error_.clear();
    return ok;
}

LogWriter::~LogWriter() {
    close();
}

int LogWriter::addVehicle(const VehicleInfo& info) {
    std::lock_guard lock(mutex_);
    const int id = vehicles_++;
    if (!closed_) {
        queue_.vehicles.push_back({id, info});
    }
    return id;
}

int LogWriter::channel(int vehicle, std::string_view name, std::string_view unit,
                       ChannelKind kind) {
    std::lock_guard lock(mutex_);
    if (vehicle < 0 || vehicle >= vehicles_) {
        return -1;
    }
    auto it = channel_ids_.find(std::make_pair(vehicle, std::string(name)));
    if (it != channel_ids_.end()) {
        return it->second;
    }
    const int id = static_cast<int>(channel_vehicle_.size());
    channel_vehicle_.push_back(vehicle);
    channel_ids_.emplace(std::make_pair(vehicle, std::string(name)), id);
    if (!closed_) {
        queue_.channels.push_back({id, vehicle, std::string(name), std::string(unit), kind});
    }
    return id;
}

std::size_t LogWriter::earlyCommit() const {
    return std::max<std::size_t>(1, std::min(kEarlyCommitSamples, options_.max_queued_samples / 2));
}

void LogWriter::noteTime(double t_s, std::unique_lock<std::mutex>& lock) {
    if (!any_time_) {
        committed_before_s_ = t_s;  // nothing before the first time to commit
    }
    if (!any_time_ || t_s > latest_s_) {
        latest_s_ = t_s;
        any_time_ = true;
    }
    const auto most = options_.max_uncommitted_log_s;
    if (!most || t_s - committed_before_s_ <= *most / 2) {
        return;
    }
    // Half the allowance used: the writer starts on it while the producer goes on, so the
    // producer seldom has to wait. All of it used: hand everything over and wait.
    if (!log_commit_asked_ || t_s - committed_before_s_ > *most) {
        ++enqueued_seq_;
        flush_requested_ = true;
        log_commit_asked_ = true;
        wake_.notify_one();
    }
    if (t_s - committed_before_s_ > *most) {
        flushed_.wait(lock, [&] { return closing_ || t_s - committed_before_s_ <= *most; });
    }
}

void LogWriter::sample(int channel, double t_s, double value) {
    std::unique_lock lock(mutex_);
    sampleLocked(channel, t_s, value, lock);
}

void LogWriter::samples(std::span<const Sample> batch) {
    std::unique_lock lock(mutex_);
    for (const Sample& s : batch) {
        sampleLocked(s.channel, s.t_s, s.value, lock);
    }
}

void LogWriter::sampleLocked(int channel, double t_s, double value,
                             std::unique_lock<std::mutex>& lock) {
    if (closed_) {
        ++stats_.samples_dropped;
        return;
    }
    if (channel < 0 || static_cast<std::size_t>(channel) >= channel_vehicle_.size() ||
        !plausibleLogTime(t_s) || !std::isfinite(value)) {
        ++stats_.samples_rejected;
        return;
    }
    if (queue_.samples.size() >= options_.max_queued_samples) {
        ++stats_.samples_dropped;
        return;
    }
    queue_.samples.push_back({static_cast<uint32_t>(channel), t_s, value});
    ++stats_.samples_queued;
    if (queue_.samples.size() == earlyCommit()) {
        wake_.notify_one();
    }
    noteTime(t_s, lock);
}

void LogWriter::event(double t_s, int vehicle, std::string_view kind, std::string_view text) {
    std::unique_lock lock(mutex_);
    if (closed_ || !plausibleLogTime(t_s)) {
        return;
    }
    queue_.events.push_back({t_s, vehicle, std::string(kind), std::string(text)});
    noteTime(t_s, lock);
}

void LogWriter::param(double t_s, int vehicle, std::string_view name, double value) {
    std::unique_lock lock(mutex_);
    if (closed_ || !plausibleLogTime(t_s) || !std::isfinite(value)) {
        return;
    }
    queue_.params.push_back({t_s, vehicle, std::string(name), value});
    noteTime(t_s, lock);
}

void LogWriter::mocapFrame(RecordedMocapFrame frame) {
    std::unique_lock lock(mutex_);
    if (closed_) {
        ++stats_.frames_dropped;
        return;
    }
    if (!plausibleRecordedFrame(frame)) {
        ++stats_.frames_rejected;
        return;
    }
    // A frame holds a few bodies: the queue's bound counts it as that many samples' worth.
    if (queue_.frames.size() * 8 >= options_.max_queued_samples) {
        ++stats_.frames_dropped;
        return;
    }
    const double t_s = frame.t_s;
    queue_.frames.push_back(std::move(frame));
    noteTime(t_s, lock);
}

void LogWriter::setMeta(std::string_view key, std::string_view value) {
    std::lock_guard lock(mutex_);
    if (!closed_) {
        queue_.meta.emplace_back(std::string(key), std::string(value));
    }
}

void LogWriter::flush() {
    std::unique_lock lock(mutex_);
    if (closed_) {
        return;
    }
    const uint64_t target = ++enqueued_seq_;
    flush_requested_ = true;
    wake_.notify_one();
    flushed_.wait(lock, [&] { return committed_seq_ >= target; });
}

void LogWriter::close(std::optional<double> end_t_s) {
    {
        std::lock_guard lock(mutex_);
        if (closed_) {
            return;
        }
        closed_ = true;
        closing_ = true;
        end_time_s_ = end_t_s ? end_t_s : (any_time_ ? std::optional(latest_s_) : 0.0);
        wake_.notify_one();
    }
    if (thread_.joinable()) {
        thread_.join();
    }
    db_.reset();  // the last connection: SQLite checkpoints the WAL into the file
}

bool LogWriter::ok() const {
    std::lock_guard lock(mutex_);
    return error_.empty();
}

std::string LogWriter::error() const {
    std::lock_guard lock(mutex_);
    return error_;
}

WriterStats LogWriter::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

double LogWriter::latestTime_s() const {
    std::lock_guard lock(mutex_);
    return latest_s_;
}

void LogWriter::fail(const std::string& what) {
    std::lock_guard lock(mutex_);
    if (error_.empty()) {
        error_ = "flight log '" + path_ + "': " + what;
    }
}

void LogWriter::run() {
    using Clock = std::chrono::steady_clock;
    const auto interval = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(options_.commit_interval_s));
    auto due = Clock::now() + interval;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait_until(lock, due, [&] {
            return closing_ || flush_requested_ || queue_.samples.size() >= earlyCommit();
        });
        Batch batch = std::move(queue_);
        queue_ = Batch{};
        queue_.samples.reserve(std::min<std::size_t>(batch.samples.size(), kEarlyCommitSamples));
        const bool closing = closing_;
        const uint64_t seq = enqueued_seq_;
        // Everything noted before this time is in the batch (a producer notes a time after
        // queueing its record, under the same lock).
        const double cut_s = any_time_ ? latest_s_ : -INFINITY;
        log_commit_asked_ = false;
        flush_requested_ = false;
        std::optional<std::string> move = std::exchange(move_to_, std::nullopt);
        if (closing) {
            batch.meta.emplace_back("end_t_s", formatDouble(end_time_s_.value_or(0.0)));
        }
        lock.unlock();
        if (!retry_.empty()) {
            auto prepend = [](auto& into, auto& from) {
                into.insert(into.begin(), std::make_move_iterator(from.begin()),
                            std::make_move_iterator(from.end()));
                from.clear();
            };
            prepend(batch.vehicles, retry_.vehicles);
            prepend(batch.channels, retry_.channels);
            prepend(batch.meta, retry_.meta);
        }
        if (!batch.empty()) {
            writeBatch(batch, true);
        }
        const std::string moved = move && !closing ? reopenAt(*move) : std::string();
        if (!moved.empty() && !db_) {
            fail(moved);
        }
        lock.lock();
        if (move) {
            move_error_ = closing ? "flight log '" + path_ + "' is closing" : moved;
        }
        committed_seq_ = seq;
        // Also after a failed batch (counted and reported): a producer must not wait for ever.
        committed_before_s_ = std::max(committed_before_s_, cut_s);
        flushed_.notify_all();
        if (closing) {
            return;
        }
        const auto now = Clock::now();
        if (now >= due) {
            due = now + interval;
        }
    }
}

struct LogWriter::BatchTally {
    uint64_t chunks = 0;
    uint64_t committed = 0;  // samples in the chunks written
    uint64_t rejected = 0;   // samples older than their channel's last
};

void LogWriter::writeBatch(Batch& batch, bool closeChunks) {
    if (!db_) {  // a moveTo() whose file did not reopen: its error() says why
        std::lock_guard lock(mutex_);
        ++stats_.failed_commits;
        stats_.samples_dropped += batch.samples.size();
        stats_.frames_dropped += batch.frames.size();
        return;
    }
    BatchTally tally;
    const bool ok = writeBatchRows(batch, closeChunks, tally);
    if (!ok) {
        rollBackBatch(batch);
    }
    countBatch(batch, ok, tally);
}

// One transaction: the batch's rows, its samples into chunks, and (closeChunks) every open chunk.
bool LogWriter::writeBatchRows(Batch& batch, bool closeChunks, BatchTally& tally) {
    Db& d = *db_;
    if (!d.exec("BEGIN") || !writeDefinitions(batch) || !appendSamples(batch.samples, tally)) {
        return false;
    }
    if (closeChunks) {
        for (std::size_t i = 0; i < chunks_.size(); ++i) {
            if (chunks_[i] && !emitChunk(static_cast<int>(i), *chunks_[i], tally)) {
                return false;
            }
        }
    }
    return writeEventsAndParams(batch) && writeMocapFrames(batch) && d.exec("COMMIT");
}

bool LogWriter::writeDefinitions(const Batch& batch) {
    Db& d = *db_;
    for (const auto& v : batch.vehicles) {
        sqlite3_bind_int(d.ins_vehicle, 1, v.id);
        sqlite3_bind_text(d.ins_vehicle, 2, v.info.name.c_str(), -1, SQLITE_STATIC);
        if (!v.info.uri.empty()) {
            sqlite3_bind_text(d.ins_vehicle, 3, v.info.uri.c_str(), -1, SQLITE_STATIC);
        }
        if (v.info.mocap_id) {
            sqlite3_bind_int(d.ins_vehicle, 4, *v.info.mocap_id);
        }
        if (!d.step(d.ins_vehicle)) {
            return false;
        }
    }
    for (const auto& c : batch.channels) {
        sqlite3_bind_int(d.ins_channel, 1, c.id);
        sqlite3_bind_int(d.ins_channel, 2, c.vehicle);
        sqlite3_bind_text(d.ins_channel, 3, c.name.c_str(), -1, SQLITE_STATIC);
        sqlite3_bind_text(d.ins_channel, 4, c.unit.c_str(), -1, SQLITE_STATIC);
        sqlite3_bind_text(d.ins_channel, 5, toString(c.kind), -1, SQLITE_STATIC);
        if (!d.step(d.ins_channel)) {
            return false;
        }
        if (chunks_.size() <= static_cast<std::size_t>(c.id)) {
            chunks_.resize(static_cast<std::size_t>(c.id) + 1);
        }
    }
    for (const auto& [k, v] : batch.meta) {
        sqlite3_bind_text(d.ins_meta, 1, k.c_str(), -1, SQLITE_STATIC);
        sqlite3_bind_text(d.ins_meta, 2, v.c_str(), -1, SQLITE_STATIC);
        if (!d.step(d.ins_meta)) {
            return false;
        }
    }
    return true;
}

// Each sample goes into its channel's open chunk; a full chunk (samples or span) is written first.
bool LogWriter::appendSamples(std::vector<SampleRec>& samples, BatchTally& tally) {
    // Stable by channel keeps every channel's samples in arrival order.
    std::stable_sort(samples.begin(), samples.end(),
                     [](const SampleRec& a, const SampleRec& b) { return a.channel < b.channel; });
    for (const auto& s : samples) {
        auto& slot = chunks_[s.channel];
        if (!slot) {
            slot = std::make_unique<OpenChunk>();
        }
        OpenChunk& c = *slot;
        if (s.t_s < c.last_s) {
            ++tally.rejected;
            continue;
        }
        if (c.n > 0 &&
            (c.n >= options_.max_chunk_samples || s.t_s - c.t0_s > options_.max_chunk_span_s)) {
            if (!emitChunk(static_cast<int>(s.channel), c, tally)) {
                return false;
            }
        }
        if (c.n == 0) {
            c.t0_s = s.t_s;
            c.vmin = c.vmax = s.value;
            c.data.reserve(8 * options_.max_chunk_samples);
        }
        c.t1_s = s.t_s;
        c.last_s = s.t_s;
        c.vmin = std::min(c.vmin, s.value);
        c.vmax = std::max(c.vmax, s.value);
        putFloatLe(c.data, static_cast<float>(s.t_s - c.t0_s));
        putFloatLe(c.data, static_cast<float>(s.value));
        ++c.n;
    }
    return true;
}

bool LogWriter::emitChunk(int channel, OpenChunk& c, BatchTally& tally) {
    if (c.n == 0) {
        return true;
    }
    Db& d = *db_;
    sqlite3_bind_int(d.ins_chunk, 1, channel);
    sqlite3_bind_double(d.ins_chunk, 2, c.t0_s);
    sqlite3_bind_double(d.ins_chunk, 3, c.t1_s);
    sqlite3_bind_int64(d.ins_chunk, 4, static_cast<sqlite3_int64>(c.n));
    sqlite3_bind_double(d.ins_chunk, 5, c.vmin);
    sqlite3_bind_double(d.ins_chunk, 6, c.vmax);
    sqlite3_bind_blob(d.ins_chunk, 7, c.data.data(), static_cast<int>(c.data.size()),
                      SQLITE_STATIC);
    const bool ok = d.step(d.ins_chunk);
    tally.committed += c.n;
    ++tally.chunks;
    c.n = 0;
    c.data.clear();
    return ok;
}

bool LogWriter::writeEventsAndParams(const Batch& batch) {
    Db& d = *db_;
    for (const auto& e : batch.events) {
        sqlite3_bind_double(d.ins_event, 1, e.t_s);
        if (e.vehicle >= 0) {
            sqlite3_bind_int(d.ins_event, 2, e.vehicle);
        }
        sqlite3_bind_text(d.ins_event, 3, e.kind.c_str(), -1, SQLITE_STATIC);
        sqlite3_bind_text(d.ins_event, 4, e.text.c_str(), -1, SQLITE_STATIC);
        if (!d.step(d.ins_event)) {
            return false;
        }
    }
    for (const auto& p : batch.params) {
        sqlite3_bind_double(d.ins_param, 1, p.t_s);
        sqlite3_bind_int(d.ins_param, 2, p.vehicle);
        sqlite3_bind_text(d.ins_param, 3, p.name.c_str(), -1, SQLITE_STATIC);
        sqlite3_bind_double(d.ins_param, 4, p.value);
        if (!d.step(d.ins_param)) {
            return false;
        }
    }
    return true;
}

bool LogWriter::writeMocapFrames(const Batch& batch) {
    Db& d = *db_;
    for (const RecordedMocapFrame& f : batch.frames) {
        const std::vector<unsigned char> blob = encodeRecordedBodies(f.bodies);
        sqlite3_bind_double(d.ins_frame, 1, f.t_s);
        sqlite3_bind_int64(d.ins_frame, 2, static_cast<sqlite3_int64>(f.frame_number));
        sqlite3_bind_double(d.ins_frame, 3, f.source_t_s);
        if (f.latency_s) {
            sqlite3_bind_double(d.ins_frame, 4, *f.latency_s);
        }
        // A zero-length blob would be stored as one; an empty frame (no body) stays a frame.
        sqlite3_bind_blob(d.ins_frame, 5, blob.data(), static_cast<int>(blob.size()),
                          SQLITE_STATIC);
        if (blob.empty()) {
            sqlite3_bind_zeroblob(d.ins_frame, 5, 0);
        }
        if (!d.step(d.ins_frame)) {
            return false;
        }
    }
    return true;
}

void LogWriter::rollBackBatch(Batch& batch) {
    Db& d = *db_;
    const std::string failure = d.message();
    if (!sqlite3_get_autocommit(d.db)) {
        d.exec("ROLLBACK");
    }
    // The rolled-back chunks are gone; nothing of them stays open.
    for (auto& c : chunks_) {
        if (c) {
            c->n = 0;
            c->data.clear();
        }
    }
    fail(failure);
    // Later samples refer to these rows: try them again with the next batch.
    retry_.vehicles = std::move(batch.vehicles);
    retry_.channels = std::move(batch.channels);
    retry_.meta = std::move(batch.meta);
}

void LogWriter::countBatch(const Batch& batch, bool ok, const BatchTally& tally) {
    std::lock_guard lock(mutex_);
    stats_.samples_rejected += tally.rejected;
    if (ok) {
        ++stats_.commits;
        stats_.samples_committed += tally.committed;
        stats_.chunks_committed += tally.chunks;
        stats_.events_committed += batch.events.size();
        stats_.params_committed += batch.params.size();
        stats_.frames_committed += batch.frames.size();
    } else {
        ++stats_.failed_commits;
        stats_.frames_dropped += batch.frames.size();
        stats_.samples_dropped += batch.samples.size() - tally.rejected;
    }
}

}  // namespace ns::rec
