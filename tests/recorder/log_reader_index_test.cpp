// The reader's in-memory chunk rows (overview() and sampleCount() without SQL after a channel's
// first query) against the rows read straight from the file: the same buckets for many ranges,
// a live file's new chunks seen by the same reader, damaged chunks counted only when a query
// covers them.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "app/recorder/log_reader.hpp"
#include "tests/recorder/log_reader_fixture.hpp"

namespace {

using ns::rec::LogReader;
using ns::rec::Overview;
using ns::rec::test::FixtureLog;
using ns::rec::test::wiggle;

struct Row {
    double t0_s, t1_s;
    int64_t n;
    double vmin, vmax;
    bool intact;
};

// Every chunk row of a channel, read with a fresh connection.
std::vector<Row> rowsOf(const std::string& path, int channel) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db,
                       "SELECT t0_s, t1_s, n, vmin, vmax, length(data) FROM chunks "
                       "WHERE channel_id = ? ORDER BY t0_s",
                       -1, &s, nullptr);
    sqlite3_bind_int(s, 1, channel);
    std::vector<Row> out;
    while (sqlite3_step(s) == SQLITE_ROW) {
        Row r{sqlite3_column_double(s, 0), sqlite3_column_double(s, 1), sqlite3_column_int64(s, 2),
              sqlite3_column_double(s, 3), sqlite3_column_double(s, 4), false};
        r.intact = r.n > 0 && sqlite3_column_int64(s, 5) == 8 * r.n;
        out.push_back(r);
    }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return out;
}

// The documented overview rule computed over all rows: a chunk counts in every bucket it
// overlaps.
Overview expectedOverview(const std::vector<Row>& rows, double t0, double t1, int buckets) {
    Overview o;
    o.buckets.resize(static_cast<size_t>(buckets));
    const double w = (t1 - t0) / buckets;
    for (const auto& c : rows) {
        if (c.t1_s < t0 || c.t0_s > t1 || !c.intact) {
            continue;
        }
        const int a = std::clamp(static_cast<int>(std::floor((c.t0_s - t0) / w)), 0, buckets - 1);
        const int b = std::clamp(static_cast<int>(std::floor((c.t1_s - t0) / w)), 0, buckets - 1);
        for (int i = a; i <= b; ++i) {
            auto& bk = o.buckets[i];
            bk.vmin = bk.n == 0 ? c.vmin : std::min(bk.vmin, c.vmin);
            bk.vmax = bk.n == 0 ? c.vmax : std::max(bk.vmax, c.vmax);
            bk.n += c.n;
        }
        o.samples += c.n;
        ++o.chunks;
    }
    return o;
}

void expectSame(const Overview& got, const Overview& want, const std::string& what) {
    ASSERT_EQ(got.buckets.size(), want.buckets.size()) << what;
    EXPECT_EQ(got.samples, want.samples) << what;
    EXPECT_EQ(got.chunks, want.chunks) << what;
    for (size_t i = 0; i < got.buckets.size(); ++i) {
        ASSERT_EQ(got.buckets[i].n, want.buckets[i].n) << what << " bucket " << i;
        if (want.buckets[i].n > 0) {
            EXPECT_EQ(got.buckets[i].vmin, want.buckets[i].vmin) << what << " bucket " << i;
            EXPECT_EQ(got.buckets[i].vmax, want.buckets[i].vmax) << what << " bucket " << i;
        }
    }
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("ns_log_index_" + std::to_string(::getpid()) + "_" + name + ".nslog"))
        .string();
}

void removeLog(const std::string& path) {
    for (const char* s : {"", "-wal", "-shm"}) {
        std::error_code ec;
        std::filesystem::remove(path + s, ec);
    }
}

TEST(LogReaderIndex, HeldRowsAnswerLikeTheFileForManyRanges) {
    const auto path = tempPath("ranges");
    int x = 0;
    int slow = 0;
    {
        FixtureLog log(path, false);
        log.vehicle(0, "cf0");
        x = log.channel(0, "stateEstimate.x", "m", "telemetry");
        slow = log.channel(0, "pm.vbat", "V", "telemetry");
        log.samples(x, wiggle(0.0, 60.0, 100.0, 0.0));
        log.samples(slow, wiggle(3.0, 57.0, 3.0, 0.4));  // chunks of 2 samples, gaps between
    }
    LogReader r(path);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> at(-5.0, 65.0);
    std::uniform_real_distribution<double> len(1e-3, 40.0);
    for (int ch : {x, slow}) {
        const auto rows = rowsOf(path, ch);
        ASSERT_GT(rows.size(), 50u);
        for (int k = 0; k < 300; ++k) {
            const double t0 = at(rng);
            const double t1 = t0 + (k % 3 == 0 ? 0.01 * len(rng) : len(rng));
            const int buckets = 1 + static_cast<int>(rng() % 900);
            const std::string what = "channel " + std::to_string(ch) + " [" + std::to_string(t0) +
                                     ", " + std::to_string(t1) + "] x" + std::to_string(buckets);
            expectSame(r.overview(ch, t0, t1, buckets), expectedOverview(rows, t0, t1, buckets),
                       what);
            int64_t count = 0;
            for (const auto& c : rows) {
                count += c.t1_s >= t0 && c.t0_s <= t1 && c.intact ? c.n : 0;
            }
            EXPECT_EQ(r.sampleCount(ch, t0, t1), count) << what;
        }
    }
    removeLog(path);
}

TEST(LogReaderIndex, ALiveFileGrowsUnderTheSameReader) {
    const auto path = tempPath("live");
    FixtureLog log(path, true);
    log.vehicle(0, "cf0");
    const int x = log.channel(0, "stateEstimate.x", "m", "telemetry");
    log.samples(x, wiggle(0.0, 20.0, 100.0, 0.0));
    LogReader r(path);
    EXPECT_EQ(r.overview(x, 0.0, 30.0, 100).samples, 2000);
    EXPECT_EQ(r.sampleCount(x, 0.0, 30.0), 2000);
    // The writer goes on. The reader asks again from the last held start time, so the last held
    // chunk comes back with the new ones and must count once.
    log.samples(x, wiggle(20.0, 22.0, 100.0, 0.0));
    const auto rows = rowsOf(path, x);
    const auto grown = r.overview(x, 0.0, 30.0, 100);
    EXPECT_EQ(grown.samples, 2200);
    expectSame(grown, expectedOverview(rows, 0.0, 30.0, 100), "grown");
    expectSame(r.overview(x, 19.0, 23.0, 37), expectedOverview(rows, 19.0, 23.0, 37), "tail");
    EXPECT_EQ(r.sampleCount(x, 0.0, 30.0), 2200);
    LogReader fresh(path);
    expectSame(fresh.overview(x, 0.0, 30.0, 100), grown, "fresh reader");
    log.close();
    removeLog(path);
}

TEST(LogReaderIndex, ADamagedChunkCountsOnlyWhenAQueryCoversIt) {
    const auto path = tempPath("damaged");
    int x = 0;
    {
        FixtureLog log(path, false);
        log.vehicle(0, "cf0");
        x = log.channel(0, "stateEstimate.x", "m", "telemetry");
        log.samples(x, wiggle(0.0, 20.0, 100.0, 0.0));
        log.truncateChunk(log.chunkIdAt(x, 4), 13);  // 2.0–2.5 s
    }
    const auto rows = rowsOf(path, x);
    LogReader r(path);
    const auto late = r.overview(x, 10.0, 20.0, 50);  // holds every row of the channel now
    expectSame(late, expectedOverview(rows, 10.0, 20.0, 50), "late");
    EXPECT_EQ(r.damagedChunksSeen(), 0);
    const auto all = r.overview(x, 0.0, 20.0, 50);
    EXPECT_EQ(all.samples, 2000 - rows[4].n);
    EXPECT_EQ(r.damagedChunksSeen(), 1);
    EXPECT_EQ(r.sampleCount(x, 0.0, 20.0), 2000 - rows[4].n);
    removeLog(path);
}

}  // namespace
