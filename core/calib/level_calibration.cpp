#include "core/calib/level_calibration.hpp"

#include <cmath>

namespace ns {

namespace {

// RMS angle of unit vectors about their mean direction from the mean's length R̄:
// E[1 − cos θ] = 1 − R̄ and 1 − cos θ ≈ θ²/2.
float spreadFromMean(const Vec3& mean_of_units) {
    const float r = mean_of_units.norm();
    return r >= 1.0f ? 0.0f : std::sqrt(2.0f * (1.0f - r));
}

}  // namespace

void LevelCalibration::reset() {
    mean_a_.setZero();
    mean_u_.setZero();
    n_ = 0;
    rejected_ = 0;
}

bool LevelCalibration::addSample(const ImuSample& imu, const Quat& q_mv) {
    if (!(imu.gyro_rad_s.norm() <= config.gyro_max_rad_s)) {
        ++rejected_;
        return false;
    }
    return addSample(imu.accel_m_s2, q_mv);
}

bool LevelCalibration::addSample(const Vec3& accel_body_m_s2, const Quat& q_mv) {
    const float a = accel_body_m_s2.norm();
    const float qn = q_mv.norm();
    if (!(std::fabs(a - kGravity_m_s2) <= config.accel_tolerance_m_s2) || !(qn > 0.5f)) {
        ++rejected_;
        return false;
    }
    const Vec3 a_unit = accel_body_m_s2 / a;
    // The mocap frame's z axis in marker coordinates.
    const Vec3 u = Quat(q_mv.coeffs() / qn).conjugate() * Vec3::UnitZ();
    ++n_;
    // Running means: no heap for the samples, and float-safe for thousands of them.
    const float w = 1.0f / static_cast<float>(n_);
    mean_a_ += w * (a_unit - mean_a_);
    mean_u_ += w * (u - mean_u_);
    return true;
}

float LevelCalibration::progress() const {
    if (config.samples_required <= 0) {
        return 1.0f;
    }
    const float p = static_cast<float>(n_) / static_cast<float>(config.samples_required);
    return p > 1.0f ? 1.0f : p;
}

float LevelCalibration::accelSpread_rad() const {
    return n_ > 0 ? spreadFromMean(mean_a_) : 0.0f;
}
float LevelCalibration::mocapSpread_rad() const {
    return n_ > 0 ? spreadFromMean(mean_u_) : 0.0f;
}

float LevelCalibration::residual_rad() const {
    const float a = accelSpread_rad(), m = mocapSpread_rad();
    return std::sqrt(a * a + m * m);
}

Vec3 LevelCalibration::upInBody() const {
    return n_ > 0 ? Vec3(mean_a_.normalized()) : Vec3::UnitZ();
}

Vec3 LevelCalibration::upInMarker() const {
    return n_ > 0 ? Vec3(mean_u_.normalized()) : Vec3::UnitZ();
}

Quat LevelCalibration::q_bm() const {
    if (n_ == 0) {
        return Quat::Identity();
    }
    // Wanted: q_bv⁻¹ e_z = â (the estimated body sees "up" where the accelerometer does). With
    // q_bv = q_mv q_bm that is q_bm⁻¹ u = â, i.e. q_bm turns â onto u; the shortest such rotation
    // has its axis along â × u, perpendicular to body z, so it carries no yaw.
    return Quat::FromTwoVectors(upInBody(), upInMarker()).normalized();
}

float LevelCalibration::correctionAngle_rad() const {
    const Quat q = q_bm();
    return 2.0f * std::atan2(q.vec().norm(), std::fabs(q.w()));
}

}  // namespace ns
