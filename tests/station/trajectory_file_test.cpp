// The trajectory file (app/station/trajectory_file.hpp): Crazyswarm's column layout with its
// header and trailing commas, errors that name the line and the column, hostile input, and the
// exact round trip of what the station writes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "app/station/trajectory_file.hpp"

using namespace ns::station;

namespace {

// A row of 33 values: duration, then the 32 coefficients given (the rest 0), and a trailing comma
// as Crazyswarm's files have.
std::string row(double duration, const std::vector<std::pair<int, double>>& coefficients) {
    std::array<double, 32> c{};
    for (const auto& [i, v] : coefficients) {
        c[static_cast<std::size_t>(i)] = v;
    }
    std::string out = std::to_string(duration) + ",";
    for (double v : c) {
        out += std::to_string(v) + ",";
    }
    return out + "\n";
}

std::string header() {
    std::string h = "duration,";
    for (const char* axis : {"x", "y", "z", "yaw"}) {
        for (int k = 0; k < 8; ++k) {
            h += std::string(axis) + "^" + std::to_string(k) + ",";
        }
    }
    return h + "\n";
}

// Three pieces in the style of Crazyswarm's figure8.csv: lowercase header, six decimals,
// every row ending in a comma, CRLF on the last line.
std::string figure8Style() {
    return header() + row(1.05, {{4, 0.8}, {5, -0.25}, {12, -1.25}, {13, 0.5}}) +
           row(0.71, {{0, 0.4}, {1, 0.9}, {8, -0.45}, {9, -0.68}, {16, 0.25}}) +
           row(0.62, {{0, 0.5}, {24, 0.125}, {25, -0.5}});
}

std::string errorOf(std::string_view text) {
    const TrajectoryLoad r = parseTrajectoryCsv(text);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.trajectory.empty());
    return r.error ? r.error->describe() : std::string();
}

}  // namespace

TEST(TrajectoryFile, ParsesCrazyswarmLayoutWithHeaderAndTrailingCommas) {
    std::string text = figure8Style();
    text.pop_back();
    text += "\r\n";
    const TrajectoryLoad r = parseTrajectoryCsv(text);
    ASSERT_TRUE(r.ok()) << r.error->describe();
    ASSERT_EQ(r.trajectory.pieces.size(), 3u);
    const auto& p0 = r.trajectory.pieces[0];
    EXPECT_FLOAT_EQ(p0.duration_s, 1.05f);
    EXPECT_FLOAT_EQ(p0.axes[0][4], 0.8f);
    EXPECT_FLOAT_EQ(p0.axes[0][5], -0.25f);
    EXPECT_FLOAT_EQ(p0.axes[1][4], -1.25f);  // column 1 + 8 + 4: y^4
    EXPECT_FLOAT_EQ(p0.axes[1][5], 0.5f);
    EXPECT_FLOAT_EQ(r.trajectory.pieces[1].axes[2][0], 0.25f);   // z^0
    EXPECT_FLOAT_EQ(r.trajectory.pieces[2].axes[3][0], 0.125f);  // yaw^0
    EXPECT_FLOAT_EQ(r.trajectory.pieces[2].axes[3][1], -0.5f);
    EXPECT_NEAR(r.trajectory.duration_s(), 1.05 + 0.71 + 0.62, 1e-6);

    // Evaluated as the vehicle does: x = 0.8 t⁴ − 0.25 t⁵ in the first piece.
    const double t = 0.5;
    const auto s = r.trajectory.sample(t);
    EXPECT_NEAR(s.p.x(), 0.8 * std::pow(t, 4) - 0.25 * std::pow(t, 5), 1e-6);
    EXPECT_NEAR(s.v.x(), 3.2 * std::pow(t, 3) - 1.25 * std::pow(t, 4), 1e-6);
    EXPECT_NEAR(r.trajectory.sample(1.05 + 0.1).p.x(), 0.4 + 0.9 * 0.1, 1e-5);
}

TEST(TrajectoryFile, HeaderIsOptionalAndBlankOrCommentLinesAreSkipped) {
    const std::string text =
        "# made by hand\n\n" + row(2.0, {{0, 1.0}}) + "   \n" + row(1.0, {{0, 2.0}});
    const TrajectoryLoad r = parseTrajectoryCsv(text);
    ASSERT_TRUE(r.ok()) << r.error->describe();
    EXPECT_EQ(r.trajectory.pieces.size(), 2u);
    // Without the trailing comma too, and with spaces around the fields.
    std::string spaced = row(1.0, {});
    spaced.erase(spaced.size() - 2, 1);  // the last comma
    std::string with_spaces;
    for (const char c : spaced) {
        with_spaces += c;
        if (c == ',') {
            with_spaces += "  ";
        }
    }
    EXPECT_TRUE(parseTrajectoryCsv(with_spaces).ok()) << errorOf(with_spaces);
}

TEST(TrajectoryFile, ErrorsNameTheLineAndTheColumn) {
    const std::string good = row(1.0, {});
    // Wrong column count (line 3: header, one good row, then 32 values).
    std::string short_row = good;
    short_row.erase(0, short_row.find(',') + 1);
    EXPECT_EQ(errorOf(header() + good + short_row),
              "line 3: 32 columns; a piece needs 33 (duration, x^0..x^7, y^0..y^7, z^0..z^7, "
              "yaw^0..yaw^7)");
    EXPECT_NE(errorOf(good + "1," + good).find("line 2, column 34: 34 columns"), std::string::npos);
    // Not a number, in x^5 (column 7).
    std::string bad = good;
    std::size_t at = 0;
    for (int i = 0; i < 6; ++i) {
        at = bad.find(',', at) + 1;
    }
    bad.replace(at, bad.find(',', at) - at, "0.5abc");
    EXPECT_EQ(errorOf(bad), "line 1, column 7 (x^5): \"0.5abc\" is not a number");
    std::string empty_field = good;
    empty_field.replace(at, empty_field.find(',', at) - at, "");
    EXPECT_EQ(errorOf(empty_field), "line 1, column 7 (x^5): empty field, a number is needed");
    // Non-finite values and floats out of range.
    std::string inf = good;
    inf.replace(at, inf.find(',', at) - at, "inf");
    EXPECT_EQ(errorOf(inf), "line 1, column 7 (x^5): \"inf\" is not a finite number");
    std::string nan = good;
    nan.replace(0, nan.find(','), "nan");
    EXPECT_EQ(errorOf(nan), "line 1, column 1 (duration): \"nan\" is not a finite number");
    std::string huge = good;
    huge.replace(at, huge.find(',', at) - at, "1e300");
    EXPECT_EQ(errorOf(huge), "line 1, column 7 (x^5): \"1e300\" is out of the range of a float");
    // Durations must be positive.
    EXPECT_EQ(errorOf(header() + row(0.0, {})),
              "line 2, column 1 (duration): the duration must be positive, not 0.000000");
    EXPECT_EQ(errorOf(row(-1.0, {})),
              "line 1, column 1 (duration): the duration must be positive, not -1.000000");
    // A header anywhere but first is a bad row.
    EXPECT_EQ(errorOf(good + header()),
              "line 2, column 1 (duration): \"duration\" is not a number");
    EXPECT_EQ(errorOf(""), "no trajectory pieces in the file");
    EXPECT_EQ(errorOf(header()), "no trajectory pieces in the file");
}

TEST(TrajectoryFile, MoreThanTheMemoryHoldsIsRefusedOnTheFirstPieceTooMany) {
    std::string text = header();
    for (std::size_t i = 0; i < ns::crtp::kPoly4dMaxPieces; ++i) {
        text += row(0.5, {{0, 0.01 * double(i)}});
    }
    ASSERT_TRUE(parseTrajectoryCsv(text).ok());
    EXPECT_EQ(parseTrajectoryCsv(text).trajectory.pieces.size(), 31u);
    text += row(0.5, {});
    EXPECT_EQ(errorOf(text),
              "line 33: more than 31 pieces: the trajectory memory holds 31 (4096 bytes, 132 a "
              "piece)");
}

TEST(TrajectoryFile, HostileTextNeverCrashes) {
    std::mt19937 rng(12);
    const std::string alphabet = "0123456789.,-+eE \t\n\rnaifx#";
    const std::string seed = figure8Style();
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text = seed;
        const int edits = 1 + static_cast<int>(rng() % 8);
        for (int e = 0; e < edits && !text.empty(); ++e) {
            const std::size_t pos = rng() % text.size();
            switch (rng() % 3) {
                case 0:
                    text[pos] = alphabet[rng() % alphabet.size()];
                    break;
                case 1:
                    text.erase(pos, 1 + rng() % 20);
                    break;
                default:
                    text.insert(pos, 1, static_cast<char>(rng() % 256));
            }
        }
        const TrajectoryLoad r = parseTrajectoryCsv(text);
        if (r.ok()) {
            for (const auto& p : r.trajectory.pieces) {
                ASSERT_GT(p.duration_s, 0.0f);
                ASSERT_TRUE(std::isfinite(p.duration_s));
            }
        } else {
            ASSERT_FALSE(r.error->message.empty());
        }
    }
    EXPECT_FALSE(parseTrajectoryCsv(std::string(100000, ',')).ok());
    EXPECT_FALSE(parseTrajectoryCsv(std::string("\0\0\0", 3)).ok());
}

TEST(TrajectoryFile, WritesWhatItReadsExactly) {
    PolyTrajectory t;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> coefficient(-3.0f, 3.0f);
    for (int i = 0; i < 31; ++i) {
        ns::crtp::Poly4dPiece p;
        p.duration_s = 0.1f + 0.01f * static_cast<float>(i) + 1e-7f;
        for (auto& axis : p.axes) {
            for (float& c : axis) {
                c = coefficient(rng);
            }
        }
        p.axes[2][7] = 1.0e-30f;  // tiny and huge floats keep every bit
        p.axes[3][6] = 3.0e30f;
        t.pieces.push_back(p);
    }
    const std::string text = formatTrajectoryCsv(t);
    EXPECT_EQ(text.substr(0, text.find('\n')),
              header().substr(0, header().size() - 2));  // same names, no trailing comma
    const TrajectoryLoad back = parseTrajectoryCsv(text);
    ASSERT_TRUE(back.ok()) << back.error->describe();
    ASSERT_EQ(back.trajectory.pieces.size(), t.pieces.size());
    for (std::size_t i = 0; i < t.pieces.size(); ++i) {
        EXPECT_EQ(back.trajectory.pieces[i].duration_s, t.pieces[i].duration_s);
        EXPECT_EQ(back.trajectory.pieces[i].axes, t.pieces[i].axes) << "piece " << i;
    }

    const auto path = std::filesystem::temp_directory_path() /
                      ("ns_trajectory_" + std::to_string(::getpid()) + ".csv");
    ASSERT_FALSE(saveTrajectoryFile(path, t).has_value());
    const TrajectoryLoad loaded = loadTrajectoryFile(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error->describe();
    EXPECT_EQ(loaded.trajectory.pieces.size(), 31u);
    EXPECT_EQ(loaded.trajectory.pieces.back().axes, t.pieces.back().axes);
    std::filesystem::remove(path);
    const TrajectoryLoad missing = loadTrajectoryFile(path);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error->line, 0u);
    EXPECT_NE(missing.error->message.find("cannot read"), std::string::npos);
}
