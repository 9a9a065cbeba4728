#include "core/calib/frame_alignment.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ns {

void FrameAlignment::reset() {
    for (Slot& s : slots_) {
        s = Slot{};
    }
}

bool FrameAlignment::addSample(int slot, const Vec3& accel_body_m_s2, const Quat& q_bv) {
    if (slot < 0 || slot >= kMaxVehicles || !accel_body_m_s2.allFinite() || !(q_bv.norm() > 0.5f) ||
        !(std::fabs(accel_body_m_s2.norm() - kGravity_m_s2) <= config.accel_tolerance_m_s2)) {
        return false;
    }
    const Mat3 R = q_bv.normalized().toRotationMatrix();
    const Vec3 y = R * accel_body_m_s2 - kGravity_m_s2 * Vec3::UnitZ();
    Slot& s = slots_[slot];
    ++s.n;
    s.sum_R += R;
    s.sum_y += y;
    s.sum_Rty += R.transpose() * y;
    s.sum_yy += y.squaredNorm();
    return true;
}

int FrameAlignment::samples(int slot) const {
    return slot >= 0 && slot < kMaxVehicles ? slots_[slot].n : 0;
}

// Normal equations for the tilt δ (horizontal: P selects x, y) with each c_j = a_j − g M_jᵀ P δ
// eliminated (a_j = mean Rᵀ y, M_j = mean R):
//   g² Σ n_j [I − M_j M_jᵀ]_xy δ = g Σ n_j [ȳ_j − M_j a_j]_xy.
Vec3 FrameAlignment::tiltVector() const {
    Eigen::Matrix2f H = Eigen::Matrix2f::Zero();
    Eigen::Vector2f rhs = Eigen::Vector2f::Zero();
    for (const Slot& s : slots_) {
        if (s.n == 0) {
            continue;
        }
        const float n = static_cast<float>(s.n);
        const Mat3 M = s.sum_R / n;
        const Vec3 a = s.sum_Rty / n;
        const Mat3 info = n * (Mat3::Identity() - M * M.transpose());
        H += info.block<2, 2>(0, 0);
        rhs += (n * (s.sum_y / n - M * a)).head<2>();
    }
    const float det = H.determinant();
    if (!(std::fabs(det) > 1e-12f)) {
        return Vec3::Zero();
    }
    const Eigen::Vector2f d = H.inverse() * rhs / kGravity_m_s2;
    return Vec3(d.x(), d.y(), 0.0f);
}

Vec3 FrameAlignment::bodyTerm_m_s2(int slot) const {
    if (slot < 0 || slot >= kMaxVehicles || slots_[slot].n == 0) {
        return Vec3::Zero();
    }
    const Slot& s = slots_[slot];
    const float n = static_cast<float>(s.n);
    const Mat3 M = s.sum_R / n;
    return s.sum_Rty / n - kGravity_m_s2 * M.transpose() * tiltVector();
}

FrameAlignmentResult FrameAlignment::estimate() const {
    FrameAlignmentResult r;
    Eigen::Matrix2f H = Eigen::Matrix2f::Zero();
    for (const Slot& s : slots_) {
        if (s.n == 0) {
            continue;
        }
        ++r.vehicles;
        r.samples += s.n;
        const float n = static_cast<float>(s.n);
        const Mat3 M = s.sum_R / n;
        H += (n * (Mat3::Identity() - M * M.transpose())).block<2, 2>(0, 0);
    }
    if (r.samples == 0) {
        return r;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> eig(H);
    r.observability =
        eig.info() == Eigen::Success ? eig.eigenvalues()[0] / static_cast<float>(r.samples) : 0.0f;

    const Vec3 delta = tiltVector();
    // Up in I_V: e_z + δ to first order; normalised it is exact enough for sub-degree tilts.
    r.up_v = (Vec3::UnitZ() + delta).normalized();
    r.tilt_rad = std::acos(r.up_v.z() > 1.0f ? 1.0f : r.up_v.z());
    r.q_correction = Quat::FromTwoVectors(r.up_v, Vec3::UnitZ()).normalized();

    // Residual: Σ|y − R c_j − g δ|² with c_j at its optimum.
    float sse = 0.0f;
    int used_vehicles = 0;
    for (int j = 0; j < kMaxVehicles; ++j) {
        const Slot& s = slots_[j];
        if (s.n == 0) {
            continue;
        }
        ++used_vehicles;
        const float n = static_cast<float>(s.n);
        const Mat3 M = s.sum_R / n;
        const Vec3 c = bodyTerm_m_s2(j);
        const Vec3 gd = kGravity_m_s2 * delta;
        // Σ|y|² − 2Σ yᵀ(R c + gδ) + Σ|R c + gδ|²
        sse += s.sum_yy - 2.0f * (s.sum_Rty.dot(c) + s.sum_y.dot(gd)) +
               n * (c.squaredNorm() + 2.0f * (M * c).dot(gd) + gd.squaredNorm());
    }
    sse = sse > 0.0f ? sse : 0.0f;
    const int dof = 3 * r.samples - 2 - 3 * used_vehicles;
    const float noise_var = dof > 0 ? sse / static_cast<float>(dof) : 0.0f;
    r.residual_rad = std::sqrt(sse / static_cast<float>(r.samples)) / kGravity_m_s2;
    const float det = H.determinant();
    if (std::fabs(det) > 1e-12f) {
        const Eigen::Matrix2f cov = noise_var / (kGravity_m_s2 * kGravity_m_s2) * H.inverse();
        // δx is a rotation about −y... report per tilt component (rad).
        r.sigma_rad = Vec3(std::sqrt(cov(0, 0) > 0.0f ? cov(0, 0) : 0.0f),
                           std::sqrt(cov(1, 1) > 0.0f ? cov(1, 1) : 0.0f), 0.0f);
    } else {
        r.sigma_rad = Vec3(kPi, kPi, 0.0f);
    }
    r.valid = r.samples >= config.min_samples && r.observability >= config.min_observability &&
              r.worstSigma_rad() <= config.max_sigma_rad;
    return r;
}

}  // namespace ns
