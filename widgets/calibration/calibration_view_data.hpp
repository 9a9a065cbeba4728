#pragma once
// Plain data the calibration wizard shows (docs/calibration.md). The app fills it from the
// station's procedure; the widgets never see the station.
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace ns::widgets {

enum class CalibrationKind {
    Marker,          // q_bm of the selected vehicles (and the frame tilt from the same run)
    FrameAlignment,  // the mocap frame against gravity only
};

enum class CalibrationPhase {
    Preparing,  // starting telemetry
    StillBefore,
    TakingOff,
    Motion,
    Landing,
    Settling,
    StillAfter,
};

struct CalibrationProgressData {
    CalibrationPhase phase = CalibrationPhase::Preparing;
    double phase_fraction = 0.0;  // 0..1
    double overall = 0.0;        // 0..1
    std::optional<double> live_residual_deg;
    int imu_samples = 0;
    int mocap_frames = 0;
};

struct CalibrationVehicleResult {
    QString vehicle;
    bool valid = false;
    double angle_deg = 0.0;   // size of the new q_bm
    double change_deg = 0.0;  // against the one in use
    double residual_deg = 0.0;
    double confidence_deg = 0.0;  // 1σ, worst axis
    QString problem;              // why not valid (English from the engine)
    // The new q_bm itself, [w, x, y, z] (docs: quaternions are written w first), and as roll,
    // pitch, yaw: the angle alone does not say which way the markers sit.
    std::array<double, 4> q_bm_wxyz{1.0, 0.0, 0.0, 0.0};
    std::array<double, 3> q_bm_rpy_deg{0.0, 0.0, 0.0};
};

struct CalibrationFrameResult {
    bool estimated = false;
    bool valid = false;
    double tilt_deg = 0.0;
    double residual_deg = 0.0;
    double confidence_deg = 0.0;
    double observability = 0.0;  // 0..1
    QString problem;
};

struct CalibrationResultData {
    std::vector<CalibrationVehicleResult> vehicles;
    CalibrationFrameResult frame;
    bool anythingToApply() const;
};

}  // namespace ns::widgets
