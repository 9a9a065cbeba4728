#pragma once
// Test helper: reads a flight log with plain SQL (independent of the viewer's reader), so a
// writer test checks the file format of docs/log-format.md itself.
#include <sqlite3.h>

#include <unistd.h>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rectest {

struct Chunk {
    int channel = 0;
    double t0_s = 0.0, t1_s = 0.0;
    int64_t n = 0;
    double vmin = 0.0, vmax = 0.0;
    std::vector<std::pair<double, double>> samples;  // absolute t_s, value
    bool blob_ok = false;
};

class LogDb {
public:
    explicit LogDb(const std::string& path) {
        if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
            const std::string why = db_ ? sqlite3_errmsg(db_) : "no memory";
            sqlite3_close(db_);
            throw std::runtime_error(why);
        }
    }
    ~LogDb() { sqlite3_close(db_); }
    LogDb(const LogDb&) = delete;
    LogDb& operator=(const LogDb&) = delete;

    // Rows of a query, every column as text (NULL as "NULL").
    std::vector<std::vector<std::string>> rows(const std::string& sql) const {
        sqlite3_stmt* s = nullptr;
        if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
            throw std::runtime_error(std::string(sqlite3_errmsg(db_)) + " in " + sql);
        }
        std::vector<std::vector<std::string>> out;
        int rc;
        while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
            std::vector<std::string> row;
            for (int i = 0; i < sqlite3_column_count(s); ++i) {
                const auto* t = sqlite3_column_text(s, i);
                row.push_back(t ? reinterpret_cast<const char*>(t) : "NULL");
            }
            out.push_back(std::move(row));
        }
        sqlite3_finalize(s);
        if (rc != SQLITE_DONE) {
            throw std::runtime_error(sqlite3_errmsg(db_));
        }
        return out;
    }
    std::string scalar(const std::string& sql) const {
        auto r = rows(sql);
        return r.empty() || r[0].empty() ? std::string() : r[0][0];
    }

    std::vector<Chunk> chunks(const std::string& where = "1") const {
        sqlite3_stmt* s = nullptr;
        const std::string sql =
            "SELECT channel_id, t0_s, t1_s, n, vmin, vmax, data FROM chunks WHERE " + where +
            " ORDER BY channel_id, t0_s";
        if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
            throw std::runtime_error(sqlite3_errmsg(db_));
        }
        std::vector<Chunk> out;
        while (sqlite3_step(s) == SQLITE_ROW) {
            Chunk c;
            c.channel = sqlite3_column_int(s, 0);
            c.t0_s = sqlite3_column_double(s, 1);
            c.t1_s = sqlite3_column_double(s, 2);
            c.n = sqlite3_column_int64(s, 3);
            c.vmin = sqlite3_column_double(s, 4);
            c.vmax = sqlite3_column_double(s, 5);
            const auto* b = static_cast<const unsigned char*>(sqlite3_column_blob(s, 6));
            const int bytes = sqlite3_column_bytes(s, 6);
            c.blob_ok = bytes == 8 * c.n;
            for (int i = 0; c.blob_ok && i < c.n; ++i) {
                auto f = [&](int at) {
                    const uint32_t u = uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 |
                                       uint32_t(b[at + 2]) << 16 | uint32_t(b[at + 3]) << 24;
                    return static_cast<double>(std::bit_cast<float>(u));
                };
                c.samples.emplace_back(c.t0_s + f(8 * i), f(8 * i + 4));
            }
            out.push_back(std::move(c));
        }
        sqlite3_finalize(s);
        return out;
    }

private:
    sqlite3* db_ = nullptr;
};

// A fresh temporary directory, removed at scope exit.
class TempDir {
public:
    TempDir() {
        std::string tmpl = (std::filesystem::temp_directory_path() / "nsrec-XXXXXX").string();
        if (!mkdtemp(tmpl.data())) {
            throw std::runtime_error("mkdtemp failed");
        }
        path_ = tmpl;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace rectest
