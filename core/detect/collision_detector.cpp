#include "core/detect/collision_detector.hpp"

#include <cmath>

namespace ns {

void CollisionDetector::reset(const Vec3& f0) {
    f_cL = f0;
    f_cL_prev_ = f0;
    f_cH.setZero();
    refractory_left_s = 0.0f;
    primed_ = true;
}

CollisionEvent CollisionDetector::step(float dt_s, const Vec3& f_e_raw_N) {
    CollisionEvent event;
    if (!(dt_s > 0.0f) || !f_e_raw_N.allFinite()) {
        return event;  // a corrupt sample would poison both filters for good
    }
    if (!primed_) {
        reset(f_e_raw_N);
    }

    // eq. 28, ḟ_cL = K_C,L (f_e − f_cL), discretised exactly for a sample held over dt, so an
    // irregular loop period changes nothing but the sampling.
    const float a = 1.0f - std::exp(-config.lp_gain * dt_s);
    f_cL += a * (f_e_raw_N - f_cL);

    // eq. 30. The paper prints α = dt/(dt + t_H) ≈ 0.09 at 100 Hz: the filter then keeps almost
    // nothing of its past and eq. 29 degenerates into a one-sample difference f_cL[k] − f_cL[k−1],
    // whose pass band sits at the Nyquist frequency — it would see only the steepest edge of a bump
    // and scale it by K·dt. α = t_H/(t_H + dt) is the usual first-order high-pass (the discrete RC
    // filter with time constant t_H): it passes everything above 1/(2π t_H) with unit gain, so with
    // the low-pass it makes the band-pass the paper describes (fig. 25). We use that form.
    const float alpha = config.hp_time_s / (config.hp_time_s + dt_s);
    // eq. 29, f_cH[k+1] = α f_cH[k] + f_cL[k] − f_cL[k−1], written without its one-sample shift,
    // which only adds a period of latency.
    f_cH = alpha * f_cH + (f_cL - f_cL_prev_);
    f_cL_prev_ = f_cL;

    if (refractory_left_s > 0.0f) {
        refractory_left_s -= dt_s;
        return event;
    }
    const float magnitude = f_cH.norm();
    if (magnitude > config.threshold_N) {
        event.detected = true;
        event.direction = f_cH / magnitude;  // eq. 31
        event.magnitude_N = magnitude;
        refractory_left_s = config.refractory_s;
    }
    return event;
}

}  // namespace ns
