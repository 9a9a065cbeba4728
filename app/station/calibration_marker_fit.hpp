#pragma once
// The marker calibration's batch fit (docs/calibration.md): q_bm, the telemetry-to-mocap lag and
// the gyro bias from a flight's gyro samples and mocap attitudes, with a confidence that holds
// up against the real error.
//
// Model. The motion is cut into windows of `window_s`. In window k the gyro, integrated from the
// window's start (bias b removed), gives the body's rotation D(s); each mocap frame i at time
// τ_i then should read M_i = A_k · Q · D(τ_i − ℓ) · Qᵀ, with Q = q_bm (body → marker), ℓ the lag
// of the mocap's time stamps behind the telemetry's and A_k the marker attitude at the window's
// start. Every frame gives a 3-vector residual r_i = Log((A_k Q D Qᵀ)ᵀ M_i) (marker frame), and
// Gauss–Newton minimises Σ|r_i|² over Q, ℓ, b and every A_k at once (double, dense normal
// equations: 7 + 3K unknowns). Using each frame once (not pairs against one anchor frame) keeps
// the mocap's per-frame noise independent; fitting ℓ continuously (∂r/∂ℓ = Q ω) removes the
// bias a lag error puts into q_bm's yaw while the vehicle turns and tilts at once.
//
// Confidence. The Cramér–Rao covariance σ²(HᵀH)⁻¹ assumes white residuals; the gyro's
// integration error and any unmodelled timing error are correlated within a window. So the
// covariance reported is the larger of that and the cluster-robust ("sandwich") one,
// (HᵀH)⁻¹ (Σ_c s_c s_cᵀ) (HᵀH)⁻¹ · C/(C−1), s_c = Σ_{i∈c} Hᵢᵀ rᵢ the score of a cluster of
// `cluster_windows` consecutive windows: it measures the scatter the data really have.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

namespace ns::station {

struct MarkerFitImu {
    double t_s = 0.0;
    Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
};

struct MarkerFitPose {
    double t_s = 0.0;
    Eigen::Quaterniond q_mv = Eigen::Quaterniond::Identity();
};

struct MarkerFitOptions {
    double window_s = 2.0;
    int cluster_windows = 2;   // windows per cluster of the robust covariance
    double max_lag_s = 0.08;   // the coarse lag search spans ±this
    double lag_step_s = 0.01;  // its step; Gauss–Newton refines from the best
    int iterations = 6;
    double max_gap_s = 0.05;  // a longer gap in the telemetry ends a window
    int min_frames_per_window = 20;
    bool fit_lag = true;
    bool fit_bias = true;
};

struct MarkerFitResult {
    bool ok = false;  // converged on enough data
    Eigen::Quaterniond q_bm = Eigen::Quaterniond::Identity();
    // Covariance of the error of q_bm as a rotation vector in body axes (rad²): the one
    // reported (the larger of the two below, direction by direction) and its two sources.
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d crb_covariance = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d robust_covariance = Eigen::Matrix3d::Identity();
    double lag_s = 0.0;
    double lag_sigma_s = 0.0;
    Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();  // mean over the windows
    double residual_rad = 0.0;  // RMS attitude residual per frame (vector norm)
    int frames = 0;
    int rejected = 0;  // frames dropped as outliers (beyond 5× the RMS residual, at least 1°)
    int windows = 0;
    int clusters = 0;
    // 1σ per body axis and of the worst direction (rad).
    Eigen::Vector3d sigma_rad() const;
    double worstSigma_rad() const;
};

// `imu` and `poses` in time order. `q0` and `bias0` start the fit (q0 may be identity: the fit
// converges from a few degrees).
MarkerFitResult fitMarkerCalibration(std::span<const MarkerFitImu> imu,
                                     std::span<const MarkerFitPose> poses,
                                     const Eigen::Quaterniond& q0, const Eigen::Vector3d& bias0,
                                     const MarkerFitOptions& options = {});

}  // namespace ns::station
