#pragma once
// CSV export of a flight log (docs/recorder.md has the formats). Plain C++, no Qt.
//
// Both layouts: a header row, comma separated, '.' decimal point, no thousands separators
// (locale-independent std::to_chars), RFC 4180 quoting for text. Time is t_s (station seconds
// since the recording started), 6 decimals; values are the stored float32, shortest form.
//
//   Wide (one file per vehicle, for PlotJuggler and pandas): `t_s` first, then one column per
//   channel of that vehicle. Rows are the union of the channels' sample times (or a fixed rate);
//   every cell holds the channel's latest sample at or before the row's time (sample-and-hold).
//   Before a channel's first sample its cells are empty (pandas reads NaN, PlotJuggler skips
//   them); nothing is invented backwards in time.
//   Long (one file for all vehicles, tidy data for pandas): `t_s,vehicle,channel,value`, one row
//   per sample, in time order; with unit_column `t_s,vehicle,channel,unit,value`.
//   Events go to a separate file in both layouts: `t_s,vehicle,kind,text`.
//
// The log is read in time windows, so memory stays bounded on an hour-long file; a stretch
// without data is one window however long, so the work follows the data, not the time span
// (a stray time of 1e6 s costs two windows, not 100 000). A requested range must be finite; it
// is clamped to ±kMaxLogTime_s (log_limits.hpp), beyond which the reader holds no data.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ns::rec {

enum class CsvLayout : uint8_t { Wide, Long };

struct CsvExportOptions {
    CsvLayout layout = CsvLayout::Wide;
    std::optional<double> t0_s, t1_s;  // the exported range; default: the whole log
    // Wide only: rows at this fixed rate instead of at every sample time (0: every sample time).
    double rate_hz = 0.0;
    std::vector<std::string> kinds;  // channel kinds to export (telemetry, mocap, …); empty: all
    std::vector<int> channels;       // channel ids to export (a viewer panel's series); empty: all
    // Long only: a `unit` column after `channel` (the channel's unit as recorded, may be empty).
    bool unit_column = false;
    bool events = true;              // also write the events file
};

struct CsvExportResult {
    bool ok = false;
    std::string error;               // one line when !ok
    std::vector<std::string> files;  // written, in order (vehicles by id, then events)
    uint64_t rows = 0;               // data rows over all files (header rows not counted)
    // The log's LogReader::recoveryReport(): what of a damaged file could not be exported
    // (empty for an intact file). Show it to the user.
    std::string warning;
};

// A fixed-rate wide export of more rows than this is refused (choose a shorter range or a
// lower rate) rather than filling the disk.
inline constexpr double kMaxCsvGridRows = 1e8;

// Writes into `outDir` (created if missing) files named `<stem>_<vehicle>.csv` (wide) or
// `<stem>.csv` (long), plus `<stem>_events.csv`. Vehicle names are made file-name safe.
CsvExportResult exportCsv(const std::string& logPath, const std::string& outDir,
                          const std::string& stem, const CsvExportOptions& options = {});

// The file-name-safe form of a vehicle name: [A-Za-z0-9_-] kept, everything else '_'.
std::string safeFileName(const std::string& name);

}  // namespace ns::rec
