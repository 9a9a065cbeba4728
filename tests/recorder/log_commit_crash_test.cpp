// Crash safety on log time: a producer far faster than the wall clock (nanoswarm-sim runs up to
// 180x real time) must not lose everything when it dies before the wall-time commit comes, and
// moveTo() (nanoswarm-sim --record's temporary file moved into place) keeps every sample.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "app/recorder/log_writer.hpp"
#include "app/sim/main_scenario_record.hpp"
#include "app/sim/scenario.hpp"
#include "tests/recorder/log_db.hpp"

using ns::rec::ChannelKind;
using ns::rec::LogWriter;
using ns::rec::WriterOptions;
using rectest::LogDb;
using rectest::TempDir;

namespace {

// Runs `child` in a forked process that must die by SIGKILL (it sends it itself: no timing).
void runKilledChild(const std::function<void()>& child) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        child();
        _exit(3);  // the child was meant to die before this
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "child exited with " << WEXITSTATUS(status);
}

double lastSampleTime(const LogDb& db, const std::string& channel) {
    const std::string t = db.scalar(
        "SELECT coalesce(max(k.t1_s), -1) FROM chunks k JOIN channels c ON c.id = k.channel_id "
        "WHERE c.name = '" +
        channel + "'");
    return std::stod(t);
}

}  // namespace

// 8 s of log time in a few milliseconds of wall time, then a crash: the commits on log time keep
// everything up to the last 0.5 s although the wall-time commit (60 s here) never came.
TEST(LogCommitCrash, FastProducerKilledKeepsAllButTheLastHalfSecondOfLogTime) {
    TempDir dir;
    const auto path = dir.file("fast.nslog");
    runKilledChild([&] {
        WriterOptions o;
        o.commit_interval_s = 60.0;
        o.max_uncommitted_log_s = 0.4;
        auto w = LogWriter::create(path, o);
        if (!w) {
            _exit(4);
        }
        const int v = w->addVehicle({"sim", "", {}});
        std::vector<int> ch;
        for (int i = 0; i < 30; ++i) {
            ch.push_back(w->channel(v, std::string("c").append(std::to_string(i)), "",
                                    ChannelKind::Telemetry));
        }
        for (int k = 0; k <= 800; ++k) {  // 100 Hz up to t = 8 s
            for (int c : ch) {
                w->sample(c, 0.01 * k, c);
            }
        }
        raise(SIGKILL);
    });
    LogDb db(path);
    EXPECT_EQ(db.scalar("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM meta WHERE key='end_t_s'"), "0");
    for (const char* c : {"c0", "c29"}) {
        EXPECT_GE(lastSampleTime(db, c), 7.5) << c;
    }
}

// The scenario recorder of nanoswarm-sim (app/sim/main_scenario_record.hpp) as the program
// runs it, dying 8 s into a hover (as a crashing controller plugin takes the process down): the
// log is at FILE (moved there at the start) and holds the flight up to at least 7.5 s.
TEST(LogCommitCrash, ScenarioKilledAtEightSecondsKeepsSevenAndAHalf) {
    TempDir dir;
    const auto path = dir.file("crash.nslog");
    runKilledChild([&] {
        ns::sim::ScenarioOptions o;
        o.name = "hover";
        ns::sim::ScenarioRecorder rec(path, o);
        o.observer = [&rec](const ns::sim::Harness& h) {
            rec.onTick(h);
            if (h.time_s() >= 8.0) {
                raise(SIGKILL);
            }
        };
        ns::sim::runScenario(o);
    });
    ASSERT_TRUE(std::filesystem::exists(path));
    LogDb db(path);
    EXPECT_EQ(db.scalar("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='scenario'"), "hover");
    EXPECT_GE(lastSampleTime(db, "stateEstimate.z"), 7.5);
    EXPECT_GE(lastSampleTime(db, "truth.z"), 7.5);
    EXPECT_LE(lastSampleTime(db, "truth.z"), 8.0);
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        EXPECT_EQ(e.path().string().find(".part"), std::string::npos) << e.path();
    }
}

// moveTo(): every sample before and after the move is in the file at its new place, the old
// name is gone, and a stale WAL of the replaced file is not replayed onto the new one.
TEST(LogCommitCrash, MoveToKeepsEverySampleAndDropsTheReplacedFilesWal) {
    TempDir dir;
    const auto temp = dir.file("a.part"), target = dir.file("a.nslog");
    {
        std::ofstream(target) << "old\n";
        std::ofstream(target + "-wal") << "stale wal of the replaced file";
    }
    auto w = LogWriter::create(temp, {});
    ASSERT_TRUE(w);
    const int v = w->addVehicle({"sim", "", {}});
    const int c = w->channel(v, "x", "m", ChannelKind::Telemetry);
    for (int k = 0; k < 100; ++k) {
        w->sample(c, 0.01 * k, k);
    }
    std::string err;
    ASSERT_TRUE(w->moveTo(target, &err)) << err;
    EXPECT_EQ(w->path(), target);
    for (int k = 100; k < 250; ++k) {
        w->sample(c, 0.01 * k, k);
    }
    w->close();
    EXPECT_TRUE(w->ok()) << w->error();
    EXPECT_FALSE(std::filesystem::exists(temp));
    EXPECT_FALSE(std::filesystem::exists(temp + "-wal"));
    LogDb db(target);
    EXPECT_EQ(db.scalar("PRAGMA integrity_check"), "ok");
    EXPECT_EQ(db.scalar("SELECT sum(n) FROM chunks"), "250");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM meta WHERE key='end_t_s'"), "1");
}

TEST(LogCommitCrash, MoveToAMissingFolderFailsAndRecordingGoesOn) {
    TempDir dir;
    const auto temp = dir.file("b.part");
    auto w = LogWriter::create(temp, {});
    ASSERT_TRUE(w);
    const int v = w->addVehicle({"sim", "", {}});
    const int c = w->channel(v, "x", "m", ChannelKind::Telemetry);
    w->sample(c, 0.0, 1.0);
    std::string err;
    EXPECT_FALSE(w->moveTo(dir.file("no/such/dir/b.nslog"), &err));
    EXPECT_NE(err.find("cannot move"), std::string::npos) << err;
    w->sample(c, 1.0, 2.0);
    w->close();
    EXPECT_TRUE(w->ok()) << w->error();
    LogDb db(temp);
    EXPECT_EQ(db.scalar("SELECT sum(n) FROM chunks"), "2");
}
