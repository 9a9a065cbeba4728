#pragma once
// The calibration wizard's engine side (docs/calibration.md): marker calibration q_bm per
// vehicle and the mocap frame's alignment to gravity, as one state machine driven on the station
// engine's thread.
//
//   StartingTelemetry  an extra 100 Hz log block acc.x/y/z, gyro.x/y/z on every vehicle
//   StillBefore        landed and still: accelerometer, gyro (its bias) and mocap for still_s
//   TakingOff          the station's take-off to height_m
//   Motion             rocking along x, y and the diagonals (tilting the vehicles ≈ 14°) and
//                      two quarter turns; it ends 180° from the start heading
//   Landing, Settling  the station's landing, then a pause
//   StillAfter         still again, now at the other heading (frame alignment needs both)
//   Result             estimates ready (report()); accept() applies them, cancel() drops them
//
// Marker calibration: every mocap frame of the motion against the integrated gyro, in 2 s
// windows, one batch fit of q_bm, the telemetry-to-mocap lag and the gyro bias
// (calibration_marker_fit.hpp), with a confidence from the data's own scatter. Frame alignment: the
// still phases' accelerometers rotated into I_V with the new q_bm (core/calib/frame_alignment.hpp).
//
// Threads: construct, start(), tick(), accept() and cancel() on the engine's thread (a GUI uses
// Station::invoke). progress() and report() are thread-safe. Mocap frames are taken on the mocap
// thread through the engine's mocap observer (one procedure at a time).
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/station/calibration_marker_fit.hpp"
#include "app/station/station_engine.hpp"
#include "core/calib/marker_calibration.hpp"

namespace ns::station {

// The log variables the procedures need (acc.x/y/z, gyro.x/y/z: the vehicle's filtered IMU).
const std::vector<std::string>& calibrationTelemetryVariables();

struct CalibrationOptions {
    std::vector<std::string> vehicles;  // empty: every enabled vehicle
    bool marker = true;                 // estimate q_bm (needs the tilting moves)
    bool frame = true;                  // estimate the mocap frame's tilt
    double still_s = 3.0;
    float height_m = 0.8f;
    // The tilting motion (docs/calibration.md): rocking back and forth along a horizontal
    // direction, rest to rest, with this amplitude and peak acceleration (≈ 14° of tilt), this
    // many cycles per direction.
    float rock_amplitude_m = 0.1f;
    double rock_accel_m_s2 = 2.5;
    int rock_cycles = 3;
    // The vehicles' setpoint filter (posFilt.lamSp, eq. 18; the paper's Λ = 5 rad/s would
    // smooth the rocking to 6° of tilt) during the motion; the old value comes back before the
    // landing, and on cancel or failure. 0: leave it.
    double setpoint_lambda_rad_s = 20.0;
    double window_s = 3.0;      // the fit's windows (calibration_marker_fit.hpp)
    int cluster_windows = 1;    // windows per cluster of its robust confidence
    double max_lag_s = 0.08;    // searched telemetry-to-mocap time offset, ±
    double max_sigma_deg = 0.2;  // a result is valid only if its worst 1σ is below this
    double settle_s = 1.5;      // after the landing, before the second still phase
    double stage_timeout_s = 25.0;
    uint16_t telemetry_period_ms = 10;
    // On accept: save the roster (q_bm) and the frame correction there, if set.
    std::string roster_path;
    std::string frame_correction_path;
};

enum class CalibrationStage : uint8_t {
    Idle,
    StartingTelemetry,
    StillBefore,
    TakingOff,
    Motion,
    Landing,
    Settling,
    StillAfter,
    Result,  // estimates ready: accept() or cancel()
    Applying,
    Done,
    Cancelled,
    Failed,
};
const char* toString(CalibrationStage s);

struct CalibrationProgress {
    CalibrationStage stage = CalibrationStage::Idle;
    double stage_fraction = 0.0;  // 0..1 within the stage (timed stages)
    double overall = 0.0;        // 0..1
    std::size_t imu_samples = 0;
    std::size_t mocap_frames = 0;
    std::optional<double> live_residual_deg;  // marker fit so far (worst vehicle)
    std::string detail;                      // English; for logs (the wizard shows its own text)
    std::string error;                       // Failed: why
};

struct VehicleCalibrationResult {
    std::string vehicle;
    bool valid = false;
    ns::Quat q_bm = ns::Quat::Identity();
    ns::Quat previous_q_bm = ns::Quat::Identity();
    bool had_previous = false;
    double change_deg = 0.0;      // new against previous (identity if none)
    double angle_deg = 0.0;       // size of q_bm
    double residual_deg = 0.0;    // RMS attitude misfit per mocap frame
    double confidence_deg = 0.0;  // 1σ of the worst-determined direction
    double sigma_roll_deg = 0.0, sigma_pitch_deg = 0.0, sigma_yaw_deg = 0.0;
    double lag_ms = 0.0;  // telemetry-to-mocap offset found
    double lag_sigma_ms = 0.0;
    // The two confidences the reported one is the larger of: Cramér–Rao from the residual,
    // and the robust one from the scatter between clusters of windows (worst direction).
    double crb_sigma_deg = 0.0, robust_sigma_deg = 0.0;
    double gravity_disagreement_deg = 0.0;
    int pairs = 0;     // mocap frames used
    int rejected = 0;  // mocap frames dropped as glitches
    int still_samples = 0;
    ns::Vec3 accel_body_term_m_s2 = ns::Vec3::Zero();  // from the frame alignment
    std::string problem;                             // why not valid
};

struct FrameAlignmentReport {
    bool estimated = false;
    bool valid = false;
    ns::Quat q_correction = ns::Quat::Identity();  // the total one to apply (previous included)
    ns::Quat previous = ns::Quat::Identity();
    double tilt_deg = 0.0;        // of the frame as seen before this run's correction
    double residual_deg = 0.0;    // RMS accelerometer fit residual over g
    double confidence_deg = 0.0;  // 1σ, worst axis
    double observability = 0.0;   // 0..1 (docs/calibration.md)
    int vehicles = 0;
    int samples = 0;
    std::string problem;
};

struct CalibrationReport {
    std::vector<VehicleCalibrationResult> vehicles;
    FrameAlignmentReport frame;
    bool anythingToApply() const;
};

class CalibrationProcedure {
public:
    CalibrationProcedure(StationEngine& engine, CalibrationOptions options);
    ~CalibrationProcedure();
    CalibrationProcedure(const CalibrationProcedure&) = delete;
    CalibrationProcedure& operator=(const CalibrationProcedure&) = delete;

    // Checks (vehicles connected, landed, tracked) and begins. Refusals name the vehicle.
    CommandResult start();
    // After every engine tick.
    void tick();
    // Result stage: applies the valid parts (q_bm to the station and vehicle, the frame
    // correction, saves if paths were given). `done` on the engine's thread.
    CommandResult accept(std::function<void(CommandResult)> done = {});
    // Any stage: lands vehicles this procedure flew, drops the data.
    void cancel();

    CalibrationProgress progress() const;
    std::optional<CalibrationReport> report() const;
    bool finished() const;

    // The estimates from the data so far (also used by tick() for the live residual).
    CalibrationReport estimate() const;

private:
    struct ImuSample {
        double t_s = 0.0;
        ns::Vec3 acc = ns::Vec3::Zero();
        ns::Vec3 gyro = ns::Vec3::Zero();
    };
    struct Partial {
        double t_s = 0.0;
        double v[6] = {0, 0, 0, 0, 0, 0};
        unsigned mask = 0;
    };
    struct PoseAt {
        double t_s = 0.0;
        ns::Quat q_mv = ns::Quat::Identity();
    };
    struct Track {
        std::string name;
        std::size_t index = 0;  // station vehicle index
        int32_t body = 0;
        std::vector<ImuSample> imu;
        std::map<uint64_t, Partial> partial;
        std::vector<PoseAt> poses;
        ns::Vec3 home = ns::Vec3::Zero();
        float yaw0_rad = 0.0f;
        bool telemetry_started = false;
        std::optional<double> lambda0;  // posFilt.lamSp before the motion (once read)
        bool lambda_asked = false;      // the motion's value sent
        bool lambda_set = false;        // and confirmed
    };
    struct Interval {
        double begin_s = 0.0, end_s = -1.0;  // empty until the stage has run
        bool contains(double t_s) const { return t_s >= begin_s && t_s <= end_s; }
    };

    void enter(CalibrationStage s);
    void landAndDetach();
    void setLambda(bool motion);  // the motion's setpoint filter, or back to the old one
    bool lambdaReady(double now) const;
    void fail(const std::string& why);
    void drainMocap();
    void onTelemetry(const TelemetryHub::Batch& batch);
    bool allModes(PilotMode m) const;
    bool commandLeg();
    std::vector<std::string> trackNames() const;

    // The steps of start(): the vehicles (all refused if one is not ready), the engine's
    // telemetry and mocap feeds, the IMU log blocks, the setpoint filters to restore later.
    CommandResult chooseTracks();
    void attachToEngine();
    CommandResult startImuTelemetry();
    void readOldLambdas();

    // The steps of tick(). The tick... functions returning bool return false when they failed
    // the procedure (fail() has then set the progress).
    std::optional<std::string> lostVehicle() const;  // why the run cannot go on, if so
    bool stageTimedOut(double in_stage) const;
    double stageFraction(double in_stage) const;
    bool advanceStage(double now, double in_stage);
    void tickStartingTelemetry();
    bool tickStillBefore(double now, double in_stage);
    void tickTakingOff();
    bool tickMotion(double now);
    void updateLiveResidual(double now);
    void tickLanding();
    void tickSettling(double in_stage);
    void tickStillAfter(double now, double in_stage);
    void publishProgress(double fraction);

    // The steps of estimateMarker().
    bool isStill(double t_s) const;  // in either still phase
    ns::MarkerCalibration stillPhases(const Track& t) const;
    MarkerFitResult fitMotion(const Track& t, const ns::Vec3& gyroBias_rad_s, bool live) const;
    void judgeMarkerFit(const MarkerFitResult& fit, const ns::MarkerCalibration& still,
                        VehicleCalibrationResult& out) const;
    std::optional<ns::Quat> poseAt(const Track& t, double t_s) const;
    VehicleCalibrationResult estimateMarker(const Track& t, ns::Quat* q_bm_used,
                                            bool live = false) const;
    double seconds() const;

    StationEngine& engine_;
    CalibrationOptions options_;
    std::vector<Track> tracks_;
    TelemetryHub::Token token_ = 0;
    bool subscribed_ = false;
    bool flew_ = false;
    std::optional<double> lambda_asked_s_;  // when the motion's filter was sent
    // Parameter replies may come after the procedure is gone: they check this first.
    std::shared_ptr<int> alive_ = std::make_shared<int>(0);

    CalibrationStage stage_ = CalibrationStage::Idle;
    double stage_start_s_ = 0.0;
    Interval still_before_, motion_, still_after_;
    std::size_t leg_ = 0;
    double leg_sent_s_ = -1.0;
    double last_live_s_ = 0.0;
    std::optional<double> live_residual_deg_;
    std::optional<CalibrationReport> report_;
    std::string error_;

    // Mocap thread → engine thread.
    struct MocapInbox {
        std::mutex mutex;
        std::vector<std::pair<double, MocapFrame>> frames;
        std::size_t count = 0;
    };
    std::shared_ptr<MocapInbox> inbox_ = std::make_shared<MocapInbox>();

    mutable std::mutex state_mutex_;  // progress_, report_ copies for other threads
    CalibrationProgress progress_;
};

}  // namespace ns::station
