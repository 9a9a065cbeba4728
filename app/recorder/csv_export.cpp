#include "app/recorder/csv_export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <system_error>

#include "app/recorder/log_limits.hpp"
#include "app/recorder/log_reader.hpp"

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
    const bool kind =
        o.kinds.empty() || std::find(o.kinds.begin(), o.kinds.end(), c.kind) != o.kinds.end();
    const bool channel = o.channels.empty() ||
                         std::find(o.channels.begin(), o.channels.end(), c.id) != o.channels.end();
    return kind && channel;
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

namespace {

using ExportError = std::optional<std::string>;  // nullopt: the step succeeded

// One export: the reader, the range and the files, written by named steps.
class CsvExporter {
public:
    CsvExporter(std::unique_ptr<LogReader> reader, const CsvExportOptions& o, std::string base)
        : reader_(std::move(reader)), o_(o), base_(std::move(base)) {
        for (const auto& v : reader_->vehicles()) {
            vehicle_name_[v.id] = v.name;
        }
        const LogTimeRange all = reader_->timeRange();
        range_ = {std::max(o.t0_s.value_or(all.t0_s), -kMaxLogTime_s),
                  std::min(o.t1_s.value_or(all.t1_s), kMaxLogTime_s)};
        empty_ = all.empty() || !(range_.t1 >= range_.t0);
    }

    ExportError checkGridSize() const {
        if (empty_ || o_.rate_hz <= 0.0 ||
            (range_.t1 - range_.t0) * o_.rate_hz <= kMaxCsvGridRows) {
            return std::nullopt;
        }
        char why[200];
        std::snprintf(why, sizeof why,
                      "CSV export: %.6g s at %.6g Hz would be %.3g rows (at most %.3g); choose "
                      "a shorter range or a lower rate",
                      range_.t1 - range_.t0, o_.rate_hz, (range_.t1 - range_.t0) * o_.rate_hz,
                      kMaxCsvGridRows);
        return why;
    }

    ExportError exportWide() {
        for (const auto& v : reader_->vehicles()) {
            if (auto e = exportWideVehicle(v)) {
                return e;
            }
        }
        return std::nullopt;
    }
    ExportError exportLong();
    ExportError exportEvents();

    CsvExportResult& result() { return res_; }
    const LogReader& reader() const { return *reader_; }

private:
    std::vector<const LogChannel*> wantedChannels(std::optional<int> vehicle_id) const {
        std::vector<const LogChannel*> chans;
        for (const auto& c : reader_->channels()) {
            if ((!vehicle_id || c.vehicle_id == *vehicle_id) && wanted(c, o_)) {
                chans.push_back(&c);
            }
        }
        return chans;
    }
    // The earliest data of `chans` at or after t (empty: none).
    std::optional<double> nextData(const std::vector<const LogChannel*>& chans, double t) const {
        std::optional<double> next;
        for (const auto* c : chans) {
            if (const auto n = reader_->nextDataTime(c->id, t); n && (!next || *n < *next)) {
                next = n;
            }
        }
        return next;
    }
    // Calls fn(w0, w1, last) for every window of the range: kWindow_s long where `chans` have
    // data, one window over each stretch without (the range is within ±kMaxLogTime_s, so
    // w0 + kWindow_s > w0 and every window moves on).
    template <typename Fn>
    void forWindows(const std::vector<const LogChannel*>& chans, Fn&& fn) const {
        if (empty_) {
            return;
        }
        for (double w0 = range_.t0;;) {
            double w1 = std::min(w0 + kWindow_s, range_.t1);
            if (const auto next = nextData(chans, w0); !next || *next > w1) {
                w1 = next ? std::min(*next, range_.t1) : range_.t1;  // [w0, next) has no data
            }
            const bool last = w1 >= range_.t1;
            fn(w0, w1, last);
            if (last) {
                break;
            }
            w0 = w1;
        }
    }
    ExportError finish(Output& out, std::string& buf) {
        if (!out.finish(buf)) {
            return "cannot write '" + out.path() + "'";
        }
        res_.files.push_back(out.path());
        return std::nullopt;
    }
    ExportError exportWideVehicle(const LogVehicle& v);
    std::vector<double> wideRowTimes(const std::vector<std::vector<LogSample>>& s, double w1,
                                     bool last);

    std::unique_ptr<LogReader> reader_;
    const CsvExportOptions& o_;
    std::string base_;
    std::map<int, std::string> vehicle_name_;
    Range range_{};
    bool empty_ = true;
    uint64_t grid_index_ = 0;  // the wide grid's next row, per vehicle file
    CsvExportResult res_;
};

// The row times of one window of a wide file: the grid's, or every sample time once.
std::vector<double> CsvExporter::wideRowTimes(const std::vector<std::vector<LogSample>>& s,
                                              double w1, bool last) {
    std::vector<double> times;
    if (o_.rate_hz > 0.0) {
        // Grid times from an integer index: no drift over an hour.
        for (;; ++grid_index_) {
            const double t = range_.t0 + static_cast<double>(grid_index_) / o_.rate_hz;
            if (last ? t > w1 : t >= w1) {
                break;
            }
            times.push_back(t);
        }
        return times;
    }
    for (const auto& samples : s) {
        for (const auto& x : samples) {
            times.push_back(x.t_s);
        }
    }
    // Times are t0 + a float32 offset per chunk: the same instant in two channels can differ by
    // ~1e-8 s. One row for times closer than the printed resolution.
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(),
                            [](double a, double b) { return b - a < kSameTime_s; }),
                times.end());
    return times;
}

// One file per vehicle: a row per time, a column per channel, each holding its last value.
ExportError CsvExporter::exportWideVehicle(const LogVehicle& v) {
    const std::vector<const LogChannel*> chans = wantedChannels(v.id);
    Output out(base_ + "_" + safeFileName(v.name) + ".csv");
    if (!out.ok()) {
        return "cannot write '" + out.path() + "'";
    }
    std::string buf = "t_s";
    for (const auto* c : chans) {
        buf += ',';
        putText(buf, c->name);
    }
    buf += '\n';
    std::vector<std::optional<double>> held(chans.size());
    grid_index_ = 0;
    forWindows(chans, [&](double w0, double w1, bool last) {
        std::vector<std::vector<LogSample>> s(chans.size());
        for (std::size_t i = 0; i < chans.size(); ++i) {
            s[i] = windowSamples(*reader_, chans[i]->id, w0, w1, last);
        }
        std::vector<std::size_t> next(chans.size(), 0);
        for (double t : wideRowTimes(s, w1, last)) {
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
            ++res_.rows;
            out.write(buf);
        }
    });
    return finish(out, buf);
}

// One file: a row per sample, in time order across all channels.
ExportError CsvExporter::exportLong() {
    const std::vector<const LogChannel*> chans = wantedChannels(std::nullopt);
    Output out(base_ + ".csv");
    if (!out.ok()) {
        return "cannot write '" + out.path() + "'";
    }
    std::string buf =
        o_.unit_column ? "t_s,vehicle,channel,unit,value\n" : "t_s,vehicle,channel,value\n";
    forWindows(chans, [&](double w0, double w1, bool last) {
        struct Row {
            double t;
            const LogChannel* c;
            double v;
        };
        std::vector<Row> rows;
        for (const auto* c : chans) {
            for (const auto& x : windowSamples(*reader_, c->id, w0, w1, last)) {
                rows.push_back({x.t_s, c, x.value});
            }
        }
        std::stable_sort(rows.begin(), rows.end(),
                         [](const Row& a, const Row& b) { return a.t < b.t; });
        for (const auto& r : rows) {
            putTime(buf, r.t);
            buf += ',';
            putText(buf, vehicle_name_[r.c->vehicle_id]);
            buf += ',';
            putText(buf, r.c->name);
            buf += ',';
            if (o_.unit_column) {
                putText(buf, r.c->unit);
                buf += ',';
            }
            putValue(buf, r.v);
            buf += '\n';
            out.write(buf);
        }
        res_.rows += rows.size();
    });
    return finish(out, buf);
}

ExportError CsvExporter::exportEvents() {
    Output out(base_ + "_events.csv");
    if (!out.ok()) {
        return "cannot write '" + out.path() + "'";
    }
    std::string buf = "t_s,vehicle,kind,text\n";
    for (const auto& e : reader_->events()) {
        if (e.t_s < range_.t0 || e.t_s > range_.t1) {
            continue;
        }
        putTime(buf, e.t_s);
        buf += ',';
        if (e.vehicle_id) {
            putText(buf, vehicle_name_[*e.vehicle_id]);
        }
        buf += ',';
        putText(buf, e.kind);
        buf += ',';
        putText(buf, e.text);
        buf += '\n';
        ++res_.rows;
    }
    return finish(out, buf);
}

ExportError checkOptions(const CsvExportOptions& o) {
    if (!(o.rate_hz >= 0.0) || !std::isfinite(o.rate_hz)) {
        return "CSV export: invalid rate";
    }
    if ((o.t0_s && !std::isfinite(*o.t0_s)) || (o.t1_s && !std::isfinite(*o.t1_s))) {
        return "CSV export: the time range must be finite seconds";
    }
    return std::nullopt;
}

CsvExportResult failed(const std::string& why) {
    CsvExportResult res;
    res.ok = false;
    res.error = why;
    return res;
}

}  // namespace

CsvExportResult exportCsv(const std::string& logPath, const std::string& outDir,
                          const std::string& stem, const CsvExportOptions& o) {
    if (auto e = checkOptions(o)) {
        return failed(*e);
    }
    std::unique_ptr<LogReader> reader;
    try {
        reader = std::make_unique<LogReader>(logPath);
    } catch (const std::exception& e) {
        return failed(e.what());
    }
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) {
        return failed("cannot create folder '" + outDir + "': " + ec.message());
    }
    CsvExporter x(std::move(reader), o, (std::filesystem::path(outDir) / stem).string());
    ExportError e = x.checkGridSize();
    if (!e) {
        e = o.layout == CsvLayout::Wide ? x.exportWide() : x.exportLong();
    }
    if (!e && o.events) {
        e = x.exportEvents();
    }
    if (e) {
        CsvExportResult res = failed(*e);
        res.rows = x.result().rows;
        res.files = x.result().files;
        return res;
    }
    x.result().ok = true;
    x.result().warning = x.reader().recoveryReport();
    return x.result();
}

}  // namespace ns::rec
