#include "core/control/third_order_filter.hpp"

#include <cmath>

namespace ns {

void ThirdOrderFilter::reset(float p0, float v0, float a0) {
    p = p0;
    v = v0;
    a = a0;
    last_input = p0;
}

void ThirdOrderFilter::step(float dt_s, float input) {
    if (!(dt_s > 0.0f)) {
        last_input = input;
        return;
    }
    const float l = lambda_rad_s;
    const float t = dt_s;
    // Particular solution for u(τ) = u0 + r τ: p = u − 3r/Λ, v = r, a = 0 (r = 0 for ZOH).
    const float r = linear_hold ? (input - last_input) / t : 0.0f;
    const float lag = 3.0f * r / l;
    const float e0 = p - ((linear_hold ? last_input : input) - lag);
    const float e1 = v - r;
    const float e2 = a;
    // N = [[Λ,1,0],[0,Λ,1],[−Λ³,−3Λ²,−2Λ]], N² = [[Λ²,2Λ,1],[−Λ³,−2Λ²,−Λ],[Λ⁴,2Λ³,Λ²]].
    const float l2 = l * l, l3 = l2 * l, l4 = l3 * l;
    const float n0 = l * e0 + e1;
    const float n1 = l * e1 + e2;
    const float n2 = -l3 * e0 - 3.0f * l2 * e1 - 2.0f * l * e2;
    const float m0 = l2 * e0 + 2.0f * l * e1 + e2;
    const float m1 = -l3 * e0 - 2.0f * l2 * e1 - l * e2;
    const float m2 = l4 * e0 + 2.0f * l3 * e1 + l2 * e2;
    const float ex = std::exp(-l * t);
    const float h = 0.5f * t * t;
    // eq. 18, exact: x⁺ = x_p(t) + e^{−Λt}(e + t N e + t²/2 N² e)
    p = (input - lag) + ex * (e0 + t * n0 + h * m0);
    v = r + ex * (e1 + t * n1 + h * m1);
    a = ex * (e2 + t * n2 + h * m2);
    last_input = input;
}

void ThirdOrderFilter3::setLambda(float lambda_rad_s) {
    for (auto& f : axis) {
        f.lambda_rad_s = lambda_rad_s;
    }
}

void ThirdOrderFilter3::setLinearHold(bool on) {
    for (auto& f : axis) {
        f.linear_hold = on;
    }
}

void ThirdOrderFilter3::reset(const Vec3& p0, const Vec3& v0, const Vec3& a0) {
    for (int i = 0; i < 3; ++i) {
        axis[i].reset(p0[i], v0[i], a0[i]);
    }
}

void ThirdOrderFilter3::step(float dt_s, const Vec3& in) {
    for (int i = 0; i < 3; ++i) {
        axis[i].step(dt_s, in[i]);
    }
}

}  // namespace ns
