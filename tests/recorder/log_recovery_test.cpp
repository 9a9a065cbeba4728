// A truncated or damaged flight log gives what it still holds, and says how much; no stored time
// (1e9 s, ±1e300 s) can make the CSV export or the reader walk a time range for ever.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "app/recorder/csv_export.hpp"
#include "app/recorder/log_reader.hpp"
#include "app/recorder/log_writer.hpp"
#include "tests/recorder/log_db.hpp"
#include "tests/recorder/log_reader_fixture.hpp"

using ns::rec::ChannelKind;
using ns::rec::LogReader;
using ns::rec::LogWriter;
using rectest::TempDir;

namespace {

// Two vehicles x 20 channels at 100 Hz for 60 s (240 000 samples), events every second, as
// the station records them.
std::string writeFlight(const TempDir& dir) {
    const auto path = dir.file("flight.nslog");
    auto w = LogWriter::create(path, {});
    EXPECT_TRUE(w);
    std::vector<int> ch;
    for (int v = 0; v < 2; ++v) {
        const int id = w->addVehicle({"cf" + std::to_string(v), "", v});
        for (int c = 0; c < 20; ++c) {
            ch.push_back(w->channel(id, "var." + std::to_string(c), "m", ChannelKind::Telemetry));
        }
    }
    std::vector<LogWriter::Sample> batch;
    for (int k = 0; k < 6000; ++k) {
        const double t = 0.01 * k;
        for (std::size_t c = 0; c < ch.size(); ++c) {
            batch.push_back({ch[c], t, std::sin(t + static_cast<double>(c))});
        }
        if (k % 100 == 0) {
            w->event(t, 0, "note", "second " + std::to_string(k / 100));
            w->samples(batch);
            batch.clear();
            w->flush();  // a commit per second, as a recording of a real flight has
        }
    }
    w->samples(batch);
    w->close();
    return path;
}

// Every sample the reader gives, over all channels and the whole range.
int64_t readableSamples(const LogReader& r) {
    int64_t n = 0;
    for (const auto& c : r.channels()) {
        n += static_cast<int64_t>(r.samples(c.id, -1e6, 1e6).size());
    }
    return n;
}

void truncateTo(const std::string& path, double fraction) {
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path,
                                 static_cast<uintmax_t>(static_cast<double>(size) * fraction));
}

// Runs `fn` in a child process; false if it has not finished after `limit_s` (it is killed).
bool finishesWithin(double limit_s, const std::function<void()>& fn) {
    const pid_t pid = fork();
    if (pid == 0) {
        fn();
        _exit(0);
    }
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
        if (waitpid(pid, &status, WNOHANG) == pid) {
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return false;
}

}  // namespace

// The brief's case: 90 % of the file left. SQLite alone refuses the whole file ("database disk
// image is malformed"); the reader gives back at least 80 % of the samples and says so.
TEST(LogRecovery, TruncatedToNinetyPercentRecoversAtLeastEightyPercentAndReportsIt) {
    TempDir dir;
    const auto path = writeFlight(dir);
    int64_t total = 0;
    {
        const LogReader whole(path);
        total = readableSamples(whole);
        EXPECT_FALSE(whole.recovery().recovered);
        EXPECT_TRUE(whole.recoveryReport().empty()) << whole.recoveryReport();
    }
    ASSERT_EQ(total, 240000);
    truncateTo(path, 0.9);
    std::unique_ptr<LogReader> r;
    ASSERT_NO_THROW(r = std::make_unique<LogReader>(path));
    const int64_t got = readableSamples(*r);
    EXPECT_GE(got, total * 8 / 10) << got << " of " << total;
    EXPECT_LE(got, total);
    const ns::rec::LogRecovery rec = r->recovery();
    EXPECT_TRUE(rec.recovered);
    EXPECT_TRUE(rec.truncated);
    EXPECT_GT(rec.chunks_read, 0);
    EXPECT_EQ(rec.samples_read, got);
    EXPECT_EQ(r->channels().size(), 40u);
    EXPECT_EQ(r->vehicles().size(), 2u);
    EXPECT_GE(r->events().size(), 40u);
    EXPECT_GT(r->timeRange().t1_s, 45.0);
    const std::string report = r->recoveryReport();
    EXPECT_NE(report.find("truncated"), std::string::npos) << report;
    EXPECT_NE(report.find("recovered"), std::string::npos) << report;
    EXPECT_NE(report.find(std::to_string(got) + " samples"), std::string::npos) << report;
    // Overview and the level-of-detail counts agree with what samples() gives.
    const int ch = r->channels().front().id;
    EXPECT_EQ(r->sampleCount(ch, -1e6, 1e6),
              static_cast<int64_t>(r->samples(ch, -1e6, 1e6).size()));

    // The CSV export writes what could be read and hands the report on.
    const auto out = ns::rec::exportCsv(path, dir.file("csv"), "cut");
    ASSERT_TRUE(out.ok) << out.error;
    EXPECT_EQ(out.warning, report);
    EXPECT_GE(out.rows, static_cast<uint64_t>(got / 20 * 8 / 10));
}

// A damaged page in the middle (not the end): the walk steps over it, what follows is read.
TEST(LogRecovery, AZeroedPageInTheMiddleCostsOnlyItsChunks) {
    TempDir dir;
    const auto path = writeFlight(dir);
    const auto size = std::filesystem::file_size(path);
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        const std::vector<char> zeros(4096 * 3, 0);
        f.seekp(static_cast<std::streamoff>(size / 2 / 4096 * 4096));
        f.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
    }
    std::unique_ptr<LogReader> r;
    ASSERT_NO_THROW(r = std::make_unique<LogReader>(path));
    const int64_t got = readableSamples(*r);
    EXPECT_GE(got, 240000 * 9 / 10) << got;
    EXPECT_LE(got, 240000);
    EXPECT_GT(r->samples(r->channels().back().id, 55.0, 60.0).size(), 400u) << "after the damage";
    EXPECT_FALSE(r->recoveryReport().empty());
}

// The simulator's own log (nanoswarm-sim scenario hover --record) truncated to 90 %.
#ifdef NANOSWARM_SIM_PATH
TEST(LogRecovery, TruncatedSimulatorLogRecoversAtLeastEightyPercent) {
    TempDir dir;
    const auto path = dir.file("hover.nslog");
    const std::string cmd = std::string(NANOSWARM_SIM_PATH) + " scenario hover --record " + path +
                            " > " + dir.file("out.txt") + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    int64_t total = 0;
    {
        const LogReader whole(path);
        total = readableSamples(whole);
    }
    ASSERT_GT(total, 100000);
    truncateTo(path, 0.9);
    const LogReader r(path);
    const int64_t got = readableSamples(r);
    EXPECT_GE(got, total * 8 / 10) << got << " of " << total;
    EXPECT_TRUE(r.recovery().truncated);
    EXPECT_FALSE(r.params().empty());
    EXPECT_FALSE(r.recoveryReport().empty());
}
#endif

// One chunk at 1e9 s, one at -1e300 s, events at ±1e300 s and 1e9 s, and a far but possible
// event at 9e6 s: the impossible ones are skipped and reported, and the export of what is left
// takes well under a second (it used to step through 1e8 ten-second windows, or never end).
TEST(LogRecovery, AbsurdTimesAreSkippedAndTheExportEndsInBoundedTime) {
    TempDir dir;
    const auto path = dir.file("absurd.nslog");
    {
        ns::rec::test::FixtureLog log(path, false);
        log.vehicle(0, "cf1");
        const int x = log.channel(0, "stateEstimate.x", "m", "telemetry");
        log.samples(x, ns::rec::test::wiggle(0.0, 10.0, 100.0, 0.0));
        log.samples(x, {{1e9, 1.0f}, {1e9 + 0.1, 2.0f}});
        log.samples(x, {{-1e300, 3.0f}});
        log.event(1.0, 0, "takeoff");
        log.event(1e300, 0, "note", "far future");
        log.event(-1e300, 0, "note", "far past");
        log.event(1e9, -1, "note", "1e9");
        log.event(9e6, -1, "note", "far but possible");
    }
    {
        const LogReader r(path);
        EXPECT_EQ(r.timeRange().t0_s, 0.0);
        EXPECT_EQ(r.timeRange().t1_s, 9e6);
        EXPECT_EQ(r.events().size(), 2u);
        EXPECT_EQ(r.recovery().chunks_out_of_range, 2);
        EXPECT_EQ(r.recovery().events_out_of_range, 3);
        EXPECT_NE(r.recoveryReport().find("impossible times"), std::string::npos)
            << r.recoveryReport();
        EXPECT_EQ(r.samples(r.channels()[0].id, -1e300, 1e300).size(), 1000u);
    }
    for (const auto layout : {ns::rec::CsvLayout::Wide, ns::rec::CsvLayout::Long}) {
        ns::rec::CsvExportOptions o;
        o.layout = layout;
        EXPECT_TRUE(finishesWithin(10.0, [&] {
            ns::rec::exportCsv(path, dir.file("hang"), "h", o);
        })) << "the export hangs";
        const auto t0 = std::chrono::steady_clock::now();
        const auto res = ns::rec::exportCsv(path, dir.file("csv"), "a", o);
        const double took_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ASSERT_TRUE(res.ok) << res.error;
        EXPECT_LT(took_s, 0.5);
        EXPECT_EQ(res.rows, 1000u + 2u);  // the samples, and the two possible events
        EXPECT_FALSE(res.warning.empty());
    }
    // A requested range that is not finite is refused; a fixed-rate grid too big is refused.
    ns::rec::CsvExportOptions inf;
    inf.t1_s = INFINITY;
    auto res = ns::rec::exportCsv(path, dir.file("csv"), "b", inf);
    EXPECT_FALSE(res.ok);
    EXPECT_NE(res.error.find("finite"), std::string::npos) << res.error;
    ns::rec::CsvExportOptions grid;
    grid.rate_hz = 1000.0;  // 9e6 s at 1 kHz: 9e9 rows
    res = ns::rec::exportCsv(path, dir.file("csv"), "c", grid);
    EXPECT_FALSE(res.ok);
    EXPECT_NE(res.error.find("rows"), std::string::npos) << res.error;
    grid.t1_s = 20.0;  // a sensible cut of the same file works
    res = ns::rec::exportCsv(path, dir.file("csv"), "d", grid);
    EXPECT_TRUE(res.ok) << res.error;
    EXPECT_EQ(res.rows, 20001u + 1u);  // 0 … 20 s at 1 kHz, and the take-off
}

// The writer refuses what the reader would skip: times beyond ±1e7 s.
TEST(LogRecovery, WriterRejectsImpossibleTimes) {
    TempDir dir;
    const auto path = dir.file("w.nslog");
    auto w = LogWriter::create(path, {});
    ASSERT_TRUE(w);
    const int v = w->addVehicle({"cf1", "", {}});
    const int c = w->channel(v, "x", "m", ChannelKind::Telemetry);
    w->sample(c, 1.0, 1.0);
    w->sample(c, 1e9, 1.0);
    w->sample(c, 1e300, 1.0);
    w->event(1e300, v, "note", "x");
    w->param(-1e300, v, "a.b", 1.0);
    w->close();
    EXPECT_EQ(w->stats().samples_rejected, 2u);
    rectest::LogDb db(path);
    EXPECT_EQ(db.scalar("SELECT count(*) FROM events"), "0");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM params"), "0");
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='end_t_s'"), "1");
}
