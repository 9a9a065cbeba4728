#pragma once
// A recorded motion-capture stream played back into a station (`nanoswarm --mocap-replay LOG`,
// docs/station.md "Replaying the motion capture"): the raw frames of a flight log (table
// mocap_frames, app/recorder/mocap_frames.hpp) delivered as a MocapSource at the pace they were
// recorded, so that they take the path live frames take — the frame alignment, the tracker and
// the mocap health, the forwarding, the recorder's taps. Each frame keeps its frame number, its
// source timestamp and latency, and every body as it came, untracked ones included; `received`
// is the station's clock at delivery.
//
// The frames are read from the log 500 at a time on the source's own thread. At the end of the
// recording the thread ends: stats().last_error says so ("replay: end of the recording ..."),
// finished() turns true, and with no more frames the tracker reports every body lost.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/recorder/mocap_frames.hpp"
#include "app/station/mocap_source.hpp"
#include "app/station/roster.hpp"

namespace ns::rec {
class LogReader;
}

namespace ns::station {

// The station's frame as the log holds it, arrived at t_s (seconds since the recording began).
ns::rec::RecordedMocapFrame recordedMocapFrame(const MocapFrame& frame, double t_s);
// A recorded frame as a source delivers it (received: 0, the source stamps it).
MocapFrame replayedMocapFrame(const ns::rec::RecordedMocapFrame& frame);

// The vehicles of a log (name, uri, mocap id) as a roster: what a replay shows when no roster
// file is given. Throws RosterError when the log's vehicles do not make a valid roster.
Roster rosterOfLog(const ns::rec::LogReader& log);

struct ReplayConfig {
    std::filesystem::path log;
    double speed = 1.0;  // 2: twice as fast as recorded; 0.5: half (0.01..100)
};

class ReplayMocapSource final : public MocapSource {
public:
    explicit ReplayMocapSource(ReplayConfig config);
    ~ReplayMocapSource() override;
    ReplayMocapSource(const ReplayMocapSource&) = delete;
    ReplayMocapSource& operator=(const ReplayMocapSource&) = delete;

    // Opens the log; throws std::runtime_error with a sentence when it cannot be read or holds
    // no raw frames. Starts from the first frame.
    void start() override;
    void stop() override;
    bool running() const override { return running_.load(); }
    std::string name() const override;  // "replay of flight.nslog"

    bool finished() const { return finished_.load(); }
    uint64_t framesReplayed() const { return replayed_.load(); }
    int64_t framesInLog() const { return frames_in_log_; }

private:
    void loop();
    // Sleeps until `due` on the steady clock; false when stop() came first.
    bool waitUntil(std::chrono::steady_clock::time_point due);

    ReplayConfig config_;
    std::unique_ptr<ns::rec::LogReader> log_;
    int64_t frames_in_log_ = 0;
    std::atomic<bool> running_{false};
    std::atomic<bool> finished_{false};
    std::atomic<uint64_t> replayed_{0};
    std::mutex wait_mutex_;
    std::condition_variable wake_;
    bool stopping_ = false;  // under wait_mutex_
    std::thread thread_;
};

}  // namespace ns::station
