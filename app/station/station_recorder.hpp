#pragma once
// The station's flight recorder: everything the station sees and does, for every vehicle, into
// one flight log per recording (docs/recorder.md, docs/log-format.md) through ns::rec::LogWriter.
//
//   telemetry  every sample of the TelemetryHub (station time from the per-link clock map)
//   mocap      every frame going to the vehicles (mocap.x/y/z, mocap.qw/qx/qy/qz = q_mv), and
//              every raw frame as the source gave it, all bodies (table mocap_frames)
//   setpoint   every setpoint streamed (setpoint.x/y/z, vx/vy/vz, ax/ay/az, yaw)
//   gamepad    the sticks (gamepad.x/y/z/yaw) on the vehicle the manual pilot flies
//   params     every value a vehicle confirmed after a write
//   events     takeoff, landing, collision, estop, link_lost, link_up, mode, and the station's
//              own messages as note
//
// Auto-record: a recording starts when any vehicle starts flying and stops `auto_stop_after_s`
// after all have landed. A manual start is only ended by a manual stop; a manual stop during
// an auto recording is respected until every vehicle has landed.
//
// Threads. The telemetry and mocap paths and onTick() only enqueue into the writer (no disk);
// start() creates the file on the caller's thread, and a stop hands the final commit to a
// closer thread, so the engine's thread never waits for a disk. Every member is thread-safe.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/recorder/log_writer.hpp"
#include "app/station/station_engine.hpp"

namespace ns::station {

struct RecorderConfig {
    std::filesystem::path folder;  // empty: defaultRecordingsFolder()
    bool auto_record = true;
    double auto_stop_after_s = 5.0;  // after the last vehicle has landed
    double commit_interval_s = 0.5;
};

// QStandardPaths' AppDataLocation + "/recordings".
std::filesystem::path defaultRecordingsFolder();

struct RecorderInfo {
    bool recording = false;
    bool automatic = false;  // started by auto-record
    std::string file;        // the current (or last) recording's path
    double elapsed_s = 0.0;  // of the current recording
    uint64_t samples = 0;    // queued so far in the current recording
    std::string error;       // the last error (create failed, disk full, ...), empty if none
};

class StationRecorder {
public:
    StationRecorder(StationEngine& engine, RecorderConfig config = {});
    ~StationRecorder();  // stops (the file is closed cleanly) and removes its taps
    StationRecorder(const StationRecorder&) = delete;
    StationRecorder& operator=(const StationRecorder&) = delete;

    // A new file named by local date-time in the folder. False (and info().error) on failure.
    bool start();
    void stop();
    void setAutoRecord(bool on);
    bool autoRecord() const;
    void setAutoStopAfter(double seconds);
    const std::filesystem::path& folder() const { return config_.folder; }

    // After every engine tick (Station::statusUpdated, or a lockstep driver): status-derived
    // events, the streamed setpoints, the sticks, auto-record.
    void onTick();

    RecorderInfo info() const;
    // Blocks until the current recording's queue is on disk (tests).
    void flush();
    // Waits for the closer threads of stopped recordings (tests; the destructor does it).
    void waitClosed();
    // The engine is being (or was) destroyed before this recorder: from now on nothing here
    // touches it (the destructor still closes the file, with the last tick's time as its end).
    void detachEngine();

private:
    struct Session;
    struct VehicleTrack {
        std::optional<PilotMode> mode;
        std::optional<ns::FlightState> fsm;
        std::optional<ns::radio::LinkState> link;
        uint64_t setpoints_sent = 0;
        std::map<std::string, double> event_counters;  // firmware event.* log variables
        std::optional<bool> mocap_lost;
    };

    bool startLocked(bool automatic);
    void stopLocked();
    double t(Nanos station) const;  // seconds since the recording started
    void onTelemetry(const TelemetryHub::Batch& batch);
    void onMocap(const MocapFrame& frame);
    // Every frame as the source gave it (table mocap_frames): what a replay plays back.
    void onRawMocap(const MocapFrame& frame);
    void onParam(const std::string& vehicle, const std::string& param, double value);
    void trackStatus(const VehicleStatus& s, VehicleTrack& track, double now_s, bool first);
    // The status's mocap figures as channels (mocap.age, .rate, .latency, .tracked), and a note
    // when the body is lost or found again.
    void trackMocapHealth(const VehicleStatus& s, VehicleTrack& track, double now_s);
    int vehicleId(const std::string& name) const;
    Nanos engineNow() const;  // under mutex_

    StationEngine& engine_;
    RecorderConfig config_;
    TelemetryHub::Token telemetry_token_ = 0;

    mutable std::mutex mutex_;
    bool engine_gone_ = false;
    Nanos last_now_{0};  // the engine's clock at the last onTick()
    std::unique_ptr<Session> session_;
    bool suppress_auto_ = false;  // a manual stop while flying: no auto start until all landed
    std::optional<double> all_landed_since_s_;
    RecorderInfo last_;
    std::vector<std::thread> closers_;
};

}  // namespace ns::station
