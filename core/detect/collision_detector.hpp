#pragma once
// Collision detection (paper section 3.4, eq. 28–31). The observer's f̂_e is too slow for short
// bumps, so the detector works on the raw disturbance f_e of eq. 23: a fast low-pass removes the
// accelerometer noise, a high-pass removes the slow part (mass error, drag, frame tilt), and
// together they form a band-pass whose output ‖f_cH‖ is compared with a threshold.
#include "core/math/types.hpp"

namespace ns {

struct CollisionEvent {
    bool detected = false;
    Vec3 direction =
        Vec3::Zero();          // eq. 31, unit vector along the force that hit the vehicle (world)
    float magnitude_N = 0.0f;  // ‖f_cH‖ when it crossed the threshold
};

struct CollisionDetector {
    struct Config {
        // Low-pass gain K_C,L of eq. 28 (1/s). 60 s⁻¹ (≈ 10 Hz) passes a 20 ms, 0.05 N bump at
        // 1.5× the threshold while 0.003 N rms white noise stays below half of it.
        float lp_gain = 60.0f;
        // t_H of eq. 30: high-pass corner 1/(2π t_H) ≈ 3 Hz. A force ramp of slope s settles at
        // ‖f_cH‖ = s·(t_H + dt), so 50 ms tolerates manoeuvre ramps up to 0.25 N/s and still
        // keeps 2× the threshold on a 0.05 N, 100 ms push.
        float hp_time_s = 0.05f;
        float threshold_N = 0.015f;  // paper
        float refractory_s = 0.5f;   // quiet time after an event, so one bump gives one event
    } config;

    Vec3 f_cL = Vec3::Zero();  // low-passed f_e (eq. 28), for telemetry (paper fig. 25 top)
    Vec3 f_cH = Vec3::Zero();  // band-passed f_e (eq. 29), for telemetry (fig. 25 bottom)
    float refractory_left_s = 0.0f;

    // Starts the filters at f0 (the current raw f_e) so a constant input gives no event. Without
    // a reset, the first step() primes the filters with its input.
    void reset(const Vec3& f0 = Vec3::Zero());
    // Call at the position-loop rate (100 Hz) with the raw f_e of eq. 23 (world frame, N).
    CollisionEvent step(float dt_s, const Vec3& f_e_raw_N);

private:
    Vec3 f_cL_prev_ = Vec3::Zero();
    bool primed_ = false;
};

}  // namespace ns
