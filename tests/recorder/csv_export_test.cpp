// CSV export: written by the real LogWriter, exported, parsed back (here and by Python's csv
// module, which is what pandas' default parser accepts too).
#include "app/recorder/csv_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "app/recorder/log_writer.hpp"
#include "tests/recorder/log_db.hpp"

using namespace ns::rec;
using rectest::TempDir;

namespace {

// RFC 4180 reader (quoted fields, doubled quotes).
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string s = ss.str();
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string cell;
    bool quoted = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (quoted) {
            if (c == '"' && i + 1 < s.size() && s[i + 1] == '"') {
                cell += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            row.push_back(cell);
            cell.clear();
        } else if (c == '\n') {
            row.push_back(cell);
            cell.clear();
            rows.push_back(row);
            row.clear();
        } else {
            cell += c;
        }
    }
    EXPECT_TRUE(row.empty() && cell.empty()) << "last line not terminated";
    return rows;
}

// Two vehicles: cf1 with x at 100 Hz (0..1 s) and z at 20 Hz from 0.5 s; cf2 with a mocap
// channel at 50 Hz. Events with a comma and a quote in the text.
std::string writeLog(const TempDir& dir) {
    const auto path = dir.file("flight.nslog");
    auto w = LogWriter::create(path, {});
    EXPECT_TRUE(w);
    const int a = w->addVehicle({"cf1", "", {}});
    const int b = w->addVehicle({"cf/2 left", "", {}});
    const int x = w->channel(a, "stateEstimate.x", "m", ChannelKind::Telemetry);
    const int z = w->channel(a, "setpoint.z", "m", ChannelKind::Setpoint);
    const int m = w->channel(b, "mocap.x", "m", ChannelKind::Mocap);
    for (int i = 0; i <= 100; ++i) {
        w->sample(x, 0.01 * i, 0.1 * i);
    }
    for (int i = 10; i <= 20; ++i) {
        w->sample(z, 0.05 * i, -1.5 * i);
    }
    for (int i = 0; i <= 50; ++i) {
        w->sample(m, 0.02 * i + 0.001, 1000.25 + i);
    }
    w->event(0.3, a, "takeoff", "to 1,5 m \"fast\"");
    w->event(0.9, -1, "estop");
    w->close();
    return path;
}

double num(const std::string& s) {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    EXPECT_EQ(used, s.size()) << s;
    return v;
}

}  // namespace

TEST(CsvExport, WidePerVehicleSampleAndHoldRoundTrip) {
    TempDir dir;
    const auto log = writeLog(dir);
    const auto r = exportCsv(log, dir.file("out"), "flight");
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.files.size(), 3u);
    EXPECT_EQ(r.files[0], dir.file("out/flight_cf1.csv"));
    EXPECT_EQ(r.files[1], dir.file("out/flight_cf_2_left.csv"));
    EXPECT_EQ(r.files[2], dir.file("out/flight_events.csv"));

    const auto a = readCsv(r.files[0]);
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a[0], (std::vector<std::string>{"t_s", "stateEstimate.x", "setpoint.z"}));
    ASSERT_EQ(a.size(), 1u + 101u);  // z's times are a subset of x's
    double lastZ = NAN;
    for (std::size_t k = 1; k < a.size(); ++k) {
        ASSERT_EQ(a[k].size(), 3u);
        const double t = num(a[k][0]);
        EXPECT_NEAR(t, 0.01 * (k - 1), 1e-6);
        EXPECT_NEAR(num(a[k][1]), 0.1 * (k - 1), 1e-5);
        if (t < 0.5 - 1e-9) {
            EXPECT_EQ(a[k][2], "") << "no value before the channel's first sample";
        } else {
            const double z = num(a[k][2]);
            // Held: the latest z sample at or before t.
            const int i = static_cast<int>(std::floor((t + 1e-7) / 0.05));
            EXPECT_NEAR(z, -1.5 * i, 1e-5) << "t " << t;
            lastZ = z;
        }
    }
    EXPECT_NEAR(lastZ, -30.0, 1e-5);

    const auto b = readCsv(r.files[1]);
    ASSERT_EQ(b.size(), 1u + 51u);
    EXPECT_EQ(b[0], (std::vector<std::string>{"t_s", "mocap.x"}));
    EXPECT_EQ(b[1][1], "1000.25");  // shortest float form, '.' decimal, no grouping

    const auto e = readCsv(r.files[2]);
    ASSERT_EQ(e.size(), 3u);
    EXPECT_EQ(e[0], (std::vector<std::string>{"t_s", "vehicle", "kind", "text"}));
    EXPECT_EQ(e[1], (std::vector<std::string>{"0.300000", "cf1", "takeoff", "to 1,5 m \"fast\""}));
    EXPECT_EQ(e[2], (std::vector<std::string>{"0.900000", "", "estop", ""}));
}

TEST(CsvExport, LongFormatHasEverySampleInTimeOrder) {
    TempDir dir;
    const auto log = writeLog(dir);
    CsvExportOptions o;
    o.layout = CsvLayout::Long;
    o.events = false;
    const auto r = exportCsv(log, dir.path().string(), "all", o);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.files.size(), 1u);
    const auto rows = readCsv(r.files[0]);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"t_s", "vehicle", "channel", "value"}));
    ASSERT_EQ(rows.size(), 1u + 101u + 11u + 51u);
    EXPECT_EQ(r.rows, 163u);
    std::map<std::string, int> perChannel;
    double prev = -1.0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
        const double t = num(rows[k][0]);
        EXPECT_GE(t, prev);
        prev = t;
        ++perChannel[rows[k][1] + "/" + rows[k][2]];
        num(rows[k][3]);
    }
    EXPECT_EQ(perChannel["cf1/stateEstimate.x"], 101);
    EXPECT_EQ(perChannel["cf1/setpoint.z"], 11);
    EXPECT_EQ(perChannel["cf/2 left/mocap.x"], 51);
}

TEST(CsvExport, FixedRateRangeAndKindFilter) {
    TempDir dir;
    const auto log = writeLog(dir);
    CsvExportOptions o;
    o.rate_hz = 10.0;
    o.t0_s = 0.2;
    o.t1_s = 0.8;
    o.kinds = {"telemetry"};
    const auto r = exportCsv(log, dir.path().string(), "cut", o);
    ASSERT_TRUE(r.ok) << r.error;
    const auto a = readCsv(dir.file("cut_cf1.csv"));
    EXPECT_EQ(a[0], (std::vector<std::string>{"t_s", "stateEstimate.x"}));
    ASSERT_EQ(a.size(), 1u + 7u);  // 0.2, 0.3, … 0.8
    for (std::size_t k = 1; k < a.size(); ++k) {
        EXPECT_NEAR(num(a[k][0]), 0.2 + 0.1 * (k - 1), 1e-9);
        EXPECT_NEAR(num(a[k][1]), 2.0 + 1.0 * (k - 1), 1e-4);
    }
    const auto b = readCsv(dir.file("cut_cf_2_left.csv"));
    EXPECT_EQ(b[0], (std::vector<std::string>{"t_s"}));  // no telemetry on that vehicle
}

TEST(CsvExport, PythonCsvModuleReadsEveryCellAsANumber) {
    TempDir dir;
    const auto log = writeLog(dir);
    const auto r = exportCsv(log, dir.path().string(), "py");
    ASSERT_TRUE(r.ok) << r.error;
    const std::string script = dir.file("check.py");
    {
        std::ofstream f(script);
        f << "import csv, sys\n"
             "rows = list(csv.reader(open(sys.argv[1], newline='')))\n"
             "assert rows[0][0] == 't_s', rows[0]\n"
             "n = 0\n"
             "for r in rows[1:]:\n"
             "    assert len(r) == len(rows[0]), r\n"
             "    for c in r:\n"
             "        if c != '':\n"
             "            float(c)\n"
             "            n += 1\n"
             "print(n)\n";
    }
    const std::string out = dir.file("n.txt");
    const std::string cmd = "python3 " + script + " " + r.files[0] + " > " + out;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream f(out);
    int n = 0;
    f >> n;
    EXPECT_EQ(n, 101 * 2 + 51);  // t and x on 101 rows, z held on the 51 rows with t ≥ 0.5 s
}

TEST(CsvExport, BadInputGivesAClearError) {
    TempDir dir;
    auto r = exportCsv(dir.file("missing.nslog"), dir.path().string(), "x");
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.error.empty());
    {
        std::ofstream f(dir.file("junk.nslog"));
        f << "not sqlite at all, just some text that is long enough to be a header ......";
    }
    r = exportCsv(dir.file("junk.nslog"), dir.path().string(), "x");
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.error.empty());
    const auto log = writeLog(dir);
    {
        std::ofstream f(dir.file("afile"));
        f << "x";
    }
    r = exportCsv(log, dir.file("afile/sub"), "x");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("afile"), std::string::npos) << r.error;
}
