#include "core/detect/landing_detector.hpp"

#include <cmath>

namespace ns {

void LandingDetector::reset(const Vec3& f0) {
    held_s = 0.0f;
    detected = false;
    force_N = f0;
}

bool LandingDetector::conditionMet(const Vec3& f) const {
    // Compare squared norms: no sqrt, same ordering for a non-negative threshold.
    return f.z() > 0.0f && f.squaredNorm() > config.threshold_N * config.threshold_N;
}

bool LandingDetector::step(float dt_s, const Vec3& f_e_N) {
    if (!f_e_N.allFinite()) {
        return detected;  // keep the last verdict; a corrupt sample says nothing
    }
    if (config.input_gain > 0.0f && dt_s > 0.0f) {
        force_N += (1.0f - std::exp(-config.input_gain * dt_s)) * (f_e_N - force_N);
    } else {
        force_N = f_e_N;
    }
    if (conditionMet(force_N)) {
        // The first step that meets the condition counts as satisfied when hold_s is 0.
        held_s += dt_s;
        detected = held_s >= config.hold_s;
    } else {
        held_s = 0.0f;
        detected = false;
    }
    return detected;
}

}  // namespace ns
