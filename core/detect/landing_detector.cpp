#include "core/detect/landing_detector.hpp"

namespace ns {

void LandingDetector::reset() {
    held_s = 0.0f;
    detected = false;
}

bool LandingDetector::conditionMet(const Vec3& f) const {
    // Compare squared norms: no sqrt, same ordering for a non-negative threshold.
    return f.z() > 0.0f && f.squaredNorm() > config.threshold_N * config.threshold_N;
}

bool LandingDetector::step(float dt_s, const Vec3& f_e_hat_N) {
    if (conditionMet(f_e_hat_N)) {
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
