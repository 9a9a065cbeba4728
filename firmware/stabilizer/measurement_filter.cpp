#include "firmware/stabilizer/measurement_filter.hpp"

#include <cmath>

namespace ns::fw {
namespace {

bool finite3(const Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

void MeasurementFilter::configure(float lambda_rad_s, bool linear_hold) {
    filter_.setLambda(lambda_rad_s);
    filter_.setLinearHold(linear_hold);
}

bool MeasurementFilter::finite() const {
    return finite3(filter_.p()) && finite3(filter_.v()) && finite3(filter_.a());
}

void MeasurementFilter::step(float dt_s, const Vec3& pose_m) {
    if (!ready_ || !finite()) {
        filter_.reset(pose_m);
        ready_ = true;
    } else {
        filter_.step(dt_s, pose_m);  // held between poses: robust to loss and jitter
    }
}

Vec3 MeasurementFilter::position_m(bool compensate, const VehicleConfig& v) const {
    Vec3 p = filter_.p();
    if (compensate && v.measurement_lag_compensation) {
        // The filter output lags its input: u = p + 3v/Λ + 3a/Λ² + j/Λ³ (eq. 18 inverted).
        // Adding back the first two terms, and the pose latency, removes the lag while the
        // jerk term, the noisiest, stays filtered.
        const float l = v.measurement_lambda_rad_s;
        const Vec3 vel = filter_.v(), acc = filter_.a();
        p += (3.0f / l + v.pose_latency_s) * vel + (3.0f / (l * l)) * acc;
    }
    return p;
}

Vec3 MeasurementFilter::velocity_m_s(bool compensate, const VehicleConfig& v) const {
    Vec3 vel = filter_.v();
    if (compensate && v.measurement_lag_compensation) {
        const float l = v.measurement_lambda_rad_s;
        vel += (3.0f / l + v.pose_latency_s) * filter_.a();
    }
    return vel;
}

}  // namespace ns::fw
