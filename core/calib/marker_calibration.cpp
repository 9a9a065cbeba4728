#include "core/calib/marker_calibration.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/math/quaternion.hpp"

namespace ns {

// --- RotationMatcher ----------------------------------------------------------------------------

void RotationMatcher::reset() {
    b_.setZero();
    s_.setZero();
    sum_rr_ = sum_bb_ = sum_br_ = sum_w_ = 0.0f;
    n_ = 0;
}

void RotationMatcher::add(const Vec3& r, const Vec3& b, float weight) {
    if (!(weight > 0.0f) || !r.allFinite() || !b.allFinite()) {
        return;
    }
    b_ += weight * b * r.transpose();
    s_ += weight * r * r.transpose();
    sum_rr_ += weight * r.squaredNorm();
    sum_bb_ += weight * b.squaredNorm();
    sum_br_ += weight * b.norm() * r.norm();
    sum_w_ += weight;
    ++n_;
}

RotationFit RotationMatcher::solve() const {
    RotationFit fit;
    fit.pairs = n_;
    if (n_ == 0 || !(sum_rr_ > 0.0f)) {
        return fit;
    }
    // Davenport: max Σ w bᵀ R(q) r = qᵀ K q over unit q (w first), with
    // K = [[tr B, zᵀ], [z, B + Bᵀ − tr B · I]], z = Σ w r × b.
    const float sigma = b_.trace();
    const Vec3 z(b_(2, 1) - b_(1, 2), b_(0, 2) - b_(2, 0), b_(1, 0) - b_(0, 1));
    Mat4 K;
    K(0, 0) = sigma;
    K.block<1, 3>(0, 1) = z.transpose();
    K.block<3, 1>(1, 0) = z;
    K.block<3, 3>(1, 1) = b_ + b_.transpose() - sigma * Mat3::Identity();
    const Eigen::SelfAdjointEigenSolver<Mat4> eig(K);
    if (eig.info() != Eigen::Success) {
        return fit;
    }
    const Vec4 v = eig.eigenvectors().col(3);  // eigenvalues ascend
    fit.q = Quat(v[0], v[1], v[2], v[3]).normalized();
    if (fit.q.w() < 0.0f) {
        fit.q.coeffs() = -fit.q.coeffs();
    }
    const float lambda = eig.eigenvalues()[3];
    fit.eigen_gap = sum_br_ > 0.0f ? (lambda - eig.eigenvalues()[2]) / sum_br_ : 0.0f;

    // Σ w|b − R r|² = Σ w|b|² + Σ w|r|² − 2λ.
    float sse = sum_bb_ + sum_rr_ - 2.0f * lambda;
    sse = sse > 0.0f ? sse : 0.0f;
    fit.residual_rad = std::sqrt(sse / sum_rr_);

    // A small rotation δ of the estimate changes the misfit by R (δ × r), so the information
    // about δ is Σ w (|r|² I − r rᵀ) / σ², σ² the per-component noise from the residual.
    const Mat3 info = sum_rr_ * Mat3::Identity() - s_;
    const Eigen::SelfAdjointEigenSolver<Mat3> ie(info);
    fit.excitation = ie.info() == Eigen::Success ? ie.eigenvalues()[0] / sum_rr_ : 0.0f;
    const int dof = 3 * n_ - 3;
    if (dof > 0 && ie.info() == Eigen::Success) {
        const float noise_var = sse / static_cast<float>(dof) * static_cast<float>(n_) / sum_w_;
        // Covariance σ² info⁻¹ through the eigenbasis, so an unexcited direction gets a large
        // σ of its own without spoiling the others.
        const float floor = 1e-9f * sum_rr_;
        for (int axis = 0; axis < 3; ++axis) {
            float var = 0.0f;
            for (int k = 0; k < 3; ++k) {
                const float lambda = ie.eigenvalues()[k];
                const float v = ie.eigenvectors()(axis, k);
                var += v * v * (lambda > floor ? noise_var / lambda : kPi * kPi);
            }
            const float sd = std::sqrt(var);
            fit.sigma_rad[axis] = sd < kPi ? sd : kPi;
        }
    }
    return fit;
}

// --- MarkerCalibration --------------------------------------------------------------------------

void MarkerCalibration::reset() {
    rates_.reset();
    gyro_mean_.setZero();
    up_body_.setZero();
    up_marker_.setZero();
    still_n_ = 0;
}

bool MarkerCalibration::addStill(const Vec3& accel_body_m_s2, const Vec3& gyro_body_rad_s,
                                 const Quat& q_mv) {
    const float a = accel_body_m_s2.norm();
    const float qn = q_mv.norm();
    if (!(gyro_body_rad_s.norm() <= config.still_gyro_max_rad_s) ||
        !(std::fabs(a - kGravity_m_s2) <= config.accel_tolerance_m_s2) || !(qn > 0.5f)) {
        return false;
    }
    ++still_n_;
    const float w = 1.0f / static_cast<float>(still_n_);
    gyro_mean_ += w * (gyro_body_rad_s - gyro_mean_);
    up_body_ += w * (accel_body_m_s2 / a - up_body_);
    const Vec3 u = Quat(q_mv.coeffs() / qn).conjugate() * Vec3::UnitZ();
    up_marker_ += w * (u - up_marker_);
    return true;
}

Vec3 MarkerCalibration::gyroBias_rad_s() const {
    return gyro_mean_;
}

bool MarkerCalibration::addRotation(const Vec3& body_rotation_rad, const Quat& q_mv_start,
                                    const Quat& q_mv_end) {
    const float angle = body_rotation_rad.norm();
    if (!(angle >= config.min_rotation_rad) || !(angle <= config.max_rotation_rad) ||
        !(q_mv_start.norm() > 0.5f) || !(q_mv_end.norm() > 0.5f)) {
        return false;
    }
    // The marker's own rotation over the interval, in marker coordinates.
    const Quat dq_m = (q_mv_start.normalized().conjugate() * q_mv_end.normalized()).normalized();
    rates_.add(body_rotation_rad, quatToRotationVector(dq_m));
    return true;
}

MarkerCalibrationResult MarkerCalibration::estimate() const {
    MarkerCalibrationResult r;
    r.fit = rates_.solve();
    r.q_bm = r.fit.q;
    r.gyro_bias_rad_s = gyro_mean_;
    r.still_samples = still_n_;
    if (still_n_ > 0) {
        // The gravity estimate in LevelCalibration's way: q_bm⁻¹ turns the marker's up onto
        // the accelerometer's.
        r.gravity_q_bm = Quat::FromTwoVectors(up_body_.normalized(), up_marker_.normalized());
        const Vec3 z_fit = r.q_bm * Vec3::UnitZ();
        const Vec3 z_grav = r.gravity_q_bm * Vec3::UnitZ();
        const float c = z_fit.dot(z_grav);
        r.gravity_disagreement_rad = std::acos(c > 1.0f ? 1.0f : (c < -1.0f ? -1.0f : c));
    }
    r.valid = still_n_ >= config.min_still_samples && r.fit.pairs >= config.min_pairs &&
              r.fit.residual_rad <= config.max_residual_rad &&
              r.fit.worstSigma_rad() <= config.max_sigma_rad;
    return r;
}

}  // namespace ns
