#include "app/station/calibration_marker_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace ns::station {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;
constexpr int kGlobal = 4;  // q (3), lag (1)
constexpr int kLocal = 6;   // per window: anchor (3), gyro bias (3)

Quat expMap(const Vec3& v) {
    const double a = v.norm();
    if (a < 1e-12) {
        return Quat(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
    }
    return Quat(Eigen::AngleAxisd(a, v / a));
}

Vec3 logMap(Quat q) {
    q.normalize();
    if (q.w() < 0.0) {
        q.coeffs() = -q.coeffs();
    }
    const double s = q.vec().norm();
    if (s < 1e-12) {
        return 2.0 * q.vec();
    }
    return 2.0 * std::atan2(s, q.w()) / s * q.vec();
}

struct Window {
    std::size_t j0 = 0, j1 = 0;      // IMU samples integrated (inclusive)
    std::vector<std::size_t> poses;  // frames that fall inside
    Quat anchor = Quat::Identity();  // A_k
    Vec3 bias = Vec3::Zero();        // b_k
    int cluster = 0;
    // Integration from j0 with the current bias: rotation D and ∫D ds at every sample.
    std::vector<Quat> d;
    std::vector<Mat3> s;
    std::vector<Vec3> rate;  // bias-corrected mean rate of step j → j+1
};

struct State {
    Quat q = Quat::Identity();
    double lag = 0.0;
};

class Problem {
public:
    Problem(std::span<const MarkerFitImu> imu, std::span<const MarkerFitPose> poses,
            const MarkerFitOptions& o)
        : imu_(imu), poses_(poses), o_(o) {}

    // Windows over the telemetry's gap-free runs; frames assigned with the lag `lag`.
    void buildWindows(double lag) {
        windows_.clear();
        std::size_t run = 0;
        while (run + 1 < imu_.size()) {
            std::size_t end = run;
            while (end + 1 < imu_.size() && imu_[end + 1].t_s - imu_[end].t_s <= o_.max_gap_s &&
                   imu_[end + 1].t_s > imu_[end].t_s) {
                ++end;
            }
            for (std::size_t j0 = run; j0 < end;) {
                std::size_t j1 = j0;
                while (j1 < end && imu_[j1 + 1].t_s - imu_[j0].t_s <= o_.window_s) {
                    ++j1;
                }
                if (j1 == j0) {
                    break;
                }
                Window w;
                w.j0 = j0;
                w.j1 = j1;
                // A margin at the ends, so a lag change while fitting keeps the frames inside.
                const double lo = imu_[j0].t_s + 0.02, hi = imu_[j1].t_s - 0.02;
                auto it =
                    std::lower_bound(poses_.begin(), poses_.end(), lo + lag,
                                     [](const MarkerFitPose& p, double t) { return p.t_s < t; });
                for (; it != poses_.end() && it->t_s - lag <= hi; ++it) {
                    w.poses.push_back(static_cast<std::size_t>(it - poses_.begin()));
                }
                if (static_cast<int>(w.poses.size()) >= o_.min_frames_per_window) {
                    windows_.push_back(std::move(w));
                }
                j0 = j1;
            }
            run = end + 1;
        }
        const int per = std::max(1, o_.cluster_windows);
        for (std::size_t k = 0; k < windows_.size(); ++k) {
            windows_[k].cluster = static_cast<int>(k) / per;
        }
    }

    std::size_t windowCount() const { return windows_.size(); }
    int clusterCount() const { return windows_.empty() ? 0 : windows_.back().cluster + 1; }

    void setBias(const Vec3& bias) {
        for (Window& w : windows_) {
            w.bias = bias;
        }
    }

    Vec3 meanBias() const {
        Vec3 sum = Vec3::Zero();
        for (const Window& w : windows_) {
            sum += w.bias;
        }
        return windows_.empty() ? sum : sum / static_cast<double>(windows_.size());
    }

    void integrate() {
        for (Window& w : windows_) {
            const Vec3& bias = w.bias;
            const std::size_t n = w.j1 - w.j0 + 1;
            w.d.assign(n, Quat::Identity());
            w.s.assign(n, Mat3::Zero());
            w.rate.assign(n, Vec3::Zero());
            for (std::size_t k = 0; k + 1 < n; ++k) {
                const MarkerFitImu& a = imu_[w.j0 + k];
                const MarkerFitImu& b = imu_[w.j0 + k + 1];
                const double dt = b.t_s - a.t_s;
                const Vec3 rate = 0.5 * (a.gyro_rad_s + b.gyro_rad_s) - bias;
                w.rate[k] = rate;
                w.d[k + 1] = (w.d[k] * expMap(rate * dt)).normalized();
                w.s[k + 1] =
                    w.s[k] + 0.5 * dt * (w.d[k].toRotationMatrix() + w.d[k + 1].toRotationMatrix());
            }
        }
    }

    // D(s), ∫D and the rate at body time s inside window w; false outside it.
    bool bodyAt(const Window& w, double s, Quat& D, Mat3& S, Vec3& rate) const {
        if (s < imu_[w.j0].t_s || s > imu_[w.j1].t_s) {
            return false;
        }
        const auto first = imu_.begin() + static_cast<std::ptrdiff_t>(w.j0);
        const auto last = imu_.begin() + static_cast<std::ptrdiff_t>(w.j1);
        auto it = std::upper_bound(first, last, s,
                                   [](double t, const MarkerFitImu& m) { return t < m.t_s; });
        std::size_t k = static_cast<std::size_t>(it - first);
        k = k == 0 ? 0 : k - 1;
        const double u = s - imu_[w.j0 + k].t_s;
        rate = w.rate[std::min(k, w.rate.size() - 1)];
        D = (w.d[k] * expMap(rate * u)).normalized();
        S = w.s[k] + 0.5 * u * (w.d[k].toRotationMatrix() + D.toRotationMatrix());
        return true;
    }

    // Anchors from the frames, given q, lag and bias (the average of what each frame says).
    void initAnchors(const State& st) {
        integrate();
        const Mat3 Q = st.q.toRotationMatrix();
        for (Window& w : windows_) {
            Eigen::Vector4d sum = Eigen::Vector4d::Zero();
            Quat ref = Quat::Identity();
            bool first = true;
            for (std::size_t i : w.poses) {
                Quat D;
                Mat3 S;
                Vec3 rate;
                if (!bodyAt(w, poses_[i].t_s - st.lag, D, S, rate)) {
                    continue;
                }
                const Quat E(Mat3(Q * D.toRotationMatrix() * Q.transpose()));
                Quat a = (poses_[i].q_mv * E.conjugate()).normalized();
                if (first) {
                    ref = a;
                    first = false;
                }
                if (a.coeffs().dot(ref.coeffs()) < 0.0) {
                    a.coeffs() = -a.coeffs();
                }
                sum += a.coeffs();
            }
            if (sum.norm() > 0.0) {
                w.anchor.coeffs() = sum.normalized();
            }
        }
    }

    struct Normal {
        MatX n;
        VecX g;
        std::vector<VecX> cluster_score;
        double sse = 0.0;
        int frames = 0;
    };

    // Residuals and normal equations at `st` (after integrate()).
    Normal evaluate(const State& st, bool scores) const {
        const int P = kGlobal + kLocal * static_cast<int>(windows_.size());
        Normal out;
        out.n = MatX::Zero(P, P);
        out.g = VecX::Zero(P);
        if (scores) {
            out.cluster_score.assign(static_cast<std::size_t>(clusterCount()), VecX::Zero(P));
        }
        const Mat3 Q = st.q.toRotationMatrix();
        constexpr int L = kGlobal + kLocal;
        Eigen::Matrix<double, 3, L> H;
        for (std::size_t k = 0; k < windows_.size(); ++k) {
            const Window& w = windows_[k];
            const Mat3 A = w.anchor.toRotationMatrix();
            const int ak = kGlobal + kLocal * static_cast<int>(k);
            Eigen::Matrix<double, L, L> Nl = Eigen::Matrix<double, L, L>::Zero();
            Eigen::Matrix<double, L, 1> gl = Eigen::Matrix<double, L, 1>::Zero();
            for (std::size_t i : w.poses) {
                Quat D;
                Mat3 S;
                Vec3 rate;
                if (!bodyAt(w, poses_[i].t_s - st.lag, D, S, rate)) {
                    continue;
                }
                const Mat3 Dm = D.toRotationMatrix();
                const Mat3 E = Q * Dm * Q.transpose();
                const Mat3 Pm = A * E;
                const Vec3 r =
                    logMap(Quat(Mat3(Pm.transpose() * poses_[i].q_mv.toRotationMatrix())));
                H.block<3, 3>(0, 0) = Mat3::Identity() - E.transpose();
                H.block<3, 1>(0, 3) = Q * rate;
                H.block<3, 3>(0, kGlobal) = -E.transpose();
                H.block<3, 3>(0, kGlobal + 3) = Q * (Dm.transpose() * S);
                Nl.noalias() += H.transpose() * H;
                gl.noalias() += H.transpose() * r;
                out.sse += r.squaredNorm();
                ++out.frames;
            }
            // Scatter the local (global, a_k) blocks.
            out.n.block<kGlobal, kGlobal>(0, 0) += Nl.block<kGlobal, kGlobal>(0, 0);
            out.n.block<kGlobal, kLocal>(0, ak) += Nl.block<kGlobal, kLocal>(0, kGlobal);
            out.n.block<kLocal, kGlobal>(ak, 0) += Nl.block<kLocal, kGlobal>(kGlobal, 0);
            out.n.block<kLocal, kLocal>(ak, ak) += Nl.block<kLocal, kLocal>(kGlobal, kGlobal);
            out.g.segment<kGlobal>(0) += gl.segment<kGlobal>(0);
            out.g.segment<kLocal>(ak) += gl.segment<kLocal>(kGlobal);
            if (scores) {
                VecX& s = out.cluster_score[static_cast<std::size_t>(w.cluster)];
                s.segment<kGlobal>(0) += gl.segment<kGlobal>(0);
                s.segment<kLocal>(ak) += gl.segment<kLocal>(kGlobal);
            }
        }
        return out;
    }

    // Parameters held fixed get a stiff prior (their step is then ~0).
    static void fix(MatX& N, int from, int count) {
        const double stiff = 1e12 * std::max(1.0, N.diagonal().cwiseAbs().maxCoeff());
        for (int i = from; i < from + count; ++i) {
            N(i, i) += stiff;
        }
    }
    void fixUnfitted(MatX& N, bool fitLag, bool fitBias) const {
        if (!fitLag) {
            fix(N, 3, 1);
        }
        if (!fitBias) {
            for (std::size_t k = 0; k < windows_.size(); ++k) {
                fix(N, kGlobal + kLocal * static_cast<int>(k) + 3, 3);
            }
        }
    }

    // One Gauss–Newton step; returns the cost before it.
    double step(State& st, bool fitLag, bool fitBias) {
        integrate();
        Normal n = evaluate(st, false);
        fixUnfitted(n.n, fitLag, fitBias);
        // A whisper of damping keeps a nearly unexcited direction from jumping.
        n.n.diagonal() *= 1.0 + 1e-9;
        const VecX dx = -n.n.ldlt().solve(n.g);
        if (!dx.allFinite()) {
            return n.sse;
        }
        st.q = (expMap(dx.segment<3>(0)) * st.q).normalized();
        st.lag += std::clamp(dx[3], -0.02, 0.02);
        for (std::size_t k = 0; k < windows_.size(); ++k) {
            Window& w = windows_[k];
            const int at = kGlobal + kLocal * static_cast<int>(k);
            w.anchor = (w.anchor * expMap(dx.segment<3>(at))).normalized();
            w.bias += dx.segment<3>(at + 3);
        }
        return n.sse;
    }

    // Drops frames whose residual exceeds `limit` (a mocap glitch, a swapped marker); returns
    // how many went.
    int rejectOutliers(const State& st, double limit) {
        integrate();
        const Mat3 Q = st.q.toRotationMatrix();
        int dropped = 0;
        for (Window& w : windows_) {
            const Mat3 A = w.anchor.toRotationMatrix();
            std::vector<std::size_t> kept;
            for (std::size_t i : w.poses) {
                Quat D;
                Mat3 S;
                Vec3 rate;
                if (!bodyAt(w, poses_[i].t_s - st.lag, D, S, rate)) {
                    kept.push_back(i);
                    continue;
                }
                const Mat3 P = A * Q * D.toRotationMatrix() * Q.transpose();
                const Vec3 r =
                    logMap(Quat(Mat3(P.transpose() * poses_[i].q_mv.toRotationMatrix())));
                if (r.norm() <= limit) {
                    kept.push_back(i);
                } else {
                    ++dropped;
                }
            }
            w.poses = std::move(kept);
        }
        return dropped;
    }

    // Mean squared residual per frame.
    double cost(const State& st) {
        integrate();
        const Normal n = evaluate(st, false);
        return n.frames > 0 ? n.sse / n.frames : std::numeric_limits<double>::infinity();
    }

private:
    std::span<const MarkerFitImu> imu_;
    std::span<const MarkerFitPose> poses_;
    const MarkerFitOptions& o_;
    std::vector<Window> windows_;
};

// The smallest covariance that dominates both a and b along their common eigenbasis.
MatX dominating(const MatX& a, const MatX& b) {
    const Eigen::LLT<MatX> llt(a);
    if (llt.info() != Eigen::Success) {
        return a + b;
    }
    const MatX L = llt.matrixL();
    const MatX Li = L.inverse();
    const MatX W = Li * b * Li.transpose();
    const Eigen::SelfAdjointEigenSolver<MatX> eig(0.5 * (W + W.transpose()));
    const VecX lam = eig.eigenvalues().cwiseMax(1.0);
    return L * eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose() *
           L.transpose();
}

// Coarse lag search: q and the anchors fitted at every candidate lag, lag and bias held. The
// best candidate, or none when no lag leaves two windows to fit.
std::optional<State> searchLag(Problem& p, const Eigen::Quaterniond& q0,
                               const Eigen::Vector3d& bias0, const MarkerFitOptions& options) {
    std::optional<State> best;
    double best_cost = std::numeric_limits<double>::infinity();
    const int steps = options.fit_lag && options.lag_step_s > 0.0
                          ? static_cast<int>(std::ceil(options.max_lag_s / options.lag_step_s))
                          : 0;
    for (int k = -steps; k <= steps; ++k) {
        State st;
        st.q = q0.normalized();
        st.lag = k * options.lag_step_s;
        p.buildWindows(st.lag);
        if (p.windowCount() < 2) {
            continue;
        }
        p.setBias(bias0);
        p.initAnchors(st);
        p.step(st, false, false);
        p.step(st, false, false);
        const double c = p.cost(st);
        if (c < best_cost) {
            best_cost = c;
            best = st;
        }
    }
    if (!std::isfinite(best_cost)) {
        return std::nullopt;
    }
    return best;
}

// The full fit from the lag search's best candidate; returns how many frames it dropped as
// outliers.
int refine(Problem& p, State& best, const Eigen::Vector3d& bias0, const MarkerFitOptions& options) {
    p.buildWindows(best.lag);
    p.setBias(bias0);
    p.initAnchors(best);
    for (int it = 0; it < options.iterations; ++it) {
        p.step(best, options.fit_lag, options.fit_bias);
    }
    // Frames far off the fit (beyond 5× the RMS, at least 1°) are not mocap noise: without
    // them, two more rounds.
    const double rms = std::sqrt(p.cost(best));
    const int rejected = p.rejectOutliers(best, std::max(5.0 * rms, 1.0 * kPi / 180.0));
    if (rejected > 0) {
        p.step(best, options.fit_lag, options.fit_bias);
        p.step(best, options.fit_lag, options.fit_bias);
    }
    return rejected;
}

// The covariances (Cramér–Rao and cluster-robust, see calibration_marker_fit.hpp) and the
// result's figures at the refined state. False, leaving `out` as it is, when fewer than 100
// frames (or no degrees of freedom) remain.
bool reportSolution(Problem& p, const State& best, const MarkerFitOptions& options,
                    MarkerFitResult& out) {
    p.integrate();
    Problem::Normal n = p.evaluate(best, true);
    const int P = static_cast<int>(n.n.rows());
    p.fixUnfitted(n.n, options.fit_lag, options.fit_bias);
    const int dof = 3 * n.frames - P;
    if (n.frames < 100 || dof <= 0) {
        return false;
    }
    const Eigen::LDLT<MatX> ldlt(n.n);
    const MatX Ni = ldlt.solve(MatX::Identity(P, P));
    const double sigma2 = n.sse / dof;
    const MatX crb = sigma2 * Ni.topLeftCorner<kGlobal, kGlobal>();
    MatX meat = MatX::Zero(P, P);
    for (const VecX& s : n.cluster_score) {
        meat.noalias() += s * s.transpose();
    }
    const int C = static_cast<int>(n.cluster_score.size());
    const double small_sample = C > 1 ? static_cast<double>(C) / (C - 1) : 1.0;
    const MatX robust = small_sample * (Ni * meat * Ni).topLeftCorner<kGlobal, kGlobal>();
    // q's error in body axes: Q ← Exp(δ_m) Q = Q Exp(Qᵀ δ_m).
    const Mat3 Qt = best.q.toRotationMatrix().transpose();
    out.crb_covariance = Qt * crb.topLeftCorner<3, 3>() * Qt.transpose();
    out.robust_covariance = Qt * robust.topLeftCorner<3, 3>() * Qt.transpose();
    const MatX both = dominating(out.crb_covariance, out.robust_covariance);
    out.covariance = both;
    out.lag_sigma_s = std::sqrt(std::max(crb(3, 3), robust(3, 3)));
    out.q_bm = best.q;
    // One sign for the same rotation, so results compare coefficient by coefficient.
    if (out.q_bm.w() < 0.0) {
        out.q_bm.coeffs() = -out.q_bm.coeffs();
    }
    out.lag_s = best.lag;
    out.gyro_bias_rad_s = p.meanBias();
    out.residual_rad = std::sqrt(n.sse / n.frames);
    out.frames = n.frames;
    out.windows = static_cast<int>(p.windowCount());
    out.clusters = C;
    return true;
}

}  // namespace

Eigen::Vector3d MarkerFitResult::sigma_rad() const {
    return covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
}

double MarkerFitResult::worstSigma_rad() const {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
    return std::sqrt(std::max(0.0, eig.eigenvalues()[2]));
}

MarkerFitResult fitMarkerCalibration(std::span<const MarkerFitImu> imu,
                                     std::span<const MarkerFitPose> poses,
                                     const Eigen::Quaterniond& q0, const Eigen::Vector3d& bias0,
                                     const MarkerFitOptions& options) {
    MarkerFitResult out;
    if (imu.size() < 10 || poses.size() < 10) {
        return out;
    }
    Problem p(imu, poses, options);
    std::optional<State> best = searchLag(p, q0, bias0, options);
    if (!best) {
        return out;
    }
    out.rejected = refine(p, *best, bias0, options);
    if (!reportSolution(p, *best, options, out)) {
        return out;
    }
    out.ok = out.covariance.allFinite() && out.windows >= 2;
    return out;
}

}  // namespace ns::station
