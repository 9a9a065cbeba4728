#pragma once
// Limits of the flight-log format (docs/log-format.md) that the writer keeps and the reader
// checks, so that no stored time can make a loop over a time range run for ever.

namespace ns::rec {

// A log time t_s (seconds since the recording started) lies within ±kMaxLogTime_s (about 116
// days). The writer rejects a sample, event or parameter change outside it (counted like a NaN);
// the reader skips a chunk or event outside it as damaged (counted and reported), so the time
// range the viewer, the CSV export and --render walk is at most 2e7 s wide.
inline constexpr double kMaxLogTime_s = 1e7;

// True for a finite time within ±kMaxLogTime_s.
constexpr bool plausibleLogTime(double t_s) {
    return t_s >= -kMaxLogTime_s && t_s <= kMaxLogTime_s;  // false for NaN
}

}  // namespace ns::rec
