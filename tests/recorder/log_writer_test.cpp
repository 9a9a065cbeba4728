// The flight-log writer against the format of docs/log-format.md, read back with plain SQL.
#include "app/recorder/log_writer.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "tests/recorder/log_db.hpp"

using ns::rec::ChannelKind;
using ns::rec::LogWriter;
using ns::rec::WriterOptions;
using rectest::LogDb;
using rectest::TempDir;

namespace {

std::unique_ptr<LogWriter> make(const std::string& path, WriterOptions o = {}) {
    std::string err;
    auto w = LogWriter::create(path, o, &err);
    EXPECT_TRUE(w) << err;
    return w;
}

double steadyNow_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

TEST(LogWriter, RoundTripOfSamplesEventsParamsAndMeta) {
    TempDir dir;
    const auto path = dir.file("a.nslog");
    {
        WriterOptions o;
        o.source = "sim";
        o.start_unix_s = 1.7e9;
        auto w = make(path, o);
        const int v0 = w->addVehicle({"cf1", "radio://0/80/2M/E7E7E7E701", 3});
        const int v1 = w->addVehicle({"cf2", "", std::nullopt});
        ASSERT_EQ(v0, 0);
        ASSERT_EQ(v1, 1);
        const int cx = w->channel(v0, "stateEstimate.x", "m", ChannelKind::Telemetry);
        const int cz = w->channel(v1, "mocap.z", "m", ChannelKind::Mocap);
        EXPECT_EQ(w->channel(v0, "stateEstimate.x", "m", ChannelKind::Telemetry), cx);
        EXPECT_NE(cx, cz);
        EXPECT_EQ(w->channel(7, "x", "", ChannelKind::Telemetry), -1);
        for (int i = 0; i < 300; ++i) {
            w->sample(cx, 0.01 * i, std::sin(0.01 * i));
            w->sample(cz, 0.004 * i, 1.0 + 0.001 * i);
        }
        w->sample(cx, NAN, 1.0);       // rejected
        w->sample(cx, 5.0, INFINITY);  // rejected
        w->sample(99, 1.0, 1.0);       // no such channel
        w->event(1.5, v0, "takeoff", "climb to 1 m");
        w->event(2.0, -1, "estop");
        w->param(1.25, v1, "posCtl.kp_xy", 6.5);
        w->setMeta("scenario", "hover");
        w->close();
        const auto st = w->stats();
        EXPECT_EQ(st.samples_queued, 600u);
        EXPECT_EQ(st.samples_committed, 600u);
        EXPECT_EQ(st.samples_rejected, 3u);
        EXPECT_TRUE(w->ok()) << w->error();
    }
    LogDb db(path);
    EXPECT_EQ(db.scalar("PRAGMA journal_mode"), "wal");
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='format_version'"), "2");
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='source'"), "sim");
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='scenario'"), "hover");
    EXPECT_DOUBLE_EQ(std::stod(db.scalar("SELECT value FROM meta WHERE key='start_unix_s'")),
                     1.7e9);
    EXPECT_DOUBLE_EQ(std::stod(db.scalar("SELECT value FROM meta WHERE key='end_t_s'")), 2.99);
    const auto veh = db.rows("SELECT id, name, uri, mocap_id FROM vehicles ORDER BY id");
    ASSERT_EQ(veh.size(), 2u);
    EXPECT_EQ(veh[0], (std::vector<std::string>{"0", "cf1", "radio://0/80/2M/E7E7E7E701", "3"}));
    EXPECT_EQ(veh[1], (std::vector<std::string>{"1", "cf2", "NULL", "NULL"}));
    const auto ch = db.rows("SELECT vehicle_id, name, unit, kind FROM channels ORDER BY id");
    ASSERT_EQ(ch.size(), 2u);
    EXPECT_EQ(ch[0], (std::vector<std::string>{"0", "stateEstimate.x", "m", "telemetry"}));
    EXPECT_EQ(ch[1], (std::vector<std::string>{"1", "mocap.z", "m", "mocap"}));

    // Every sample back, in order, to float precision.
    for (int c : {0, 1}) {
        std::vector<std::pair<double, double>> got;
        for (const auto& k : db.chunks("channel_id=" + std::to_string(c))) {
            ASSERT_TRUE(k.blob_ok);
            got.insert(got.end(), k.samples.begin(), k.samples.end());
        }
        ASSERT_EQ(got.size(), 300u);
        for (int i = 0; i < 300; ++i) {
            const double t = (c == 0 ? 0.01 : 0.004) * i;
            const double v = c == 0 ? std::sin(t) : 1.0 + 0.001 * i;
            EXPECT_NEAR(got[i].first, t, 1e-6);
            EXPECT_NEAR(got[i].second, v, 1e-6);
        }
    }
    const auto ev = db.rows("SELECT t_s, vehicle_id, kind, text FROM events ORDER BY t_s");
    ASSERT_EQ(ev.size(), 2u);
    EXPECT_EQ(ev[0], (std::vector<std::string>{"1.5", "0", "takeoff", "climb to 1 m"}));
    EXPECT_EQ(ev[1], (std::vector<std::string>{"2.0", "NULL", "estop", ""}));
    const auto pa = db.rows("SELECT t_s, vehicle_id, name, value FROM params");
    ASSERT_EQ(pa.size(), 1u);
    EXPECT_EQ(pa[0], (std::vector<std::string>{"1.25", "1", "posCtl.kp_xy", "6.5"}));
}

TEST(LogWriter, ChunksHoldAtMost512SamplesAndHalfASecond) {
    TempDir dir;
    const auto path = dir.file("c.nslog");
    {
        WriterOptions o;
        o.commit_interval_s = 10.0;  // only the chunk rules cut (and the final commit)
        auto w = make(path, o);
        const int v = w->addVehicle({"cf1", "", {}});
        const int fast = w->channel(v, "fast", "", ChannelKind::Telemetry);  // 2 kHz
        const int slow = w->channel(v, "slow", "", ChannelKind::Telemetry);  // 30 Hz
        for (int i = 0; i < 4000; ++i) {
            w->sample(fast, i * 0.0005, i);
        }
        for (int i = 0; i < 60; ++i) {
            w->sample(slow, i / 30.0, -i);
        }
        w->close();
    }
    LogDb db(path);
    const auto fast = db.chunks("channel_id=0");
    const auto slow = db.chunks("channel_id=1");
    int64_t nFast = 0, nSlow = 0;
    for (const auto& c : fast) {
        EXPECT_LE(c.n, 512);
        EXPECT_LE(c.t1_s - c.t0_s, 0.5 + 1e-12);
        EXPECT_TRUE(c.blob_ok);
        EXPECT_DOUBLE_EQ(c.vmin, c.samples.front().second);
        EXPECT_DOUBLE_EQ(c.vmax, c.samples.back().second);
        EXPECT_NEAR(c.t1_s, c.samples.back().first, 1e-6);
        nFast += c.n;
    }
    for (const auto& c : slow) {
        EXPECT_LE(c.t1_s - c.t0_s, 0.5 + 1e-12);
        nSlow += c.n;
    }
    EXPECT_EQ(nFast, 4000);
    EXPECT_EQ(nSlow, 60);
    EXPECT_EQ(fast.size(), 8u);  // ceil(4000 / 512): the count rule cuts the 2 kHz channel
    EXPECT_EQ(slow.size(), 4u);  // 2 s at 30 Hz: the 0.5 s rule cuts (16 samples per chunk)
    // Contiguous: every chunk starts after the previous one ended.
    for (std::size_t i = 1; i < fast.size(); ++i) {
        EXPECT_GT(fast[i].t0_s, fast[i - 1].t1_s);
    }
}

TEST(LogWriter, CommitsPeriodicallyWhileRecording) {
    TempDir dir;
    const auto path = dir.file("p.nslog");
    WriterOptions o;
    o.commit_interval_s = 0.1;
    auto w = make(path, o);
    const int c = w->channel(w->addVehicle({"cf1", "", {}}), "x", "", ChannelKind::Telemetry);
    for (int i = 0; i < 10; ++i) {
        w->sample(c, i, i);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    // A second connection sees them without close() or flush(): they were committed.
    LogDb db(path);
    EXPECT_EQ(db.scalar("SELECT sum(n) FROM chunks"), "10");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM meta WHERE key='end_t_s'"), "0");
    EXPECT_GE(w->stats().commits, 1u);
}

TEST(LogWriter, OutOfOrderSampleOfAChannelIsRejected) {
    TempDir dir;
    const auto path = dir.file("o.nslog");
    auto w = make(path);
    const int c = w->channel(w->addVehicle({"cf1", "", {}}), "x", "", ChannelKind::Telemetry);
    w->sample(c, 1.0, 1);
    w->sample(c, 0.5, 2);
    w->sample(c, 1.0, 3);  // equal time is fine
    w->close();
    EXPECT_EQ(w->stats().samples_rejected, 1u);
    EXPECT_EQ(w->stats().samples_committed, 2u);
}

TEST(LogWriter, UnwritablePathGivesAClearError) {
    TempDir dir;
    std::string err;
    EXPECT_FALSE(LogWriter::create(dir.file("no/such/dir/x.nslog"), {}, &err));
    EXPECT_NE(err.find("cannot create flight log"), std::string::npos) << err;
    EXPECT_NE(err.find("no/such/dir/x.nslog"), std::string::npos) << err;
    err.clear();
    EXPECT_FALSE(LogWriter::create(dir.path().string(), {}, &err));
    EXPECT_NE(err.find("is a directory"), std::string::npos) << err;
    err.clear();
    EXPECT_FALSE(LogWriter::create("", {}, &err));
    EXPECT_FALSE(err.empty());
}

TEST(LogWriter, ReplacesAnExistingOrCorruptFile) {
    TempDir dir;
    const auto path = dir.file("old.nslog");
    {
        std::ofstream f(path);
        f << "this is not a database";
    }
    {
        std::ofstream f(path + "-wal");
        f << "garbage wal";
    }
    auto w = make(path);
    ASSERT_TRUE(w);
    const int c = w->channel(w->addVehicle({"cf1", "", {}}), "x", "", ChannelKind::Telemetry);
    w->sample(c, 0.0, 4.0);
    w->close();
    LogDb db(path);
    EXPECT_EQ(db.scalar("SELECT sum(n) FROM chunks"), "1");
}

TEST(LogWriter, FullDiskIsReportedAndWhatWasCommittedStays) {
    TempDir dir;
    const auto path = dir.file("full.nslog");
    WriterOptions o;
    o.max_page_count = 40;  // 40 pages of 4 KiB: the "disk" fills after ~100 kB
    auto w = make(path, o);
    const int c = w->channel(w->addVehicle({"cf1", "", {}}), "x", "", ChannelKind::Telemetry);
    for (int i = 0; i < 100; ++i) {
        w->sample(c, i * 0.01, i);
    }
    w->flush();
    ASSERT_TRUE(w->ok()) << w->error();
    // Far more than fits; the producer keeps going without blocking or throwing.
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 100; i < 200000; ++i) {
        w->sample(c, i * 0.01, i);
    }
    const double produce_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(produce_s, 1.0);
    w->flush();
    EXPECT_FALSE(w->ok());
    EXPECT_NE(w->error().find("full"), std::string::npos) << w->error();
    EXPECT_GE(w->stats().failed_commits, 1u);
    EXPECT_GT(w->stats().samples_dropped, 0u);
    w->close();
    LogDb db(path);
    EXPECT_GE(std::stoi(db.scalar("SELECT sum(n) FROM chunks")), 100);
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='format_version'"), "2");
}

TEST(LogWriter, FullQueueDropsInsteadOfGrowing) {
    TempDir dir;
    WriterOptions o;
    o.max_queued_samples = 1000;
    o.commit_interval_s = 10.0;
    auto w = make(dir.file("q.nslog"), o);
    const int c = w->channel(w->addVehicle({"cf1", "", {}}), "x", "", ChannelKind::Telemetry);
    for (int i = 0; i < 5000; ++i) {
        w->sample(c, i, i);
    }
    w->close();
    const auto st = w->stats();
    EXPECT_EQ(st.samples_queued + st.samples_dropped, 5000u);
    EXPECT_GT(st.samples_dropped, 0u);
    EXPECT_LE(st.samples_queued, 2000u);  // at most the cap per commit
    EXPECT_EQ(st.samples_committed, st.samples_queued);
}

// A recording process killed with SIGKILL: the file opens and holds everything up to at most
// 1 s before the kill (the writer commits every 0.5 s).
TEST(LogWriter, SigkillLosesAtMostTheLastSecond) {
    TempDir dir;
    const auto path = dir.file("killed.nslog");
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        // Child: 30 channels at 100 Hz on the monotonic clock (shared with the parent).
        auto w = LogWriter::create(path, {});
        if (!w) {
            _exit(3);
        }
        const int v = w->addVehicle({"cf1", "", {}});
        std::vector<int> ch;
        for (int i = 0; i < 30; ++i) {
            ch.push_back(w->channel(v, std::string("c").append(std::to_string(i)), "",
                                    ChannelKind::Telemetry));
        }
        for (;;) {
            const double t = steadyNow_s();
            for (int c : ch) {
                w->sample(c, t, c);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1700));
    const double killed_s = steadyNow_s();
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
    EXPECT_TRUE(std::filesystem::exists(path + "-wal"));  // not checkpointed: a real crash

    LogDb db(path);
    EXPECT_EQ(db.scalar("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM meta WHERE key='end_t_s'"), "0");
    const double last = std::stod(db.scalar("SELECT max(t1_s) FROM chunks"));
    EXPECT_LE(last, killed_s);
    EXPECT_GT(last, killed_s - 1.0) << "lost " << killed_s - last << " s";
    for (const auto& c : db.chunks()) {
        EXPECT_TRUE(c.blob_ok);
    }
}

// Throughput: the recorder must sustain far more than 10 vehicles x 30 channels x 100 Hz
// (30 000 samples/s). This records 300 channels as fast as one producer can.
TEST(LogWriter, ThroughputFarAboveTenVehiclesAt100Hz) {
    TempDir dir;
    const auto path = dir.file("rate.nslog");
    auto w = make(path);
    std::vector<int> ch;
    for (int v = 0; v < 10; ++v) {
        const int id = w->addVehicle({std::string("cf").append(std::to_string(v)), "", {}});
        for (int i = 0; i < 30; ++i) {
            ch.push_back(w->channel(id, std::string("var").append(std::to_string(i)), "",
                                    ChannelKind::Telemetry));
        }
    }
    const int steps = 4000;  // 40 s of flight at 100 Hz: 1.2 M samples
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
        for (std::size_t i = 0; i < ch.size(); ++i) {
            w->sample(ch[i], k * 0.01, static_cast<double>(i) + k);
        }
    }
    w->close();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto st = w->stats();
    ASSERT_EQ(st.samples_committed, static_cast<uint64_t>(steps) * ch.size());
    const double rate = st.samples_committed / s;
    std::printf("record_rate_samples_per_s %.0f (%llu samples in %.3f s, %llu chunks)\n", rate,
                static_cast<unsigned long long>(st.samples_committed), s,
                static_cast<unsigned long long>(st.chunks_committed));
    EXPECT_GT(rate, 10 * 30000.0);  // ten times the need, on a loaded machine
}
