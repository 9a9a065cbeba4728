#include "app/station/recorder/csv_export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <system_error>

#include "app/station/recorder/log_limits.hpp"
#include "app/station/recorder/log_reader.hpp"

namespace ns::rec {

namespace {

// The log is read this many seconds at a time.
constexpr double kWindow_s = 10.0;
// Sample times closer than this are one row of a wide file (half the printed 1 µs).
constexpr double kSameTime_s = 5e-7;

void putTime(std::string& out, double t_s) {
    char buf[400];  // enough for any double in fixed notation with 6 decimals
    auto r = std::to_chars(buf, buf + sizeof buf, t_s, std::chars_format::fixed, 6);
    out.append(buf, r.ptr);
}

void putValue(std::string& out, double v) {
    char buf[64];
    // The blob holds float32: its shortest round-trip form, not the double's 17 digits.
    auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v));
    out.append(buf, r.ptr);
}

void putText(std::string& out, const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) {
        out += s;
        return;
    }
    out += '"';
    for (char c : s) {
        if (c == '"') {
            out += '"';
        }
        out += c;
    }
    out += '"';
}

bool wanted(const LogChannel& c, const CsvExportOptions& o) {
    return o.kinds.empty() || std::find(o.kinds.begin(), o.kinds.end(), c.kind) != o.kinds.end();
}

// One window's samples of a channel: [w0, w1), or [w0, w1] for the last window.
std::vector<LogSample> windowSamples(const LogReader& r, int channel, double w0, double w1,
                                     bool last) {
    auto s = r.samples(channel, w0, w1);
    if (!last) {
        s.erase(std::remove_if(s.begin(), s.end(), [&](const LogSample& x) { return x.t_s >= w1; }),
                s.end());
    }
    return s;
}

class Output {
public:
    explicit Output(const std::string& path) : path_(path), f_(path, std::ios::binary) {}
    bool ok() const { return static_cast<bool>(f_); }
    void write(std::string& buf, bool force = false) {
        if (force || buf.size() > (1u << 20)) {
            f_.write(buf.data(), static_cast<std::streamsize>(buf.size()));
            buf.clear();
        }
    }
    bool finish(std::string& buf) {
        write(buf, true);
        f_.close();
        return static_cast<bool>(f_);
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::ofstream f_;
};

struct Range {
    double t0, t1;
};

}  // namespace

std::string safeFileName(const std::string& name) {
    std::string out;
    for (char c : name) {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '_' || c == '-';
        out += keep ? c : '_';
    }
    return out.empty() ? "_" : out;
}

CsvExportResult exportCsv(const std::string& logPath, const std::string& outDir,
                          const std::string& stem, const CsvExportOptions& o) {
    CsvExportResult res;
    auto fail = [&](const std::string& why) {
        res.ok = false;
        res.error = why;
        return res;
    };
    if (!(o.rate_hz >= 0.0) || !std::isfinite(o.rate_hz)) {
        return fail("CSV export: invalid rate");
    }
    if ((o.t0_s && !std::isfinite(*o.t0_s)) || (o.t1_s && !std::isfinite(*o.t1_s))) {
        return fail("CSV export: the time range must be finite seconds");
    }
    std::unique_ptr<LogReader> reader;
    try {
        reader = std::make_unique<LogReader>(logPath);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) {
        return fail("cannot create folder '" + outDir + "': " + ec.message());
    }
    const LogTimeRange all = reader->timeRange();
    Range range{std::max(o.t0_s.value_or(all.t0_s), -kMaxLogTime_s),
                std::min(o.t1_s.value_or(all.t1_s), kMaxLogTime_s)};
    const bool empty = all.empty() || !(range.t1 >= range.t0);
    if (!empty && o.rate_hz > 0.0 && (range.t1 - range.t0) * o.rate_hz > kMaxCsvGridRows) {
        char why[200];
        std::snprintf(why, sizeof why,
                      "CSV export: %.6g s at %.6g Hz would be %.3g rows (at most %.3g); choose "
                      "a shorter range or a lower rate",
                      range.t1 - range.t0, o.rate_hz, (range.t1 - range.t0) * o.rate_hz,
                      kMaxCsvGridRows);
        return fail(why);
    }
    const std::string base = (std::filesystem::path(outDir) / stem).string();

    std::map<int, std::string> vehicleName;
    for (const auto& v : reader->vehicles()) {
        vehicleName[v.id] = v.name;
    }

    // The earliest data of `chans` at or after t (empty: none).
    auto nextData = [&](const std::vector<const LogChannel*>& chans, double t) {
        std::optional<double> next;
        for (const auto* c : chans) {
            if (const auto n = reader->nextDataTime(c->id, t); n && (!next || *n < *next)) {
                next = n;
            }
        }
        return next;
    };
    // Calls fn(w0, w1, last) for every window of the range: kWindow_s long where `chans` have
    // data, one window over each stretch without (the range is within ±kMaxLogTime_s, so
    // w0 + kWindow_s > w0 and every window moves on).
    auto forWindows = [&](const std::vector<const LogChannel*>& chans, auto&& fn) {
        if (empty) {
            return;
        }
        for (double w0 = range.t0;;) {
            double w1 = std::min(w0 + kWindow_s, range.t1);
            if (const auto next = nextData(chans, w0); !next || *next > w1) {
                w1 = next ? std::min(*next, range.t1) : range.t1;  // [w0, next) has no data
            }
            const bool last = w1 >= range.t1;
            fn(w0, w1, last);
            if (last) {
                break;
            }
            w0 = w1;
        }
    };

    if (o.layout == CsvLayout::Wide) {
        for (const auto& v : reader->vehicles()) {
            std::vector<const LogChannel*> chans;
            for (const auto& c : reader->channels()) {
                if (c.vehicle_id == v.id && wanted(c, o)) {
                    chans.push_back(&c);
                }
            }
            Output out(base + "_" + safeFileName(v.name) + ".csv");
            if (!out.ok()) {
                return fail("cannot write '" + out.path() + "'");
            }
            std::string buf = "t_s";
            for (const auto* c : chans) {
                buf += ',';
                putText(buf, c->name);
            }
            buf += '\n';
            std::vector<std::optional<double>> held(chans.size());
            uint64_t gridIndex = 0;
            forWindows(chans, [&](double w0, double w1, bool last) {
                std::vector<std::vector<LogSample>> s(chans.size());
                std::vector<double> times;
                for (std::size_t i = 0; i < chans.size(); ++i) {
                    s[i] = windowSamples(*reader, chans[i]->id, w0, w1, last);
                    if (o.rate_hz == 0.0) {
                        for (const auto& x : s[i]) {
                            times.push_back(x.t_s);
                        }
                    }
                }
                if (o.rate_hz > 0.0) {
                    // Grid times from an integer index: no drift over an hour.
                    for (;; ++gridIndex) {
                        const double t = range.t0 + static_cast<double>(gridIndex) / o.rate_hz;
                        if (last ? t > w1 : t >= w1) {
                            break;
                        }
                        times.push_back(t);
                    }
                } else {
                    // Times are t0 + a float32 offset per chunk: the same instant in two
                    // channels can differ by ~1e-8 s. One row for times closer than the
                    // printed resolution.
                    std::sort(times.begin(), times.end());
                    times.erase(std::unique(times.begin(), times.end(),
                                            [](double a, double b) { return b - a < kSameTime_s; }),
                                times.end());
                }
                std::vector<std::size_t> next(chans.size(), 0);
                for (double t : times) {
                    putTime(buf, t);
                    for (std::size_t i = 0; i < chans.size(); ++i) {
                        while (next[i] < s[i].size() && s[i][next[i]].t_s <= t + kSameTime_s) {
                            held[i] = s[i][next[i]].value;
                            ++next[i];
                        }
                        buf += ',';
                        if (held[i]) {
                            putValue(buf, *held[i]);
                        }
                    }
                    buf += '\n';
                    ++res.rows;
                    out.write(buf);
                }
            });
            if (!out.finish(buf)) {
                return fail("cannot write '" + out.path() + "'");
            }
            res.files.push_back(out.path());
        }
    } else {
        std::vector<const LogChannel*> chans;
        for (const auto& c : reader->channels()) {
            if (wanted(c, o)) {
                chans.push_back(&c);
            }
        }
        Output out(base + ".csv");
        if (!out.ok()) {
            return fail("cannot write '" + out.path() + "'");
        }
        std::string buf = "t_s,vehicle,channel,value\n";
        forWindows(chans, [&](double w0, double w1, bool last) {
            struct Row {
                double t;
                const LogChannel* c;
                double v;
            };
            std::vector<Row> rows;
            for (const auto* c : chans) {
                for (const auto& x : windowSamples(*reader, c->id, w0, w1, last)) {
                    rows.push_back({x.t_s, c, x.value});
                }
            }
            std::stable_sort(rows.begin(), rows.end(),
                             [](const Row& a, const Row& b) { return a.t < b.t; });
            for (const auto& r : rows) {
                putTime(buf, r.t);
                buf += ',';
                putText(buf, vehicleName[r.c->vehicle_id]);
                buf += ',';
                putText(buf, r.c->name);
                buf += ',';
                putValue(buf, r.v);
                buf += '\n';
                out.write(buf);
            }
            res.rows += rows.size();
        });
        if (!out.finish(buf)) {
            return fail("cannot write '" + out.path() + "'");
        }
        res.files.push_back(out.path());
    }

    if (o.events) {
        Output out(base + "_events.csv");
        if (!out.ok()) {
            return fail("cannot write '" + out.path() + "'");
        }
        std::string buf = "t_s,vehicle,kind,text\n";
        for (const auto& e : reader->events()) {
            if (e.t_s < range.t0 || e.t_s > range.t1) {
                continue;
            }
            putTime(buf, e.t_s);
            buf += ',';
            if (e.vehicle_id) {
                putText(buf, vehicleName[*e.vehicle_id]);
            }
            buf += ',';
            putText(buf, e.kind);
            buf += ',';
            putText(buf, e.text);
            buf += '\n';
            ++res.rows;
        }
        if (!out.finish(buf)) {
            return fail("cannot write '" + out.path() + "'");
        }
        res.files.push_back(out.path());
    }
    res.ok = true;
    res.warning = reader->recoveryReport();
    return res;
}

}  // namespace ns::rec
