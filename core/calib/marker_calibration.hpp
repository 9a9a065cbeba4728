#pragma once
// The marker calibration q_bm (paper section 3.3, fig. 9): applying it, and estimating it.
//
// Applying. The paper writes q_bv = q_bm ⊗ q_mv with an ⊗ that chains frames left to right
// (first B→M, then M→I_V). In our convention (q_xy rotates x-frame vectors into y, Hamilton
// product, Eigen) the same thing is q_bv = q_mv * q_bm: q_bm is a body-fixed rotation taking
// body coordinates to marker coordinates. Keep the composition here so every caller gets the
// order right.
//
// Estimating (MarkerCalibration). The vehicle's gyro measures its angular motion in B, the
// motion capture the same motion in M. Over any interval [t0, t1] the marker's rotation
// q_mv(t0)⁻¹ q_mv(t1) is the body's rotation Δq_B conjugated by q_bm, so their rotation vectors
// obey θ_M = q_bm · θ_B, whatever the mocap frame's tilt (it cancels in the relative rotation)
// and whatever the accelerometer's bias (it is not used). Pairs (θ_B, θ_M) from a short motion
// are Wahba's problem; it is solved in closed form with Davenport's q-method (the eigenvector of
// the largest eigenvalue of the 4×4 K matrix; Eigen's fixed-size symmetric solver, no heap).
// Yaw turns align body z with marker z (they fix q_bm's roll and pitch); tilting motions (roll
// and pitch rates: horizontal accelerations) fix its yaw. The confidence is the Cramér–Rao
// bound of the fit: σ² from the residual and the excitation Σ(|θ_B|² I − θ_B θ_Bᵀ), so one
// kind of motion only shows up as a large σ about the axis it did not excite.
//
// The gyro bias is taken from the still phase (addStill), which also gives the gravity-based
// roll/pitch estimate of LevelCalibration's kind as a cross-check: that one is biased by the
// accelerometer bias (0.05 m/s² ≈ 0.3°) and by the mocap frame tilt, the rate fit is not.
#include "core/math/types.hpp"

namespace ns {

// Body attitude in the mocap frame from the marker attitude the mocap reports.
inline Quat applyMarkerCalibration(const Quat& q_mv, const Quat& q_bm) {
    return (q_mv * q_bm).normalized();
}

// The result of a rotation fit b ≈ q · r over weighted vector pairs.
struct RotationFit {
    Quat q = Quat::Identity();
    int pairs = 0;
    // RMS misfit |b − q r| over RMS |r|: a small-angle residual (rad).
    float residual_rad = 0.0f;
    // 1σ of the attitude error about each axis of r's frame (rad), from the residual and the
    // excitation; large about an axis the pairs did not excite.
    Vec3 sigma_rad = Vec3::Constant(kPi);
    // Smallest eigenvalue of Σ w(|r|² I − r rᵀ) over Σ w|r|²: 0 when every r is parallel (one
    // axis of motion), 0.5 when r spans a plane evenly, 2/3 for isotropic motion.
    float excitation = 0.0f;
    // Largest minus second-largest eigenvalue of K over Σ w|b||r|: 0 = no unique solution.
    float eigen_gap = 0.0f;
    float worstSigma_rad() const { return sigma_rad.maxCoeff(); }
};

// Wahba's problem by Davenport's q-method, accumulated pair by pair in fixed storage.
class RotationMatcher {
public:
    void reset();
    // One pair: `r` in the source frame, `b` the same vector measured in the target frame.
    void add(const Vec3& r, const Vec3& b, float weight = 1.0f);
    int pairs() const { return n_; }
    RotationFit solve() const;

private:
    Mat3 b_ = Mat3::Zero();  // Σ w b rᵀ
    Mat3 s_ = Mat3::Zero();  // Σ w r rᵀ
    float sum_rr_ = 0.0f;    // Σ w |r|²
    float sum_bb_ = 0.0f;    // Σ w |b|²
    float sum_br_ = 0.0f;    // Σ w |b||r|
    float sum_w_ = 0.0f;
    int n_ = 0;
};

struct MarkerCalibrationResult {
    bool valid = false;  // enough pairs, residual and σ within the limits
    Quat q_bm = Quat::Identity();
    RotationFit fit;  // the rate fit (q = q_bm)
    // From the still phase: the gyro bias and the gravity-based q_bm (roll/pitch only, biased by
    // the accelerometer bias and the mocap frame tilt).
    Vec3 gyro_bias_rad_s = Vec3::Zero();
    Quat gravity_q_bm = Quat::Identity();
    int still_samples = 0;
    // Angle between the rate fit's and the gravity estimate's body z axes (rad): a sanity check.
    float gravity_disagreement_rad = 0.0f;
};

class MarkerCalibration {
public:
    struct Config {
        float still_gyro_max_rad_s = 0.1f;         // still samples turning faster are rejected
        float accel_tolerance_m_s2 = 0.5f;         // |‖a‖ − g| above this: not still
        float min_rotation_rad = degToRad(1.0f);   // smaller increments carry mostly noise
        float max_rotation_rad = degToRad(60.0f);  // larger: the gyro integration is suspect
        int min_still_samples = 50;
        int min_pairs = 20;
        float max_residual_rad = degToRad(3.0f);
        float max_sigma_rad = degToRad(0.2f);  // valid() needs every axis this well determined
    } config;

    MarkerCalibration() = default;
    explicit MarkerCalibration(const Config& c) : config(c) {}

    void reset();
    // Still phase: the vehicle rests (on the floor or held). Returns false if rejected.
    bool addStill(const Vec3& accel_body_m_s2, const Vec3& gyro_body_rad_s, const Quat& q_mv);
    int stillSamples() const { return still_n_; }
    Vec3 gyroBias_rad_s() const;

    // Motion phase: the body's rotation over an interval from the gyro (its integral with the
    // bias removed, as a rotation vector) and the marker attitudes at the interval's ends.
    // Returns false if the increment is too small or too large to use.
    bool addRotation(const Vec3& body_rotation_rad, const Quat& q_mv_start, const Quat& q_mv_end);
    int rotationPairs() const { return rates_.pairs(); }

    MarkerCalibrationResult estimate() const;

private:
    RotationMatcher rates_;
    // Running means (float-safe for many samples).
    Vec3 gyro_mean_ = Vec3::Zero();
    Vec3 up_body_ = Vec3::Zero();    // unit accelerometer directions
    Vec3 up_marker_ = Vec3::Zero();  // mocap z axes in marker coordinates
    int still_n_ = 0;
};

}  // namespace ns
