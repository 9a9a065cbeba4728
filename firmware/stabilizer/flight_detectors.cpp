#include "firmware/stabilizer/flight_detectors.hpp"

#include <cmath>

namespace ns::fw {

void FlightDetectors::configure(const LandingDetector::Config& landing,
                                const CollisionDetector::Config& coll) {
    landing_.config = landing;
    collision_.config = coll;
}

void FlightDetectors::updateFastForce(float dt_s, const Vec3& f_e_raw_N, const VehicleConfig& v) {
    const float fast_gain = v.landing_fast_gain > 0.0f ? v.landing_fast_gain : 10.0f;
    fast_N_ += (1.0f - std::exp(-fast_gain * dt_s)) * (f_e_raw_N - fast_N_);
}

DetectorResult FlightDetectors::step(float dt_s, const DetectorInput& in,
                                     const DetectorOptions& options, const VehicleConfig& v) {
    DetectorResult r;
    Vec3 land_in = in.f_e_hat_N;
    if (options.fast_landing && v.landing_fast_gain > 0.0f && in.landing) {
        land_in = fast_N_;
    }
    r.landed = landing_.step(dt_s, land_in);
    if (options.fast_landing && v.landing_only_when_landing && !in.landing) {
        r.landed = false;
    }
    const Vec3& f_raw = in.f_e_raw_N;
    Vec3 f_coll = f_raw;
    const float thrust_rate = (in.thrust_model_N - thrust_model_prev_N_) / dt_s;
    thrust_model_prev_N_ = in.thrust_model_N;
    if (options.collision_thrust_rate_comp && v.collision_thrust_rate_N_s > 0.0f) {
        const float w = clampf(std::fabs(thrust_rate) / v.collision_thrust_rate_N_s, 0.0f, 1.0f);
        const Vec3 zb = in.q_bi * Vec3::UnitZ();
        f_coll -= (w * zb.dot(f_raw)) * zb;
    }
    r.collision = collision_.step(dt_s, f_coll);
    r.f_collision_N = f_coll;
    return r;
}

}  // namespace ns::fw
