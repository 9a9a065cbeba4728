#pragma once
// Roll/pitch part of the marker calibration q_bm, estimated while the vehicle sits level and
// still on the ground before take-off. The accelerometer then says where "up" is in the body
// frame (the floor is level with respect to gravity); the mocap says where the mocap frame's z
// axis is in the marker frame. q_bm is the smallest rotation (no yaw component) that makes the two
// agree, so q_bv = q_mv * q_bm (applyMarkerCalibration) tilts the body z axis onto the
// accelerometer's up.
//
// This absorbs a marker misalignment and a tilt of the mocap frame against gravity alike — the
// cause of the paper's x–y offset (section 4.1): with it, the controllers' idea of level is the
// true one. From one resting pose the two cannot be told apart, so the frame-tilt part is exact at
// the calibration heading and leaves up to twice the frame tilt at other headings; the marker part
// is exact at every heading. An accelerometer offset enters 1:1 (0.1 m/s² ≈ 0.6°).
#include "core/flight/messages.hpp"

namespace ns {

class LevelCalibration {
public:
    struct Config {
        int samples_required = 500;         // 0.5 s at 1 kHz, 5 s at 100 Hz
        float accel_tolerance_m_s2 = 0.5f;  // reject samples with |‖a‖ − g| above this (moving)
        float gyro_max_rad_s = 0.1f;        // reject samples turning faster than this
        float max_residual_rad = degToRad(0.5f);  // valid() needs the spread below this
    } config;

    LevelCalibration() = default;
    explicit LevelCalibration(const Config& c) : config(c) {}

    void reset();
    // One pair of simultaneous samples. Returns false if rejected (the vehicle is not at rest).
    bool addSample(const Vec3& accel_body_m_s2, const Quat& q_mv);
    bool addSample(const ImuSample& imu, const Quat& q_mv);

    int sampleCount() const { return n_; }
    int rejectedCount() const { return rejected_; }
    float progress() const;  // 0..1
    bool done() const { return n_ >= config.samples_required; }
    bool valid() const { return done() && residual_rad() <= config.max_residual_rad; }

    // RMS angular spread of the samples about their mean (accelerometer, mocap, combined): large
    // when the vehicle moved or the mocap jittered during the calibration.
    float accelSpread_rad() const;
    float mocapSpread_rad() const;
    float residual_rad() const;

    Vec3 upInBody() const;    // mean accelerometer direction (body frame, unit)
    Vec3 upInMarker() const;  // mean mocap-frame z axis seen in the marker frame (unit)
    // The calibration; identity until the first sample.
    Quat q_bm() const;
    float correctionAngle_rad() const;

private:
    Vec3 mean_a_ = Vec3::Zero();  // running means of unit vectors
    Vec3 mean_u_ = Vec3::Zero();
    int n_ = 0;
    int rejected_ = 0;
};

}  // namespace ns
