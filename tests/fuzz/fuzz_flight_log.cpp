// The flight-log reader and the CSV export (app/recorder/log_reader.cpp, csv_export.cpp)
// on damaged files. A small valid log is written once at start-up with the recorder's own
// LogWriter; each input then damages a copy of it (records of 4 bytes: op, offset hi, offset
// lo, value: set or xor a byte, overwrite 8 bytes, or truncate there), or, if its first byte is
// below 8, is the file itself. Whatever the file holds, opening it either throws a
// std::exception or gives a reader whose queries and exports finish and never crash.
#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#include "app/recorder/csv_export.hpp"
#include "app/recorder/log_reader.hpp"
#include "app/recorder/log_writer.hpp"
#include "fuzz_file_common.hpp"

namespace {

std::vector<uint8_t> makeBaseLog() {
    const std::filesystem::path p = ns::fuzz::scratchDir() / "base.nslog";
    ns::rec::WriterOptions o;
    o.max_chunk_samples = 64;
    o.source = "sim";
    std::string error;
    auto w = ns::rec::LogWriter::create(p.string(), o, &error);
    ns::fuzz::require(w != nullptr);
    const int v0 = w->addVehicle({"cf1", "radio://0/80/2M/E7E7E7E701", 1});
    const int v1 = w->addVehicle({"cf2", "udp://127.0.0.1:19850", std::nullopt});
    const int z = w->channel(v0, "stateEstimate.z", "m", ns::rec::ChannelKind::Telemetry);
    const int x = w->channel(v0, "mocap.x", "m", ns::rec::ChannelKind::Mocap);
    const int s = w->channel(v1, "setpoint.z", "m", ns::rec::ChannelKind::Setpoint);
    for (int i = 0; i < 400; ++i) {
        const double t = i * 0.01;
        w->sample(z, t, std::sin(t));
        w->sample(x, t, 0.5 * t);
        if (i % 4 == 0) {
            w->sample(s, t, 1.0);
        }
    }
    w->event(0.5, v0, "takeoff", "to 1 m");
    w->event(3.0, v1, "land");
    w->param(1.0, v0, "posCtl.kpX", 2.0);
    w->setMeta("scenario", "hover");
    w->close(4.0);
    w.reset();
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::vector<uint8_t> damaged(const std::vector<uint8_t>& base, const uint8_t* data,
                             std::size_t size) {
    if (size > 0 && data[0] < 8) {
        return {data + 1, data + size};
    }
    std::vector<uint8_t> file = base;
    for (std::size_t i = 1; i + 4 <= size && !file.empty(); i += 4) {
        const std::size_t at = ((std::size_t{data[i + 1]} << 8) | data[i + 2]) * file.size() >> 16;
        const uint8_t v = data[i + 3];
        switch (data[i] & 3) {
            case 0:
                file[at] = v;
                break;
            case 1:
                file[at] ^= v;
                break;
            case 2:
                for (std::size_t k = at; k < at + 8 && k < file.size(); ++k) {
                    file[k] = v;
                }
                break;
            default:
                file.resize(at);
                break;
        }
    }
    return file;
}

void query(const ns::rec::LogReader& r) {
    const ns::rec::LogTimeRange range = r.timeRange();
    (void)r.vehicles();
    (void)r.events();
    (void)r.params();
    (void)r.damageReport();
    int n = 0;
    for (const ns::rec::LogChannel& c : r.channels()) {
        if (++n > 8) {
            break;
        }
        const auto samples = r.samples(c.id, range.t0_s, range.t1_s);
        (void)r.sampleCount(c.id, range.t0_s, range.t1_s);
        (void)r.overview(c.id, range.t0_s, range.t1_s, 64);
        (void)samples;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    static const std::vector<uint8_t> base = makeBaseLog();
    const std::vector<uint8_t> file = damaged(base, data, size);
    const std::filesystem::path p = ns::fuzz::writeInput("input.nslog", file.data(), file.size());
    std::error_code ec;
    std::filesystem::remove(ns::fuzz::scratchDir() / "input.nslog-journal", ec);
    std::filesystem::remove(ns::fuzz::scratchDir() / "input.nslog-wal", ec);
    try {
        const ns::rec::LogReader r(p.string());
        query(r);
    } catch (const std::exception& e) {
        ns::fuzz::require(e.what() != nullptr);
    }
    const std::string out = (ns::fuzz::scratchDir() / "csv").string();
    for (const ns::rec::CsvLayout layout : {ns::rec::CsvLayout::Wide, ns::rec::CsvLayout::Long}) {
        ns::rec::CsvExportOptions o;
        o.layout = layout;
        try {
            const ns::rec::CsvExportResult res = ns::rec::exportCsv(p.string(), out, "f", o);
            ns::fuzz::require(res.ok || !res.error.empty());
        } catch (const std::exception& e) {
            ns::fuzz::require(e.what() != nullptr);
        }
    }
    return 0;
}
