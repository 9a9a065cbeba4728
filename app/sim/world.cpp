#include "app/sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace ns::sim {

namespace {

constexpr double kPi = 3.141592653589793238463;
constexpr double kDegToRad = kPi / 180.0;

// Noise stream ids (see World::streamSeed).
enum Stream : std::uint64_t {
    kStreamBias = 1,
    kStreamImu,
    kStreamMocap,
    kStreamMocapLoss,
    kStreamUplinkLoss
};

// Contact points: the four motor pods, at the bottom (feet) and at the top (propeller guards /
// markers), so the vehicle rests sensibly on its feet, its side or upside down.
constexpr double kFootBelow_m = 0.015;
constexpr double kTopAbove_m = 0.015;
// A point farther than this from the centre cannot touch anything: skip the contact test.
constexpr double kContactRadius_m = 0.06;

// Rotation of angle_rad about the horizontal axis at azimuth az_rad.
Quatd horizontalAxisRotation(double angle_rad, double az_rad) {
    return Quatd(Eigen::AngleAxisd(angle_rad, Vec3d(std::cos(az_rad), std::sin(az_rad), 0.0)));
}

// exp of a body rotation increment θ = ω h, as a unit quaternion. Small steps avoid sin/cos.
Quatd rotationIncrement(const Vec3d& theta) {
    const double a2 = 0.25 * theta.squaredNorm();  // (|θ|/2)²
    double c = 0.0;
    double s_over = 0.0;  // sin(|θ|/2) / |θ|
    if (a2 < 1e-6) {
        c = 1.0 - 0.5 * a2 + a2 * a2 / 24.0;
        s_over = 0.5 * (1.0 - a2 / 6.0 + a2 * a2 / 120.0);
    } else {
        const double half = std::sqrt(a2);
        c = std::cos(half);
        s_over = std::sin(half) / (2.0 * half);
    }
    return Quatd(c, s_over * theta.x(), s_over * theta.y(), s_over * theta.z());
}

Quatd canonical(const Quatd& q) {
    return q.w() < 0.0 ? Quatd(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

}  // namespace

Vec3d Bump::impulse_N_s() const {
    const double factor = shape == BumpShape::HalfSine ? 2.0 / kPi : 1.0;
    return force_world_N * (factor * duration_s);
}

double tiltDeg(const Quatd& q) {
    const double cz = std::clamp((q * Vec3d::UnitZ()).z(), -1.0, 1.0);
    return std::acos(cz) / kDegToRad;
}

World::World(const WorldParams& params, std::uint64_t seed)
    : params_(params),
      seed_(seed),
      imu_rng_(deriveSeed(seed, kStreamImu)),
      mocap_rng_(deriveSeed(seed, kStreamMocap)),
      mocap_queue_(params.mocap.latency_s + params.link.latency_s, params.link.loss,
                   deriveSeed(seed, kStreamMocapLoss)),
      uplink_(params.link.latency_s, params.link.loss, deriveSeed(seed, kStreamUplinkLoss)) {
    validateWorldParams(params_);
    const auto& p = params_;
    mass_kg_ = p.vehicle.mass_kg;
    inertia_ = Vec3d(p.vehicle.inertia_x_kgm2, p.vehicle.inertia_y_kgm2, p.vehicle.inertia_z_kgm2);
    inv_inertia_ = inertia_.cwiseInverse();
    arm_axis_m_ = p.vehicle.arm_m / std::sqrt(2.0);
    gravity_ = Vec3d(0.0, 0.0, -p.world.gravity_m_s2);
    hover_thrust_N_ = std::max(mass_kg_ * p.world.gravity_m_s2, 1e-9);
    q_vg_ = horizontalAxisRotation(p.mocap.frame_tilt_deg * kDegToRad,
                                   p.mocap.frame_tilt_axis_deg * kDegToRad);
    q_bm_ = horizontalAxisRotation(p.marker.misalign_deg * kDegToRad,
                                   p.marker.misalign_axis_deg * kDegToRad) *
            Quatd(Eigen::AngleAxisd(p.marker.misalign_yaw_deg * kDegToRad, Vec3d::UnitZ()));
    q_bm_inv_ = q_bm_.conjugate();

    SimRandom bias_rng(deriveSeed(seed, kStreamBias));
    for (int i = 0; i < 3; ++i) {
        gyro_bias_[i] = bias_rng.uniform(-p.imu.gyro_bias_rad_s, p.imu.gyro_bias_rad_s);
    }
    for (int i = 0; i < 3; ++i) {
        accel_bias_[i] = bias_rng.uniform(-p.imu.accel_bias, p.imu.accel_bias);
    }
    // Discrete white noise of density N sampled at f_s has σ = N·√f_s.
    gyro_sigma_ = p.imu.gyro_noise * std::sqrt(p.imu.rate_hz);
    accel_sigma_ = p.imu.accel_noise * std::sqrt(p.imu.rate_hz);

    // Vibration: a resonant AR(2) process at vibration_hz, bandwidth about 30 Hz, scaled to unit
    // stationary variance. Its stationary variance for unit input is
    // (1 − a2) / ((1 + a2)((1 − a2)² − a1²)).
    const double theta =
        std::clamp(2.0 * kPi * p.imu.vibration_hz / p.imu.rate_hz, 0.05, kPi - 0.05);
    const double r = 0.9;
    vib_a1_ = 2.0 * r * std::cos(theta);
    vib_a2_ = -r * r;
    const double var = (1.0 - vib_a2_) /
                       ((1.0 + vib_a2_) * ((1.0 - vib_a2_) * (1.0 - vib_a2_) - vib_a1_ * vib_a1_));
    vib_input_sigma_ = 1.0 / std::sqrt(var);

    mocap_period_s_ = 1.0 / p.mocap.rate_hz;
    updateStepConstants(p.sim.dt_s);
    placeOnSurface(0.0, 0.0, 0.0);
}

double World::restingHeight_m() const {
    return kFootBelow_m -
           mass_kg_ * params_.world.gravity_m_s2 / (4.0 * params_.ground.stiffness_N_m);
}

void World::resetState(const Vec3d& position_m, const Quatd& q_bg, const Vec3d& velocity_m_s,
                       const Vec3d& omega_body_rad_s) {
    p_ = position_m;
    q_ = q_bg.normalized();
    v_ = velocity_m_s;
    w_ = omega_body_rad_s;
    accel_world_ = gravity_;
    in_contact_ = false;  // found again by the next substep
    surface_ = ContactSurface::None;
    specific_force_world_.setZero();
}

void World::placeOnSurface(double x_m, double y_m, double yaw_rad) {
    const auto& b = params_.world;
    double base = 0.0;
    if (b.box_enabled && std::abs(x_m - b.box_x_m) <= 0.5 * b.box_size_x_m &&
        std::abs(y_m - b.box_y_m) <= 0.5 * b.box_size_y_m) {
        base = b.box_height_m;
    }
    resetState(Vec3d(x_m, y_m, base + restingHeight_m()),
               Quatd(Eigen::AngleAxisd(yaw_rad, Vec3d::UnitZ())));
    // Resting: the accelerometer already feels the support.
    specific_force_world_ = -gravity_;
    accel_world_.setZero();
    in_contact_ = true;
    surface_ = base > 0.0 ? ContactSurface::Box : ContactSurface::Floor;
}

void World::resetMotors(double thrust_N) {
    resetMotors({thrust_N, thrust_N, thrust_N, thrust_N});
}

void World::resetMotors(const std::array<double, 4>& thrust_N) {
    for (int i = 0; i < 4; ++i) {
        const double t =
            std::clamp(thrust_N[i], params_.motor.min_thrust_N, params_.motor.max_thrust_N);
        cmd_[i] = t;
        motor_[i] = t;
    }
}

void World::setMotorThrusts(const std::array<float, 4>& thrust_N) {
    const double lo = params_.motor.min_thrust_N;
    const double hi = params_.motor.max_thrust_N;
    for (int i = 0; i < 4; ++i) {
        const double c = static_cast<double>(thrust_N[i]);
        cmd_[i] = std::isnan(c) ? lo : std::clamp(c, lo, hi);
    }
}

void World::addBump(double start_s, double duration_s, const Vec3d& force_world_N,
                    BumpShape shape) {
    const Bump bump{start_s, std::max(duration_s, 1e-9), force_world_N, shape};
    const auto pos =
        std::upper_bound(bumps_.begin(), bumps_.end(), start_s,
                         [](double s, const Bump& other) { return s < other.start_s; });
    const auto index = static_cast<std::size_t>(pos - bumps_.begin());
    bumps_.insert(pos, bump);
    first_bump_ = std::min(first_bump_, index);
}

void World::markContactReference() {
    contact_reference_s_ = t_;
    first_contact_s_.reset();
}

void World::updateStepConstants(double h) {
    step_h_ = h;
    const auto& m = params_.motor;
    alpha_up_ = m.tau_up_s > 0.0 ? 1.0 - std::exp(-h / m.tau_up_s) : 1.0;
    alpha_down_ = m.tau_down_s > 0.0 ? 1.0 - std::exp(-h / m.tau_down_s) : 1.0;

    // Contact damping is explicit. Four feet damping a roll or pitch rock act on J through
    // 4 c a², and semi-implicit Euler needs 2 h (4 c a² / J) well below 4: cap c there, so a
    // 1 ms step stays stable (less damped) instead of chattering.
    const double a2 = arm_axis_m_ * arm_axis_m_;
    contact_damping_ =
        std::min(params_.ground.damping_N_s_m, 3.0 * inertia_.minCoeff() / (8.0 * h * a2));
    // Same for the regularised Coulomb friction slope: h·c·(1/m + r²/J) well below 1 with all
    // four feet sliding.
    const double r2 = 2.0 * a2 + kFootBelow_m * kFootBelow_m;
    friction_damping_max_ = 0.25 / (h * (1.0 / mass_kg_ + r2 / inertia_.minCoeff()));
}

void World::advance(double dt_s) {
    if (!(dt_s > 0.0)) {
        return;
    }
    const int n = std::max(1, static_cast<int>(std::ceil(dt_s / params_.sim.dt_s - 1e-9)));
    const double h = dt_s / n;
    if (h != step_h_) {
        updateStepConstants(h);
        clock_base_s_ = t_;
        clock_steps_ = 0;
    }
    for (int i = 0; i < n; ++i) {
        substep(h);
        // Time as base + count·h rather than a running sum, so hours of 0.5 ms steps do not
        // drift against the mocap schedule.
        ++clock_steps_;
        t_ = clock_base_s_ + static_cast<double>(clock_steps_) * h;
        // Frames are due at k / rate; capture on the first substep boundary at or after that.
        while (t_ >= static_cast<double>(mocap_index_) * mocap_period_s_ - 1e-9) {
            captureMocap();
            ++mocap_index_;
        }
    }
}

Vec3d World::bumpForce(double t0, double h) {
    Vec3d f = Vec3d::Zero();
    const double t1 = t0 + h;
    while (first_bump_ < bumps_.size() &&
           bumps_[first_bump_].start_s + bumps_[first_bump_].duration_s <= t0) {
        ++first_bump_;
    }
    for (std::size_t j = first_bump_; j < bumps_.size(); ++j) {
        const Bump& b = bumps_[j];
        if (b.start_s >= t1) {
            break;
        }
        const double end = b.start_s + b.duration_s;
        const double a = std::max(t0, b.start_s);
        const double c = std::min(t1, end);
        if (c <= a) {
            continue;
        }
        // Average force over the substep, so the delivered impulse is exact.
        double weight = 0.0;
        if (b.shape == BumpShape::HalfSine) {
            const double k = kPi / b.duration_s;
            weight = (std::cos(k * (a - b.start_s)) - std::cos(k * (c - b.start_s))) / (k * h);
        } else {
            weight = (c - a) / h;
        }
        f += weight * b.force_world_N;
    }
    return f;
}

void World::contactForces(const Eigen::Matrix3d& R, const Vec3d& omega_world, Vec3d& force,
                          Vec3d& torque_world) {
    const auto& box = params_.world;
    const bool near_floor = p_.z() < kContactRadius_m;
    const double bx0 = box.box_x_m - 0.5 * box.box_size_x_m;
    const double bx1 = box.box_x_m + 0.5 * box.box_size_x_m;
    const double by0 = box.box_y_m - 0.5 * box.box_size_y_m;
    const double by1 = box.box_y_m + 0.5 * box.box_size_y_m;
    const bool near_box = box.box_enabled && p_.z() < box.box_height_m + kContactRadius_m &&
                          p_.x() > bx0 - kContactRadius_m && p_.x() < bx1 + kContactRadius_m &&
                          p_.y() > by0 - kContactRadius_m && p_.y() < by1 + kContactRadius_m;
    if (!near_floor && !near_box) {
        return;
    }
    const auto& g = params_.ground;
    const double a = arm_axis_m_;
    for (int i = 0; i < 8; ++i) {
        const Vec3d r_body((i & 1) ? -a : a, (i & 2) ? -a : a,
                           (i & 4) ? kTopAbove_m : -kFootBelow_m);
        if (!near_box && p_.z() + R.row(2).dot(r_body) >= 0.0) {
            continue;  // cheap height test first: most points are in the air
        }
        const Vec3d r = R * r_body;
        const Vec3d pt = p_ + r;
        double depth = 0.0;
        Vec3d n = Vec3d::UnitZ();
        ContactSurface surface = ContactSurface::None;
        if (pt.z() < 0.0) {
            depth = -pt.z();
            surface = ContactSurface::Floor;
        }
        if (near_box && pt.z() < box.box_height_m && pt.x() > bx0 && pt.x() < bx1 && pt.y() > by0 &&
            pt.y() < by1) {
            // Inside the box: push out through the nearest face (top or one of the sides).
            double d = box.box_height_m - pt.z();
            Vec3d nb = Vec3d::UnitZ();
            const double faces[4] = {pt.x() - bx0, bx1 - pt.x(), pt.y() - by0, by1 - pt.y()};
            const Vec3d normals[4] = {-Vec3d::UnitX(), Vec3d::UnitX(), -Vec3d::UnitY(),
                                      Vec3d::UnitY()};
            for (int f = 0; f < 4; ++f) {
                if (faces[f] < d) {
                    d = faces[f];
                    nb = normals[f];
                }
            }
            if (d > depth) {
                depth = d;
                n = nb;
                surface = ContactSurface::Box;
            }
        }
        if (depth <= 0.0) {
            continue;
        }
        const Vec3d v_pt = v_ + omega_world.cross(r);
        const double vn = v_pt.dot(n);
        const double fn = g.stiffness_N_m * depth - contact_damping_ * vn;
        if (fn <= 0.0) {
            continue;  // separating faster than the spring pushes: no pulling
        }
        const Vec3d vt = v_pt - vn * n;
        const double speed = vt.norm();
        // Regularised Coulomb friction: |F_t| = μ F_n while sliding, a capped viscous slope near
        // zero speed so a resting vehicle neither creeps nor chatters.
        const double c_t =
            std::min(g.friction * fn / std::max(speed, 1e-12), friction_damping_max_);
        const Vec3d f_pt = fn * n - c_t * vt;
        force += f_pt;
        torque_world += r.cross(f_pt);
        in_contact_ = true;
        if (surface_ != ContactSurface::Box) {
            surface_ = surface;
        }
    }
}

void World::substep(double h) {
    const auto& prm = params_;
    // Motors: first-order lag, τ_up while rising, τ_down while falling.
    double thrust[4];
    double sum_thrust = 0.0;
    double sum_omega = 0.0;
    for (int i = 0; i < 4; ++i) {
        const double target = cmd_[i];
        motor_[i] += (target - motor_[i]) * (target > motor_[i] ? alpha_up_ : alpha_down_);
        thrust[i] = prm.motor.thrust_scale * motor_[i];
        sum_thrust += thrust[i];
        sum_omega += std::sqrt(std::max(thrust[i], 0.0) / prm.motor.kf);
    }

    const Eigen::Matrix3d R = q_.toRotationMatrix();
    const Vec3d v_body = R.transpose() * v_;

    // Body-frame force: thrust along +z and Förster rotor drag ∝ Σω.
    Vec3d f_body(-prm.drag.kd_xy * sum_omega * v_body.x(), -prm.drag.kd_xy * sum_omega * v_body.y(),
                 sum_thrust - prm.drag.kd_z * sum_omega * v_body.z());
    // X layout (eq. 14): M1 (+,−), M2 (−,−), M3 (−,+), M4 (+,+); τ_z = k(−T1 + T2 − T3 + T4).
    const double a = arm_axis_m_;
    Vec3d tau_body(a * (-thrust[0] - thrust[1] + thrust[2] + thrust[3]),
                   a * (-thrust[0] + thrust[1] + thrust[2] - thrust[3]),
                   prm.vehicle.torque_ratio_m * (-thrust[0] + thrust[1] - thrust[2] + thrust[3]));

    Vec3d force = R * f_body - prm.drag.linear_N_s_m * v_;
    force += bumpForce(t_, h);

    was_in_contact_ = in_contact_;
    in_contact_ = false;
    surface_ = ContactSurface::None;
    Vec3d contact_force = Vec3d::Zero();
    Vec3d contact_torque_world = Vec3d::Zero();
    const Vec3d omega_world = R * w_;
    contactForces(R, omega_world, contact_force, contact_torque_world);
    contact_force_ = contact_force;
    if (in_contact_) {
        force += contact_force;
        tau_body += R.transpose() * contact_torque_world;
        if (!was_in_contact_ && !first_contact_s_ && t_ >= contact_reference_s_) {
            first_contact_s_ = t_;
        }
    }

    // Semi-implicit Euler: velocities first, then positions with the new velocities. It keeps
    // the stiff contact springs from gaining energy.
    specific_force_world_ = force / mass_kg_;
    accel_world_ = specific_force_world_ + gravity_;
    v_ += accel_world_ * h;
    // Euler's equation with the gyroscopic term: J ω̇ = τ − ω × Jω. Midpoint rule, so a fast
    // tumble (upset) keeps its energy; the torque is held over the substep.
    const Vec3d w_mid =
        w_ + 0.5 * h * inv_inertia_.cwiseProduct(tau_body - w_.cross(inertia_.cwiseProduct(w_)));
    w_ += h * inv_inertia_.cwiseProduct(tau_body - w_mid.cross(inertia_.cwiseProduct(w_mid)));
    p_ += v_ * h;
    q_ = q_ * rotationIncrement(w_ * h);
    q_.normalize();
}

ImuSample World::sampleImu() {
    const auto& prm = params_;
    const Vec3d f_body = q_.conjugate() * specific_force_world_;

    double total_thrust = 0.0;
    for (double m : motor_) {
        total_thrust += prm.motor.thrust_scale * m;
    }
    const double vib_scale = prm.imu.vibration_m_s2 * total_thrust / hover_thrust_N_;
    Vec3d vib;
    for (int i = 0; i < 3; ++i) {
        vib[i] = vib_a1_ * vib_state_[0][i] + vib_a2_ * vib_state_[1][i] +
                 vib_input_sigma_ * imu_rng_.normal();
    }
    vib_state_[1] = vib_state_[0];
    vib_state_[0] = vib;

    Vec3d gyro;
    Vec3d accel;
    for (int i = 0; i < 3; ++i) {
        gyro[i] = w_[i] + gyro_bias_[i] + gyro_sigma_ * imu_rng_.normal();
    }
    for (int i = 0; i < 3; ++i) {
        accel[i] =
            f_body[i] + accel_bias_[i] + accel_sigma_ * imu_rng_.normal() + vib_scale * vib[i];
    }
    ImuSample s;
    s.gyro_rad_s = gyro.cast<float>();
    s.accel_m_s2 = accel.cast<float>();
    return s;
}

void World::captureMocap() {
    const auto& prm = params_;
    const Quatd q_vg_inv = q_vg_.conjugate();
    Vec3d pos = q_vg_inv * p_;
    for (int i = 0; i < 3; ++i) {
        pos[i] += mocap_rng_.normal(prm.mocap.noise_m);
    }
    const double att_sigma = prm.mocap.att_noise_deg * kDegToRad;
    Vec3d dtheta;
    for (int i = 0; i < 3; ++i) {
        dtheta[i] = mocap_rng_.normal(att_sigma);
    }
    const Quatd q_mv =
        canonical((q_vg_inv * q_ * q_bm_inv_ * rotationIncrement(dtheta)).normalized());

    StampedPose frame;
    frame.capture_s = t_;
    frame.due_s = t_ + mocap_queue_.latency_s();
    frame.pose.position_m = pos.cast<float>();
    frame.pose.attitude_mv = q_mv.cast<float>();
    frame.pose.has_attitude = prm.mocap.attitude;
    if (!prm.mocap.attitude) {
        frame.pose.attitude_mv = Quat::Identity();
    }
    mocap_queue_.push(t_, frame);
}

std::optional<StampedPose> World::pollMocapStamped() {
    return mocap_queue_.pop(t_);
}

std::optional<PoseMeasurement> World::pollMocap() {
    if (auto f = mocap_queue_.pop(t_)) {
        return f->pose;
    }
    return std::nullopt;
}

bool World::sendSetpoint(const Setpoint& setpoint) {
    return uplink_.push(t_, setpoint);
}

std::optional<Setpoint> World::pollSetpoint() {
    return uplink_.pop(t_);
}

TruthState World::truth() const {
    TruthState s;
    s.time_s = t_;
    s.position_m = p_;
    s.velocity_m_s = v_;
    s.accel_m_s2 = accel_world_;
    s.q_bg = q_;
    s.omega_body_rad_s = w_;
    const Quatd q_vg_inv = q_vg_.conjugate();
    s.position_v_m = q_vg_inv * p_;
    s.velocity_v_m_s = q_vg_inv * v_;
    s.q_bv = q_vg_inv * q_;
    s.q_mv = s.q_bv * q_bm_inv_;
    for (int i = 0; i < 4; ++i) {
        s.motor_thrust_N[i] = params_.motor.thrust_scale * motor_[i];
    }
    s.in_contact = in_contact_;
    s.surface = surface_;
    s.contact_force_N = contact_force_;
    s.first_contact_s = first_contact_s_;
    return s;
}

}  // namespace ns::sim
