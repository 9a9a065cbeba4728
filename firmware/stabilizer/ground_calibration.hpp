#pragma once
// The ground calibration: while the vehicle sits still on the ground with its motors off, the
// accelerometer's "up" and the motion-capture attitude are collected
// (core/calib/level_calibration), and at take-off they give the marker's roll and pitch on the body
// (q_bm), so a marker glued on a little crooked does not show as a tilt the attitude loop fights in
// the air.
#include <optional>

#include "core/calib/level_calibration.hpp"
#include "core/flight/messages.hpp"
#include "core/math/types.hpp"

namespace ns::fw {

class GroundCalibration {
public:
    LevelCalibration::Config& config() { return level_.config; }
    void reset() { level_.reset(); }

    // One tick on the ground with a fresh pose (q_mv: the marker's attitude in the world).
    void collect(const Vec3& gyro_rad_s, const Vec3& accel_m_s2, const Quat& q_mv);

    // At take-off: the marker's roll, pitch and yaw on the body (rad) when enough still samples
    // were collected, otherwise nothing (keep the configured q_bm). Starts the next collection.
    std::optional<Vec3> finish();

    // The last result, for telemetry (0 until a calibration succeeded).
    float roll_rad() const { return roll_rad_; }
    float pitch_rad() const { return pitch_rad_; }

private:
    LevelCalibration level_;
    float roll_rad_ = 0.0f;
    float pitch_rad_ = 0.0f;
};

}  // namespace ns::fw
