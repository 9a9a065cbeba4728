#pragma once
// The simulated Crazyflie and its surroundings: rigid body, motors, rotor drag, floor and box
// contact, bumps, IMU, motion capture and the radio link. Stepped in lockstep with the firmware
// by the scenario runner at the 1 kHz tick:
//
//   world.setMotorThrusts(cmd);  world.advance(0.001);
//   ImuSample imu = world.sampleImu();  if (auto pose = world.pollMocap()) { ... }
//
// Frames. G is the true gravity frame: z up, gravity along −z; the truth state lives there.
// I_V is the motion-capture frame, G rotated by the frame tilt: v_G = q_vg · v_V (origins
// coincide). B is the body (x forward, y left, z up, the IMU frame), M the marker frame.
// In Eigen notation (q · v rotates a vector of the first frame into the second):
//   q_bg: body → G (truth),  q_bv = q_vg⁻¹ · q_bg: body → I_V,
//   q_mv = q_bv · q_bm⁻¹: marker → I_V (what the mocap reports),
// so q_bv = q_mv · q_bm recovers the body attitude from the mocap with the true q_bm. The paper
// writes this q_bv = q_bm ⊗ q_mv; its ⊗ chains frames left to right (first B→M, then M→I_V),
// i.e. the paper's a ⊗ b is Eigen's b * a. q_bm is a body-fixed rotation (B → M coordinates).
//
// Deterministic per seed: every noise source draws from its own mt19937_64 stream derived from
// the seed, and Gaussian noise uses SimRandom's own Box-Muller. No heap allocation per step.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "app/sim/delayed_lossy_queue.hpp"
#include "app/sim/sim_random.hpp"
#include "app/sim/world_params.hpp"
#include "core/flight/messages.hpp"

namespace ns::sim {

using Vec3d = Eigen::Vector3d;
using Quatd = Eigen::Quaterniond;

enum class ContactSurface : std::uint8_t { None, Floor, Box };

struct TruthState {
    double time_s = 0.0;
    // In the gravity frame G.
    Vec3d position_m = Vec3d::Zero();
    Vec3d velocity_m_s = Vec3d::Zero();
    Vec3d accel_m_s2 = Vec3d::Zero();  // total acceleration of the last substep
    Quatd q_bg = Quatd::Identity();
    Vec3d omega_body_rad_s = Vec3d::Zero();
    // As the motion capture would see it without noise or delay (frame I_V).
    Vec3d position_v_m = Vec3d::Zero();
    Vec3d velocity_v_m_s = Vec3d::Zero();
    Quatd q_bv = Quatd::Identity();
    Quatd q_mv = Quatd::Identity();
    // Actuators and contact.
    std::array<double, 4> motor_thrust_N{};  // produced thrust, after lag and thrust_scale
    bool in_contact = false;
    ContactSurface surface = ContactSurface::None;
    Vec3d contact_force_N = Vec3d::Zero();  // world frame, summed over contact points
    // First touchdown (contact starting from no contact) at or after markContactReference().
    std::optional<double> first_contact_s;
};

// A motion-capture frame with its timing, for tests and logs.
struct StampedPose {
    double capture_s = 0.0;
    double due_s = 0.0;  // when it reaches the vehicle
    PoseMeasurement pose;
    bool tracked = true;  // false: the cameras did not see the body (SimVehicle::occlude)
};

enum class BumpShape : std::uint8_t { HalfSine, Rectangle };

// An external force pulse at the centre of mass, in the gravity frame. force_world_N is the
// peak (half-sine) or constant (rectangle) force.
struct Bump {
    double start_s = 0.0;
    double duration_s = 0.0;
    Vec3d force_world_N = Vec3d::Zero();
    BumpShape shape = BumpShape::HalfSine;
    Vec3d impulse_N_s() const;  // ∫F dt
};

// Tilt of the body z axis from the frame's z axis, degrees.
double tiltDeg(const Quatd& q);

class World {
public:
    explicit World(const WorldParams& params = WorldParams{}, std::uint64_t seed = 1);

    const WorldParams& params() const { return params_; }
    std::uint64_t seed() const { return seed_; }
    // Seed for an extra noise stream (use stream ids ≥ 100; lower ones are the world's own).
    std::uint64_t streamSeed(std::uint64_t stream) const { return deriveSeed(seed_, stream); }

    // --- per firmware tick ---------------------------------------------------------------
    // Commanded thrust per motor M1..M4, clamped to [min, max]; the motors lag behind it.
    void setMotorThrusts(const std::array<float, 4>& thrust_N);
    // Integrates dt_s in equal substeps no longer than sim.dt_s; captures mocap frames on time.
    void advance(double dt_s);
    // One IMU reading at the current time; call once per IMU period (imu.rate_hz).
    ImuSample sampleImu();
    // The next pose that has arrived at the vehicle by now (after latency and loss), if any.
    std::optional<PoseMeasurement> pollMocap();
    std::optional<StampedPose> pollMocapStamped();
    double time_s() const { return t_; }

    // --- ground station → vehicle link (latency link.latency_s, loss link.loss) ----------
    bool sendSetpoint(const Setpoint& setpoint);  // false if the packet was lost
    std::optional<Setpoint> pollSetpoint();

    // --- scenario setup ------------------------------------------------------------------
    // Puts the vehicle in a state (gravity frame; body rates in the body frame). Motors keep
    // their current thrust; time goes on.
    void resetState(const Vec3d& position_m, const Quatd& q_bg,
                    const Vec3d& velocity_m_s = Vec3d::Zero(),
                    const Vec3d& omega_body_rad_s = Vec3d::Zero());
    // Level and at rest on whatever is below (x, y): the floor or the box top.
    void placeOnSurface(double x_m, double y_m, double yaw_rad = 0.0);
    // Sets both commanded and produced motor thrust (no lag transient), clamped to the limits.
    void resetMotors(double thrust_N = 0.0);
    void resetMotors(const std::array<double, 4>& thrust_N);
    void setBoxEnabled(bool enabled) { params_.world.box_enabled = enabled; }
    void addBump(double start_s, double duration_s, const Vec3d& force_world_N,
                 BumpShape shape = BumpShape::HalfSine);
    const std::vector<Bump>& bumps() const { return bumps_; }
    // Restarts the first-touchdown clock (e.g. at take-off, before a landing is timed). A vehicle
    // that is resting at that moment must lift off and touch down again to count.
    void markContactReference();

    // --- truth, for metrics and tests ----------------------------------------------------
    TruthState truth() const;
    const Vec3d& position_m() const { return p_; }
    const Quatd& attitude() const { return q_; }
    bool inContact() const { return in_contact_; }
    // q_bm with q_bv = q_mv · q_bm (Eigen), see the header comment.
    const Quatd& trueMarkerCalibration() const { return q_bm_; }
    // q_vg: rotates I_V vectors into G. Gravity seen in I_V is q_vg⁻¹ · (0, 0, −g).
    const Quatd& trueFrameTilt() const { return q_vg_; }
    const Vec3d& gyroBias() const { return gyro_bias_; }
    const Vec3d& accelBias() const { return accel_bias_; }
    // Body z of the resting vehicle above the surface (contact geometry + static deflection).
    double restingHeight_m() const;
    std::uint64_t mocapFramesCaptured() const { return mocap_queue_.sent(); }
    std::uint64_t mocapFramesLost() const { return mocap_queue_.lost(); }

private:
    void substep(double h);
    void updateStepConstants(double h);
    Vec3d bumpForce(double t0, double h);
    void contactForces(const Eigen::Matrix3d& R, const Vec3d& omega_world, Vec3d& force,
                       Vec3d& torque_world);
    void captureMocap();

    WorldParams params_;
    std::uint64_t seed_;

    // Derived constants.
    double mass_kg_;
    Vec3d inertia_;
    Vec3d inv_inertia_;
    double arm_axis_m_;  // arm / √2
    Vec3d gravity_;
    Quatd q_vg_;
    Quatd q_bm_;
    Quatd q_bm_inv_;
    double hover_thrust_N_;
    double friction_damping_max_ = 0.0;  // keep explicit contact stable at the substep
    double contact_damping_ = 0.0;
    double step_h_ = -1.0;
    double alpha_up_ = 1.0;
    double alpha_down_ = 1.0;

    // State.
    double t_ = 0.0;
    double clock_base_s_ = 0.0;
    std::uint64_t clock_steps_ = 0;
    Vec3d p_ = Vec3d::Zero();
    Vec3d v_ = Vec3d::Zero();
    Quatd q_ = Quatd::Identity();
    Vec3d w_ = Vec3d::Zero();
    std::array<double, 4> cmd_{};
    std::array<double, 4> motor_{};
    Vec3d specific_force_world_ = Vec3d::Zero();
    Vec3d accel_world_ = Vec3d::Zero();
    bool in_contact_ = false;
    bool was_in_contact_ = false;
    ContactSurface surface_ = ContactSurface::None;
    Vec3d contact_force_ = Vec3d::Zero();
    double contact_reference_s_ = 0.0;
    std::optional<double> first_contact_s_;

    // Bumps, sorted by start; first_bump_ skips the finished ones.
    std::vector<Bump> bumps_;
    std::size_t first_bump_ = 0;

    // Sensors.
    SimRandom imu_rng_;
    SimRandom mocap_rng_;
    Vec3d gyro_bias_;
    Vec3d accel_bias_;
    double gyro_sigma_;
    double accel_sigma_;
    double vib_a1_ = 0.0, vib_a2_ = 0.0, vib_input_sigma_ = 0.0;  // AR(2) band-pass, unit rms
    std::array<Vec3d, 2> vib_state_{Vec3d::Zero(), Vec3d::Zero()};
    std::uint64_t mocap_index_ = 1;
    double mocap_period_s_;
    DelayedLossyQueue<StampedPose> mocap_queue_;
    DelayedLossyQueue<Setpoint> uplink_;
};

}  // namespace ns::sim
