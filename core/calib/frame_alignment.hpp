#pragma once
// Motion-capture frame to gravity alignment: the tilt of I_V against gravity (the cause of the
// paper's x–y offset, section 4.1, left as future work there) from landed vehicles'
// accelerometers.
//
// Model. A vehicle at rest measures the specific force f_B = g · q_bv⁻¹ u + b, with u the unit
// "up" of gravity in I_V and b everything fixed to the body: the accelerometer's bias and a
// marker-calibration error of q_bv (its roll/pitch; to first order a rotation error δ gives
// −g δ × e_z). Rotated into I_V with the mocap's q_bv:
//     y = q_bv · f_B − g e_z = g (u − e_z) + R c,    R = R(q_bv), c body-fixed per vehicle.
// Observability. The frame tilt u − e_z is fixed in the world, c is fixed in the body and turns
// with the vehicle's heading. One vehicle at one heading cannot tell them apart (any tilt can be
// read as a body term). The information about u from vehicle j is n_j (I − M_j M_jᵀ) with M_j
// the mean of its R (eliminating c_j in closed form): zero for one heading, (1 − cos²-ish) for
// several — two headings 180° apart give the full n_j. So the vehicles must rest at two or more
// headings each (the calibration procedure turns them in the air between two still phases).
// The per-vehicle body terms come out as well (bodyTerm): a vehicle's accelerometer bias plus
// its q_bm roll/pitch error, which a static test alone can never split.
//
// Least squares over every sample with the c_j eliminated, accumulated in fixed storage (no
// samples kept): per vehicle n, Σ R, Σ y, Σ Rᵀ y, Σ |y|².
#include "core/math/types.hpp"

namespace ns {

struct FrameAlignmentResult {
    bool valid = false;
    // Rotates I_V vectors into the gravity-aligned frame (z up against gravity, no yaw): apply
    // it to every mocap position and attitude (p' = q p, q_mv' = q q_mv).
    Quat q_correction = Quat::Identity();
    Vec3 up_v = Vec3::UnitZ();  // gravity's up seen in I_V
    float tilt_rad = 0.0f;      // angle between up_v and e_z
    // Smallest eigenvalue of the information about the tilt over the samples, 0..1: 0 = every
    // vehicle rested at one heading only, 1 = headings 180° apart.
    float observability = 0.0f;
    Vec3 sigma_rad = Vec3::Zero();  // 1σ of the tilt about x and y (z: 0, no yaw)
    float residual_rad = 0.0f;      // RMS fit residual / g
    int vehicles = 0;               // vehicles with samples
    int samples = 0;
    float worstSigma_rad() const { return sigma_rad.maxCoeff(); }
};

class FrameAlignment {
public:
    static constexpr int kMaxVehicles = 32;

    struct Config {
        float accel_tolerance_m_s2 = 0.5f;  // |‖f‖ − g| above this: not at rest
        int min_samples = 100;
        float min_observability = 0.2f;
        float max_sigma_rad = degToRad(0.1f);
    } config;

    FrameAlignment() = default;
    explicit FrameAlignment(const Config& c) : config(c) {}

    void reset();
    // One accelerometer sample of the resting vehicle in `slot` (0..kMaxVehicles−1) with its
    // body attitude in I_V at that time. False if rejected.
    bool addSample(int slot, const Vec3& accel_body_m_s2, const Quat& q_bv);
    int samples(int slot) const;
    FrameAlignmentResult estimate() const;
    // After estimate(): the body-fixed term c of a vehicle (m/s², body frame).
    Vec3 bodyTerm_m_s2(int slot) const;

private:
    struct Slot {
        int n = 0;
        Mat3 sum_R = Mat3::Zero();
        Vec3 sum_y = Vec3::Zero();
        Vec3 sum_Rty = Vec3::Zero();
        float sum_yy = 0.0f;
    };
    Vec3 tiltVector() const;  // (δx, δy, 0) = u − e_z to first order
    Slot slots_[kMaxVehicles];
};

}  // namespace ns
