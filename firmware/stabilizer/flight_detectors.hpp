#pragma once
// The landing and collision detectors (paper section 3.4) with what the nanoswarm controller adds
// around them:
//  - a fast first-order filter of the raw f_e (veh.landFastGain): a touch-down shows in it long
//    before the observer's f̂_e has settled, so while Landing it feeds the landing detector, and the
//    landing probe and the failsafe's touch-down test read it;
//  - the thrust-rate compensation of the collision input: while the thrust changes fast, the
//    thrust model's error (a motor a little faster or slower than modelled) lies along body z and
//    scales with the thrust rate, so that component of f_e is trusted less, in proportion, and a
//    manoeuvre is not a bump.
#include "core/detect/collision_detector.hpp"
#include "core/detect/landing_detector.hpp"
#include "core/math/types.hpp"
#include "firmware/params.hpp"

namespace ns::fw {

// Which of the additions the controller uses (its ControllerTraits).
struct DetectorOptions {
    bool fast_landing = false;                // veh.landFastGain and veh.landOnlyLanding apply
    bool collision_thrust_rate_comp = false;  // veh.collThrustRate applies
};

struct DetectorInput {
    Vec3 f_e_hat_N = Vec3::Zero();  // the observer's estimate (eq. 24)
    Vec3 f_e_raw_N = Vec3::Zero();  // its raw input (eq. 23)
    bool landing = false;           // the state machine was in Landing before this step
    float thrust_model_N = 0.0f;    // ThrustModel::thrust_N
    Quat q_bi = Quat::Identity();
};

struct DetectorResult {
    bool landed = false;
    CollisionEvent collision{};
    Vec3 f_collision_N = Vec3::Zero();  // what the collision detector was given
};

class FlightDetectors {
public:
    void configure(const LandingDetector::Config& landing, const CollisionDetector::Config& coll);
    void reset(const Vec3& f_collision_N = Vec3::Zero()) {
        landing_.reset();
        collision_.reset(f_collision_N);
    }

    // Every position step, also in the failsafe: the fast filter of the raw f_e.
    void updateFastForce(float dt_s, const Vec3& f_e_raw_N, const VehicleConfig& v);
    // A position step outside the failsafe: both detectors.
    DetectorResult step(float dt_s, const DetectorInput& in, const DetectorOptions& options,
                        const VehicleConfig& v);

    const Vec3& fastForce_N() const { return fast_N_; }
    const CollisionDetector& collision() const { return collision_; }

private:
    LandingDetector landing_;
    CollisionDetector collision_;
    Vec3 fast_N_ = Vec3::Zero();
    float thrust_model_prev_N_ = 0.0f;  // at the previous step outside the failsafe
};

}  // namespace ns::fw
