#pragma once
// Writes .nslog files straight through the sqlite3 C API, following docs/log-format.md and
// nothing else: the reader is tested against the documented format, not only against what
// LogWriter happens to produce, and a test can damage a file on purpose.
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace ns::rec::test {

struct FixtureSample {
    double t_s;
    float value;
};

class FixtureLog {
public:
    // wal: journal_mode=WAL with automatic checkpoints off, so data stays in the -wal file.
    explicit FixtureLog(const std::string& path, bool wal = true, const char* version = "1") {
        std::remove(path.c_str());
        std::remove((path + "-wal").c_str());
        std::remove((path + "-shm").c_str());
        if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
            throw std::runtime_error("fixture: cannot create " + path);
        }
        if (wal) {
            exec("PRAGMA journal_mode=WAL; PRAGMA wal_autocheckpoint=0;");
        }
        exec(R"(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE vehicles (id INTEGER PRIMARY KEY, name TEXT NOT NULL, uri TEXT, mocap_id INTEGER);
CREATE TABLE channels (id INTEGER PRIMARY KEY, vehicle_id INTEGER NOT NULL, name TEXT NOT NULL,
  unit TEXT NOT NULL DEFAULT '', kind TEXT NOT NULL, UNIQUE (vehicle_id, name));
CREATE TABLE chunks (id INTEGER PRIMARY KEY, channel_id INTEGER NOT NULL, t0_s REAL NOT NULL,
  t1_s REAL NOT NULL, n INTEGER NOT NULL, vmin REAL NOT NULL, vmax REAL NOT NULL,
  data BLOB NOT NULL);
CREATE INDEX chunks_by_channel_time ON chunks (channel_id, t0_s);
CREATE TABLE events (id INTEGER PRIMARY KEY, t_s REAL NOT NULL, vehicle_id INTEGER,
  kind TEXT NOT NULL, text TEXT NOT NULL DEFAULT '');
CREATE INDEX events_by_time ON events (t_s);
CREATE TABLE params (id INTEGER PRIMARY KEY, t_s REAL NOT NULL, vehicle_id INTEGER NOT NULL,
  name TEXT NOT NULL, value REAL NOT NULL);
)");
        if (version != nullptr) {
            exec(std::string("INSERT INTO meta VALUES ('format_version', '") + version + "')");
        }
        exec("INSERT INTO meta VALUES ('source', 'sim')");
    }
    ~FixtureLog() { close(); }

    void close() {
        if (db_ != nullptr) {
            sqlite3_close(db_);
            db_ = nullptr;
        }
    }
    sqlite3* db() { return db_; }

    void exec(const std::string& sql) {
        char* err = nullptr;
        if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
            const std::string why = err ? err : "?";
            sqlite3_free(err);
            throw std::runtime_error("fixture: " + why + " in " + sql);
        }
    }

    void vehicle(int id, const std::string& name) {
        exec("INSERT INTO vehicles VALUES (" + std::to_string(id) + ", '" + name +
             "', 'radio://0/80/2M/E7E7E7E70" + std::to_string(id) + "', " + std::to_string(id) +
             ")");
    }
    int channel(int vehicle, const std::string& name, const std::string& unit,
                const std::string& kind) {
        exec("INSERT INTO channels (vehicle_id, name, unit, kind) VALUES (" +
             std::to_string(vehicle) + ", '" + name + "', '" + unit + "', '" + kind + "')");
        return static_cast<int>(sqlite3_last_insert_rowid(db_));
    }
    // Cuts samples into chunks of ≤ 512 samples and ≤ 0.5 s, one transaction.
    void samples(int channel, const std::vector<FixtureSample>& s) {
        exec("BEGIN");
        size_t i = 0;
        while (i < s.size()) {
            size_t j = i;
            while (j < s.size() && j - i < 512 && s[j].t_s - s[i].t_s <= 0.5) {
                ++j;
            }
            chunk(channel, s.data() + i, j - i);
            i = j;
        }
        exec("COMMIT");
    }
    void event(double t_s, int vehicle, const std::string& kind, const std::string& text = {}) {
        exec("INSERT INTO events (t_s, vehicle_id, kind, text) VALUES (" + num(t_s) + ", " +
             (vehicle < 0 ? std::string("NULL") : std::to_string(vehicle)) + ", '" + kind + "', '" +
             text + "')");
    }
    void param(double t_s, int vehicle, const std::string& name, double value) {
        exec("INSERT INTO params (t_s, vehicle_id, name, value) VALUES (" + num(t_s) + ", " +
             std::to_string(vehicle) + ", '" + name + "', " + num(value) + ")");
    }
    // Cuts the blob of a chunk to `bytes` (a torn write).
    void truncateChunk(int64_t chunk_id, int bytes) {
        exec("UPDATE chunks SET data = substr(data, 1, " + std::to_string(bytes) +
             ") WHERE id = " + std::to_string(chunk_id));
    }
    int64_t chunkIdAt(int channel, int index) {
        sqlite3_stmt* s = nullptr;
        sqlite3_prepare_v2(db_, "SELECT id FROM chunks WHERE channel_id = ? ORDER BY t0_s", -1, &s,
                           nullptr);
        sqlite3_bind_int(s, 1, channel);
        int64_t id = -1;
        for (int k = 0; sqlite3_step(s) == SQLITE_ROW; ++k) {
            if (k == index) {
                id = sqlite3_column_int64(s, 0);
                break;
            }
        }
        sqlite3_finalize(s);
        return id;
    }

private:
    static std::string num(double v) {
        char b[64];
        std::snprintf(b, sizeof b, "%.17g", v);
        return b;
    }
    static void putFloat(std::vector<unsigned char>& out, float f) {
        uint32_t bits = 0;
        std::memcpy(&bits, &f, 4);
        for (int k = 0; k < 4; ++k) {
            out.push_back(static_cast<unsigned char>(bits >> (8 * k)));
        }
    }
    void chunk(int channel, const FixtureSample* s, size_t n) {
        std::vector<unsigned char> blob;
        float vmin = s[0].value;
        float vmax = s[0].value;
        for (size_t k = 0; k < n; ++k) {
            putFloat(blob, static_cast<float>(s[k].t_s - s[0].t_s));
            putFloat(blob, s[k].value);
            vmin = std::min(vmin, s[k].value);
            vmax = std::max(vmax, s[k].value);
        }
        sqlite3_stmt* st = nullptr;
        sqlite3_prepare_v2(db_,
                           "INSERT INTO chunks (channel_id, t0_s, t1_s, n, vmin, vmax, data) "
                           "VALUES (?, ?, ?, ?, ?, ?, ?)",
                           -1, &st, nullptr);
        sqlite3_bind_int(st, 1, channel);
        sqlite3_bind_double(st, 2, s[0].t_s);
        sqlite3_bind_double(st, 3, s[n - 1].t_s);
        sqlite3_bind_int64(st, 4, static_cast<int64_t>(n));
        sqlite3_bind_double(st, 5, vmin);
        sqlite3_bind_double(st, 6, vmax);
        sqlite3_bind_blob(st, 7, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
        if (sqlite3_step(st) != SQLITE_DONE) {
            sqlite3_finalize(st);
            throw std::runtime_error("fixture: chunk insert failed");
        }
        sqlite3_finalize(st);
    }

    sqlite3* db_ = nullptr;
};

// A deterministic, wiggly signal: a few sines and a step, so min/max are not at the ends.
inline std::vector<FixtureSample> wiggle(double t0_s, double t1_s, double rate_hz, double phase) {
    std::vector<FixtureSample> out;
    const int n = static_cast<int>((t1_s - t0_s) * rate_hz);
    for (int i = 0; i < n; ++i) {
        const double t = t0_s + i / rate_hz;
        const double v = std::sin(1.3 * t + phase) + 0.3 * std::sin(17.0 * t) +
                         (t > 0.5 * (t0_s + t1_s) ? 0.5 : 0.0);
        out.push_back({t, static_cast<float>(v)});
    }
    return out;
}

}  // namespace ns::rec::test
