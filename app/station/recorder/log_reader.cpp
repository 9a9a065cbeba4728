#include "app/station/recorder/log_reader.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace ns::rec {
namespace {

// Chunks are at most 0.5 s long (docs/log-format.md); the range query starts this far before
// the last chunk that begins before t0, so a chunk that overlaps its predecessor is still found.
constexpr double kChunkLookBack_s = 1.0;
// A sample time is stored as a float32 offset from its chunk's t0_s (≤ 0.5 s, so within 3e-8 s);
// range ends are compared with this slack so that a sample written at exactly t1 is inside.
constexpr double kTimeSlack_s = 1e-7;

const char* kChunksInRange =
    "SELECT id, t0_s, t1_s, n, vmin, vmax, length(data)%s FROM chunks "
    "WHERE channel_id = ?1 AND t0_s <= ?3 AND t0_s >= coalesce((SELECT max(t0_s) FROM chunks "
    "WHERE channel_id = ?1 AND t0_s <= ?2), ?2) - ?4 ORDER BY t0_s";

std::string chunkQuery(bool with_data) {
    char buf[512];
    std::snprintf(buf, sizeof buf, kChunksInRange, with_data ? ", data" : "");
    return buf;
}

bool fileLooksLikeSqlite(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    char header[16] = {};
    f.read(header, sizeof header);
    if (f.gcount() == 0) {
        return true;  // an empty file is an empty database; the meta check reports it
    }
    return f.gcount() == 16 && std::memcmp(header, "SQLite format 3", 16) == 0;
}

float readFloatLE(const unsigned char* p) {
    uint32_t bits = static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
                    (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
    return std::bit_cast<float>(bits);
}

std::string text(sqlite3_stmt* s, int col) {
    const unsigned char* t = sqlite3_column_text(s, col);
    return t ? reinterpret_cast<const char*>(t) : std::string();
}

}  // namespace

// A prepared statement that finalizes itself.
struct LogReader::Stmt {
    sqlite3_stmt* s = nullptr;
    Stmt(sqlite3* db, const std::string& sql) {
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
            const std::string why = sqlite3_errmsg(db);
            sqlite3_finalize(s);
            s = nullptr;
            throw LogReadError(why);
        }
    }
    ~Stmt() { sqlite3_finalize(s); }
    Stmt(const Stmt&) = delete;
    Stmt& operator=(const Stmt&) = delete;
    // SQLITE_ROW → true, SQLITE_DONE → false, anything else (a corrupt page) → throws.
    bool step(sqlite3* db) {
        const int rc = sqlite3_step(s);
        if (rc == SQLITE_ROW) {
            return true;
        }
        if (rc == SQLITE_DONE) {
            return false;
        }
        throw LogReadError(sqlite3_errmsg(db));
    }
};

LogReader::LogReader(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw LogReadError("Cannot open '" + path + "': no such file.");
    }
    if (!fileLooksLikeSqlite(path)) {
        throw LogReadError("'" + path + "' is not a nanoswarm log: it is not an SQLite file.");
    }
    // Read-only: the viewer never changes a recording, and a live recorder keeps writing.
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_FULLMUTEX,
                        nullptr) != SQLITE_OK) {
        const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        throw LogReadError("Cannot open '" + path + "': " + why + ".");
    }
    sqlite3_busy_timeout(db_, 2000);
    // Pages by mmap instead of read() (SQLite caps the size at its compile-time maximum), and a
    // page cache big enough that panning back and forth does not read the same pages again.
    sqlite3_exec(db_, "PRAGMA mmap_size = 17179869184; PRAGMA cache_size = -131072", nullptr,
                 nullptr, nullptr);
    try {
        loadMeta();
        loadListings();
    } catch (...) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
}

LogReader::~LogReader() {
    sqlite3_close(db_);
}

void LogReader::loadMeta() {
    const std::string prefix = "'" + path_ + "' is not a nanoswarm log: ";
    try {
        Stmt s(db_, "SELECT key, value FROM meta");
        while (s.step(db_)) {
            meta_[text(s.s, 0)] = text(s.s, 1);
        }
    } catch (const LogReadError& e) {
        const int code = sqlite3_errcode(db_);
        if (code == SQLITE_NOTADB) {
            throw LogReadError(prefix + "it is not an SQLite file.");
        }
        if (std::strstr(e.what(), "no such table") != nullptr) {
            throw LogReadError(prefix + "it has no meta table.");
        }
        throw LogReadError("Cannot read '" + path_ + "': " + e.what() + ".");
    }
    const auto it = meta_.find("format_version");
    if (it == meta_.end()) {
        throw LogReadError(prefix + "meta has no format_version.");
    }
    if (it->second != std::to_string(kLogFormatVersion)) {
        throw LogReadError("'" + path_ + "' has log format version " + it->second +
                           "; this build reads version " + std::to_string(kLogFormatVersion) + ".");
    }
}

void LogReader::loadListings() {
    try {
        {
            Stmt s(db_, "SELECT id, name, coalesce(uri, ''), mocap_id FROM vehicles ORDER BY id");
            while (s.step(db_)) {
                LogVehicle v;
                v.id = sqlite3_column_int(s.s, 0);
                v.name = text(s.s, 1);
                v.uri = text(s.s, 2);
                if (sqlite3_column_type(s.s, 3) != SQLITE_NULL) {
                    v.mocap_id = sqlite3_column_int(s.s, 3);
                }
                vehicles_.push_back(std::move(v));
            }
        }
        {
            Stmt s(db_,
                   "SELECT id, vehicle_id, name, unit, kind FROM channels ORDER BY vehicle_id, id");
            while (s.step(db_)) {
                LogChannel c;
                c.id = sqlite3_column_int(s.s, 0);
                c.vehicle_id = sqlite3_column_int(s.s, 1);
                c.name = text(s.s, 2);
                c.unit = text(s.s, 3);
                c.kind = text(s.s, 4);
                channel_index_[c.id] = channels_.size();
                channels_.push_back(std::move(c));
            }
        }
        // First and last chunk of every channel: two index seeks each, no table scan.
        Stmt first(db_, "SELECT t0_s FROM chunks WHERE channel_id = ? ORDER BY t0_s LIMIT 1");
        Stmt last(db_,
                  "SELECT max(t1_s) FROM (SELECT t1_s FROM chunks WHERE channel_id = ? "
                  "ORDER BY t0_s DESC LIMIT 4)");
        range_.t0_s = std::numeric_limits<double>::infinity();
        range_.t1_s = -std::numeric_limits<double>::infinity();
        for (auto& c : channels_) {
            sqlite3_reset(first.s);
            sqlite3_bind_int(first.s, 1, c.id);
            if (first.step(db_)) {
                c.t0_s = sqlite3_column_double(first.s, 0);
            }
            sqlite3_reset(last.s);
            sqlite3_bind_int(last.s, 1, c.id);
            if (last.step(db_) && sqlite3_column_type(last.s, 0) != SQLITE_NULL) {
                c.t1_s = sqlite3_column_double(last.s, 0);
            }
            if (std::isfinite(c.t0_s)) {
                range_.t0_s = std::min(range_.t0_s, c.t0_s);
            }
            if (std::isfinite(c.t1_s)) {
                range_.t1_s = std::max(range_.t1_s, c.t1_s);
            }
        }
        {
            Stmt s(db_, "SELECT t_s, vehicle_id, kind, text FROM events ORDER BY t_s, id");
            while (s.step(db_)) {
                LogEvent e;
                e.t_s = sqlite3_column_double(s.s, 0);
                if (sqlite3_column_type(s.s, 1) != SQLITE_NULL) {
                    e.vehicle_id = sqlite3_column_int(s.s, 1);
                }
                e.kind = text(s.s, 2);
                e.text = text(s.s, 3);
                range_.t0_s = std::min(range_.t0_s, e.t_s);
                range_.t1_s = std::max(range_.t1_s, e.t_s);
                events_.push_back(std::move(e));
            }
        }
    } catch (const LogReadError& e) {
        throw LogReadError("'" + path_ + "' is not a complete nanoswarm log: " + e.what() + ".");
    }
    if (!std::isfinite(range_.t0_s)) {
        range_ = LogTimeRange{0.0, 0.0};
    }
}

std::string LogReader::metaValue(const std::string& key) const {
    const auto it = meta_.find(key);
    return it == meta_.end() ? std::string() : it->second;
}

const LogChannel* LogReader::channel(int channel_id) const {
    const auto it = channel_index_.find(channel_id);
    return it == channel_index_.end() ? nullptr : &channels_[it->second];
}

const LogChannel* LogReader::findChannel(int vehicle_id, const std::string& name) const {
    for (const auto& c : channels_) {
        if (c.vehicle_id == vehicle_id && c.name == name) {
            return &c;
        }
    }
    return nullptr;
}

std::vector<LogParamChange> LogReader::params() const {
    std::lock_guard lock(mutex_);
    std::vector<LogParamChange> out;
    try {
        Stmt s(db_, "SELECT t_s, vehicle_id, name, value FROM params ORDER BY t_s, id");
        while (s.step(db_)) {
            LogParamChange p;
            p.t_s = sqlite3_column_double(s.s, 0);
            p.vehicle_id = sqlite3_column_int(s.s, 1);
            p.name = text(s.s, 2);
            p.value = sqlite3_column_double(s.s, 3);
            out.push_back(std::move(p));
        }
    } catch (const LogReadError&) {
        // A damaged params table: what was read so far is still shown.
    }
    return out;
}

template <class Row>
void LogReader::forEachChunk(int channel_id, double t0_s, double t1_s, bool with_data,
                             Row&& row) const {
    try {
        Stmt s(db_, chunkQuery(with_data));
        sqlite3_bind_int(s.s, 1, channel_id);
        sqlite3_bind_double(s.s, 2, t0_s);
        sqlite3_bind_double(s.s, 3, t1_s);
        sqlite3_bind_double(s.s, 4, kChunkLookBack_s);
        while (s.step(db_)) {
            row(s.s);
        }
    } catch (const LogReadError&) {
        // A corrupt page mid-way: keep what was read before it.
    }
}

const LogReader::ChunkIndex& LogReader::chunkIndex(int channel_id) const {
    ChunkIndex& ix = chunk_index_[channel_id];
    const bool first = ix.rows.empty();
    const double from = first ? -std::numeric_limits<double>::infinity() : ix.rows.back().t0_s;
    try {
        // The whole channel the first time, later only chunks from the last known start on
        // (one index seek, usually no row): a live recording keeps appending.
        Stmt s(db_,
               "SELECT id, t0_s, t1_s, n, vmin, vmax, length(data) FROM chunks "
               "WHERE channel_id = ?1 AND t0_s >= ?2 ORDER BY t0_s");
        sqlite3_bind_int(s.s, 1, channel_id);
        sqlite3_bind_double(s.s, 2, from);
        while (s.step(db_)) {
            ChunkRow r;
            r.id = sqlite3_column_int64(s.s, 0);
            r.t0_s = sqlite3_column_double(s.s, 1);
            if (!first && r.t0_s == from &&
                std::find(ix.ids_at_last_t0.begin(), ix.ids_at_last_t0.end(), r.id) !=
                    ix.ids_at_last_t0.end()) {
                continue;  // already held
            }
            r.t1_s = sqlite3_column_double(s.s, 2);
            const int64_t n = sqlite3_column_int64(s.s, 3);
            r.n = static_cast<int32_t>(std::clamp<int64_t>(n, 0, INT32_MAX));
            r.vmin = sqlite3_column_double(s.s, 4);
            r.vmax = sqlite3_column_double(s.s, 5);
            r.intact = n > 0 && n <= INT32_MAX && sqlite3_column_int64(s.s, 6) == 8 * n;
            if (ix.rows.empty() || r.t0_s != ix.rows.back().t0_s) {
                ix.ids_at_last_t0.clear();
            }
            ix.ids_at_last_t0.push_back(r.id);
            ix.rows.push_back(r);
        }
    } catch (const LogReadError&) {
        // A corrupt page mid-way: keep what was read before it.
    }
    return ix;
}

std::pair<size_t, size_t> LogReader::rowsInRange(const ChunkIndex& ix, double t0_s, double t1_s) {
    // The same rows as kChunksInRange: starts from (the last start at or before t0_s, else
    // t0_s) − kChunkLookBack_s up to t1_s.
    const auto& rows = ix.rows;
    const auto by_start = [](const ChunkRow& r, double t) { return r.t0_s < t; };
    const auto start_after = [](double t, const ChunkRow& r) { return t < r.t0_s; };
    const auto after_t0 = std::upper_bound(rows.begin(), rows.end(), t0_s, start_after);
    const double anchor = after_t0 == rows.begin() ? t0_s : std::prev(after_t0)->t0_s;
    const auto lo = std::lower_bound(rows.begin(), rows.end(), anchor - kChunkLookBack_s, by_start);
    const auto hi = std::upper_bound(lo, rows.end(), t1_s, start_after);
    return {static_cast<size_t>(lo - rows.begin()), static_cast<size_t>(hi - rows.begin())};
}

Overview LogReader::overview(int channel_id, double t0_s, double t1_s, int buckets) const {
    Overview out;
    if (buckets <= 0 || !(t1_s > t0_s)) {
        return out;
    }
    out.buckets.resize(static_cast<size_t>(buckets));
    const double width = (t1_s - t0_s) / buckets;
    for (int i = 0; i < buckets; ++i) {
        out.buckets[i].t0_s = t0_s + i * width;
        out.buckets[i].t1_s = i == buckets - 1 ? t1_s : t0_s + (i + 1) * width;
    }
    std::lock_guard lock(mutex_);
    const ChunkIndex& ix = chunkIndex(channel_id);
    const auto [from, to] = rowsInRange(ix, t0_s, t1_s);
    for (size_t k = from; k < to; ++k) {
        const ChunkRow& c = ix.rows[k];
        if (c.t1_s < t0_s || c.t0_s > t1_s) {
            continue;
        }
        if (!c.intact) {
            damaged_.insert(c.id);
            continue;
        }
        const int first =
            std::clamp(static_cast<int>(std::floor((c.t0_s - t0_s) / width)), 0, buckets - 1);
        const int last =
            std::clamp(static_cast<int>(std::floor((c.t1_s - t0_s) / width)), 0, buckets - 1);
        for (int i = first; i <= last; ++i) {
            auto& b = out.buckets[i];
            b.vmin = b.n == 0 ? c.vmin : std::min(b.vmin, c.vmin);
            b.vmax = b.n == 0 ? c.vmax : std::max(b.vmax, c.vmax);
            b.n += c.n;
        }
        out.samples += c.n;
        ++out.chunks;
    }
    return out;
}

int64_t LogReader::sampleCount(int channel_id, double t0_s, double t1_s) const {
    std::lock_guard lock(mutex_);
    const ChunkIndex& ix = chunkIndex(channel_id);
    const auto [from, to] = rowsInRange(ix, t0_s, t1_s);
    int64_t total = 0;
    for (size_t k = from; k < to; ++k) {
        const ChunkRow& c = ix.rows[k];
        if (c.t1_s >= t0_s && c.intact) {
            total += c.n;
        }
    }
    return total;
}

std::vector<LogSample> LogReader::samples(int channel_id, double t0_s, double t1_s) const {
    std::vector<LogSample> out;
    std::lock_guard lock(mutex_);
    forEachChunk(channel_id, t0_s, t1_s, true, [&](sqlite3_stmt* row) {
        const double c0 = sqlite3_column_double(row, 1);
        const double c1 = sqlite3_column_double(row, 2);
        const int64_t n = sqlite3_column_int64(row, 3);
        if (c1 < t0_s || c0 > t1_s) {
            return;
        }
        const auto* blob = static_cast<const unsigned char*>(sqlite3_column_blob(row, 7));
        const int bytes = sqlite3_column_bytes(row, 7);
        if (n <= 0 || blob == nullptr || bytes != 8 * n) {
            damaged_.insert(sqlite3_column_int64(row, 0));
            return;
        }
        for (int64_t i = 0; i < n; ++i) {
            // The last offset is exact in the row (t1_s); the others are float32.
            const double t = i == n - 1 ? c1 : c0 + static_cast<double>(readFloatLE(blob + 8 * i));
            if (t >= t0_s - kTimeSlack_s && t <= t1_s + kTimeSlack_s) {
                out.push_back({t, static_cast<double>(readFloatLE(blob + 8 * i + 4))});
            }
        }
    });
    const auto earlier = [](const LogSample& a, const LogSample& b) { return a.t_s < b.t_s; };
    if (!std::is_sorted(out.begin(), out.end(), earlier)) {
        std::stable_sort(out.begin(), out.end(), earlier);  // overlapping chunks
    }
    return out;
}

int64_t LogReader::damagedChunksSeen() const {
    std::lock_guard lock(mutex_);
    return static_cast<int64_t>(damaged_.size());
}

int64_t LogReader::scanDamagedChunks() const {
    std::lock_guard lock(mutex_);
    int64_t count = 0;
    try {
        // length() of a blob comes from the record header: no blob is read.
        Stmt s(db_, "SELECT id FROM chunks WHERE n <= 0 OR length(data) != 8 * n");
        while (s.step(db_)) {
            damaged_.insert(sqlite3_column_int64(s.s, 0));
            ++count;
        }
    } catch (const LogReadError&) {
    }
    return count;
}

std::string LogReader::damageReport() const {
    const int64_t n = damagedChunksSeen();
    if (n == 0) {
        return {};
    }
    return std::to_string(n) + (n == 1 ? " damaged chunk skipped" : " damaged chunks skipped");
}

}  // namespace ns::rec
