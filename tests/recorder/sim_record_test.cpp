// `nanoswarm-sim scenario NAME --record FILE`: the real program writes the flight log format.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/recorder/log_db.hpp"

#ifdef NANOSWARM_SIM_PATH

namespace {

struct SimRun {
    int status = -1;
    std::string out, err;
};

SimRun sim(const std::string& args, const rectest::TempDir& dir) {
    const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
    const std::string cmd =
        std::string(NANOSWARM_SIM_PATH) + " " + args + " > " + out + " 2> " + err;
    SimRun r;
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    auto slurp = [](const std::string& p) {
        std::ifstream f(p);
        std::stringstream ss;
        ss << f.rdbuf();
        return ss.str();
    };
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::string slurpFile(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

// Files in `dir` whose name contains ".part" (a temporary log left behind).
int partFiles(const rectest::TempDir& dir) {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        n += e.path().filename().string().find(".part") != std::string::npos;
    }
    return n;
}

long long samples(const rectest::LogDb& db, const std::string& channel) {
    return std::stoll(db.scalar(
        "SELECT coalesce(sum(k.n), 0) FROM chunks k JOIN channels c ON c.id = k.channel_id "
        "WHERE c.name = '" +
        channel + "'"));
}

}  // namespace

TEST(SimRecord, HoverScenarioWritesTelemetryMocapSetpointsTruthEventsAndParams) {
    rectest::TempDir dir;
    const auto path = dir.file("hover.nslog");
    const SimRun r = sim("scenario hover --seed 3 --record " + path, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    rectest::LogDb db(path);
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='source'"), "sim");
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='scenario'"), "hover");
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='seed'"), "3");
    const double dur = std::stod(db.scalar("SELECT value FROM meta WHERE key='end_t_s'"));
    EXPECT_GT(dur, 30.0);
    // The result line printed on stdout is the one stored.
    EXPECT_NE(r.out.find(db.scalar("SELECT value FROM meta WHERE key='result_json'")),
              std::string::npos);

    // Telemetry at 100 Hz with the firmware's units; the firmware's setpoint group is fw.*.
    EXPECT_NEAR(samples(db, "stateEstimate.z"), dur * 100, 2);
    EXPECT_EQ(db.scalar("SELECT unit FROM channels WHERE name='stateEstimate.z'"), "m");
    EXPECT_EQ(db.scalar("SELECT kind FROM channels WHERE name='fw.setpoint.z'"), "telemetry");
    EXPECT_EQ(db.scalar("SELECT kind FROM channels WHERE name='setpoint.z'"), "setpoint");
    EXPECT_EQ(db.scalar("SELECT kind FROM channels WHERE name='truth.z'"), "truth");
    // Mocap at the simulated system's 100 Hz (minus nothing: poses are not lost in hover).
    EXPECT_GT(samples(db, "mocap.z"), static_cast<long long>(dur * 100 * 0.95));
    EXPECT_EQ(samples(db, "mocap.qw"), samples(db, "mocap.z"));
    // Setpoints at 100 Hz while streamed (the hold), at the hover height.
    EXPECT_GT(samples(db, "setpoint.z"), 25 * 100);
    EXPECT_NEAR(std::stod(db.scalar("SELECT max(vmax) FROM chunks k JOIN channels c ON "
                                    "c.id=k.channel_id WHERE c.name='setpoint.z'")),
                0.6, 0.05);
    const auto ev = db.rows("SELECT kind FROM events WHERE kind != 'mode' ORDER BY t_s");
    ASSERT_EQ(ev.size(), 2u);
    EXPECT_EQ(ev[0][0], "takeoff");
    EXPECT_EQ(ev[1][0], "landing");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM events WHERE kind='mode' AND text='Flying'"), "1");
    // Every parameter at t = 0.
    EXPECT_GT(std::stoi(db.scalar("SELECT count(*) FROM params WHERE t_s < 0.1")), 50);
    EXPECT_EQ(db.scalar("SELECT count(*) FROM chunks WHERE n > 512 OR t1_s - t0_s > 0.5 OR "
                        "length(data) != 8 * n"),
              "0");
}

TEST(SimRecord, CollisionScenarioLogsEveryDetection) {
    rectest::TempDir dir;
    const auto path = dir.file("coll.nslog");
    const SimRun r = sim("scenario collision --record " + path, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    // The JSON's detected count is what the log holds as collision events.
    const auto at = r.out.find("\"collisions_detected\":");
    ASSERT_NE(at, std::string::npos);
    const int detected = std::atoi(r.out.c_str() + at + 22);
    const auto late = r.out.find("\"collisions_detected_late\":");
    const int detectedLate = std::atoi(r.out.c_str() + late + 27);
    const auto fa = r.out.find("\"false_collisions\":");
    const int falseColl = std::atoi(r.out.c_str() + fa + 19);
    rectest::LogDb db(path);
    EXPECT_GE(detected, 10);
    EXPECT_EQ(std::stoi(db.scalar("SELECT count(*) FROM events WHERE kind='collision'")),
              detected + detectedLate + falseColl);
}

TEST(SimRecord, UnwritableRecordPathIsAUsageErrorBeforeFlying) {
    rectest::TempDir dir;
    const SimRun r = sim("scenario hover --record " + dir.file("no/such/dir/x.nslog"), dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("cannot create flight log"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << "no scenario ran";
}

// A command that fails before the scenario starts (a bad --set, a missing plugin) leaves an
// existing log byte for byte as it was, and no temporary file; a good one replaces it.
TEST(SimRecord, BadCommandLeavesAnExistingLogByteIdentical) {
    rectest::TempDir dir;
    const auto path = dir.file("keep.nslog");
    ASSERT_EQ(sim("scenario hover --seed 5 --record " + path, dir).status, 0);
    const std::string before = slurpFile(path);
    ASSERT_GT(before.size(), 10000u);

    const SimRun badSet = sim("scenario hover --set no.such.param=1 --record " + path, dir);
    EXPECT_EQ(badSet.status, 2) << badSet.err;
    const SimRun badValue = sim("scenario hover --set vehicle.mass_kg=abc --record " + path, dir);
    EXPECT_EQ(badValue.status, 2) << badValue.err;
    const SimRun noPlugin =
        sim("scenario hover --controller plugin:/no/such/plugin.so --record " + path, dir);
    EXPECT_EQ(noPlugin.status, 1) << noPlugin.err;
    EXPECT_TRUE(slurpFile(path) == before) << "the old log was changed";
    EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
    EXPECT_EQ(partFiles(dir), 0);

    // A good run replaces the old log (it is a flight log: no --force needed).
    ASSERT_EQ(sim("scenario step --record " + path, dir).status, 0);
    rectest::LogDb db(path);
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='scenario'"), "step");
    EXPECT_EQ(partFiles(dir), 0);
}

// A file that is not a flight log is not replaced unless --force says so.
TEST(SimRecord, RefusesToReplaceAFileThatIsNotAFlightLogUnlessForced) {
    rectest::TempDir dir;
    const auto path = dir.file("notes.txt");
    std::ofstream(path) << "my flight notes\n";
    const SimRun refused = sim("scenario hover --record " + path, dir);
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(refused.err.find("not a flight log"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
    EXPECT_TRUE(refused.out.empty()) << "no scenario ran";
    EXPECT_EQ(slurpFile(path), "my flight notes\n");
    EXPECT_EQ(partFiles(dir), 0);

    const SimRun forced = sim("scenario hover --record " + path + " --force", dir);
    ASSERT_EQ(forced.status, 0) << forced.err;
    rectest::LogDb db(path);
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='scenario'"), "hover");

    const SimRun lone = sim("scenario hover --force", dir);
    EXPECT_EQ(lone.status, 2);
    EXPECT_NE(lone.err.find("--force needs --record"), std::string::npos) << lone.err;
}

#endif
