// LogReader against files written to the documented format (docs/log-format.md) by a fixture
// that talks to SQLite directly: listings, overview envelope = exact extremes, exact samples,
// clear errors for files that are not logs, damaged chunks skipped and counted, and files with a
// live or orphaned (SIGKILL) WAL.
#include "app/recorder/log_reader.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/recorder/log_reader_fixture.hpp"

namespace {

using ns::rec::LogReader;
using ns::rec::LogReadError;
using ns::rec::test::FixtureLog;
using ns::rec::test::wiggle;

// Every file a test made, with the -wal/-shm SQLite leaves next to it even for a read-only
// reader, is removed when the program ends (after the readers are gone).
struct TempLogs {
    std::vector<std::string> paths;
    ~TempLogs() {
        for (const auto& p : paths) {
            for (const char* s : {"", "-wal", "-shm"}) {
                std::error_code ec;
                std::filesystem::remove(p + s, ec);
            }
        }
    }
};

std::string tempPath(const std::string& name) {
    static TempLogs logs;
    const std::string path =
        (std::filesystem::temp_directory_path() /
         ("ns_log_reader_" + std::to_string(::getpid()) + "_" + name + ".nslog"))
            .string();
    logs.paths.push_back(path);
    return path;
}

// Two vehicles, three channels, events and params; returns the samples of channel 1.
std::vector<ns::rec::test::FixtureSample> writeBasic(FixtureLog& log) {
    log.vehicle(0, "cf0");
    log.vehicle(1, "cf1");
    const int x = log.channel(0, "stateEstimate.x", "m", "telemetry");
    const int mx = log.channel(0, "mocap.x", "m", "mocap");
    const int y = log.channel(1, "stateEstimate.y", "m", "telemetry");
    auto sx = wiggle(0.0, 20.0, 100.0, 0.0);
    log.samples(x, sx);
    log.samples(mx, wiggle(0.01, 20.0, 250.0, 0.2));
    log.samples(y, wiggle(1.0, 19.0, 100.0, 1.0));
    log.event(2.0, 0, "takeoff");
    log.event(12.5, 1, "collision", "bump");
    log.event(15.0, -1, "estop");
    log.param(3.0, 0, "posCtl.kp", 2.5);
    return sx;
}

void removeLog(const std::string& path) {
    for (const char* s : {"", "-wal", "-shm"}) {
        std::filesystem::remove(path + s);
    }
}

std::string errorOf(const std::string& path) {
    try {
        LogReader r(path);
    } catch (const LogReadError& e) {
        return e.what();
    }
    return {};
}

TEST(LogReader, ListsVehiclesChannelsEventsParamsAndRange) {
    const auto path = tempPath("basic");
    {
        FixtureLog log(path);
        writeBasic(log);
    }
    LogReader r(path);
    EXPECT_EQ(r.metaValue("format_version"), "1");
    EXPECT_FALSE(r.closedCleanly());
    ASSERT_EQ(r.vehicles().size(), 2u);
    EXPECT_EQ(r.vehicles()[1].name, "cf1");
    EXPECT_EQ(r.vehicles()[1].mocap_id.value_or(-1), 1);
    ASSERT_EQ(r.channels().size(), 3u);
    const auto* mx = r.findChannel(0, "mocap.x");
    ASSERT_NE(mx, nullptr);
    EXPECT_EQ(mx->unit, "m");
    EXPECT_EQ(mx->kind, "mocap");
    EXPECT_NEAR(mx->t0_s, 0.01, 1e-9);
    const auto* y = r.findChannel(1, "stateEstimate.y");
    ASSERT_NE(y, nullptr);
    EXPECT_NEAR(y->t0_s, 1.0, 1e-9);
    EXPECT_NEAR(y->t1_s, 1.0 + (18.0 * 100 - 1) / 100.0, 1e-6);
    ASSERT_EQ(r.events().size(), 3u);
    EXPECT_EQ(r.events()[1].kind, "collision");
    EXPECT_EQ(r.events()[1].text, "bump");
    EXPECT_FALSE(r.events()[2].vehicle_id.has_value());
    const auto params = r.params();
    ASSERT_EQ(params.size(), 1u);
    EXPECT_EQ(params[0].name, "posCtl.kp");
    EXPECT_DOUBLE_EQ(params[0].value, 2.5);
    EXPECT_NEAR(r.timeRange().t0_s, 0.0, 1e-9);
    EXPECT_NEAR(r.timeRange().t1_s, 0.01 + 4996 / 250.0, 1e-9);  // the last mocap sample
    EXPECT_TRUE(r.damageReport().empty());
    removeLog(path);
}

TEST(LogReader, SamplesRoundTripExactly) {
    const auto path = tempPath("samples");
    std::vector<ns::rec::test::FixtureSample> written;
    {
        FixtureLog log(path);
        written = writeBasic(log);
    }
    LogReader r(path);
    const int x = r.findChannel(0, "stateEstimate.x")->id;
    const auto all = r.samples(x, -1.0, 100.0);
    ASSERT_EQ(all.size(), written.size());
    for (size_t i = 0; i < all.size(); ++i) {
        EXPECT_NEAR(all[i].t_s, written[i].t_s, 1e-6);  // float32 offset within a 0.5 s chunk
        EXPECT_EQ(static_cast<float>(all[i].value), written[i].value);
    }
    // A sub-range is cut at its ends exactly, across chunk boundaries.
    const auto part = r.samples(x, 3.255, 7.5);
    ASSERT_FALSE(part.empty());
    EXPECT_GE(part.front().t_s, 3.255);
    EXPECT_LE(part.back().t_s, 7.5 + 1e-7);
    const auto expected = std::count_if(written.begin(), written.end(), [](const auto& s) {
        return s.t_s >= 3.255 && s.t_s <= 7.5;
    });
    EXPECT_EQ(static_cast<long>(part.size()), expected);
    EXPECT_EQ(r.sampleCount(x, -1.0, 100.0), static_cast<int64_t>(written.size()));
    removeLog(path);
}

TEST(LogReader, OverviewEnvelopeEqualsExactExtremes) {
    const auto path = tempPath("overview");
    {
        FixtureLog log(path);
        writeBasic(log);
    }
    LogReader r(path);
    for (const auto& c : r.channels()) {
        const auto exact = r.samples(c.id, c.t0_s, c.t1_s);
        ASSERT_FALSE(exact.empty());
        const auto [lo, hi] =
            std::minmax_element(exact.begin(), exact.end(),
                                [](const auto& a, const auto& b) { return a.value < b.value; });
        for (int buckets : {1, 7, 300}) {
            const auto ov = r.overview(c.id, c.t0_s, c.t1_s, buckets);
            ASSERT_EQ(static_cast<int>(ov.buckets.size()), buckets);
            double omin = 1e300;
            double omax = -1e300;
            for (const auto& b : ov.buckets) {
                if (b.n > 0) {
                    omin = std::min(omin, b.vmin);
                    omax = std::max(omax, b.vmax);
                }
            }
            EXPECT_EQ(omin, lo->value) << c.name << " buckets " << buckets;
            EXPECT_EQ(omax, hi->value) << c.name << " buckets " << buckets;
            EXPECT_EQ(ov.samples, static_cast<int64_t>(exact.size()));
            // Every sample lies inside the envelope of a bucket that covers its time.
            for (const auto& s : exact) {
                const bool held =
                    std::any_of(ov.buckets.begin(), ov.buckets.end(), [&](const auto& bk) {
                        return s.t_s >= bk.t0_s && s.t_s <= bk.t1_s && bk.n > 0 &&
                               bk.vmin <= s.value && s.value <= bk.vmax;
                    });
                ASSERT_TRUE(held) << c.name << " t " << s.t_s;
            }
        }
    }
    removeLog(path);
}

TEST(LogReader, RefusesFilesThatAreNotLogsWithAClearMessage) {
    const auto missing = tempPath("missing");
    EXPECT_NE(errorOf(missing).find("no such file"), std::string::npos) << errorOf(missing);

    const auto text = tempPath("text");
    std::ofstream(text) << "time,x\n0,1\n1,2\n";
    EXPECT_NE(errorOf(text).find("not an SQLite file"), std::string::npos) << errorOf(text);

    // A valid SQLite header followed by garbage pages.
    const auto garbage = tempPath("garbage");
    {
        std::ofstream f(garbage, std::ios::binary);
        f.write("SQLite format 3", 16);
        for (int i = 0; i < 8192; ++i) {
            f.put(static_cast<char>((i * 7919) & 0xff));
        }
    }
    EXPECT_FALSE(errorOf(garbage).empty());

    const auto empty = tempPath("empty");
    std::ofstream(empty).close();
    EXPECT_NE(errorOf(empty).find("no meta table"), std::string::npos) << errorOf(empty);

    const auto noversion = tempPath("noversion");
    { FixtureLog log(noversion, false, nullptr); }
    EXPECT_NE(errorOf(noversion).find("no format_version"), std::string::npos)
        << errorOf(noversion);

    // A version newer than this build writes (docs/log-format.md, "Versions").
    const auto v3 = tempPath("v3");
    { FixtureLog log(v3, false, "3"); }
    EXPECT_NE(errorOf(v3).find("version 3"), std::string::npos) << errorOf(v3);

    for (const auto& p : {text, garbage, empty, noversion, v3}) {
        std::filesystem::remove(p);
    }
}

TEST(LogReader, TruncatedBlobIsSkippedCountedAndTheRestReads) {
    const auto path = tempPath("truncated");
    std::vector<ns::rec::test::FixtureSample> written;
    int64_t torn_n = 0;
    {
        FixtureLog log(path, false);
        written = writeBasic(log);
        const int64_t id = log.chunkIdAt(1, 5);
        ASSERT_GT(id, 0);
        sqlite3_stmt* s = nullptr;
        sqlite3_prepare_v2(log.db(), "SELECT n FROM chunks WHERE id = ?", -1, &s, nullptr);
        sqlite3_bind_int64(s, 1, id);
        ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
        torn_n = sqlite3_column_int64(s, 0);
        sqlite3_finalize(s);
        log.truncateChunk(id, 13);
    }
    LogReader r(path);
    const int x = r.findChannel(0, "stateEstimate.x")->id;
    const auto all = r.samples(x, -1.0, 100.0);
    EXPECT_EQ(static_cast<int64_t>(all.size()), static_cast<int64_t>(written.size()) - torn_n);
    EXPECT_EQ(r.damagedChunksSeen(), 1);
    EXPECT_EQ(r.damageReport(), "1 damaged chunk skipped");
    // Asking again does not count the same chunk twice; the overview skips it too.
    r.samples(x, -1.0, 100.0);
    const auto ov = r.overview(x, 0.0, 20.0, 10);
    EXPECT_EQ(ov.samples, static_cast<int64_t>(all.size()));
    EXPECT_EQ(r.damagedChunksSeen(), 1);
    EXPECT_EQ(r.scanDamagedChunks(), 1);
    // Other channels are untouched.
    const int y = r.findChannel(1, "stateEstimate.y")->id;
    EXPECT_EQ(r.samples(y, 0.0, 100.0).size(), 1800u);
    std::filesystem::remove(path);
}

TEST(LogReader, ReadsAFileLeftBySigkillWithTheWalNotCheckpointed) {
    const auto path = tempPath("sigkill");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // The child records and dies without closing anything.
        FixtureLog* log = new FixtureLog(path, true);
        writeBasic(*log);
        ::raise(SIGKILL);
        ::_exit(3);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    ASSERT_TRUE(std::filesystem::exists(path + "-wal"));
    EXPECT_GT(std::filesystem::file_size(path + "-wal"), 100000u);  // the data is in the WAL
    LogReader r(path);
    ASSERT_EQ(r.channels().size(), 3u);
    EXPECT_EQ(r.samples(r.findChannel(0, "stateEstimate.x")->id, 0.0, 100.0).size(), 2000u);
    EXPECT_EQ(r.events().size(), 3u);
    EXPECT_FALSE(r.closedCleanly());
    for (const char* s : {"", "-wal", "-shm"}) {
        std::filesystem::remove(path + s);
    }
}

TEST(LogReader, ReadsWhileTheWriterKeepsItsConnectionOpen) {
    const auto path = tempPath("live");
    FixtureLog log(path, true);
    writeBasic(log);
    LogReader r(path);
    const int x = r.findChannel(0, "stateEstimate.x")->id;
    EXPECT_EQ(r.samples(x, 0.0, 100.0).size(), 2000u);
    // The writer goes on; a new reader sees the new rows, the old one its snapshot.
    log.samples(x, wiggle(20.0, 22.0, 100.0, 0.0));
    LogReader r2(path);
    EXPECT_EQ(r2.samples(x, 0.0, 100.0).size(), 2200u);
    EXPECT_NEAR(r2.timeRange().t1_s, 21.99, 1e-6);
    log.close();
    for (const char* s : {"", "-wal", "-shm"}) {
        std::filesystem::remove(path + s);
    }
}

TEST(LogReader, ReadsACleanlyClosedWalFile) {
    const auto path = tempPath("closed");
    {
        FixtureLog log(path, true);
        writeBasic(log);
        log.exec("INSERT INTO meta VALUES ('end_t_s', '20')");
        log.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    }
    EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
    LogReader r(path);
    EXPECT_TRUE(r.closedCleanly());
    EXPECT_EQ(r.samples(r.findChannel(1, "stateEstimate.y")->id, 0.0, 100.0).size(), 1800u);
    std::filesystem::remove(path);
}

}  // namespace
