#pragma once
// Landing detection from the force disturbance estimate (paper section 3.4). A vehicle resting on
// something has the supporting force in f̂_e: it points up and, once the thrust is low, approaches
// m·g. The detector fires when |f̂_e| > threshold and f̂_e,z > 0, held for hold_s.
#include "core/math/types.hpp"

namespace ns {

struct LandingDetector {
    struct Config {
        float threshold_N = 0.11f;  // paper: above the up/down manoeuvre forces, ~1/3 of m·g
        float hold_s = 0.0f;        // the condition must hold this long (0: the paper's instant)
        // Optional first-order low-pass (1/s) on the input. 0: the input is used as is — the
        // paper feeds f̂_e. With e.g. 10 s⁻¹ the detector can be fed the raw f_e of eq. 23 and
        // react faster than the observer (gain 3 s⁻¹) lets it.
        float input_gain = 0.0f;
    } config;

    float held_s = 0.0f;          // how long the condition has held without a break
    bool detected = false;        // level output: the condition has held for hold_s
    Vec3 force_N = Vec3::Zero();  // the force the condition was tested on (input, or filtered)

    void reset(const Vec3& f0 = Vec3::Zero());
    // Call at the position-loop rate with f̂_e (or, with input_gain > 0, the raw f_e), world
    // frame, N. Returns `detected`.
    bool step(float dt_s, const Vec3& f_e_N);
    // The instantaneous condition (no hold).
    bool conditionMet(const Vec3& f_e_hat_N) const;
};

}  // namespace ns
