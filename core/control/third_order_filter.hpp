#pragma once
// Third-order filter with a triple pole at −Λ (paper eq. 18), one axis and a 3-axis wrapper.
#include "core/math/types.hpp"

namespace ns {

// ẋ = A x + b u with x = [p v a], A = companion((s + Λ)³), b = [0 0 Λ³] (eq. 18); unit DC gain.
// step() is the exact discretisation over any dt: x⁺ = x_p(dt) + Φ(dt)(x − x_p(0)), where
// Φ = e^{A dt} = e^{−Λdt}(I + dt N + dt² N²/2), N = A + ΛI (nilpotent, N³ = 0), and x_p is the
// particular solution for the held input. Irregular or missing samples: step with the elapsed
// time and the newest input.
//  - zero-order hold (default): the input is constant over the interval (right for setpoint
//    steps, eq. 18 feed-forward filter);
//  - linear hold: the input ramps from the previous to the new sample (right for sampled
//    measurements of a moving body — the mocap filter — and removes the dt/2 lag of ZOH).
//    Step it when a sample arrives (with the time since the previous one), not on ticks without
//    a sample: re-feeding an old sample would tell it the body stopped.
struct ThirdOrderFilter {
    float lambda_rad_s = 5.0f;
    bool linear_hold = false;
    float p = 0.0f, v = 0.0f, a = 0.0f;
    float last_input = 0.0f;

    void reset(float p0, float v0 = 0.0f, float a0 = 0.0f);
    void step(float dt_s, float input);
};

struct ThirdOrderFilter3 {
    ThirdOrderFilter axis[3];

    void setLambda(float lambda_rad_s);
    void setLinearHold(bool on);
    void reset(const Vec3& p0, const Vec3& v0 = Vec3::Zero(), const Vec3& a0 = Vec3::Zero());
    void step(float dt_s, const Vec3& in);
    Vec3 p() const { return {axis[0].p, axis[1].p, axis[2].p}; }
    Vec3 v() const { return {axis[0].v, axis[1].v, axis[2].v}; }
    Vec3 a() const { return {axis[0].a, axis[1].a, axis[2].a}; }
};

}  // namespace ns
