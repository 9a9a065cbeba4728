#include "app/sim/scenario_harness.hpp"

#include <cmath>
#include <stdexcept>

#include "core/math/quaternion.hpp"

namespace ns::sim {

Harness::Harness(const WorldParams& world_params, const fw::FlightParams& flight_params,
                 std::uint64_t seed)
    : world_(world_params, seed), vehicle_(std::make_unique<fw::Vehicle>(hal_, flight_params)) {}

void Harness::step() {
    world_.setMotorThrusts(hal_.cmd);
    world_.advance(kTick_s);
    const ImuSample imu = world_.sampleImu();
    while (auto pose = world_.pollMocap()) {
        vehicle_->onExternalPose(*pose);
        last_pose_ = *pose;
        ++poses_;
    }
    while (auto sp = world_.pollSetpoint()) {
        vehicle_->onSetpoint(*sp);
    }
    vehicle_->tick(imu);
    ++tick_;
    if (gs_ && tick_ % 10 == 0) {
        world_.sendSetpoint(*gs_);
    }
    collectEvents();
    if (csv_every_ > 0 && tick_ % static_cast<std::uint64_t>(csv_every_) == 0) {
        writeCsvRow();
    }
}

void Harness::attachPlugin(std::unique_ptr<PluginController> plugin) {
    vehicle_->setExternalController(plugin.get());
    plugin_ = std::move(plugin);
}

void Harness::run(double duration_s) {
    const auto n = static_cast<long>(std::llround(duration_s / kTick_s));
    for (long i = 0; i < n; ++i) {
        step();
    }
}

void Harness::collectEvents() {
    const fw::TelemetryFrame& t = vehicle_->telemetry();
    const double now = world_.time_s();
    if (t.ev_coll > seen_coll_) {
        seen_coll_ = t.ev_coll;
        const Vec3& d = vehicle_->lastCollisionDirection();
        collisions_.push_back({now, Eigen::Vector3d(d.x(), d.y(), d.z())});
    }
    if (t.ev_land > seen_land_) {
        seen_land_ = t.ev_land;
        const TruthState truth = world_.truth();
        landings_.push_back({now,
                             truth.first_contact_s.has_value() && *truth.first_contact_s <= now,
                             truth.first_contact_s});
    }
    if (t.ev_pose_lost > seen_lost_) {
        seen_lost_ = t.ev_pose_lost;
        ++pose_lost_;
    }
    if (t.ev_estop > seen_estop_) {
        seen_estop_ = t.ev_estop;
        ++estops_;
    }
}

void Harness::openCsv(const std::string& path, int every_ticks) {
    csv_.open(path);
    if (!csv_) {
        throw std::invalid_argument("cannot write CSV file '" + path + "'");
    }
    csv_every_ = every_ticks > 0 ? every_ticks : 1;
    csv_ << "t";
    for (std::size_t i = 0; i < fw::logVarCount(); ++i) {
        const fw::LogVarDescriptor& d = fw::logVar(i);
        csv_ << ',' << d.group << '.' << d.name;
    }
    csv_ << ",truth.x,truth.y,truth.z,truth.vx,truth.vy,truth.vz,truth.roll,truth.pitch,"
            "truth.yaw,truth.tilt_deg,truth.m1,truth.m2,truth.m3,truth.m4,truth.contact,"
            "truth.fcz";
    if (plugin_) {
        for (const std::string& n : plugin_->telemetryNames()) {
            csv_ << ",plugin." << n;
        }
    }
    csv_ << '\n';
    csv_.precision(7);
}

void Harness::writeCsvRow() {
    const fw::TelemetryFrame& t = vehicle_->telemetry();
    const TruthState s = world_.truth();
    csv_ << s.time_s;
    for (std::size_t i = 0; i < fw::logVarCount(); ++i) {
        csv_ << ',' << *fw::logVarPointer(t, fw::logVar(i));
    }
    // Truth in the mocap frame I_V (what the vehicle tracks); Euler angles of q_bv, tilt of
    // the body against gravity.
    const Vec3 e = quatToEuler(s.q_bv.cast<float>());
    csv_ << ',' << s.position_v_m.x() << ',' << s.position_v_m.y() << ',' << s.position_v_m.z()
         << ',' << s.velocity_v_m_s.x() << ',' << s.velocity_v_m_s.y() << ','
         << s.velocity_v_m_s.z() << ',' << e.x() << ',' << e.y() << ',' << e.z() << ','
         << tiltDeg(s.q_bg);
    for (double m : s.motor_thrust_N) {
        csv_ << ',' << m;
    }
    csv_ << ',' << (s.in_contact ? 1 : 0) << ',' << s.contact_force_N.z();
    if (plugin_) {
        plugin_->telemetryValues(plugin_values_);
        for (double v : plugin_values_) {
            csv_ << ',' << v;
        }
    }
    csv_ << '\n';
}

}  // namespace ns::sim
