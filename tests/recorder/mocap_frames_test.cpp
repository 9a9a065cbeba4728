// Raw mocap frames in the flight log (table mocap_frames, format 2; app/recorder/mocap_frames.hpp):
// written by LogWriter, read back by LogReader exactly and in order — untracked bodies, ids no
// vehicle has, frames without a latency or without a body — and still read from a file cut
// short (the salvage path); a version-1 log still opens, with no frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/recorder/log_reader.hpp"
#include "app/recorder/log_writer.hpp"
#include "tests/recorder/log_db.hpp"
#include "tests/recorder/log_reader_fixture.hpp"

namespace {

using ns::rec::RecordedBody;
using ns::rec::RecordedMocapFrame;

RecordedBody body(int32_t id, bool tracked, float x) {
    RecordedBody b;
    b.id = id;
    b.tracked = tracked;
    b.position_m[0] = x;
    b.position_m[1] = -x;
    b.position_m[2] = 0.5f * x;
    b.q_mv[0] = 0.6f;
    b.q_mv[3] = 0.8f;
    b.mean_error_m = 1e-4f;
    return b;
}

RecordedMocapFrame frame(uint64_t number, double t_s) {
    RecordedMocapFrame f;
    f.t_s = t_s;
    f.frame_number = number;
    f.source_t_s = 1000.0 + static_cast<double>(number) / 120.0;
    f.latency_s = 0.004 + 1e-6 * static_cast<double>(number % 7);
    f.bodies = {body(1, true, static_cast<float>(number) * 0.01f), body(2, number % 3 != 0, 1.5f),
                body(77, true, -2.0f)};
    return f;
}

void expectSame(const RecordedMocapFrame& a, const RecordedMocapFrame& b) {
    EXPECT_EQ(a.frame_number, b.frame_number);
    EXPECT_DOUBLE_EQ(a.t_s, b.t_s);
    EXPECT_DOUBLE_EQ(a.source_t_s, b.source_t_s);
    EXPECT_EQ(a.latency_s, b.latency_s);
    ASSERT_EQ(a.bodies.size(), b.bodies.size());
    for (std::size_t i = 0; i < a.bodies.size(); ++i) {
        EXPECT_EQ(a.bodies[i].id, b.bodies[i].id);
        EXPECT_EQ(a.bodies[i].tracked, b.bodies[i].tracked);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a.bodies[i].position_m[k], b.bodies[i].position_m[k]);
        }
        for (int k = 0; k < 4; ++k) {
            EXPECT_EQ(a.bodies[i].q_mv[k], b.bodies[i].q_mv[k]);
        }
        EXPECT_EQ(a.bodies[i].mean_error_m, b.bodies[i].mean_error_m);
    }
}

}  // namespace

TEST(MocapFrames, WrittenAndReadBackExactlyAndInOrder) {
    rectest::TempDir dir;
    const std::string path = (dir.path() / "raw.nslog").string();
    std::vector<RecordedMocapFrame> written;
    {
        auto w = ns::rec::LogWriter::create(path, {});
        ASSERT_TRUE(w);
        w->addVehicle({"cf1", "radio://0/80/2M/E7E7E7E701", 1});
        for (uint64_t n = 1; n <= 1200; ++n) {
            written.push_back(frame(n, 0.01 * static_cast<double>(n)));
        }
        written[10].latency_s.reset();  // a source that does not tell
        written[11].bodies.clear();     // a frame in which the cameras saw nothing listed
        written[12].frame_number = 5;   // kept as it came (a source's repeat is its business)
        for (const auto& f : written) {
            w->mocapFrame(f);
        }
        RecordedMocapFrame bad = frame(9999, 13.0);
        bad.bodies[0].position_m[1] = std::nanf("");
        w->mocapFrame(bad);
        w->close();
        EXPECT_EQ(w->stats().frames_committed, written.size());
        EXPECT_EQ(w->stats().frames_rejected, 1u);
    }
    rectest::LogDb db(path);
    EXPECT_EQ(db.scalar("SELECT value FROM meta WHERE key='format_version'"), "2");
    EXPECT_EQ(db.scalar("SELECT count(*) FROM mocap_frames WHERE latency_s IS NULL"), "1");

    const ns::rec::LogReader r(path);
    EXPECT_EQ(r.mocapFrameCount(), static_cast<int64_t>(written.size()));
    std::vector<RecordedMocapFrame> read;
    int64_t after = 0;
    for (;;) {
        auto part = r.mocapFrames(after, 500);
        if (part.empty()) {
            break;
        }
        EXPECT_LE(part.size(), 500u);
        after = part.back().row;
        read.insert(read.end(), part.begin(), part.end());
    }
    ASSERT_EQ(read.size(), written.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        SCOPED_TRACE(i);
        expectSame(read[i], written[i]);
        if (i > 0) {
            EXPECT_GT(read[i].row, read[i - 1].row);
        }
    }
    EXPECT_EQ(r.damagedFramesSeen(), 0);
}

TEST(MocapFrames, AVersionOneLogStillOpensWithNoFrames) {
    rectest::TempDir dir;
    const std::string path = (dir.path() / "v1.nslog").string();
    {
        ns::rec::test::FixtureLog f(path, false, "1");
        f.vehicle(0, "cf1");
    }
    const ns::rec::LogReader r(path);
    EXPECT_EQ(r.metaValue("format_version"), "1");
    EXPECT_EQ(r.mocapFrameCount(), 0);
    EXPECT_TRUE(r.mocapFrames(0, 100).empty());
    ASSERT_EQ(r.vehicles().size(), 1u);
}

TEST(MocapFrames, ALaterVersionIsRefusedNamingTheVersionsThisBuildReads) {
    rectest::TempDir dir;
    const std::string path = (dir.path() / "v3.nslog").string();
    { ns::rec::test::FixtureLog f(path, false, "3"); }
    try {
        const ns::rec::LogReader r(path);
        FAIL() << "a version-3 log opened";
    } catch (const ns::rec::LogReadError& e) {
        EXPECT_NE(std::string(e.what()).find("reads versions 1 to 2"), std::string::npos)
            << e.what();
    }
}

TEST(MocapFrames, AFileCutShortStillGivesItsFramesBack) {
    rectest::TempDir dir;
    const std::string path = (dir.path() / "cut.nslog").string();
    constexpr int kFrames = 6000;
    {
        auto w = ns::rec::LogWriter::create(path, {});
        ASSERT_TRUE(w);
        w->addVehicle({"cf1", "", 1});
        for (int n = 1; n <= kFrames; ++n) {
            w->mocapFrame(frame(static_cast<uint64_t>(n), 0.01 * n));
        }
        w->close();
    }
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, size * 9 / 10);
    const ns::rec::LogReader r(path);
    EXPECT_TRUE(r.recovery().recovered);
    const auto frames = r.mocapFrames(0, kFrames);
    EXPECT_GT(frames.size(), static_cast<std::size_t>(kFrames * 7 / 10)) << r.recoveryReport();
    for (std::size_t i = 1; i < frames.size(); ++i) {
        ASSERT_GT(frames[i].row, frames[i - 1].row);
    }
    for (const auto& f : frames) {
        expectSame(f, frame(f.frame_number, 0.01 * static_cast<double>(f.frame_number)));
    }
}
