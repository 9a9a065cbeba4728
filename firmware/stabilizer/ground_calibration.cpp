#include "firmware/stabilizer/ground_calibration.hpp"

#include "core/math/quaternion.hpp"

namespace ns::fw {

void GroundCalibration::collect(const Vec3& gyro_rad_s, const Vec3& accel_m_s2, const Quat& q_mv) {
    ImuSample sample;
    sample.gyro_rad_s = gyro_rad_s;
    sample.accel_m_s2 = accel_m_s2;
    level_.addSample(sample, q_mv);
}

std::optional<Vec3> GroundCalibration::finish() {
    if (!level_.valid()) {
        level_.reset();
        return std::nullopt;
    }
    const Vec3 rpy = quatToEuler(level_.q_bm());
    roll_rad_ = rpy.x();
    pitch_rad_ = rpy.y();
    level_.reset();
    return rpy;
}

}  // namespace ns::fw
