#include "app/recorder/log_reader.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/recorder/log_limits.hpp"
#include "app/recorder/log_salvage.hpp"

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

// A page SQLite cannot read (damaged, or beyond the end of a truncated file), as opposed to a
// file that is not a log at all or an I/O error (a disk error is reported, not worked around).
bool isDamage(int rc) {
    return (rc & 0xff) == SQLITE_CORRUPT;
}

// Thrown by Stmt for a damaged page: the constructor then reads the file row by row.
class DamageError : public LogReadError {
public:
    using LogReadError::LogReadError;
};

// A chunk row whose times a writer of the format can have produced (docs/log-format.md).
bool plausibleChunk(double t0_s, double t1_s) {
    return plausibleLogTime(t0_s) && plausibleLogTime(t1_s) && t0_s <= t1_s;
}

// Appends the samples of one chunk blob within [t0_s, t1_s]; false (nothing added) when the blob
// does not hold 8·n bytes.
bool decodeChunk(const unsigned char* blob, int bytes, int64_t n, double c0, double c1, double t0_s,
                 double t1_s, std::vector<LogSample>& out) {
    if (n <= 0 || blob == nullptr || bytes != 8 * n) {
        return false;
    }
    for (int64_t i = 0; i < n; ++i) {
        // The last offset is exact in the row (t1_s); the others are float32.
        const double t = i == n - 1 ? c1 : c0 + static_cast<double>(readFloatLE(blob + 8 * i));
        if (t >= t0_s - kTimeSlack_s && t <= t1_s + kTimeSlack_s) {
            out.push_back({t, static_cast<double>(readFloatLE(blob + 8 * i + 4))});
        }
    }
    return true;
}

// Page size and page count from the database header (0 when unreadable).
std::pair<int64_t, int64_t> headerPages(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    unsigned char h[32] = {};
    f.read(reinterpret_cast<char*>(h), sizeof h);
    if (f.gcount() != sizeof h) {
        return {0, 0};
    }
    int64_t page = (int64_t{h[16]} << 8) | h[17];
    if (page == 1) {
        page = 65536;
    }
    const int64_t count =
        (int64_t{h[28]} << 24) | (int64_t{h[29]} << 16) | (int64_t{h[30]} << 8) | h[31];
    return {page, count};
}

}  // namespace

// `path` as the path of an SQLite file: URI (the characters a URI gives a meaning escaped).
std::string fileUri(const std::string& path, const char* query) {
    std::string out = "file:";
    for (char c : path) {
        if (c == '%' || c == '?' || c == '#') {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02x", static_cast<unsigned char>(c));
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "?" + query;
}

bool isFlightLog(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) == 0 ||
        !fileLooksLikeSqlite(path)) {
        return false;
    }
    // First as an immutable file (no -wal/-shm made beside it), then as a live one (a crashed
    // recording whose rows are still in its WAL).
    for (const std::string& uri : {fileUri(path, "immutable=1"), fileUri(path, "mode=ro")}) {
        sqlite3* db = nullptr;
        bool yes = false;
        if (sqlite3_open_v2(uri.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) ==
            SQLITE_OK) {
            // A truncated log is still a log (LogReader recovers it): relax the length check.
            sqlite3_exec(db, "PRAGMA writable_schema = ON", nullptr, nullptr, nullptr);
            sqlite3_stmt* s = nullptr;
            if (sqlite3_prepare_v2(db, "SELECT value FROM meta WHERE key = 'format_version'", -1,
                                   &s, nullptr) == SQLITE_OK) {
                yes = sqlite3_step(s) == SQLITE_ROW;
            }
            sqlite3_finalize(s);
        }
        sqlite3_close(db);
        if (yes) {
            return true;
        }
    }
    return false;
}

// A prepared statement that finalizes itself.
struct LogReader::Stmt {
    sqlite3_stmt* s = nullptr;
    Stmt(sqlite3* db, const std::string& sql) {
        if (const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr); rc != SQLITE_OK) {
            const std::string why = sqlite3_errmsg(db);
            sqlite3_finalize(s);
            s = nullptr;
            if (isDamage(rc)) {
                throw DamageError(why);
            }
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
        if (isDamage(rc)) {
            throw DamageError(sqlite3_errmsg(db));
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
    try {
        openConnection(false);
        loadMeta();
        loadListings();
    } catch (const DamageError&) {
        // A truncated or damaged file: start again and read what SQLite still can, row by row.
        sqlite3_close(db_);
        db_ = nullptr;
        meta_.clear();
        vehicles_.clear();
        channels_.clear();
        channel_index_.clear();
        events_.clear();
        chunk_index_.clear();
        recovery_ = LogRecovery{};
        recovery_.recovered = true;
        try {
            openConnection(true);
            try {
                loadMeta();
            } catch (const DamageError&) {
                meta_.clear();  // the meta table's pages too: taken from the salvaged rows
            }
            salvage(true);
            adoptSalvagedListings();
        } catch (const DamageError& e) {
            sqlite3_close(db_);
            db_ = nullptr;
            throw LogReadError("Cannot read '" + path_ + "', it is too damaged: " + e.what() + ".");
        } catch (...) {
            sqlite3_close(db_);
            db_ = nullptr;
            throw;
        }
    } catch (...) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
    noteTruncation();
}

void LogReader::openConnection(bool recovery) {
    // Read-only: the viewer never changes a recording, and a live recorder keeps writing.
    if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_FULLMUTEX,
                        nullptr) != SQLITE_OK) {
        const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        throw LogReadError("Cannot open '" + path_ + "': " + why + ".");
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, 2000);
    if (recovery) {
        // SQLite refuses a file shorter than its header's page count ("malformed") unless the
        // schema is writable; the flag only relaxes that check and the schema parse (this
        // connection is read-only). Plain reads instead of mmap: pages past the end stay out.
        sqlite3_exec(db_, "PRAGMA writable_schema = ON; PRAGMA cache_size = -65536", nullptr,
                     nullptr, nullptr);
        return;
    }
    // Pages by mmap instead of read() (SQLite caps the size at its compile-time maximum), and a
    // page cache big enough that panning back and forth does not read the same pages again.
    sqlite3_exec(db_, "PRAGMA mmap_size = 17179869184; PRAGMA cache_size = -131072", nullptr,
                 nullptr, nullptr);
}

void LogReader::noteTruncation() {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path_, ec);
    const auto [page, pages] = headerPages(path_);
    if (ec || page <= 0 || pages <= 0) {
        return;
    }
    recovery_.file_bytes = static_cast<int64_t>(size);
    recovery_.expected_bytes = page * pages;
    recovery_.truncated = recovery_.file_bytes < recovery_.expected_bytes;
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
    } catch (const DamageError&) {
        throw;  // read it again from its pages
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
    checkMeta();
}

void LogReader::checkMeta() const {
    const std::string prefix = "'" + path_ + "' is not a nanoswarm log: ";
    const auto it = meta_.find("format_version");
    if (it == meta_.end()) {
        throw LogReadError(prefix + "meta has no format_version.");
    }
    int version = 0;
    for (int v = kOldestLogFormatVersion; v <= kLogFormatVersion; ++v) {
        if (it->second == std::to_string(v)) {
            version = v;
        }
    }
    if (version == 0) {
        throw LogReadError("'" + path_ + "' has log format version " + it->second +
                           "; this build reads versions " +
                           std::to_string(kOldestLogFormatVersion) + " to " +
                           std::to_string(kLogFormatVersion) + ".");
    }
}

void LogReader::loadListings() {
    try {
        loadVehicles();
        loadChannels();
        range_.t0_s = std::numeric_limits<double>::infinity();
        range_.t1_s = -std::numeric_limits<double>::infinity();
        loadChannelRanges();
        loadEvents();
        Stmt t(db_, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'mocap_frames'");
        frames_table_ = t.step(db_);
    } catch (const DamageError&) {
        throw;  // read it again row by row
    } catch (const LogReadError& e) {
        throw LogReadError("'" + path_ + "' is not a complete nanoswarm log: " + e.what() + ".");
    }
    if (!std::isfinite(range_.t0_s)) {
        range_ = LogTimeRange{0.0, 0.0};
    }
}

void LogReader::loadVehicles() {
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

void LogReader::loadChannels() {
    Stmt s(db_, "SELECT id, vehicle_id, name, unit, kind FROM channels ORDER BY vehicle_id, id");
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

// First and last chunk of every channel: two index seeks each, no table scan. A chunk at an
// impossible time (beyond ±kMaxLogTime_s) does not count (a third seek counts it).
void LogReader::loadChannelRanges() {
    const std::string plausible = " AND t0_s BETWEEN -" + std::to_string(kMaxLogTime_s) + " AND " +
                                  std::to_string(kMaxLogTime_s) + " AND t1_s BETWEEN t0_s AND " +
                                  std::to_string(kMaxLogTime_s);
    Stmt first(
        db_, "SELECT t0_s FROM chunks WHERE channel_id = ?" + plausible + " ORDER BY t0_s LIMIT 1");
    Stmt last(db_, "SELECT max(t1_s) FROM (SELECT t1_s FROM chunks WHERE channel_id = ?" +
                       plausible + " ORDER BY t0_s DESC LIMIT 4)");
    Stmt outside(db_, "SELECT count(*) FROM chunks WHERE channel_id = ?1 AND (t0_s < -" +
                          std::to_string(kMaxLogTime_s) + " OR t0_s > " +
                          std::to_string(kMaxLogTime_s) + " OR t0_s IS NULL)");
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
        sqlite3_reset(outside.s);
        sqlite3_bind_int(outside.s, 1, c.id);
        if (outside.step(db_)) {
            recovery_.chunks_out_of_range += sqlite3_column_int64(outside.s, 0);
        }
        if (std::isfinite(c.t0_s)) {
            range_.t0_s = std::min(range_.t0_s, c.t0_s);
        }
        if (std::isfinite(c.t1_s)) {
            range_.t1_s = std::max(range_.t1_s, c.t1_s);
        }
    }
}

void LogReader::loadEvents() {
    Stmt s(db_, "SELECT t_s, vehicle_id, kind, text FROM events ORDER BY t_s, id");
    while (s.step(db_)) {
        LogEvent e;
        e.t_s = sqlite3_column_double(s.s, 0);
        if (sqlite3_column_type(s.s, 1) != SQLITE_NULL) {
            e.vehicle_id = sqlite3_column_int(s.s, 1);
        }
        e.kind = text(s.s, 2);
        e.text = text(s.s, 3);
        if (!plausibleLogTime(e.t_s)) {
            ++recovery_.events_out_of_range;
            continue;
        }
        range_.t0_s = std::min(range_.t0_s, e.t_s);
        range_.t1_s = std::max(range_.t1_s, e.t_s);
        events_.push_back(std::move(e));
    }
}

namespace {

enum class RowKind : uint8_t { Other, Meta, Vehicle, Channel, Event, Param, Chunk, MocapFrame };

// Which table of the flight-log schema (log_writer.cpp) a salvaged row has the shape of. An
// INTEGER PRIMARY KEY column is stored as NULL (the rowid is the id); a REAL column may hold an
// integer (SQLite stores integral reals so). sqlite_master rows start with text, not NULL.
RowKind kindOf(const SalvagedRow& r) {
    using T = SalvagedValue::Type;
    const auto& v = r.values;
    const auto is = [&](size_t i, T t) { return v[i].type == t; };
    switch (v.size()) {
        case 2:
            return is(0, T::Text) && is(1, T::Text) ? RowKind::Meta : RowKind::Other;
        case 4:
            return is(0, T::Null) && is(1, T::Text) && (is(2, T::Text) || is(2, T::Null)) &&
                           (is(3, T::Int) || is(3, T::Null))
                       ? RowKind::Vehicle
                       : RowKind::Other;
        case 5:
            if (!is(0, T::Null)) {
                return RowKind::Other;
            }
            if (is(1, T::Int) && is(2, T::Text) && is(3, T::Text) && is(4, T::Text)) {
                return RowKind::Channel;
            }
            if (v[1].numeric() && (is(2, T::Int) || is(2, T::Null)) && is(3, T::Text) &&
                is(4, T::Text)) {
                return RowKind::Event;
            }
            if (v[1].numeric() && is(2, T::Int) && is(3, T::Text) && v[4].numeric()) {
                return RowKind::Param;
            }
            return RowKind::Other;
        case 6:
            return is(0, T::Null) && v[1].numeric() && is(2, T::Int) && v[3].numeric() &&
                           (v[4].numeric() || is(4, T::Null)) && is(5, T::Blob)
                       ? RowKind::MocapFrame
                       : RowKind::Other;
        case 8:
            return is(0, T::Null) && is(1, T::Int) && v[2].numeric() && v[3].numeric() &&
                           is(4, T::Int) && v[5].numeric() && v[6].numeric() && is(7, T::Blob)
                       ? RowKind::Chunk
                       : RowKind::Other;
        default:
            return RowKind::Other;
    }
}

// Rowids are dense from 1 in the writer's tables (no deletes): the ones missing below the
// largest seen are rows lost in damaged pages.
int64_t missingBelowMax(const std::set<int64_t>& ids) {
    return ids.empty() ? 0 : *ids.rbegin() - static_cast<int64_t>(ids.size());
}

LogVehicle vehicleOf(const SalvagedRow& r) {
    LogVehicle x;
    x.id = static_cast<int>(r.rowid);
    x.name = r.values[1].bytes;
    x.uri = r.values[2].bytes;
    if (r.values[3].type == SalvagedValue::Type::Int) {
        x.mocap_id = static_cast<int>(r.values[3].i);
    }
    return x;
}

LogChannel channelOf(const SalvagedRow& r) {
    LogChannel c;
    c.id = static_cast<int>(r.rowid);
    c.vehicle_id = static_cast<int>(r.values[1].i);
    c.name = r.values[2].bytes;
    c.unit = r.values[3].bytes;
    c.kind = r.values[4].bytes;
    return c;
}

LogEvent eventOf(const SalvagedRow& r) {
    LogEvent e;
    e.t_s = r.values[1].number();
    if (r.values[2].type == SalvagedValue::Type::Int) {
        e.vehicle_id = static_cast<int>(r.values[2].i);
    }
    e.kind = r.values[3].bytes;
    e.text = r.values[4].bytes;
    return e;
}

LogParamChange paramOf(const SalvagedRow& r) {
    LogParamChange p;
    p.t_s = r.values[1].number();
    p.vehicle_id = static_cast<int>(r.values[2].i);
    p.name = r.values[3].bytes;
    p.value = r.values[4].number();
    return p;
}

}  // namespace

void LogReader::salvage(bool listings) const {
    chunk_index_.clear();
    chunk_at_.clear();
    recovery_.recovered = true;
    recovery_.chunks_read = recovery_.samples_read = recovery_.chunks_out_of_range = 0;
    if (!salvager_) {
        salvager_ = std::make_unique<PageSalvager>(path_);
    }
    std::set<int64_t> chunk_ids, event_ids, param_ids, vehicle_ids, channel_ids;
    std::vector<std::pair<int, ChunkRow>> rows;
    const auto chunk = [&](const SalvagedRow& r) {
        const auto& v = r.values;
        ChunkRow c;
        c.id = r.rowid;
        c.t0_s = v[2].number();
        c.t1_s = v[3].number();
        c.n = static_cast<int32_t>(std::clamp<int64_t>(v[4].i, 0, INT32_MAX));
        c.vmin = v[5].number();
        c.vmax = v[6].number();
        c.intact = v[4].i > 0 && v[4].i <= INT32_MAX && v[7].i == 8 * v[4].i &&
                   plausibleChunk(c.t0_s, c.t1_s);
        rows.emplace_back(static_cast<int>(v[1].i), c);
        chunk_at_[c.id] = {r.page, r.cell};
    };
    salvager_->forEachRow(
        [&](const SalvagedRow& r) {
            const RowKind kind = kindOf(r);
            if (kind == RowKind::Chunk && chunk_ids.insert(r.rowid).second) {
                chunk(r);
            }
            if (kind == RowKind::MocapFrame) {
                frame_at_.emplace(r.rowid, std::make_pair(r.page, r.cell));
            }
            if (!listings) {
                return;
            }
            if (kind == RowKind::Meta) {
                salvaged_meta_.emplace(r.values[0].bytes, r.values[1].bytes);
            } else if (kind == RowKind::Vehicle && vehicle_ids.insert(r.rowid).second) {
                salvaged_vehicles_.push_back(vehicleOf(r));
            } else if (kind == RowKind::Channel && channel_ids.insert(r.rowid).second) {
                salvaged_channels_.push_back(channelOf(r));
            } else if (kind == RowKind::Event && event_ids.insert(r.rowid).second) {
                if (LogEvent e = eventOf(r); plausibleLogTime(e.t_s)) {
                    salvaged_events_.push_back(std::move(e));
                } else {
                    ++recovery_.events_out_of_range;
                }
            } else if (kind == RowKind::Param && param_ids.insert(r.rowid).second) {
                if (LogParamChange p = paramOf(r); plausibleLogTime(p.t_s)) {
                    salvaged_params_.push_back(std::move(p));
                }
            }
        },
        0);
    if (listings) {
        recovery_.events_lost = missingBelowMax(event_ids);
        recovery_.params_lost = missingBelowMax(param_ids);
    } else {
        for (const auto& c : channels_) {
            channel_ids.insert(c.id);
        }
    }
    recovery_.chunks_lost = missingBelowMax(chunk_ids);
    indexSalvagedChunks(rows, channel_ids);
}

void LogReader::indexSalvagedChunks(std::vector<std::pair<int, ChunkRow>>& rows,
                                    const std::set<int64_t>& channel_ids) const {
    for (auto& [channel, c] : rows) {
        if (channel_ids.count(channel) == 0) {
            damaged_.insert(c.id);  // a row of no known channel
            continue;
        }
        if (!plausibleLogTime(c.t0_s)) {
            ++recovery_.chunks_out_of_range;
            continue;
        }
        ++recovery_.chunks_read;
        if (c.intact) {
            recovery_.samples_read += c.n;
        } else {
            damaged_.insert(c.id);
        }
        chunk_index_[channel].rows.push_back(c);
    }
    for (auto& [channel, ix] : chunk_index_) {
        std::stable_sort(ix.rows.begin(), ix.rows.end(), [](const ChunkRow& a, const ChunkRow& b) {
            return a.t0_s < b.t0_s || (a.t0_s == b.t0_s && a.id < b.id);
        });
    }
}

void LogReader::adoptSalvagedListings() {
    if (meta_.count("format_version") == 0) {
        meta_ = std::move(salvaged_meta_);
        checkMeta();
    }
    vehicles_ = std::move(salvaged_vehicles_);
    std::sort(vehicles_.begin(), vehicles_.end(),
              [](const auto& a, const auto& b) { return a.id < b.id; });
    channels_ = std::move(salvaged_channels_);
    std::sort(channels_.begin(), channels_.end(), [](const auto& a, const auto& b) {
        return a.vehicle_id < b.vehicle_id || (a.vehicle_id == b.vehicle_id && a.id < b.id);
    });
    for (size_t i = 0; i < channels_.size(); ++i) {
        channel_index_[channels_[i].id] = i;
    }
    range_.t0_s = std::numeric_limits<double>::infinity();
    range_.t1_s = -std::numeric_limits<double>::infinity();
    for (const auto& [channel, ix] : chunk_index_) {
        LogChannel& c = channels_[channel_index_.at(channel)];
        for (const ChunkRow& r : ix.rows) {
            if (r.intact) {
                c.t0_s = std::isfinite(c.t0_s) ? std::min(c.t0_s, r.t0_s) : r.t0_s;
                c.t1_s = std::isfinite(c.t1_s) ? std::max(c.t1_s, r.t1_s) : r.t1_s;
            }
        }
        if (std::isfinite(c.t0_s)) {
            range_.t0_s = std::min(range_.t0_s, c.t0_s);
            range_.t1_s = std::max(range_.t1_s, c.t1_s);
        }
    }
    events_ = std::move(salvaged_events_);
    std::stable_sort(events_.begin(), events_.end(),
                     [](const LogEvent& a, const LogEvent& b) { return a.t_s < b.t_s; });
    for (const auto& e : events_) {
        range_.t0_s = std::min(range_.t0_s, e.t_s);
        range_.t1_s = std::max(range_.t1_s, e.t_s);
    }
    std::stable_sort(salvaged_params_.begin(), salvaged_params_.end(),
                     [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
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
    if (recovery_.recovered) {
        return salvaged_params_;  // read from the pages at open
    }
    try {
        Stmt s(db_, "SELECT t_s, vehicle_id, name, value FROM params ORDER BY t_s, id");
        while (s.step(db_)) {
            LogParamChange p;
            p.t_s = sqlite3_column_double(s.s, 0);
            p.vehicle_id = sqlite3_column_int(s.s, 1);
            p.name = text(s.s, 2);
            p.value = sqlite3_column_double(s.s, 3);
            if (plausibleLogTime(p.t_s)) {
                out.push_back(std::move(p));
            }
        }
    } catch (const LogReadError&) {
        // A damaged params table: what was read so far is still shown.
    }
    return out;
}

template <class Row>
bool LogReader::forEachChunk(int channel_id, double t0_s, double t1_s, bool with_data,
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
        return false;  // a corrupt page mid-way
    }
    return true;
}

const LogReader::ChunkIndex& LogReader::chunkIndex(int channel_id) const {
    ChunkIndex& ix = chunk_index_[channel_id];
    if (recovery_.recovered) {
        return ix;  // every readable row was read at open; the file does not grow
    }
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
            r.intact = n > 0 && n <= INT32_MAX && sqlite3_column_int64(s.s, 6) == 8 * n &&
                       plausibleChunk(r.t0_s, r.t1_s);
            if (ix.rows.empty() || r.t0_s != ix.rows.back().t0_s) {
                ix.ids_at_last_t0.clear();
            }
            ix.ids_at_last_t0.push_back(r.id);
            ix.rows.push_back(r);
        }
    } catch (const DamageError&) {
        // A damaged page: the index walk cannot step over it, so read every chunk row of the
        // file from its pages (once).
        salvage(false);
        return chunk_index_[channel_id];
    } catch (const LogReadError&) {
        // Not a damaged page (a busy file): keep what was read; the tail is asked for again.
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
    const bool whole =
        !recovery_.recovered && forEachChunk(channel_id, t0_s, t1_s, true, [&](sqlite3_stmt* row) {
            const double c0 = sqlite3_column_double(row, 1);
            const double c1 = sqlite3_column_double(row, 2);
            if (c1 < t0_s || c0 > t1_s) {
                return;
            }
            const auto* blob = static_cast<const unsigned char*>(sqlite3_column_blob(row, 7));
            if (!plausibleChunk(c0, c1) ||
                !decodeChunk(blob, sqlite3_column_bytes(row, 7), sqlite3_column_int64(row, 3), c0,
                             c1, t0_s, t1_s, out)) {
                damaged_.insert(sqlite3_column_int64(row, 0));
            }
        });
    if (!whole) {
        // A damaged page in the range (or a recovered file): chunk by chunk, skipping the bad.
        out.clear();
        samplesByRow(channel_id, t0_s, t1_s, out);
    }
    const auto earlier = [](const LogSample& a, const LogSample& b) { return a.t_s < b.t_s; };
    if (!std::is_sorted(out.begin(), out.end(), earlier)) {
        std::stable_sort(out.begin(), out.end(), earlier);  // overlapping chunks
    }
    return out;
}

void LogReader::samplesByRow(int channel_id, double t0_s, double t1_s,
                             std::vector<LogSample>& out) const {
    const ChunkIndex& ix = chunkIndex(channel_id);
    const auto [from, to] = rowsInRange(ix, t0_s, t1_s);
    if (from == to) {
        return;
    }
    std::unique_ptr<Stmt> blob;  // prepared when a row is not a salvaged one
    try {
        for (size_t k = from; k < to; ++k) {
            const ChunkRow& c = ix.rows[k];
            if (c.t1_s < t0_s || c.t0_s > t1_s) {
                continue;
            }
            bool ok = false;
            if (!c.intact) {
                // counted below
            } else if (const auto at = chunk_at_.find(c.id); at != chunk_at_.end()) {
                // A recovered file: the blob from the page the row was found on.
                const auto row = salvager_->row(at->second.first, at->second.second);
                if (row && row->rowid == c.id && kindOf(*row) == RowKind::Chunk) {
                    const std::string& data = row->values[7].bytes;
                    ok = decodeChunk(reinterpret_cast<const unsigned char*>(data.data()),
                                     static_cast<int>(data.size()), c.n, c.t0_s, c.t1_s, t0_s, t1_s,
                                     out);
                }
            } else {
                if (!blob) {
                    blob = std::make_unique<Stmt>(db_, "SELECT data FROM chunks WHERE id = ?");
                }
                sqlite3_reset(blob->s);
                sqlite3_bind_int64(blob->s, 1, c.id);
                if (sqlite3_step(blob->s) == SQLITE_ROW) {
                    const auto* data =
                        static_cast<const unsigned char*>(sqlite3_column_blob(blob->s, 0));
                    ok = decodeChunk(data, sqlite3_column_bytes(blob->s, 0), c.n, c.t0_s, c.t1_s,
                                     t0_s, t1_s, out);
                }
                sqlite3_reset(blob->s);
            }
            if (!ok) {
                damaged_.insert(c.id);
            }
        }
    } catch (const LogReadError&) {
        // Not even the statement prepares: nothing more to read.
    }
}

std::optional<double> LogReader::nextDataTime(int channel_id, double t_s) const {
    std::lock_guard lock(mutex_);
    const auto& rows = chunkIndex(channel_id).rows;
    auto it = std::upper_bound(rows.begin(), rows.end(), t_s,
                               [](double t, const ChunkRow& r) { return t < r.t0_s; });
    // A chunk that starts before t_s may still span it (the same look-back as rowsInRange).
    for (auto b = it; b != rows.begin();) {
        --b;
        if (b->t0_s < t_s - kChunkLookBack_s) {
            break;
        }
        if (b->intact && b->t1_s >= t_s) {
            return t_s;
        }
    }
    for (; it != rows.end(); ++it) {
        if (it->intact) {
            return it->t0_s;
        }
    }
    return std::nullopt;
}

// --- raw mocap frames ----------------------------------------------------------------------------

namespace {

RecordedMocapFrame frameHead(double t_s, int64_t number, double source_t_s,
                             std::optional<double> latency_s) {
    RecordedMocapFrame f;
    f.t_s = t_s;
    f.frame_number = static_cast<uint64_t>(number);
    f.source_t_s = source_t_s;
    f.latency_s = latency_s;
    return f;
}

}  // namespace

int64_t LogReader::mocapFrameCount() const {
    std::lock_guard lock(mutex_);
    if (recovery_.recovered || !frames_table_) {
        return static_cast<int64_t>(frame_at_.size());
    }
    try {
        Stmt s(db_, "SELECT count(*) FROM mocap_frames");
        return s.step(db_) ? sqlite3_column_int64(s.s, 0) : 0;
    } catch (const LogReadError&) {
        return 0;  // a damaged page: mocapFrames() reads the rows from the pages then
    }
}

std::vector<RecordedMocapFrame> LogReader::mocapFrames(int64_t after_row, std::size_t max) const {
    std::lock_guard lock(mutex_);
    std::vector<RecordedMocapFrame> out;
    if (!recovery_.recovered && frames_table_) {
        try {
            framesFromSql(after_row, max, out);
            return out;
        } catch (const DamageError&) {
            salvage(false);  // every row from its page, frames included
            out.clear();
        } catch (const LogReadError&) {
            return out;  // not damage (a busy file): what was read; asked again later
        }
    }
    framesFromPages(after_row, max, out);
    return out;
}

void LogReader::framesFromSql(int64_t after_row, std::size_t max,
                              std::vector<RecordedMocapFrame>& out) const {
    Stmt s(db_,
           "SELECT id, t_s, frame_number, source_t_s, latency_s, bodies FROM mocap_frames "
           "WHERE id > ?1 ORDER BY id LIMIT ?2");
    sqlite3_bind_int64(s.s, 1, after_row);
    sqlite3_bind_int64(s.s, 2, static_cast<sqlite3_int64>(std::min<std::size_t>(max, INT32_MAX)));
    while (s.step(db_)) {
        std::optional<double> latency;
        if (sqlite3_column_type(s.s, 4) != SQLITE_NULL) {
            latency = sqlite3_column_double(s.s, 4);
        }
        RecordedMocapFrame f =
            frameHead(sqlite3_column_double(s.s, 1), sqlite3_column_int64(s.s, 2),
                      sqlite3_column_double(s.s, 3), latency);
        f.row = sqlite3_column_int64(s.s, 0);
        const auto* blob = static_cast<const unsigned char*>(sqlite3_column_blob(s.s, 5));
        const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(s.s, 5));
        auto bodies = decodeRecordedBodies({blob, blob == nullptr ? 0 : bytes});
        if (!bodies) {
            ++damaged_frames_;
            continue;
        }
        f.bodies = std::move(*bodies);
        if (!plausibleRecordedFrame(f)) {
            ++damaged_frames_;
            continue;
        }
        out.push_back(std::move(f));
    }
}

void LogReader::framesFromPages(int64_t after_row, std::size_t max,
                                std::vector<RecordedMocapFrame>& out) const {
    if (!salvager_) {
        return;
    }
    for (auto it = frame_at_.upper_bound(after_row); it != frame_at_.end() && out.size() < max;
         ++it) {
        const auto row = salvager_->row(it->second.first, it->second.second);
        if (!row || row->values.size() != 6 || row->values[5].type != SalvagedValue::Type::Blob) {
            ++damaged_frames_;
            continue;
        }
        const auto& v = row->values;
        std::optional<double> latency;
        if (v[4].numeric()) {
            latency = v[4].number();
        }
        RecordedMocapFrame f = frameHead(v[1].number(), v[2].i, v[3].number(), latency);
        f.row = it->first;
        const auto* bytes = reinterpret_cast<const unsigned char*>(v[5].bytes.data());
        auto bodies = decodeRecordedBodies({bytes, v[5].bytes.size()});
        if (!bodies || (f.bodies = std::move(*bodies), !plausibleRecordedFrame(f))) {
            ++damaged_frames_;
            continue;
        }
        out.push_back(std::move(f));
    }
}

int64_t LogReader::damagedFramesSeen() const {
    std::lock_guard lock(mutex_);
    return damaged_frames_;
}

int64_t LogReader::damagedChunksSeen() const {
    std::lock_guard lock(mutex_);
    return static_cast<int64_t>(damaged_.size());
}

int64_t LogReader::scanDamagedChunks() const {
    std::lock_guard lock(mutex_);
    int64_t count = 0;
    if (recovery_.recovered) {
        for (const auto& [channel, ix] : chunk_index_) {
            for (const ChunkRow& r : ix.rows) {
                if (!r.intact) {
                    damaged_.insert(r.id);
                }
            }
        }
        return static_cast<int64_t>(damaged_.size());
    }
    try {
        // length() of a blob comes from the record header: no blob is read.
        Stmt s(db_,
               "SELECT id FROM chunks WHERE n <= 0 OR length(data) != 8 * n OR "
               "NOT (t0_s BETWEEN -1e7 AND 1e7) OR NOT (t1_s BETWEEN t0_s AND 1e7)");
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

LogRecovery LogReader::recovery() const {
    std::lock_guard lock(mutex_);
    return recovery_;
}

std::string LogReader::recoveryReport() const {
    const LogRecovery r = recovery();
    std::vector<std::string> parts;
    const auto mb = [](int64_t bytes) {
        char buf[32];
        if (bytes < 1'000'000) {
            std::snprintf(buf, sizeof buf, "%.0f kB", static_cast<double>(bytes) / 1e3);
        } else {
            std::snprintf(buf, sizeof buf, "%.1f MB", static_cast<double>(bytes) / 1e6);
        }
        return std::string(buf);
    };
    if (r.recovered) {
        std::string head = "damaged file";
        if (r.truncated) {
            head += " (truncated to " + mb(r.file_bytes) + " of " + mb(r.expected_bytes) + ")";
        }
        parts.push_back(head + ": recovered " + std::to_string(r.chunks_read) + " chunks (" +
                        std::to_string(r.samples_read) + " samples)");
        if (r.chunks_lost + r.events_lost + r.params_lost > 0) {
            parts.push_back("at least " + std::to_string(r.chunks_lost) + " chunk, " +
                            std::to_string(r.events_lost) + " event and " +
                            std::to_string(r.params_lost) +
                            " parameter rows lost in damaged pages");
        }
        if (r.truncated) {
            parts.push_back("the end of the recording is missing");
        }
    }
    if (r.chunks_out_of_range + r.events_out_of_range > 0) {
        parts.push_back(std::to_string(r.chunks_out_of_range) + " chunks and " +
                        std::to_string(r.events_out_of_range) +
                        " events at impossible times (beyond +-1e7 s) skipped");
    }
    if (const std::string d = damageReport(); !d.empty()) {
        parts.push_back(d);
    }
    std::string out;
    for (const auto& p : parts) {
        out += (out.empty() ? "" : "; ") + p;
    }
    return out;
}

}  // namespace ns::rec
